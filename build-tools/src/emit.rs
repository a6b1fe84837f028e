//! Emit stage: straight-line programs → formatted Rust source for one model.
//!
//! In: the parsed model (names, docs, parameters) and one [`Program`] per generated
//! function. Out: the text of `crane-models/src/generated/<id>.rs`, formatted by
//! prettyplease. Every identifier comes from a validated model name or is generated
//! here, and every text from the model file enters as a string literal, so a model file
//! cannot inject code.

use crate::parse::ModelFile;
use crate::simplify::{Input, Node, NodeId, Program};
use num_traits::ToPrimitive;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

/// The command that writes generated files, named in their headers.
pub const GENERATE_COMMAND: &str = "cargo run --release -p build-tools -- generate";
/// The command that checks generated files are fresh.
pub const CHECK_COMMAND: &str = "cargo run --release -p build-tools -- check";

/// The six generated functions of a model, as programs.
pub struct Programs {
    /// M(q), upper triangle only.
    pub mass_matrix: Program,
    /// M (upper triangle, block 0), C (block 1) and G (block 2) in one program, so the
    /// three share sin/cos and subexpressions.
    pub mass_coriolis_gravity: Program,
    /// C(q, q̇).
    pub coriolis_matrix: Program,
    /// G(q).
    pub gravity_vector: Program,
    /// Ṁ(q, q̇), upper triangle only.
    pub mass_matrix_dot: Program,
    /// ∂G/∂q, upper triangle only.
    pub gravity_jacobian: Program,
    /// T(q, q̇).
    pub kinetic_energy: Program,
    /// V(q).
    pub potential_energy: Program,
    /// Each derived parameter from the parameters before it.
    pub derived_parameters: Vec<Program>,
}

/// The header every generated file starts with.
pub fn header(source_path: &str) -> String {
    format!(
        "// @generated from {source_path} by `{GENERATE_COMMAND}`.\n\
         // Do not edit: change the model file and regenerate. `{CHECK_COMMAND}` fails while this file is stale.\n\n"
    )
}

/// The module for `model` as tokens: inner attributes and items of the generated file, the
/// same for the generator (which formats them) and the `model!` macro (which wraps them in
/// a `mod`). Paths go through `::crane_models`, which resolves inside that crate too.
pub fn model_tokens(model: &ModelFile, programs: &Programs) -> TokenStream {
    let n = model.coordinates.len();
    let size = index(n);
    let names = Names::new(model);
    let type_name = format_ident!("{}", model.name);
    let id = &model.id;
    let title = &model.title;
    let source = &model.source;
    let path = &model.path;
    let module_doc = doc_lines(&format!(
        "{title}.\n\nSource: {source}.\n\nGenerated from `{path}`."
    ));
    let struct_doc = format!(" {title} (`{path}`).");

    let param_fields = model.parameters.iter().map(|p| {
        let name = format_ident!("{}", p.name.text);
        let doc = format!(
            " {} (unit: {}).",
            markdown_text(&p.doc),
            markdown_text(&p.unit)
        );
        quote! { #[doc = #doc] pub #name: Real, }
    });
    let derived_fields = model.derived.iter().map(|d| {
        let name = format_ident!("{}", d.name.text);
        let formula = model
            .text
            .get(d.expr.span.start..d.expr.span.end)
            .unwrap_or_default();
        let doc = format!(
            " Derived parameter `{} = {}`, set by `params_from_values` from the parameters above.",
            d.name.text,
            formula.replace('`', "'")
        );
        quote! { #[doc = #doc] pub #name: Real, }
    });
    let param_defaults: Vec<Literal> = model.parameters.iter().map(|p| float(p.value)).collect();
    let param_names: Vec<Ident> = model
        .parameters
        .iter()
        .map(|p| format_ident!("{}", p.name.text))
        .collect();
    let derived_names: Vec<Ident> = model
        .derived
        .iter()
        .map(|d| format_ident!("{}", d.name.text))
        .collect();
    let derived_values = programs
        .derived_parameters
        .iter()
        .map(|program| function_body(&names, program, Shape::Scalar, Parameters::Locals));
    let param_indices: Vec<Literal> = (0..model.parameters.len()).map(index).collect();
    let param_count = index(model.parameters.len());
    let param_infos = model.parameters.iter().map(|p| {
        let (name, unit, doc) = (&p.name.text, &p.unit, &p.doc);
        let v = float(p.value);
        quote! { ParameterInfo { name: #name, unit: #unit, doc: #doc, default: #v }, }
    });
    let coordinate_infos = model.coordinates.iter().map(|c| {
        let (name, unit, doc, actuated) = (&c.name.text, &c.unit, &c.doc, c.actuated);
        let text = &c.domain.text;
        let lower = option_float(c.domain.lower);
        let upper = option_float(c.domain.upper);
        let (lower_inclusive, upper_inclusive) =
            (c.domain.lower_inclusive, c.domain.upper_inclusive);
        quote! {
            CoordinateInfo {
                name: #name, unit: #unit, doc: #doc, actuated: #actuated,
                domain: Interval {
                    lower: #lower, upper: #upper,
                    lower_inclusive: #lower_inclusive, upper_inclusive: #upper_inclusive,
                    text: #text,
                },
            },
        }
    });

    let mass_matrix = function_body(
        &names,
        &programs.mass_matrix,
        Shape::Symmetric(n),
        Parameters::Struct,
    );
    let coriolis_matrix = function_body(
        &names,
        &programs.coriolis_matrix,
        Shape::Square(n),
        Parameters::Struct,
    );
    let gravity_vector = function_body(
        &names,
        &programs.gravity_vector,
        Shape::Vector(n),
        Parameters::Struct,
    );
    let mass_matrix_dot = function_body(
        &names,
        &programs.mass_matrix_dot,
        Shape::Symmetric(n),
        Parameters::Struct,
    );
    let mass_coriolis_gravity = function_body(
        &names,
        &programs.mass_coriolis_gravity,
        Shape::MassCoriolisGravity(n),
        Parameters::Struct,
    );
    let gravity_jacobian = function_body(
        &names,
        &programs.gravity_jacobian,
        Shape::Symmetric(n),
        Parameters::Struct,
    );
    let kinetic_energy = function_body(
        &names,
        &programs.kinetic_energy,
        Shape::Scalar,
        Parameters::Struct,
    );
    let potential_energy = function_body(
        &names,
        &programs.potential_energy,
        Shape::Scalar,
        Parameters::Struct,
    );
    let (q_mm, _, p_mm) = arg_names(&programs.mass_matrix);
    let (q_c, qd_c, p_c) = arg_names(&programs.coriolis_matrix);
    let (q_g, _, p_g) = arg_names(&programs.gravity_vector);
    let (q_md, qd_md, p_md) = arg_names(&programs.mass_matrix_dot);
    let (q_gj, _, p_gj) = arg_names(&programs.gravity_jacobian);
    let (q_mcg, qd_mcg, p_mcg) = arg_names(&programs.mass_coriolis_gravity);
    let (q_t, qd_t, p_t) = arg_names(&programs.kinetic_energy);
    let (q_v, _, p_v) = arg_names(&programs.potential_energy);

    let tokens = quote! {
        #(#![doc = #module_doc])*
        #![allow(non_snake_case, clippy::all)]

        use ::crane_models::runtime::{lit, CoordinateInfo, Interval, LagrangianModel, ParameterInfo};
        use nalgebra::{RealField, SMatrix, SVector};

        #[doc = " Parameters, with the source's values as defaults."]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params<Real> {
            #(#param_fields)*
            #(#derived_fields)*
        }

        impl Default for Params<f64> {
            fn default() -> Self {
                <#type_name as LagrangianModel<#size>>::params_from_values(&[#(#param_defaults),*])
                    .expect("one default per parameter")
            }
        }

        #[doc = #struct_doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct #type_name;

        impl LagrangianModel<#size> for #type_name {
            type Params<Real: RealField + Copy> = Params<Real>;

            const ID: &'static str = #id;
            const NAME: &'static str = stringify!(#type_name);
            const TITLE: &'static str = #title;
            const SOURCE: &'static str = #source;
            const COORDINATES: &'static [CoordinateInfo] = &[#(#coordinate_infos)*];
            const PARAMETERS: &'static [ParameterInfo] = &[#(#param_infos)*];

            fn params_from_values<Real: RealField + Copy>(values: &[Real]) -> Option<Params<Real>> {
                if values.len() != #param_count {
                    return None;
                }
                #(let #param_names = values[#param_indices];)*
                #(let #derived_names = { #derived_values };)*
                Some(Params { #(#param_names,)* #(#derived_names,)* })
            }

            fn params_values<Real: RealField + Copy>(params: &Params<Real>) -> Vec<Real> {
                vec![#(params.#param_names),*]
            }

            fn mass_matrix<Real: RealField + Copy>(#p_mm: &Params<Real>, #q_mm: &SVector<Real, #size>) -> SMatrix<Real, #size, #size> {
                #mass_matrix
            }

            fn coriolis_matrix<Real: RealField + Copy>(#p_c: &Params<Real>, #q_c: &SVector<Real, #size>, #qd_c: &SVector<Real, #size>) -> SMatrix<Real, #size, #size> {
                #coriolis_matrix
            }

            fn gravity_vector<Real: RealField + Copy>(#p_g: &Params<Real>, #q_g: &SVector<Real, #size>) -> SVector<Real, #size> {
                #gravity_vector
            }

            fn mass_matrix_dot<Real: RealField + Copy>(#p_md: &Params<Real>, #q_md: &SVector<Real, #size>, #qd_md: &SVector<Real, #size>) -> SMatrix<Real, #size, #size> {
                #mass_matrix_dot
            }

            fn mass_coriolis_gravity<Real: RealField + Copy>(#p_mcg: &Params<Real>, #q_mcg: &SVector<Real, #size>, #qd_mcg: &SVector<Real, #size>) -> (SMatrix<Real, #size, #size>, SMatrix<Real, #size, #size>, SVector<Real, #size>) {
                #mass_coriolis_gravity
            }

            fn gravity_jacobian<Real: RealField + Copy>(#p_gj: &Params<Real>, #q_gj: &SVector<Real, #size>) -> SMatrix<Real, #size, #size> {
                #gravity_jacobian
            }

            fn kinetic_energy<Real: RealField + Copy>(#p_t: &Params<Real>, #q_t: &SVector<Real, #size>, #qd_t: &SVector<Real, #size>) -> Real {
                #kinetic_energy
            }

            fn potential_energy<Real: RealField + Copy>(#p_v: &Params<Real>, #q_v: &SVector<Real, #size>) -> Real {
                #potential_energy
            }
        }
    };
    tokens
}

/// Rust source of the module for `model`, as the generator writes it.
pub fn emit_model(model: &ModelFile, programs: &Programs) -> String {
    format!(
        "{}{}",
        header(&model.path),
        format_module(model_tokens(model, programs))
    )
}

/// Module tokens (inner attributes and items) formatted the way generated files are.
pub fn format_module(tokens: TokenStream) -> String {
    let file: syn::File = syn::parse2(tokens).expect("generated tokens are valid Rust");
    space_items(&prettyplease::unparse(&file))
}

/// Source of the registry module listing every model.
pub fn emit_registry(models: &[(String, String, usize)]) -> String {
    let mods = models.iter().map(|(id, _, _)| {
        let m = format_ident!("{}", id);
        quote! { #[rustfmt::skip] pub mod #m; }
    });
    let entries = models.iter().map(|(id, name, n)| {
        let m = format_ident!("{}", id);
        let t = format_ident!("{}", name);
        let n = index(*n);
        quote! { &Erased::<#m::#t, #n>::NEW, }
    });
    let tokens = quote! {
        #![doc = " Every generated model, and a registry of them by id."]

        #(#mods)*

        use crate::runtime::{Erased, Model};

        #[doc = " Every generated model, ordered by id."]
        pub static MODELS: &[&dyn Model] = &[#(#entries)*];

    };
    let file: syn::File = syn::parse2(tokens).expect("generated tokens are valid Rust");
    // prettyplease leaves macro bodies on run-on lines; this one is written one model per line.
    let mut callback = String::from(
        "\n/// Invokes `$callback!(module, Type, N)` for every generated model, so generic code\n\
         /// (tests, benchmarks) covers a new model without being edited.\n\
         #[macro_export]\nmacro_rules! for_each_model {\n    ($callback:ident) => {\n",
    );
    for (id, name, n) in models {
        callback.push_str(&format!("        $callback!({id}, {name}, {n});\n"));
    }
    callback.push_str("    };\n}\n");
    let code = space_items(&prettyplease::unparse(&file));
    let text = format!("{}{code}{callback}", header("models/*.toml"));
    debug_assert!(syn::parse_file(&text).is_ok(), "registry is valid Rust");
    text
}

/// Model-file text as literal Markdown in a doc comment: brackets, angle brackets and
/// backticks are escaped so rustdoc reads no links, HTML or code spans into it.
fn markdown_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '[' | ']' | '<' | '>' | '`' | '\\' | '*') {
            out.push('\\');
        }
        out.push(if c == '\n' || c == '\r' { ' ' } else { c });
    }
    out
}

/// One doc attribute per line, so prettyplease prints `//!` / `///` lines.
fn doc_lines(text: &str) -> Vec<String> {
    text.lines()
        .map(|l| {
            if l.is_empty() {
                String::new()
            } else {
                format!(" {l}")
            }
        })
        .collect()
}

/// A blank line after each top-level or impl-level item and after the module header,
/// which prettyplease does not put in.
fn space_items(code: &str) -> String {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = String::with_capacity(code.len() + 256);
    for (i, line) in lines.iter().enumerate() {
        out.push_str(line);
        out.push('\n');
        let Some(next) = lines.get(i + 1) else {
            continue;
        };
        let closes_item = *line == "}"
            || *line == "    }"
            || (line.starts_with("pub struct ") && line.ends_with(';'))
            || (line.starts_with("pub mod ") && !next.starts_with("pub mod "));
        let next_closes = next.trim() == "}";
        let header_ends =
            line.starts_with("#![") || (line.starts_with("use ") && !next.starts_with("use "));
        let doc_ends = line.starts_with("//!") && !next.starts_with("//!");
        if ((closes_item && !next_closes) || header_ends || doc_ends) && !next.is_empty() {
            out.push('\n');
        }
    }
    out
}

fn index(i: usize) -> Literal {
    Literal::usize_unsuffixed(i)
}

fn float(v: f64) -> Literal {
    // f64_unsuffixed prints the shortest representation that round-trips.
    let v = if v == 0.0 { 0.0 } else { v };
    Literal::f64_unsuffixed(v)
}

fn option_float(v: Option<f64>) -> TokenStream {
    match v {
        Some(v) => {
            let lit = float(v.abs());
            if v < 0.0 {
                quote! { Some(-#lit) }
            } else {
                quote! { Some(#lit) }
            }
        }
        None => quote! { None },
    }
}

/// Argument names, `_`-prefixed when the program does not read them.
fn arg_names(program: &Program) -> (Ident, Ident, Ident) {
    let (mut uses_q, mut uses_qd, mut uses_p) = (false, false, false);
    for id in program.live_nodes() {
        match program.node(id) {
            Node::Input(Input::Coordinate(_)) => uses_q = true,
            Node::Input(Input::Velocity(_)) => uses_qd = true,
            Node::Input(Input::Parameter(_)) => uses_p = true,
            _ => {}
        }
    }
    let name = |used: bool, n: &str| {
        if used {
            format_ident!("{}", n)
        } else {
            format_ident!("_{}", n)
        }
    };
    (
        name(uses_q, "q"),
        name(uses_qd, "qd"),
        name(uses_p, "params"),
    )
}

struct Names {
    coordinates: Vec<String>,
    parameters: Vec<String>,
}

impl Names {
    fn new(model: &ModelFile) -> Self {
        Names {
            coordinates: model
                .coordinates
                .iter()
                .map(|c| c.name.text.clone())
                .collect(),
            parameters: model
                .parameters
                .iter()
                .map(|p| &p.name)
                .chain(model.derived.iter().map(|d| &d.name))
                .map(|n| n.text.clone())
                .collect(),
        }
    }

    fn input(&self, input: Input) -> Ident {
        match input {
            Input::Coordinate(i) => format_ident!("{}", self.coordinates[i]),
            Input::Velocity(i) => format_ident!("{}_dot", self.coordinates[i]),
            Input::Parameter(i) => format_ident!("{}", self.parameters[i]),
            Input::Pi => format_ident!("pi"),
        }
    }
}

#[derive(Clone, Copy)]
enum Shape {
    Scalar,
    Vector(usize),
    Square(usize),
    Symmetric(usize),
    /// (M, C, G): blocks 0 (symmetric), 1 and 2.
    MassCoriolisGravity(usize),
}

struct Body<'a> {
    names: &'a Names,
    program: &'a Program,
    bound: HashMap<NodeId, Ident>,
}

/// Where a function reads parameters from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Parameters {
    /// Fields of `params`.
    Struct,
    /// Locals of the same names already in scope.
    Locals,
}

fn function_body(
    names: &Names,
    program: &Program,
    shape: Shape,
    parameters: Parameters,
) -> TokenStream {
    let live = program.live_nodes();
    let uses = program.use_counts();
    let mut body = Body {
        names,
        program,
        bound: HashMap::new(),
    };
    let mut statements = Vec::new();
    let mut temp = 0usize;

    // Arguments first, in argument order, only those that are read.
    let mut inputs: Vec<(Input, NodeId)> = live
        .iter()
        .filter_map(|&id| match program.node(id) {
            Node::Input(i) => Some((*i, id)),
            _ => None,
        })
        .collect();
    inputs.sort();
    for (input, id) in inputs {
        let name = names.input(input);
        if parameters == Parameters::Locals && matches!(input, Input::Parameter(_)) {
            body.bound.insert(id, name);
            continue;
        }
        let value = match input {
            Input::Coordinate(i) => {
                let i = index(i);
                quote! { q[#i] }
            }
            Input::Velocity(i) => {
                let i = index(i);
                quote! { qd[#i] }
            }
            Input::Parameter(_) => quote! { params.#name },
            Input::Pi => quote! { Real::pi() },
        };
        statements.push(quote! { let #name = #value; });
        body.bound.insert(id, name);
    }

    // The arguments of sin/cos are bound so each angle's sin and cos are computed once.
    let mut trig_args: Vec<NodeId> = live
        .iter()
        .filter_map(|&id| match program.node(id) {
            Node::Sin(x) | Node::Cos(x) => Some(*x),
            _ => None,
        })
        .collect();
    trig_args.sort();
    trig_args.dedup();

    for &id in &live {
        if body.bound.contains_key(&id) {
            continue;
        }
        let node = program.node(id);
        match node {
            Node::Sin(x) | Node::Cos(x) => {
                let x = *x;
                let arg = body.bind_arg(x, &mut statements, &mut temp);
                let sin = find(program, &live, &Node::Sin(x));
                let cos = find(program, &live, &Node::Cos(x));
                let sin_name = format_ident!("sin_{}", arg);
                let cos_name = format_ident!("cos_{}", arg);
                match (sin, cos) {
                    (Some(s), Some(c)) => {
                        statements.push(quote! { let (#sin_name, #cos_name) = #arg.sin_cos(); });
                        body.bound.insert(s, sin_name);
                        body.bound.insert(c, cos_name);
                    }
                    (Some(s), None) => {
                        statements.push(quote! { let #sin_name = #arg.sin(); });
                        body.bound.insert(s, sin_name);
                    }
                    (None, Some(c)) => {
                        statements.push(quote! { let #cos_name = #arg.cos(); });
                        body.bound.insert(c, cos_name);
                    }
                    (None, None) => unreachable!("id is one of them"),
                }
            }
            Node::Num(_) | Node::Input(_) => {}
            _ if uses[id.0 as usize] >= 2 && !trig_args.contains(&id) => {
                let name = format_ident!("t{}", temp);
                temp += 1;
                let value = body.expr(id);
                statements.push(quote! { let #name = #value; });
                body.bound.insert(id, name);
            }
            _ => {}
        }
    }

    let tail = match shape {
        Shape::Scalar => {
            let value = program.outputs[0]
                .value
                .map_or_else(|| quote! { lit::<Real>(0.0) }, |v| body.expr(v));
            quote! { #value }
        }
        Shape::Vector(n) => {
            let sets = program.outputs.iter().filter_map(|o| {
                o.value.map(|v| {
                    let e = body.expr(v);
                    let r = index(o.row);
                    quote! { vector[#r] = #e; }
                })
            });
            let sets: Vec<_> = sets.collect();
            let binding = if sets.is_empty() {
                quote! { let vector }
            } else {
                quote! { let mut vector }
            };
            let n = index(n);
            quote! {
                #binding = SVector::<Real, #n>::zeros();
                #(#sets)*
                vector
            }
        }
        Shape::MassCoriolisGravity(n) => {
            let mut sets = Vec::new();
            for o in &program.outputs {
                let Some(v) = o.value else { continue };
                let e = body.expr(v);
                let (r, c) = (index(o.row), index(o.col));
                match o.block {
                    0 => {
                        sets.push(quote! { mass[(#r, #c)] = #e; });
                        if o.row != o.col {
                            sets.push(quote! { mass[(#c, #r)] = mass[(#r, #c)]; });
                        }
                    }
                    1 => sets.push(quote! { coriolis[(#r, #c)] = #e; }),
                    _ => sets.push(quote! { gravity[#r] = #e; }),
                }
            }
            let n = index(n);
            let written = |block: usize| {
                program
                    .outputs
                    .iter()
                    .any(|o| o.block == block && o.value.is_some())
            };
            let binding = |block: usize, name: &str| {
                let name = format_ident!("{}", name);
                if written(block) {
                    quote! { let mut #name }
                } else {
                    quote! { let #name }
                }
            };
            let (mass, coriolis, gravity) = (
                binding(0, "mass"),
                binding(1, "coriolis"),
                binding(2, "gravity"),
            );
            quote! {
                #mass = SMatrix::<Real, #n, #n>::zeros();
                #coriolis = SMatrix::<Real, #n, #n>::zeros();
                #gravity = SVector::<Real, #n>::zeros();
                #(#sets)*
                (mass, coriolis, gravity)
            }
        }
        Shape::Square(n) | Shape::Symmetric(n) => {
            let symmetric = matches!(shape, Shape::Symmetric(_));
            let mut sets = Vec::new();
            for o in &program.outputs {
                if let Some(v) = o.value {
                    let e = body.expr(v);
                    let (r, c) = (index(o.row), index(o.col));
                    sets.push(quote! { matrix[(#r, #c)] = #e; });
                    if symmetric && o.row != o.col {
                        sets.push(quote! { matrix[(#c, #r)] = matrix[(#r, #c)]; });
                    }
                }
            }
            let binding = if sets.is_empty() {
                quote! { let matrix }
            } else {
                quote! { let mut matrix }
            };
            let n = index(n);
            quote! {
                #binding = SMatrix::<Real, #n, #n>::zeros();
                #(#sets)*
                matrix
            }
        }
    };
    quote! { #(#statements)* #tail }
}

fn find(program: &Program, live: &[NodeId], node: &Node) -> Option<NodeId> {
    live.iter().copied().find(|&id| program.node(id) == node)
}

impl Body<'_> {
    /// Name of the argument of a sin/cos, binding it to a temporary when it is compound.
    fn bind_arg(
        &mut self,
        x: NodeId,
        statements: &mut Vec<TokenStream>,
        temp: &mut usize,
    ) -> Ident {
        if let Some(name) = self.bound.get(&x) {
            return name.clone();
        }
        let name = format_ident!("t{}", *temp);
        *temp += 1;
        let value = self.expr(x);
        statements.push(quote! { let #name = #value; });
        self.bound.insert(x, name.clone());
        name
    }

    /// The expression for `id`, inlining what is not bound.
    fn expr(&self, id: NodeId) -> TokenStream {
        if let Some(name) = self.bound.get(&id) {
            return quote! { #name };
        }
        match self.program.node(id) {
            Node::Num(c) => {
                let v = float(c.to_f64().unwrap_or(f64::NAN));
                quote! { lit::<Real>(#v) }
            }
            Node::Input(i) => {
                let name = self.names.input(*i);
                quote! { #name }
            }
            Node::Sin(x) => {
                let x = self.operand(*x);
                quote! { #x.sin() }
            }
            Node::Cos(x) => {
                let x = self.operand(*x);
                quote! { #x.cos() }
            }
            Node::Sqrt(x) => {
                let x = self.operand(*x);
                quote! { #x.sqrt() }
            }
            Node::Root(x, n) => {
                let x = self.operand(*x);
                let e = float(1.0 / *n as f64);
                quote! { #x.powf(lit::<Real>(#e)) }
            }
            Node::Recip(x) => {
                let x = self.factor(*x);
                quote! { lit::<Real>(1.0) / #x }
            }
            Node::Pow(x, k) => {
                if self.is_name(*x) && *k <= 3 {
                    // x * x is cheaper than powi for the small powers models have
                    let parts: Vec<TokenStream> = (0..*k).map(|_| self.expr(*x)).collect();
                    join(&parts, quote! { * })
                } else {
                    let x = self.operand(*x);
                    let k = *k as i32;
                    quote! { #x.powi(#k) }
                }
            }
            Node::Mul(factors) => {
                let parts: Vec<TokenStream> = factors.iter().map(|&f| self.factor(f)).collect();
                join(&parts, quote! { * })
            }
            Node::Sum(terms) => {
                let mut out = TokenStream::new();
                for (index, &(minus, t)) in terms.iter().enumerate() {
                    // a subtracted sum keeps its parentheses; the lowering flattens most away
                    let e = if minus
                        && !self.is_name(t)
                        && matches!(self.program.node(t), Node::Sum(_))
                    {
                        let inner = self.expr(t);
                        quote! { (#inner) }
                    } else {
                        self.expr(t)
                    };
                    if index == 0 {
                        if minus {
                            out.extend(quote! { -#e });
                        } else {
                            out.extend(e);
                        }
                    } else if minus {
                        out.extend(quote! { - #e });
                    } else {
                        out.extend(quote! { + #e });
                    }
                }
                out
            }
            Node::Neg(x) => {
                let x = self.factor(*x);
                quote! { -#x }
            }
        }
    }

    fn is_name(&self, id: NodeId) -> bool {
        self.bound.contains_key(&id) || matches!(self.program.node(id), Node::Input(_))
    }

    /// `id` as a factor of a product: sums and negations in parentheses.
    fn factor(&self, id: NodeId) -> TokenStream {
        let e = self.expr(id);
        if self.is_name(id) {
            return e;
        }
        match self.program.node(id) {
            Node::Sum(_) | Node::Neg(_) | Node::Recip(_) => quote! { (#e) },
            _ => e,
        }
    }

    /// `id` as the receiver of a method call: anything compound in parentheses.
    fn operand(&self, id: NodeId) -> TokenStream {
        let e = self.expr(id);
        if self.is_name(id) {
            return e;
        }
        match self.program.node(id) {
            Node::Num(_)
            | Node::Input(_)
            | Node::Sin(_)
            | Node::Cos(_)
            | Node::Sqrt(_)
            | Node::Root(..) => e,
            _ => quote! { (#e) },
        }
    }
}

fn join(parts: &[TokenStream], sep: TokenStream) -> TokenStream {
    let mut out = TokenStream::new();
    for (i, p) in parts.iter().enumerate() {
        if i > 0 {
            out.extend(sep.clone());
        }
        out.extend(p.clone());
    }
    out
}
