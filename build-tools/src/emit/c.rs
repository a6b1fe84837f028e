//! Emit stage, C: the same straight-line programs as C99 for one model.
//!
//! In: the parsed model and its [`Programs`], one per row of `FUNCTIONS`. Out: the text
//! of `crane-models/c/<id>.h` and `<id>.c`: the parameters as a struct built by one
//! function, one C function per row of the table, and forward dynamics with its
//! derivatives, whose factorisation M = L D Lᵀ is written out for the model's structure.
//! The programs are printed by the same `Printer` as the Rust, so each C function
//! computes the same values in the same order as its Rust twin.
//!
//! The C is `double` throughout, allocates nothing, keeps no state and calls only `sin`,
//! `cos`, `sqrt`, `tanh`, `exp`, `fabs` (and `pow`, for a root of order three or more,
//! which no shipped model has). Model names appear as locals and struct fields: the parser
//! refuses C keywords and every name this file uses itself ([`crate::names`]); model text
//! appears only in comments, escaped by `comment`.

use super::Names;
use super::program::{Call, Printer, Syntax};
use crate::functions::{Argument, Function, Kind, Quantity, Shape};
use crate::parse::ModelFile;
use crate::simplify::{Input, Program, Programs};
use crate::symbolic::Elementary;

/// The command that writes C files, named in their headers.
pub const EXPORT_COMMAND: &str = "cargo run --release -p build-tools -- export c";

/// How every file the exporter writes starts: a file that does not is the user's, and is
/// never overwritten.
pub const GENERATED_MARK: &str = "/* @generated from ";

/// The first lines of a C file: what it was written from and by what.
pub(crate) fn generated_mark(path: &str) -> String {
    format!(
        "{GENERATED_MARK}{} by `{EXPORT_COMMAND}`.\n * Do not edit: change the model file and export it again. */\n\n",
        comment(path)
    )
}

/// The return codes of the C functions that can fail: the `ModelError`s of the Rust
/// functions, `NotFinite` by quantity. In the order the header defines them, from 1.
pub const RETURN_CODES: &[(&str, &str)] = &[
    (
        "CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE",
        "M is not positive definite, or not finite",
    ),
    ("CRANE_NOT_FINITE_CORIOLIS_FORCE", "C q̇ is not finite"),
    ("CRANE_NOT_FINITE_GRAVITY", "G is not finite"),
    ("CRANE_NOT_FINITE_FORCES", "τ is not finite"),
    (
        "CRANE_NOT_FINITE_RIGHT_HAND_SIDE",
        "τ − C q̇ − G is not finite (each term is)",
    ),
    ("CRANE_NOT_FINITE_ACCELERATION", "q̈ is not finite"),
    ("CRANE_NOT_FINITE_BY_COORDINATES", "∂q̈/∂q is not finite"),
    ("CRANE_NOT_FINITE_BY_VELOCITIES", "∂q̈/∂q̇ is not finite"),
];

/// The header and source of `model` as C: (`<id>.h`, `<id>.c`).
pub fn emit_c(model: &ModelFile, programs: &Programs) -> (String, String) {
    let names = Names::new(model, &programs.parameters);
    let pattern = super::cholesky_nonzeros(programs, model.coordinates.len());
    let model = CModel::new(model, &names, pattern, &programs.parameters);
    let mut declarations = Vec::new();
    let mut definitions = Vec::new();
    let parameters = model.parameters_new(&programs.parameters);
    declarations.push(parameters.0);
    definitions.push(parameters.1);
    for (function, program) in programs.iter() {
        let (declaration, definition) = model.function(function, program);
        declarations.push(declaration);
        definitions.push(definition);
    }
    if let Some(program) = programs.get("mass_coriolis_force_gravity") {
        let forward = model.forward_dynamics(program);
        declarations.push(forward.0);
        definitions.push(forward.1);
    }
    (model.header(&declarations), model.source(&definitions))
}

/// Text from the model file inside a `/* */` comment: nothing in it can end the comment,
/// open a nested one, form a trigraph (`??/` is a backslash in C99) or end a line with a
/// backslash that would splice it to the next.
fn comment(text: &str) -> String {
    let mut out: String = text
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    // each replacement removes one occurrence and makes none, so the loops end
    for (from, to) in [("*/", "* /"), ("/*", "/ *"), ("??", "? ?")] {
        while out.contains(from) {
            out = out.replace(from, to);
        }
    }
    if out.ends_with('\\') {
        out.push(' ');
    }
    out
}

/// A `double` literal that round-trips, negative ones in parentheses so that no `--`
/// or `- -` can form around them.
pub(crate) fn number(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    if !value.is_finite() {
        // the simplify stage lets only finite constants through
        return "(0.0 / 0.0)".to_owned();
    }
    let text = format!("{value:?}");
    if value < 0.0 {
        format!("({text})")
    } else {
        text
    }
}

/// How C99 writes a program: `const double` locals, calls to `<math.h>` and the helpers
/// of [`HELPERS`].
struct C {
    /// Whether base parameters are read from the `values` array (in `params_new`) or from
    /// `params` (in the functions).
    from_values: bool,
}

impl Syntax for C {
    type Code = String;

    fn text(&self, code: &String) -> String {
        code.clone()
    }

    fn name(&self, name: &str) -> String {
        name.to_owned()
    }

    fn number(&self, value: f64) -> String {
        number(value)
    }

    fn read(&self, input: Input, names: &Names) -> String {
        match input {
            Input::Coordinate(i) => format!("q[{i}]"),
            Input::Velocity(i) => format!("qd[{i}]"),
            Input::Acceleration(i) => format!("qdd[{i}]"),
            Input::Parameter(k) if self.from_values => format!("values[{k}]"),
            Input::Parameter(k) => format!("params->{}", names.parameters[k]),
            Input::Hoisted(k) => format!("params->{}", names.hoisted[k]),
            // the double nearest π, as Rust's `f64::consts::PI`; C99 has no M_PI
            Input::Pi => "3.141592653589793".to_owned(),
            Input::Control(k) => format!("u[{k}]"),
        }
    }

    fn bind(&self, name: &str, value: String) -> String {
        format!("const double {name} = {value};")
    }

    fn sin_cos(&self, arg: &str, sin: &str, cos: &str) -> String {
        format!("const double {sin} = sin({arg}), {cos} = cos({arg});")
    }

    fn call(&self, f: Call, x: String, _compound: bool) -> String {
        let function = match f {
            Call::Sin => "sin",
            Call::Cos => "cos",
            Call::Sqrt => "sqrt",
            Call::Root(n) => return format!("pow({x}, {})", number(1.0 / f64::from(n))),
            Call::Apply(Elementary::Tanh) => "tanh",
            Call::Apply(Elementary::Exp) => "exp",
            Call::Apply(Elementary::Abs) => "fabs",
            Call::Apply(Elementary::Sign) => "crane_signum",
            Call::Apply(Elementary::RootOfSquares) => "crane_root_of_squares",
            Call::Apply(Elementary::ReciprocalRootOfSquares) => "crane_reciprocal_root_of_squares",
        };
        format!("{function}({x})")
    }

    fn reciprocal(&self, x: String, compound: bool) -> String {
        if compound {
            format!("1.0 / ({x})")
        } else {
            format!("1.0 / {x}")
        }
    }

    fn power(&self, x: String, k: u32, _compound: bool) -> String {
        format!("crane_powi({x}, {k})")
    }

    fn product(&self, factors: Vec<String>) -> String {
        factors.join(" * ")
    }

    fn sum(&self, terms: Vec<(bool, String)>) -> String {
        let mut out = String::new();
        for (position, (minus, e)) in terms.into_iter().enumerate() {
            match (position, minus) {
                (0, false) => out.push_str(&e),
                (0, true) => out.push_str(&self.negation(e)),
                (_, true) => out.push_str(&format!(" - {e}")),
                (_, false) => out.push_str(&format!(" + {e}")),
            }
        }
        out
    }

    fn negation(&self, x: String) -> String {
        if x.starts_with('-') {
            format!("-({x})")
        } else {
            format!("-{x}")
        }
    }

    fn parenthesised(&self, x: String) -> String {
        format!("({x})")
    }
}

/// The helpers a C source may call, each defined (as `static`) only where it is called.
/// They compute exactly what the Rust runtime and `f64` methods compute.
const HELPERS: &[(&str, &str)] = &[
    (
        "crane_powi",
        "/* x^k by repeated squaring, in the order of the Rust `powi` the Rust twin calls. */\n\
         static double crane_powi(double x, int k)\n{\n    double result = 1.0;\n    \
         for (;;) {\n        if (k & 1) {\n            result *= x;\n        }\n        \
         k /= 2;\n        if (k == 0) {\n            return result;\n        }\n        \
         x *= x;\n    }\n}\n",
    ),
    (
        "crane_signum",
        "/* 1 or -1 by the sign bit (so -1 for -0.0) and NaN for NaN, as Rust's `signum`. */\n\
         static double crane_signum(double x)\n{\n    if (x != x) {\n        return x;\n    }\n    \
         if (x > 0.0 || (x == 0.0 && 1.0 / x > 0.0)) {\n        return 1.0;\n    }\n    \
         return -1.0;\n}\n",
    ),
    (
        "crane_root_of_squares",
        "/* sqrt(max(x, 0)): a sum of squares that rounding left below zero is zero. */\n\
         static double crane_root_of_squares(double x)\n{\n    return sqrt(x > 0.0 ? x : 0.0);\n}\n",
    ),
    (
        "crane_reciprocal_root_of_squares",
        "/* 1/sqrt(x) for x > 0 and 0 otherwise: the derivative of a norm is 0 where it vanishes. */\n\
         static double crane_reciprocal_root_of_squares(double x)\n{\n    \
         return x > 0.0 ? 1.0 / sqrt(x) : 0.0;\n}\n",
    ),
];

/// One model as the C printer sees it: its names and the C spellings of its types.
struct CModel<'a> {
    model: &'a ModelFile,
    names: &'a Names,
    /// `crane_<id>`, the prefix of every function and type.
    prefix: String,
    n: usize,
    m: usize,
    /// Number of points of the view.
    k: usize,
    /// Which entries of M's factor L can be nonzero (row ≥ column).
    pattern: Vec<Vec<bool>>,
    /// The parameters' program: the products [`Names::hoisted`] names.
    parameters: &'a Program,
}

impl<'a> CModel<'a> {
    fn new(
        model: &'a ModelFile,
        names: &'a Names,
        pattern: Vec<Vec<bool>>,
        parameters: &'a Program,
    ) -> Self {
        CModel {
            pattern,
            parameters,
            model,
            names,
            prefix: format!("crane_{}", model.id),
            n: model.coordinates.len(),
            m: names.inputs.len(),
            k: model.visual.points.len(),
        }
    }

    fn params_type(&self) -> String {
        format!("{}_params", self.prefix)
    }

    fn macro_prefix(&self) -> String {
        self.prefix.to_uppercase()
    }

    /// The declaration of an argument.
    fn argument(&self, argument: Argument) -> String {
        let n = self.n;
        match argument {
            Argument::Coordinates => format!("const double q[{n}]"),
            Argument::Velocities => format!("const double qd[{n}]"),
            Argument::Accelerations => format!("const double qdd[{n}]"),
            Argument::Inputs if self.m == 0 => "const double *u".to_owned(),
            Argument::Inputs => format!("const double u[{}]", self.m),
            Argument::Forces => format!("const double tau[{n}]"),
        }
    }

    /// The declaration of an output array, `None` for a scalar (returned).
    fn output(&self, quantity: Quantity) -> Option<String> {
        let (n, local) = (self.n, quantity.local());
        match quantity.shape() {
            Shape::Scalar => None,
            Shape::Vector => Some(format!("double {local}[{n}]")),
            Shape::Square | Shape::Symmetric => Some(format!("double {local}[{n}][{n}]")),
            Shape::InputColumns if self.m == 0 => Some(format!("double *{local}")),
            Shape::InputColumns => Some(format!("double {local}[{n}][{}]", self.m)),
            Shape::Points => Some(format!("double {local}[{}][3]", self.k)),
        }
    }

    /// The doc comment of a function: what it computes, with the equations' symbols.
    fn function_doc(&self, function: &Function) -> String {
        let outputs: Vec<String> = function
            .outputs
            .iter()
            .map(|q| match q.shape() {
                Shape::Scalar => format!("{} (returned)", q.symbol()),
                _ => format!("{} in `{}`", q.symbol(), q.local()),
            })
            .collect();
        format!(
            "/* {}: {}; the Rust `{}::{}`. */",
            function.name,
            outputs.join(", "),
            self.model.name,
            function.name
        )
    }

    /// `params_new` and `default_values`: declarations and definitions.
    fn parameters_new(&self, parameters: &Program) -> (String, String) {
        let (prefix, params) = (&self.prefix, self.params_type());
        let count = self.model.parameters.len();
        let values = if count == 0 {
            "const double *values".to_owned()
        } else {
            format!("const double values[{count}]")
        };
        let out_values = values.replacen("const ", "", 1);
        let declaration = format!(
            "/* The model file's values of the parameters, in order. */\n\
             void {prefix}_default_values({out_values});\n\n\
             /* The parameters from their values, in order, with everything computed from them alone. */\n\
             void {prefix}_params_new({values}, {params} *params);"
        );
        let mut printer = Printer::new(C { from_values: true }, self.names, parameters);
        printer.bind_all();
        let mut body: Vec<String> = Vec::new();
        if count == 0 {
            body.push("(void)values;".to_owned());
        }
        for (k, name) in self.names.parameters[..count].iter().enumerate() {
            body.push(format!("params->{name} = values[{k}];"));
        }
        body.extend(printer.statements.iter().cloned());
        for o in &parameters.outputs {
            let field = &self.names.hoisted[o.row];
            match o.value {
                Some(v) if printer.bound.get(&v) == Some(field) => {
                    body.push(format!("params->{field} = {field};"));
                }
                Some(v) => body.push(format!("params->{field} = {};", printer.expr(v))),
                None => body.push(format!("params->{field} = 0.0;")),
            }
        }
        if self.names.hoisted.is_empty() && count == 0 {
            body.push("(void)params;".to_owned());
        }
        let defaults: Vec<String> = self
            .model
            .parameters
            .iter()
            .enumerate()
            .map(|(k, p)| format!("values[{k}] = {};", number(p.value)))
            .collect();
        let defaults = if defaults.is_empty() {
            vec!["(void)values;".to_owned()]
        } else {
            defaults
        };
        let definition = format!(
            "void {prefix}_default_values({out_values})\n{{\n{}}}\n\n\
             void {prefix}_params_new({values}, {params} *params)\n{{\n{}}}\n",
            indented(&defaults),
            indented(&body)
        );
        (declaration, definition)
    }

    /// One row of the function table: its declaration and definition.
    fn function(&self, function: &Function, program: &Program) -> (String, String) {
        let mut arguments = vec![format!("const {} *params", self.params_type())];
        arguments.extend(function.arguments.iter().map(|a| self.argument(*a)));
        let fallible = function.kind == Kind::ForwardDynamicsDerivatives;
        let scalar = function.outputs.len() == 1 && function.outputs[0].shape() == Shape::Scalar;
        if fallible {
            arguments.extend(
                ["qdd", "by_coordinates", "by_velocities", "by_forces"]
                    .iter()
                    .zip([false, true, true, true])
                    .map(|(name, square)| match square {
                        true => format!("double {name}[{n}][{n}]", n = self.n),
                        false => format!("double {name}[{}]", self.n),
                    }),
            );
        } else {
            arguments.extend(function.outputs.iter().filter_map(|q| self.output(*q)));
        }
        let returns = match (fallible, scalar) {
            (true, _) => "int",
            (false, true) => "double",
            (false, false) => "void",
        };
        let signature = format!(
            "{returns} {}_{}({})",
            self.prefix,
            function.name,
            arguments.join(", ")
        );
        let doc = self.function_doc(function);
        let mut body = unused_arguments(function, program);
        if fallible {
            body.extend(self.forward_dynamics_derivatives_body(function, program));
        } else {
            let mut printer = Printer::new(C { from_values: false }, self.names, program);
            printer.bind_all();
            body.extend(printer.statements.iter().cloned());
            for (k, quantity) in function.outputs.iter().enumerate() {
                body.extend(self.write_output(&printer, k, *quantity));
            }
        }
        (
            format!("{doc}\n{signature};"),
            format!("{signature}\n{{\n{}}}\n", indented(&body)),
        )
    }

    /// Forward dynamics with its derivatives: M, C q̇, G, then q̈ from them with M's
    /// factor, then ∂ID/∂q and ∂ID/∂q̇ at that q̈, reusing every name bound before; then
    /// ∂q̈/∂q = −M⁻¹ ∂ID/∂q, ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇ and ∂q̈/∂τ = M⁻¹.
    fn forward_dynamics_derivatives_body(
        &self,
        function: &Function,
        program: &Program,
    ) -> Vec<String> {
        let prefix = &self.prefix;
        let reads = program.reads_accelerations();
        let mut printer = Printer::new(C { from_values: false }, self.names, program);
        printer.bind_where(|id| !reads[id.0 as usize]);
        let mut body = std::mem::take(&mut printer.statements);
        for k in 0..3 {
            let quantity = function.outputs[k];
            body.push(format!("{};", self.output(quantity).unwrap_or_default()));
            body.extend(self.write_output(&printer, k, quantity));
        }
        body.push(format!("{prefix}_factor mass_factor;"));
        body.push(format!(
            "const int status = {prefix}_accelerations(mass, coriolis_force, gravity, tau, &mass_factor, qdd);"
        ));
        body.push("if (status != CRANE_OK) {\n    return status;\n}".to_owned());
        printer.bind_where(|id| reads[id.0 as usize]);
        body.extend(printer.statements.iter().cloned());
        for (k, quantity) in function.outputs.iter().enumerate().skip(3) {
            body.push(format!("{};", self.output(*quantity).unwrap_or_default()));
            body.extend(self.write_output(&printer, k, *quantity));
        }
        body.push(format!(
            "return {prefix}_response(&mass_factor, dtau_dq, dtau_dqd, by_coordinates, by_velocities, by_forces);"
        ));
        body
    }

    /// The statements that write output `k`: every entry, structural zeros included, the
    /// lower triangle of a symmetric matrix mirrored from the upper.
    fn write_output(&self, printer: &Printer<'_, C>, k: usize, quantity: Quantity) -> Vec<String> {
        let local = quantity.local();
        let entries: std::collections::BTreeMap<(usize, usize), String> = printer
            .program
            .outputs
            .iter()
            .filter(|o| o.output == k)
            .filter_map(|o| o.value.map(|v| ((o.row, o.col), printer.expr(v))))
            .collect();
        let value = |r: usize, c: usize| {
            entries
                .get(&(r, c))
                .cloned()
                .unwrap_or_else(|| "0.0".to_owned())
        };
        let n = self.n;
        match quantity.shape() {
            Shape::Scalar => vec![format!("return {};", value(0, 0))],
            Shape::Vector => (0..n)
                .map(|r| format!("{local}[{r}] = {};", value(r, 0)))
                .collect(),
            Shape::InputColumns if self.m == 0 => vec![format!("(void){local};")],
            Shape::InputColumns => (0..n)
                .flat_map(|r| (0..self.m).map(move |c| (r, c)))
                .map(|(r, c)| format!("{local}[{r}][{c}] = {};", value(r, c)))
                .collect(),
            // one row per point, as the Rust's columns: the same memory
            Shape::Points => (0..self.k)
                .flat_map(|c| (0..3).map(move |r| (r, c)))
                .map(|(r, c)| format!("{local}[{c}][{r}] = {};", value(r, c)))
                .collect(),
            Shape::Square => (0..n)
                .flat_map(|r| (0..n).map(move |c| (r, c)))
                .map(|(r, c)| format!("{local}[{r}][{c}] = {};", value(r, c)))
                .collect(),
            Shape::Symmetric => (0..n)
                .flat_map(|r| (0..n).map(move |c| (r, c)))
                .map(|(r, c)| match r > c {
                    true => format!("{local}[{r}][{c}] = {local}[{c}][{r}];"),
                    false => format!("{local}[{r}][{c}] = {};", value(r, c)),
                })
                .collect(),
        }
    }

    /// `forward_dynamics` from the program of `mass_coriolis_force_gravity`, which computes
    /// M, C q̇ and G in one pass.
    fn forward_dynamics(&self, program: &Program) -> (String, String) {
        let (prefix, n, params) = (&self.prefix, self.n, self.params_type());
        let signature = format!(
            "int {prefix}_forward_dynamics(const {params} *params, const double q[{n}], \
             const double qd[{n}], const double tau[{n}], double qdd[{n}])"
        );
        let declaration = format!(
            "/* forward_dynamics: q̈ = M⁻¹(τ − C q̇ − G) in `qdd`; CRANE_OK or why not; \
             the Rust `{}::forward_dynamics`. */\n{signature};",
            self.model.name
        );
        // M, C q̇ and G printed in place rather than called: a call of an exported function
        // from a shared library goes through its procedure linkage table
        let outputs = [
            Quantity::MassMatrix,
            Quantity::CoriolisForce,
            Quantity::GravityVector,
        ];
        let mut printer = Printer::new(C { from_values: false }, self.names, program);
        printer.bind_all();
        let used = super::used_inputs(program);
        let mut body: Vec<String> = [
            ("params", used.parameters),
            ("q", used.coordinates),
            ("qd", used.velocities),
        ]
        .iter()
        .filter(|(_, read)| !read)
        .map(|(name, _)| format!("(void){name};"))
        .collect();
        body.extend(printer.statements.iter().cloned());
        for (k, quantity) in outputs.iter().enumerate() {
            body.push(format!("{};", self.output(*quantity).unwrap_or_default()));
            body.extend(self.write_output(&printer, k, *quantity));
        }
        body.push(format!("{prefix}_factor mass_factor;"));
        body.push(format!(
            "return {prefix}_accelerations(mass, coriolis_force, gravity, tau, &mass_factor, qdd);"
        ));
        let definition = format!("{signature}\n{{\n{}}}\n", indented(&body));
        (declaration, definition)
    }

    /// The header: guard, return codes, sizes, the parameters' struct and the declarations.
    fn header(&self, declarations: &[String]) -> String {
        let model = self.model;
        let guard = format!("{}_H", self.macro_prefix());
        let upper = self.macro_prefix();
        let mut out = generated_mark(&model.path);
        out.push_str(&format!(
            "/* {}.\n *\n * Source: {}.\n *\n * q = ({}). Matrices are row-major `double[rows][columns]`; \
             every function writes every entry of its outputs.\n */\n",
            comment(&model.title),
            comment(&model.source),
            self.names.coordinates.join(", ")
        ));
        out.push_str(&format!(
            "#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
        ));
        out.push_str("#ifndef CRANE_OK\n/* What the functions that can fail return: CRANE_OK, or why not. */\n#define CRANE_OK 0\n");
        for (k, (name, why)) in RETURN_CODES.iter().enumerate() {
            out.push_str(&format!("/* {why}. */\n#define {name} {}\n", k + 1));
        }
        out.push_str("#endif\n\n");
        out.push_str(&format!(
            "/* The number of coordinates, of inputs and of parameters. */\n\
             #define {upper}_COORDINATES {}\n#define {upper}_INPUTS {}\n#define {upper}_PARAMETERS {}\n\n",
            self.n,
            self.m,
            model.parameters.len()
        ));
        out.push_str(&self.coordinates_comment());
        out.push_str(&self.params_struct());
        for d in declarations {
            out.push_str(d);
            out.push_str("\n\n");
        }
        out.push_str(&format!(
            "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {guard} */\n"
        ));
        out
    }

    /// The coordinates and inputs with their units and docs, as a comment.
    fn coordinates_comment(&self) -> String {
        let mut out = String::from("/* Coordinates, in the order of q, qd and qdd:\n");
        for (i, c) in self.model.coordinates.iter().enumerate() {
            out.push_str(&format!(
                " *   [{i}] {} ({}): {}\n",
                c.name.text,
                comment(&c.unit),
                comment(&c.doc)
            ));
        }
        if self.m > 0 {
            out.push_str(" * Inputs, in the order of u:\n");
            for (k, name) in self.model.input_names().iter().enumerate() {
                out.push_str(&format!(" *   [{k}] {name}\n"));
            }
        }
        out.push_str(" */\n");
        out
    }

    /// The parameters' struct: the values, then what is computed from them alone.
    fn params_struct(&self) -> String {
        let mut out = format!(
            "/* The parameters as the functions take them, built by {}_params_new: the values \
             (in this order in `values`), then what the functions compute from them alone. */\n\
             typedef struct {{\n",
            self.prefix
        );
        for p in &self.model.parameters {
            out.push_str(&format!(
                "    double {}; /* {} ({}) */\n",
                p.name.text,
                comment(&p.doc),
                comment(&p.unit)
            ));
        }
        // each product says what it holds, so a reviewer can check it against the model file
        for (o, name) in self.parameters.outputs.iter().zip(&self.names.hoisted) {
            let value = o.value.map_or_else(
                || "0".to_owned(),
                |v| super::formula(self.parameters, self.names, v, super::Precedence::Sum),
            );
            out.push_str(&format!("    double {name}; /* = {} */\n", comment(&value)));
        }
        if self.model.parameters.is_empty() && self.names.hoisted.is_empty() {
            // C99 has no empty structs
            out.push_str("    double unused;\n");
        }
        out.push_str(&format!("}} {};\n\n", self.params_type()));
        out
    }

    /// The source: the header's include, `<math.h>`, the helpers it calls, the factor of M
    /// and the definitions.
    fn source(&self, definitions: &[String]) -> String {
        let mut body = String::new();
        for d in definitions {
            body.push('\n');
            body.push_str(d);
        }
        let mut out = generated_mark(&self.model.path);
        out.push_str(&format!(
            "#include \"{}.h\"\n\n#include <math.h>\n",
            self.model.id
        ));
        for (name, definition) in HELPERS {
            if body.contains(&format!("{name}(")) {
                out.push('\n');
                out.push_str(definition);
            }
        }
        out.push('\n');
        out.push_str(&self.factor_code());
        out.push_str(&body);
        out
    }

    /// The factor M = L D Lᵀ of this model's M, its solve, q̈ and the response of q̈:
    /// static functions both forward-dynamics functions share.
    fn factor_code(&self) -> String {
        let (prefix, n) = (&self.prefix, self.n);
        let pattern = &self.pattern;
        let mut out = format!(
            "/* M = L D Lᵀ: `u` holds Lᵀ above its unit diagonal, `pivot` the diagonal D. Only the\n \
             * entries of L that M's structure (with its fill-in) allows are computed or read. */\n\
             typedef struct {{\n    double u[{n}][{n}];\n    double pivot[{n}];\n    \
             double inverse_diagonal[{n}];\n}} {prefix}_factor;\n\n"
        );
        out.push_str(&factor_function(prefix, n, pattern));
        out.push_str(&solve_function(prefix, n, pattern));
        out.push_str(
            &ACCELERATIONS
                .replace("PREFIX", prefix)
                .replace("NN", &n.to_string()),
        );
        out.push_str(
            &RESPONSE
                .replace("PREFIX", prefix)
                .replace("NN", &n.to_string()),
        );
        out
    }
}

/// M = L D Lᵀ written out, in the order of the Rust runtime's `StructuredLdlt::factor`:
/// for each column j the pivot d_j = M_jj − Σ_k L_jk² d_k, then L_ij = (M_ij − Σ_k L_ik
/// L_jk d_k) / d_j, each sum over the k the structure allows (the others add exact zeros).
fn factor_function(prefix: &str, n: usize, pattern: &[Vec<bool>]) -> String {
    let mut body = vec!["double pivot;".to_owned()];
    for j in 0..n {
        let mut pivot = format!("pivot = mass[{j}][{j}]");
        for k in (0..j).filter(|&k| pattern[j][k]) {
            pivot.push_str(&format!(
                " - factor->u[{k}][{j}] * factor->u[{k}][{j}] * factor->pivot[{k}]"
            ));
        }
        body.push(format!("{pivot};"));
        body.push(
            "if (!(pivot > 0.0)) {\n    return CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE;\n}"
                .to_owned(),
        );
        body.push(format!("factor->pivot[{j}] = pivot;"));
        body.push(format!("factor->inverse_diagonal[{j}] = 1.0 / pivot;"));
        for i in (j + 1..n).filter(|&i| pattern[i][j]) {
            let mut entry = format!("mass[{i}][{j}]");
            for k in (0..j).filter(|&k| pattern[i][k] && pattern[j][k]) {
                entry.push_str(&format!(
                    " - factor->u[{k}][{i}] * factor->u[{k}][{j}] * factor->pivot[{k}]"
                ));
            }
            let entry = if entry.contains(" - ") {
                format!("({entry})")
            } else {
                entry
            };
            body.push(format!(
                "factor->u[{j}][{i}] = {entry} * factor->inverse_diagonal[{j}];"
            ));
        }
    }
    body.push("return CRANE_OK;".to_owned());
    format!(
        "/* Factors M, or CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE when a pivot is not positive (or NaN). */\n\
         static int {prefix}_factor_mass(double mass[{n}][{n}], {prefix}_factor *factor)\n{{\n{}}}\n\n",
        indented(&body)
    )
}

/// x ← M⁻¹ x by L y = x, D z = y, Lᵀ x = z, in the order of `StructuredLdlt::solve`.
fn solve_function(prefix: &str, n: usize, pattern: &[Vec<bool>]) -> String {
    let mut body = Vec::new();
    for (i, row) in pattern.iter().enumerate() {
        for k in (0..i).filter(|&k| row[k]) {
            body.push(format!("x[{i}] -= factor->u[{k}][{i}] * x[{k}];"));
        }
    }
    for i in 0..n {
        body.push(format!("x[{i}] *= factor->inverse_diagonal[{i}];"));
    }
    for i in (0..n).rev() {
        for k in (i + 1..n).filter(|&k| pattern[k][i]) {
            body.push(format!("x[{i}] -= factor->u[{i}][{k}] * x[{k}];"));
        }
    }
    format!(
        "/* x <- M⁻¹ x with M's factor. */\n\
         static void {prefix}_solve(const {prefix}_factor *factor, double x[{n}])\n{{\n{}}}\n\n",
        indented(&body)
    )
}

// Matrix arguments of the static functions are not `const`: C before C2x does not convert
// `double (*)[N]` to `const double (*)[N]` implicitly, and `-Wpedantic` says so.

/// q̈ from M, C q̇, G and τ, refusing what is not finite in the order of the Rust
/// runtime's `accelerations`; `PREFIX` and `NN` are the model's prefix and size.
const ACCELERATIONS: &str =
    "/* qdd = M⁻¹(τ − C q̇ − G), with M's factor in `factor`; CRANE_OK or why not. */
static int PREFIX_accelerations(double mass[NN][NN], const double coriolis_force[NN],
    const double gravity[NN], const double tau[NN], PREFIX_factor *factor, double qdd[NN])
{
    int i, j;
    for (i = 0; i < NN; i++) {
        for (j = 0; j < NN; j++) {
            if (!isfinite(mass[i][j])) {
                return CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE;
            }
        }
    }
    for (i = 0; i < NN; i++) {
        if (!isfinite(coriolis_force[i])) {
            return CRANE_NOT_FINITE_CORIOLIS_FORCE;
        }
    }
    for (i = 0; i < NN; i++) {
        if (!isfinite(gravity[i])) {
            return CRANE_NOT_FINITE_GRAVITY;
        }
    }
    for (i = 0; i < NN; i++) {
        if (!isfinite(tau[i])) {
            return CRANE_NOT_FINITE_FORCES;
        }
    }
    for (i = 0; i < NN; i++) {
        qdd[i] = tau[i] - coriolis_force[i] - gravity[i];
        if (!isfinite(qdd[i])) {
            return CRANE_NOT_FINITE_RIGHT_HAND_SIDE;
        }
    }
    if (PREFIX_factor_mass(mass, factor) != CRANE_OK) {
        return CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE;
    }
    PREFIX_solve(factor, qdd);
    for (i = 0; i < NN; i++) {
        if (!isfinite(qdd[i])) {
            return CRANE_NOT_FINITE_ACCELERATION;
        }
    }
    return CRANE_OK;
}

";

/// ∂q̈/∂q = −M⁻¹ ∂ID/∂q, ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇ column by column (a column of zeros, as a
/// cyclic coordinate gives, without a solve) and ∂q̈/∂τ = M⁻¹, as the Rust runtime's
/// `ForwardDynamicsDerivatives`.
const RESPONSE: &str =
    "/* The derivatives of q̈ from those of the inverse dynamics; CRANE_OK or why not. */
static int PREFIX_response(const PREFIX_factor *factor, double dtau_dq[NN][NN],
    double dtau_dqd[NN][NN], double by_coordinates[NN][NN], double by_velocities[NN][NN],
    double by_forces[NN][NN])
{
    double x[NN];
    int i, c, zero;
    for (c = 0; c < NN; c++) {
        zero = 1;
        for (i = 0; i < NN; i++) {
            x[i] = dtau_dq[i][c];
            zero = zero && x[i] == 0.0;
        }
        if (!zero) {
            PREFIX_solve(factor, x);
        }
        for (i = 0; i < NN; i++) {
            by_coordinates[i][c] = -x[i];
        }
        zero = 1;
        for (i = 0; i < NN; i++) {
            x[i] = dtau_dqd[i][c];
            zero = zero && x[i] == 0.0;
        }
        if (!zero) {
            PREFIX_solve(factor, x);
        }
        for (i = 0; i < NN; i++) {
            by_velocities[i][c] = -x[i];
        }
        for (i = 0; i < NN; i++) {
            x[i] = i == c ? 1.0 : 0.0;
        }
        PREFIX_solve(factor, x);
        for (i = 0; i < NN; i++) {
            by_forces[i][c] = x[i];
        }
    }
    for (i = 0; i < NN * NN; i++) {
        if (!isfinite(by_coordinates[i / NN][i % NN])) {
            return CRANE_NOT_FINITE_BY_COORDINATES;
        }
    }
    for (i = 0; i < NN * NN; i++) {
        if (!isfinite(by_velocities[i / NN][i % NN])) {
            return CRANE_NOT_FINITE_BY_VELOCITIES;
        }
    }
    return CRANE_OK;
}
";

/// The arguments a program does not read, cast to void so that `-Wextra` is quiet.
fn unused_arguments(function: &Function, program: &Program) -> Vec<String> {
    let used = super::used_inputs(program);
    let mut out = Vec::new();
    if !used.parameters {
        out.push("(void)params;".to_owned());
    }
    for a in function.arguments {
        let (name, read) = match a {
            Argument::Coordinates => ("q", used.coordinates),
            Argument::Velocities => ("qd", used.velocities),
            Argument::Accelerations => ("qdd", used.accelerations),
            Argument::Inputs => ("u", used.inputs),
            Argument::Forces => ("tau", true),
        };
        if !read {
            out.push(format!("(void){name};"));
        }
    }
    out
}

/// Statements one per line, indented by four spaces (a statement's own lines too).
fn indented(statements: &[String]) -> String {
    let mut out = String::new();
    for s in statements {
        for line in s.lines() {
            out.push_str("    ");
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}
