//! Emit stage: straight-line programs → formatted Rust source for one model.
//!
//! In: the parsed model (names, docs, parameters) and [`Programs`], one per row of
//! `FUNCTIONS` (in `functions.rs`). Out: the text of
//! `crane-models/src/generated/<id>.rs`, formatted by prettyplease. Signatures, locals and
//! returns come from the function table; a `Printer` (module `program`) turns one program into
//! statements, in Rust here and in C in [`c`] ([`casadi`] wraps that C for CasADi, [`fmu`] as an FMU).
//! Every identifier is a validated model name or one of [`crate::names`], and every text
//! from the model file enters as a string literal or an escaped doc line, so a model file
//! cannot inject code.

use crate::functions::{Argument, Function, Kind, Quantity, Shape};
use crate::names;
use crate::parse::ModelFile;
use crate::parse::visual::{BodyShape, LinkKind, Size, Visual};
use crate::simplify::{Input, Node, NodeId, Program, Programs};
use crate::symbolic::Elementary;
use proc_macro2::{Ident, Literal, TokenStream, TokenTree};
use program::{Call, Printer, Syntax};
use quote::{format_ident, quote};

pub mod c;
pub mod casadi;
pub mod fmu;
mod program;

/// The command that writes generated files, named in their headers.
pub const GENERATE_COMMAND: &str = "cargo run --release -p build-tools -- generate";
/// The command that checks generated files are fresh.
pub const CHECK_COMMAND: &str = "cargo run --release -p build-tools -- check";

/// The header every generated file starts with. `source_path` has no control characters
/// (the parser refuses such paths), so it stays on its comment line.
pub fn header(source_path: &str) -> String {
    format!(
        "// @generated from {source_path} by `{GENERATE_COMMAND}`.\n\
         // Do not edit: change the model file and regenerate. `{CHECK_COMMAND}` fails while this file is stale.\n\n"
    )
}

/// The module for `model` as tokens: inner attributes and items of the generated file, the
/// same for the generator (which formats them) and the `model!` macro (which wraps them in
/// a `mod`). Paths go through `::crane_models`, which resolves inside that crate too.
pub(crate) fn model_tokens(model: &ModelFile, programs: &Programs) -> TokenStream {
    let n = model.coordinates.len();
    let size = index(n);
    let names = Names::new(model, &programs.parameters);
    let type_name = format_ident!("{}", model.name);
    let (id, name, title, source) = (&model.id, &model.name, &model.title, &model.source);
    let path = markdown_text(&model.path);
    let module_doc = doc_lines(&format!(
        "{}.\n\nSource: {}.\n\nGenerated from `{path}`.\n\n{}",
        markdown_text(title),
        markdown_text(source),
        equations_doc(model, &programs.equations)
    ));
    let struct_doc = format!(" {} (`{path}`).", markdown_text(title));
    let params = params_struct(model, &names, &programs.parameters);
    let (coordinates, parameters) = (coordinate_infos(model), parameter_infos(model));
    let inputs = input_infos(model, &unit_columns(programs, n, model.input_names().len()));
    let param_names: Vec<Ident> = names.base_parameters().collect();
    let param_indices = (0..param_names.len()).map(index);
    let param_count = index(param_names.len());
    let marker = param_names
        .is_empty()
        .then(|| quote! { _real: ::core::marker::PhantomData });
    let functions = programs
        .iter()
        .map(|(f, program)| function_item(&names, f, program, n));
    let pattern = cholesky_pattern(programs, n);
    let scene = visual_scene(&model.visual);
    let items = quote! {
        #params

        #[doc = #struct_doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct #type_name;

        impl LagrangianModel<#size> for #type_name {
            type Params<Real: SimdRealField + Copy> = Params<Real>;

            const ID: &'static str = #id;
            const NAME: &'static str = #name;
            const TITLE: &'static str = #title;
            const SOURCE: &'static str = #source;
            const COORDINATES: &'static [CoordinateInfo] = &[#(#coordinates)*];
            const PARAMETERS: &'static [ParameterInfo] = &[#(#parameters)*];
            const INPUTS: &'static [InputInfo] = &[#(#inputs)*];
            const CHOLESKY_PATTERN: [[bool; #size]; #size] = #pattern;
            const VISUAL: visual::Scene = #scene;

            fn params_from_slice<Real: SimdRealField + Copy>(values: &[Real]) -> Option<Params<Real>> {
                if values.len() != #param_count {
                    return None;
                }
                Some(Params::new(ParameterValues { #(#param_names: values[#param_indices],)* #marker }))
            }

            fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
                vec![#(params.#param_names),*]
            }

            #(#functions)*
        }
    };
    let lit = mentions(&items, "lit").then(|| quote! { lit, });
    let zeros = mentions(&items, "zeros").then(|| quote! { zeros, });
    let forward = mentions(&items, "ForwardDynamicsDerivatives")
        .then(|| quote! { ForwardDynamicsDerivatives, });
    quote! {
        #(#![doc = #module_doc])*
        #![allow(non_snake_case, clippy::all)]

        use ::crane_models::runtime::{#lit CoordinateInfo, #forward InputInfo, Interval, LagrangianModel, ModelError, ParameterInfo, visual, #zeros};
        use nalgebra::{DMatrix, RealField, SMatrix, SVector, SimdRealField};

        #items
    }
}

/// The longest line of the equations in the module documentation; a longer formula wraps
/// before a `+` or `-` between terms.
const EQUATION_WIDTH: usize = 96;

/// The equations of motion as a section of the module documentation: what a reviewer
/// checks, where the code below is the same in factored, straight-line form.
fn equations_doc(model: &ModelFile, equations: &[crate::simplify::Equation]) -> String {
    let names: Vec<&str> = model
        .coordinates
        .iter()
        .map(|c| c.name.text.as_str())
        .collect();
    let mut out = format!(
        "# Equations of motion\n\nM(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = ({}), as derived, \
         before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).\n",
        names.join(", ")
    );
    for equation in equations {
        out.push_str(&format!("\n{}:\n\n```text\n", equation.heading));
        if equation.entries.is_empty() {
            out.push_str("0\n");
        }
        for (entry, formula) in &equation.entries {
            out.push_str(&wrapped(&format!("{entry} = {formula}"), entry.len() + 3));
        }
        out.push_str("```\n");
    }
    out
}

/// `line` broken before ` + ` and ` - ` so that no line passes [`EQUATION_WIDTH`] where a
/// break is possible, continuation lines indented by `indent`.
fn wrapped(line: &str, indent: usize) -> String {
    let mut out = String::new();
    let mut current = String::new();
    let mut rest = line;
    while !rest.is_empty() {
        // the next term: up to the next ` + ` or ` - ` after the first character
        let cut = [" + ", " - "]
            .iter()
            .filter_map(|sep| rest[1..].find(sep).map(|i| i + 1))
            .min()
            .unwrap_or(rest.len());
        let (term, tail) = rest.split_at(cut);
        if !current.is_empty() && current.chars().count() + term.chars().count() > EQUATION_WIDTH {
            out.push_str(current.trim_end());
            out.push('\n');
            current = " ".repeat(indent);
            current.push_str(term.trim_start());
        } else {
            current.push_str(term);
        }
        rest = tail;
    }
    out.push_str(current.trim_end());
    out.push('\n');
    out
}

/// `ParameterValues<Real>`, one public field per base parameter, and `Params<Real>`, what
/// the functions take: the values (read through `Deref`, never written) and the outputs of
/// the parameters' program as private fields, computed by `Params::new` from the values.
/// Nothing can change a value without building `Params` again, so no computed field can go
/// stale.
fn params_struct(model: &ModelFile, names: &Names, parameters: &Program) -> TokenStream {
    let fields = model.parameters.iter().map(|p| {
        let name = format_ident!("{}", p.name.text);
        let doc = format!(
            " {} (unit: {}).",
            markdown_text(&p.doc),
            markdown_text(&p.unit)
        );
        quote! { #[doc = #doc] pub #name: Real, }
    });
    let marker = model.parameters.is_empty().then(|| {
        quote! {
            #[doc = " The model has no parameters; this only carries the scalar type."]
            pub _real: ::core::marker::PhantomData<Real>,
        }
    });
    let mut doc = vec![
        " The parameters as the functions take them: their values, read through `Deref`".to_owned(),
        " (`params.m`) and never written, and what the functions compute from them alone,"
            .to_owned(),
        " computed once by [`Params::new`]. Changing a value means building `Params` again,"
            .to_owned(),
        " so nothing computed from the values can go stale.".to_owned(),
    ];
    if !model.derived.is_empty() {
        doc.push(String::new());
        doc.push(" Derived parameters, computed with the rest:".to_owned());
        doc.push(String::new());
        for d in &model.derived {
            let formula = model
                .text
                .get(d.expr.span.start..d.expr.span.end)
                .unwrap_or_default();
            doc.push(format!(
                " - `{} = {}`",
                d.name.text,
                markdown_text(formula).replace('`', "'")
            ));
        }
    }
    let hoisted = names.hoisted.iter().map(|h| format_ident!("{}", h));
    // each field says what it holds, so a reviewer can check it against the model file
    let formulas = parameters
        .outputs
        .iter()
        .zip(&names.hoisted)
        .map(|(o, name)| {
            let value = o.value.map_or_else(
                || "0".to_owned(),
                |v| formula(parameters, names, v, Precedence::Sum),
            );
            format!(" `{name} = {value}`")
        });
    let body = Printer::new(Rust::functions(), names, parameters).parameters_body();
    quote! {
        #[doc = " Parameter values, with the source's values as defaults."]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct ParameterValues<Real> {
            #(#fields)*
            #marker
        }

        #(#[doc = #doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params<Real> {
            values: ParameterValues<Real>,
            #(#[doc = #formulas] #hoisted: Real,)*
        }

        impl<Real: SimdRealField + Copy> Params<Real> {
            #[doc = " The parameters from their values, with everything computed from them alone."]
            pub fn new(values: ParameterValues<Real>) -> Self {
                #body
            }

            #[doc = " The values."]
            pub fn values(&self) -> &ParameterValues<Real> {
                &self.values
            }
        }

        impl<Real> ::core::ops::Deref for Params<Real> {
            type Target = ParameterValues<Real>;

            fn deref(&self) -> &ParameterValues<Real> {
                &self.values
            }
        }
    }
}

fn coordinate_infos(model: &ModelFile) -> Vec<TokenStream> {
    model
        .coordinates
        .iter()
        .map(|c| {
            let (name, unit, doc, actuated) = (&c.name.text, &c.unit, &c.doc, c.actuated);
            let d = &c.domain;
            let (lower, upper, text) = (option_float(d.lower), option_float(d.upper), &d.text);
            let (lower_inclusive, upper_inclusive) = (d.lower_inclusive, d.upper_inclusive);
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
        })
        .collect()
}

/// For each input, the coordinate it drives alone with unit gain (its column of B is the
/// constant e_i), read off the input matrix's program.
fn unit_columns(programs: &Programs, n: usize, m: usize) -> Vec<Option<usize>> {
    let Some(program) = programs.get("input_matrix") else {
        return vec![None; m];
    };
    (0..m)
        .map(|j| {
            let column: Vec<_> = program
                .outputs
                .iter()
                .filter(|o| o.col == j && o.value.is_some())
                .collect();
            match column.as_slice() {
                [one] if one.row < n => match one.value.map(|v| program.node(v)) {
                    Some(Node::Num(c)) if c.value() == 1.0 => Some(one.row),
                    _ => None,
                },
                _ => None,
            }
        })
        .collect()
}

fn input_infos(model: &ModelFile, acts_on: &[Option<usize>]) -> Vec<TokenStream> {
    let info = |k: usize, name: &str, unit: &str, doc: &str, min: Option<f64>, max: Option<f64>| {
        let (min, max) = (option_float(min), option_float(max));
        let acts_on = match acts_on[k] {
            Some(i) => {
                let i = index(i);
                quote! { Some(#i) }
            }
            None => quote! { None },
        };
        quote! {
            InputInfo { name: #name, unit: #unit, doc: #doc, min: #min, max: #max, acts_on: #acts_on },
        }
    };
    model
        .described_inputs()
        .iter()
        .enumerate()
        .map(|(k, i)| info(k, &i.name, &i.unit, &i.doc, i.min, i.max))
        .collect()
}

/// The `VISUAL` constant: the view's points, links and bodies.
fn visual_scene(v: &Visual) -> TokenStream {
    let size = |s: &Size| match s {
        Size::Number(x) => {
            let x = float(*x);
            quote! { visual::Size::Metres(#x) }
        }
        Size::Parameter(k) => {
            let k = index(*k);
            quote! { visual::Size::Parameter(#k) }
        }
    };
    let points = v.points.iter().map(|p| p.name.text.as_str());
    let links = v.links.iter().map(|l| {
        let (name, from, to) = (&l.name.text, index(l.from), index(l.to));
        let kind = format_ident!(
            "{}",
            match l.kind {
                LinkKind::Beam => "Beam",
                LinkKind::Rope => "Rope",
                LinkKind::Cable => "Cable",
            }
        );
        let radius = match &l.radius {
            Some(r) => {
                let r = size(r);
                quote! { Some(#r) }
            }
            None => quote! { None },
        };
        quote! { visual::Link { name: #name, from: #from, to: #to, kind: visual::LinkKind::#kind, radius: #radius }, }
    });
    let bodies = v.bodies.iter().map(|b| {
        let (name, at) = (&b.name.text, index(b.at));
        let sizes = b
            .size
            .as_ref()
            .map(|s| s.iter().map(size).collect::<Vec<_>>());
        let shape = match (b.shape, sizes) {
            (BodyShape::Sphere, Some(s)) => {
                let r = &s[0];
                quote! { visual::Shape::Sphere(Some(#r)) }
            }
            (BodyShape::Sphere, None) => quote! { visual::Shape::Sphere(None) },
            (BodyShape::Box, Some(s)) => quote! { visual::Shape::Box(Some([#(#s),*])) },
            (BodyShape::Box, None) => quote! { visual::Shape::Box(None) },
            (BodyShape::Cylinder, Some(s)) => quote! { visual::Shape::Cylinder(Some([#(#s),*])) },
            (BodyShape::Cylinder, None) => quote! { visual::Shape::Cylinder(None) },
        };
        quote! { visual::Body { name: #name, at: #at, shape: #shape }, }
    });
    let trace = match v.trace {
        Some(k) => {
            let k = index(k);
            quote! { Some(#k) }
        }
        None => quote! { None },
    };
    quote! {
        visual::Scene {
            points: &[#(#points),*],
            links: &[#(#links)*],
            bodies: &[#(#bodies)*],
            trace: #trace,
        }
    }
}

fn parameter_infos(model: &ModelFile) -> Vec<TokenStream> {
    model
        .parameters
        .iter()
        .map(|p| {
            let (name, unit, doc) = (&p.name.text, &p.unit, &p.doc);
            let v = float(p.value);
            quote! { ParameterInfo { name: #name, unit: #unit, doc: #doc, default: #v }, }
        })
        .collect()
}

/// One generated function: its signature from the table, its body from the program.
fn function_item(names: &Names, function: &Function, program: &Program, n: usize) -> TokenStream {
    let name = format_ident!("{}", function.name);
    let size = index(n);
    let used = used_inputs(program);
    let argument = |used: bool, name: &str| {
        if used {
            format_ident!("{}", name)
        } else {
            format_ident!("_{}", name)
        }
    };
    let params = argument(used.parameters, "params");
    let arguments = function.arguments.iter().map(|a| match a {
        Argument::Coordinates => {
            let q = argument(used.coordinates, "q");
            quote! { #q: &SVector<Real, #size> }
        }
        Argument::Velocities => {
            let qd = argument(used.velocities, "qd");
            quote! { #qd: &SVector<Real, #size> }
        }
        Argument::Accelerations => {
            let qdd = argument(used.accelerations, "qdd");
            quote! { #qdd: &SVector<Real, #size> }
        }
        // always read: its length is checked
        Argument::Inputs => quote! { u: &[Real] },
        Argument::Forces => quote! { tau: &SVector<Real, #size> },
    });
    if function.kind == Kind::ForwardDynamicsDerivatives {
        let body = Printer::new(Rust::functions(), names, program)
            .forward_dynamics_derivatives_body(function.outputs, n);
        return quote! {
            fn #name<Real: RealField + SimdRealField + Copy>(
                #params: &Params<Real>, #(#arguments),*
            ) -> Result<ForwardDynamicsDerivatives<Real, #size>, ModelError> {
                #body
            }
        };
    }
    let types: Vec<TokenStream> = function
        .outputs
        .iter()
        .map(|q| quantity_type(*q, n))
        .collect();
    let result = function.result_struct();
    let returns = match (types.as_slice(), result) {
        ([one], _) => one.clone(),
        (_, Some(r)) => {
            let name = format_ident!("{}", r.name);
            quote! { ::crane_models::runtime::#name<Real, #size> }
        }
        (many, None) => quote! { (#(#many),*) },
    };
    let takes_inputs = function.arguments.contains(&Argument::Inputs);
    let body = Printer::new(Rust::functions(), names, program).function_body(
        function.outputs,
        n,
        takes_inputs,
        result,
    );
    let (returns, body) = if takes_inputs {
        let m = index(names.inputs.len());
        (
            quote! { Result<#returns, ModelError> },
            quote! {
                if u.len() != #m {
                    return Err(ModelError::WrongLength { what: "u", expected: #m, found: u.len() });
                }
                #body
            },
        )
    } else {
        (returns, body)
    };
    quote! {
        fn #name<Real: SimdRealField + Copy>(#params: &Params<Real>, #(#arguments),*) -> #returns {
            #body
        }
    }
}

/// Which entries of the Cholesky factor L of M (row ≥ column) can be nonzero: those of M
/// that are not identically zero, and the fill-in they cause. The runtime's factorisation
/// skips the rest, so a structural zero of M costs nothing.
fn cholesky_nonzeros(programs: &Programs, n: usize) -> Vec<Vec<bool>> {
    let mut nonzero = vec![vec![false; n]; n];
    if let Some(mass) = programs.get("mass_matrix") {
        for o in mass.outputs.iter().filter(|o| o.value.is_some()) {
            nonzero[o.row][o.col] = true;
            nonzero[o.col][o.row] = true;
        }
    }
    // L_ij (i > j) fills in where some earlier column k has L_ik and L_jk
    for j in 0..n {
        for i in j + 1..n {
            let fill = (0..j).any(|k| nonzero[i][k] && nonzero[j][k]);
            nonzero[i][j] |= fill;
            nonzero[j][i] = nonzero[i][j];
        }
    }
    nonzero
}

/// [`cholesky_nonzeros`] as the `CHOLESKY_PATTERN` constant.
fn cholesky_pattern(programs: &Programs, n: usize) -> TokenStream {
    let rows = cholesky_nonzeros(programs, n)
        .into_iter()
        .map(|row| quote! { [#(#row),*] });
    quote! { [#(#rows),*] }
}

fn quantity_type(quantity: Quantity, n: usize) -> TokenStream {
    let n = index(n);
    match quantity.shape() {
        Shape::InputColumns | Shape::Points => quote! { DMatrix<Real> },
        Shape::Scalar => quote! { Real },
        Shape::Vector => quote! { SVector<Real, #n> },
        Shape::Square | Shape::Symmetric => quote! { SMatrix<Real, #n, #n> },
    }
}

/// Rust source of the module for `model`, as the generator writes it.
pub(crate) fn emit_model(model: &ModelFile, programs: &Programs) -> Result<String, String> {
    Ok(format!(
        "{}{}",
        header(&model.path),
        format_module(model_tokens(model, programs))?
    ))
}

/// Module tokens (inner attributes and items) formatted the way generated files are; an
/// error (never a panic) if they are not a Rust file.
pub fn format_module(tokens: TokenStream) -> Result<String, String> {
    let file: syn::File = syn::parse2(tokens).map_err(|e| e.to_string())?;
    Ok(space_items(&prettyplease::unparse(&file)))
}

/// Source of the registry module listing every model: (id, type name, coordinates).
pub(crate) fn emit_registry(models: &[(String, String, usize)]) -> Result<String, String> {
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
    let arms = models.iter().map(|(id, name, n)| {
        let m = format_ident!("{}", id);
        let t = format_ident!("{}", name);
        let n = index(*n);
        quote! { #id => Some(visitor.visit::<#m::#t, #n>()), }
    });
    let tokens = quote! {
        #![doc = " Every generated model, and a registry of them by id."]

        #(#mods)*

        use crate::runtime::{Erased, Model, ModelVisitor};

        #[doc = " Every generated model, ordered by id."]
        pub static MODELS: &[&dyn Model] = &[#(#entries)*];

        #[doc = " Runs `visitor` on the model with this id, as a type; `None` for an unknown id."]
        pub fn visit<V: ModelVisitor>(id: &str, visitor: V) -> Option<V::Output> {
            match id {
                #(#arms)*
                _ => None,
            }
        }

    };
    let code = format_module(tokens)?;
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
    Ok(format!("{}{code}{callback}", header("models/*.toml")))
}

/// Whether `tokens` contain the identifier `name` anywhere.
fn mentions(tokens: &TokenStream, name: &str) -> bool {
    tokens.clone().into_iter().any(|t| match t {
        TokenTree::Ident(i) => i == name,
        TokenTree::Group(g) => mentions(&g.stream(), name),
        _ => false,
    })
}

/// Model-file text as literal Markdown in a doc comment: brackets, angle brackets and
/// backticks are escaped so rustdoc reads no links, HTML or code spans into it.
/// How tightly an operator binds, for parentheses in [`formula`].
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Precedence {
    Sum,
    Product,
    Power,
}

/// Node `id` of `program` as a formula in the model's names (`(4*m + m_B)*l_B^2/4`), for
/// doc comments: parenthesised where the context binds tighter than `id` does.
fn formula(program: &Program, names: &Names, id: NodeId, context: Precedence) -> String {
    let own = |id: NodeId, context| formula(program, names, id, context);
    let call = |f: &str, x: NodeId| format!("{f}({})", own(x, Precedence::Sum));
    let (text, binds) = match program.node(id) {
        Node::Num(c) => {
            let exact = c.exact();
            if exact.is_int() {
                (exact.to_string(), Precedence::Power)
            } else {
                (exact.to_string(), Precedence::Product)
            }
        }
        Node::Derived(k, _) => (names.parameters[*k].clone(), Precedence::Power),
        Node::Input(input) => (
            match input {
                Input::Parameter(k) => names.parameters[*k].clone(),
                Input::Hoisted(k) => names.hoisted[*k].clone(),
                Input::Pi => "pi".to_owned(),
                Input::Coordinate(i) => names.coordinates[*i].clone(),
                Input::Velocity(i) => format!("dot({})", names.coordinates[*i]),
                Input::Acceleration(i) => format!("ddot({})", names.coordinates[*i]),
                Input::Control(k) => names.inputs[*k].clone().unwrap_or_else(|| format!("u{k}")),
            },
            Precedence::Power,
        ),
        Node::Sin(x) => (call("sin", *x), Precedence::Power),
        Node::Cos(x) => (call("cos", *x), Precedence::Power),
        Node::Sqrt(x) => (call("sqrt", *x), Precedence::Power),
        Node::Root(x, n) => (
            format!("{}^(1/{n})", own(*x, Precedence::Power)),
            Precedence::Power,
        ),
        Node::Apply(f, x) => (call(f.name(), *x), Precedence::Power),
        Node::Recip(x) => (
            format!("1/{}", own(*x, Precedence::Power)),
            Precedence::Product,
        ),
        // a rational constant in a product is written by `product`; alone it needs no help
        Node::Pow(x, k) => (
            format!("{}^{k}", own(*x, Precedence::Power)),
            Precedence::Power,
        ),
        Node::Mul(factors) => (product(program, names, factors), Precedence::Product),
        Node::Sum(terms) => {
            let mut text = String::new();
            for (i, &(minus, t)) in terms.iter().enumerate() {
                match (i, minus) {
                    (0, true) => text.push('-'),
                    (0, false) => {}
                    (_, true) => text.push_str(" - "),
                    (_, false) => text.push_str(" + "),
                }
                text.push_str(&own(t, Precedence::Product));
            }
            (text, Precedence::Sum)
        }
        Node::Neg(x) => (format!("-{}", own(*x, Precedence::Power)), Precedence::Sum),
    };
    if binds < context {
        format!("({text})")
    } else {
        text
    }
}

/// A product as a reader writes it: the number first (a reciprocal one as a division at the
/// end), equal factors as a power, reciprocals as divisions: `l_B^2*m/2`.
fn product(program: &Program, names: &Names, factors: &[NodeId]) -> String {
    // products of products (shared pairs) read as one product
    fn flatten(program: &Program, factors: &[NodeId], out: &mut Vec<NodeId>) {
        for &f in factors {
            match program.node(f) {
                Node::Mul(inner) => flatten(program, inner, out),
                _ => out.push(f),
            }
        }
    }
    let mut flat = Vec::new();
    flatten(program, factors, &mut flat);
    let mut number: Option<crate::symbolic::Coef> = None;
    let mut numerator: Vec<(NodeId, u32)> = Vec::new();
    let mut denominator: Vec<NodeId> = Vec::new();
    for f in flat {
        match program.node(f) {
            Node::Num(c) => {
                number = Some(match number {
                    Some(n) => n * c.exact(),
                    None => c.exact().clone(),
                })
            }
            Node::Recip(x) => denominator.push(*x),
            _ => match numerator.iter_mut().find(|(g, _)| *g == f) {
                Some((_, k)) => *k += 1,
                None => numerator.push((f, 1)),
            },
        }
    }
    let power = |(f, k): &(NodeId, u32)| match k {
        1 => formula(program, names, *f, Precedence::Product),
        _ => format!("{}^{k}", formula(program, names, *f, Precedence::Power)),
    };
    let mut parts: Vec<String> = Vec::new();
    let mut divisor = None;
    if let Some(c) = &number {
        if c.numerator() == &dashu_int::IBig::ONE && !c.is_int() {
            divisor = Some(c.denominator().to_string());
        } else {
            parts.push(c.to_string());
        }
    }
    parts.extend(numerator.iter().map(power));
    let mut text = if parts.is_empty() {
        "1".to_owned()
    } else {
        parts.join("*")
    };
    for d in denominator {
        text.push('/');
        text.push_str(&formula(program, names, d, Precedence::Power));
    }
    if let Some(d) = divisor {
        text.push('/');
        text.push_str(&d);
    }
    text
}

fn markdown_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '[' | ']' | '<' | '>' | '`' | '\\' | '*') {
            out.push('\\');
        }
        out.push(if c.is_control() { ' ' } else { c });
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
/// which prettyplease does not put in; none inside a `use` that spans several lines.
fn space_items(code: &str) -> String {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = String::with_capacity(code.len() + 256);
    let mut in_use = false;
    for (i, line) in lines.iter().enumerate() {
        out.push_str(line);
        out.push('\n');
        in_use |= line.starts_with("use ");
        let use_ends = in_use && line.ends_with(';');
        if use_ends {
            in_use = false;
        }
        let Some(next) = lines.get(i + 1) else {
            continue;
        };
        let closes_item = *line == "}"
            || *line == "    }"
            || (line.starts_with("pub struct ") && line.ends_with(';'))
            || (line.starts_with("pub mod ") && !next.starts_with("pub mod "));
        let next_closes = next.trim() == "}";
        let header_ends = line.starts_with("#![") || (use_ends && !next.starts_with("use "));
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

/// An `f64` literal; the parser and the simplify stage only let finite values through,
/// and a non-finite one still prints as valid Rust rather than panicking.
fn float(v: f64) -> TokenStream {
    if v.is_finite() {
        // f64_unsuffixed prints the shortest representation that round-trips
        let lit = Literal::f64_unsuffixed(if v == 0.0 { 0.0 } else { v });
        quote! { #lit }
    } else {
        quote! { f64::NAN }
    }
}

fn option_float(v: Option<f64>) -> TokenStream {
    match v {
        Some(v) if v < 0.0 => {
            let lit = float(-v);
            quote! { Some(-#lit) }
        }
        Some(v) => {
            let lit = float(v);
            quote! { Some(#lit) }
        }
        None => quote! { None },
    }
}

/// Which arguments a program reads.
struct UsedInputs {
    parameters: bool,
    coordinates: bool,
    velocities: bool,
    accelerations: bool,
    /// `u`, which the Rust reads anyway (it checks its length).
    inputs: bool,
}

fn used_inputs(program: &Program) -> UsedInputs {
    let mut used = UsedInputs {
        parameters: false,
        coordinates: false,
        velocities: false,
        accelerations: false,
        inputs: false,
    };
    for id in program.live_nodes() {
        match program.node(id) {
            Node::Input(Input::Coordinate(_)) => used.coordinates = true,
            Node::Input(Input::Velocity(_)) => used.velocities = true,
            Node::Input(Input::Acceleration(_)) => used.accelerations = true,
            Node::Input(Input::Parameter(_) | Input::Hoisted(_)) => used.parameters = true,
            Node::Input(Input::Control(_)) => used.inputs = true,
            _ => {}
        }
    }
    used
}

/// The model's names as generated code spells them.
struct Names {
    coordinates: Vec<String>,
    /// Base parameters, then derived ones.
    parameters: Vec<String>,
    base_parameters: usize,
    /// Input names; `None` for the `actuated = true` shorthand, read as `u[k]`.
    inputs: Vec<Option<String>>,
    /// The fields of `Params` that hold the parameters' program's outputs: a derived
    /// parameter's own name, else `p` and a number drawn from its formula (reserved, see
    /// [`crate::names`]).
    hoisted: Vec<String>,
    /// Number of points of the view (`[visual]`), the columns of `visual_positions`.
    visual_points: usize,
}

impl Names {
    fn new(model: &ModelFile, parameters: &Program) -> Self {
        let derived_names: Vec<&str> = model.derived.iter().map(|d| d.name.text.as_str()).collect();
        let base = model.parameters.len();
        let mut names = Names {
            hoisted: Vec::new(),
            visual_points: model.visual.points.len(),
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
            base_parameters: model.parameters.len(),
            inputs: model
                .input_names()
                .into_iter()
                .map(|name| (!model.shorthand_inputs()).then(|| name.to_owned()))
                .collect(),
        };
        // a product's field is named after its formula, in the model's names alone, so that
        // an edit of the model file renames only the products it changes
        let mut taken = std::collections::BTreeSet::new();
        names.hoisted = parameters
            .outputs
            .iter()
            .map(|o| match o.value.map(|v| (v, parameters.node(v))) {
                Some((_, Node::Derived(k, _))) => derived_names[*k - base].to_owned(),
                value => {
                    let text = value.map_or_else(
                        || "0".to_owned(),
                        |(v, _)| formula(parameters, &names, v, Precedence::Sum),
                    );
                    let name = stable_name('p', &text, &taken);
                    taken.insert(name.clone());
                    name
                }
            })
            .collect();
        names
    }

    fn base_parameters(&self) -> impl Iterator<Item = Ident> + '_ {
        self.parameters[..self.base_parameters]
            .iter()
            .map(|p| format_ident!("{}", p))
    }

    fn parameter(&self, k: usize) -> Ident {
        format_ident!("{}", self.parameters[k])
    }

    /// The local an argument is read into; `None` for a shorthand input, read in place.
    fn local(&self, input: Input) -> Option<String> {
        match input {
            Input::Control(k) => self.inputs[k].clone(),
            Input::Coordinate(i) => Some(self.coordinates[i].clone()),
            Input::Velocity(i) => Some(format!("{}_dot", self.coordinates[i])),
            Input::Acceleration(i) => Some(format!("{}_ddot", self.coordinates[i])),
            Input::Parameter(i) => Some(self.parameters[i].clone()),
            Input::Pi => Some("pi".to_owned()),
            Input::Hoisted(k) => Some(self.hoisted[k].clone()),
        }
    }
}

/// Numbered names from a text's hash: `t` or `p` and five digits.
const STABLE_NAMES: u64 = 100_000;

/// `prefix` and a number in 0..100 000 drawn from `text` (FNV-1a, the same on every
/// platform), the next free one when it is taken: the same text gets the same name from
/// one generation to the next, whatever else the model holds, but for a collision.
fn stable_name(prefix: char, text: &str, taken: &std::collections::BTreeSet<String>) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in text.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    let mut number = hash % STABLE_NAMES;
    loop {
        let name = format!("{prefix}{number}");
        if !taken.contains(&name) {
            return name;
        }
        number = (number + 1) % STABLE_NAMES;
    }
}

/// How Rust over nalgebra's `SimdRealField` writes a program: generic `Real`, literals
/// through `lit`, functions as `simd_` methods.
pub(crate) struct Rust {
    /// Where the base parameters are read from: `params` in the functions, `values` in
    /// `Params::new`.
    source: Ident,
}

impl Rust {
    fn functions() -> Self {
        Rust {
            source: format_ident!("params"),
        }
    }
}

impl Syntax for Rust {
    type Code = TokenStream;

    fn text(&self, code: &TokenStream) -> String {
        code.to_string()
    }

    fn name(&self, name: &str) -> TokenStream {
        let name = format_ident!("{}", name);
        quote! { #name }
    }

    fn number(&self, value: f64) -> TokenStream {
        let v = float(value);
        quote! { lit::<Real>(#v) }
    }

    fn read(&self, input: Input, names: &Names) -> TokenStream {
        match input {
            Input::Coordinate(i) => {
                let i = index(i);
                quote! { q[#i] }
            }
            Input::Velocity(i) => {
                let i = index(i);
                quote! { qd[#i] }
            }
            Input::Acceleration(i) => {
                let i = index(i);
                quote! { qdd[#i] }
            }
            Input::Parameter(k) => {
                let name = names.parameter(k);
                let source = &self.source;
                quote! { #source.#name }
            }
            Input::Hoisted(k) => {
                let name = format_ident!("{}", names.hoisted[k]);
                quote! { params.#name }
            }
            Input::Pi => quote! { Real::simd_pi() },
            Input::Control(k) => {
                let k = index(k);
                quote! { u[#k] }
            }
        }
    }

    fn bind(&self, name: &str, value: TokenStream) -> TokenStream {
        let name = format_ident!("{}", name);
        quote! { let #name = #value; }
    }

    fn sin_cos(&self, arg: &str, sin: &str, cos: &str) -> TokenStream {
        let [arg, sin, cos] = [arg, sin, cos].map(|n| format_ident!("{}", n));
        quote! { let (#sin, #cos) = #arg.simd_sin_cos(); }
    }

    fn call(&self, f: Call, x: TokenStream, compound: bool) -> TokenStream {
        let method = match f {
            Call::Sin => "simd_sin",
            Call::Cos => "simd_cos",
            Call::Sqrt => "simd_sqrt",
            Call::Root(n) => {
                let x = self.operand(x, compound);
                let e = float(1.0 / f64::from(n));
                return quote! { #x.simd_powf(lit::<Real>(#e)) };
            }
            Call::Apply(Elementary::Tanh) => "simd_tanh",
            Call::Apply(Elementary::Exp) => "simd_exp",
            Call::Apply(Elementary::Abs) => "simd_abs",
            Call::Apply(Elementary::Sign) => "simd_signum",
            // not methods of SimdRealField: the runtime defines them for every lane
            Call::Apply(Elementary::RootOfSquares) => {
                return quote! { ::crane_models::runtime::root_of_squares(#x) };
            }
            Call::Apply(Elementary::ReciprocalRootOfSquares) => {
                return quote! { ::crane_models::runtime::reciprocal_root_of_squares(#x) };
            }
        };
        let x = self.operand(x, compound);
        let method = format_ident!("{method}");
        quote! { #x.#method() }
    }

    fn reciprocal(&self, x: TokenStream, compound: bool) -> TokenStream {
        // `1 / a * b` would divide by `a` alone
        let x = self.operand(x, compound);
        quote! { lit::<Real>(1.0) / #x }
    }

    fn power(&self, x: TokenStream, k: u32, compound: bool) -> TokenStream {
        let x = self.operand(x, compound);
        // exponents are bounded by MAX_POWER, far inside i32
        let k = Literal::i32_unsuffixed(k as i32);
        quote! { #x.simd_powi(#k) }
    }

    fn product(&self, factors: Vec<TokenStream>) -> TokenStream {
        join(&factors, quote! { * })
    }

    fn sum(&self, terms: Vec<(bool, TokenStream)>) -> TokenStream {
        let mut out = TokenStream::new();
        for (position, (minus, e)) in terms.into_iter().enumerate() {
            out.extend(match (position, minus) {
                (0, false) => e,
                (0, true) => quote! { -#e },
                (_, true) => quote! { - #e },
                (_, false) => quote! { + #e },
            });
        }
        out
    }

    fn negation(&self, x: TokenStream) -> TokenStream {
        quote! { -#x }
    }

    fn parenthesised(&self, x: TokenStream) -> TokenStream {
        quote! { (#x) }
    }
}

impl Rust {
    /// `x` as the receiver of a method call.
    fn operand(&self, x: TokenStream, compound: bool) -> TokenStream {
        if compound {
            quote! { (#x) }
        } else {
            x
        }
    }
}

impl Printer<'_, Rust> {
    /// The body of `Params::new`: the parameters' program, its outputs as the fields.
    fn parameters_body(mut self) -> TokenStream {
        self.syntax.source = format_ident!("values");
        self.bind_all();
        let fields = self.program.outputs.iter().map(|o| {
            let name = &self.names.hoisted[o.row];
            let field = format_ident!("{}", name);
            match o.value {
                Some(v) if self.bound.get(&v) == Some(name) => quote! { #field },
                Some(v) => {
                    let value = self.expr(v);
                    quote! { #field: #value }
                }
                None => quote! { #field: lit::<Real>(0.0) },
            }
        });
        let statements = &self.statements;
        quote! {
            #(#statements)*
            Params { values, #(#fields),* }
        }
    }

    /// The body of forward dynamics with its derivatives: everything that does not read q̈
    /// and (M, C q̇, G) from it, the runtime's solve for q̈ and M's factor, then what reads
    /// q̈ (∂ID/∂q, ∂ID/∂q̇ at that q̈), reusing every name bound before the solve.
    fn forward_dynamics_derivatives_body(mut self, outputs: &[Quantity], n: usize) -> TokenStream {
        let reads = self.program.reads_accelerations();
        self.bind_where(|id| !reads[id.0 as usize]);
        let mut values = self.set_outputs(outputs, 0..3, n);
        let [mass, coriolis_force, gravity] = [&values[0], &values[1], &values[2]];
        self.statements.push(quote! {
            let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
                &#mass, &#coriolis_force, &#gravity, tau, &Self::CHOLESKY_PATTERN,
            )?;
        });
        self.bind_where(|id| reads[id.0 as usize]);
        values.extend(self.set_outputs(outputs, 3..outputs.len(), n));
        let statements = &self.statements;
        let [by_q, by_qd] = [&values[3], &values[4]];
        quote! {
            #(#statements)*
            ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(qdd, mass_factor, &#by_q, &#by_qd)
        }
    }

    /// The whole body of a function returning `outputs`, in `Ok(...)` when `fallible`.
    fn function_body(
        mut self,
        outputs: &[Quantity],
        n: usize,
        fallible: bool,
        result: Option<crate::functions::ResultStruct>,
    ) -> TokenStream {
        self.bind_all();
        let values = self.set_outputs(outputs, 0..outputs.len(), n);
        let statements = &self.statements;
        let value = match (values.as_slice(), result) {
            ([one], _) => one.clone(),
            (many, Some(r)) => {
                let name = format_ident!("{}", r.name);
                let fields = r.fields.iter().map(|f| format_ident!("{}", f));
                quote! { ::crane_models::runtime::#name { #(#fields: #many),* } }
            }
            (many, None) => quote! { (#(#many),*) },
        };
        if fallible {
            quote! { #(#statements)* Ok(#value) }
        } else {
            quote! { #(#statements)* #value }
        }
    }

    /// The statements of outputs `which` of `outputs`, appended; their values, in order.
    fn set_outputs(
        &mut self,
        outputs: &[Quantity],
        which: std::ops::Range<usize>,
        n: usize,
    ) -> Vec<TokenStream> {
        which
            .map(|k| {
                let (statements, value) = self.output(k, outputs[k], n);
                self.statements.extend(statements);
                value
            })
            .collect()
    }

    /// Output `k` of the function: the statements that compute it and its value, either a
    /// scalar expression or a zeroed local with its nonzero entries set (symmetric entries
    /// once, then mirrored).
    fn output(&self, k: usize, quantity: Quantity, n: usize) -> (Vec<TokenStream>, TokenStream) {
        let entries: Vec<_> = self
            .program
            .outputs
            .iter()
            .filter(|o| o.output == k)
            .filter_map(|o| o.value.map(|v| (o.row, o.col, self.expr(v))))
            .collect();
        let shape = quantity.shape();
        if shape == Shape::Scalar {
            let value = match entries.into_iter().next() {
                Some((_, _, e)) => e,
                None => quote! { lit::<Real>(0.0) },
            };
            return (Vec::new(), value);
        }
        let local = format_ident!("{}", quantity.local());
        let mut sets = Vec::new();
        for (row, col, e) in entries {
            let (r, c) = (index(row), index(col));
            if shape == Shape::Vector {
                sets.push(quote! { #local[#r] = #e; });
                continue;
            }
            sets.push(quote! { #local[(#r, #c)] = #e; });
            if shape == Shape::Symmetric && row != col {
                sets.push(quote! { #local[(#c, #r)] = #local[(#r, #c)]; });
            }
        }
        let binding = if sets.is_empty() {
            quote! { let #local }
        } else {
            quote! { let mut #local }
        };
        let size = index(n);
        let zeros = match shape {
            Shape::Vector => quote! { zeros::<Real, #size, 1>() },
            Shape::InputColumns => {
                let m = index(self.names.inputs.len());
                quote! { DMatrix::<Real>::zeros(#size, #m) }
            }
            Shape::Points => {
                let k = index(self.names.visual_points);
                quote! { DMatrix::<Real>::zeros(3, #k) }
            }
            _ => quote! { zeros::<Real, #size, #size>() },
        };
        let mut statements = vec![quote! { #binding = #zeros; }];
        statements.extend(sets);
        (statements, quote! { #local })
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

/// Whether `name` may appear in generated code for `model`: a keyword, a name the
/// generated code owns ([`names`]) or one of the model's own names and their forms.
pub fn is_expected_identifier(model: &ModelFile, name: &str) -> bool {
    let model_names = model
        .coordinates
        .iter()
        .map(|c| &c.name)
        .chain(model.parameters.iter().map(|p| &p.name))
        .chain(model.derived.iter().map(|d| &d.name))
        .chain(model.inputs.iter().map(|i| &i.name))
        .any(|n| n.text == name);
    model_names
        || name == model.name
        || names::GENERATED.contains(&name)
        || names::MEMBERS.contains(&name)
        || names::RUST_PRELUDE.contains(&name)
        || names::is_reserved(name)
        || names::is_keyword(name)
        || name
            .strip_prefix('_')
            .is_some_and(|n| names::GENERATED.contains(&n))
}
