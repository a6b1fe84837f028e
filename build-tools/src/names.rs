//! Which names a model file may define, so nothing it says can break or inject into
//! the generated Rust.
//!
//! Generated code is readable because it names things as the model does (`let m =
//! params.m;`), so a model name and a name of the generated code must never meet. The
//! generated code's own identifiers are all listed here ([`GENERATED`], [`RUST_PRELUDE`],
//! the prefixes and suffixes of [`is_reserved`]); a test of the emitter checks that every
//! identifier it writes is either listed or a model's own name, and the parser refuses
//! every listed name.

/// Rust keywords (2015–2024 editions, strict and reserved) and primitive type names.
const RUST_KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "try", "typeof", "unsized", "virtual", "yield", "union", "f32", "f64",
    "i8", "i16", "i32", "i64", "i128", "isize", "u8", "u16", "u32", "u64", "u128", "usize", "bool",
    "char", "str",
];

/// C99 keywords that are not Rust's: models are also exported as C, where model names are
/// locals and struct fields.
const C_KEYWORDS: &[&str] = &[
    "auto", "case", "default", "double", "float", "goto", "inline", "int", "long", "register",
    "restrict", "short", "signed", "sizeof", "switch", "typedef", "unsigned", "void", "volatile",
];

/// What else is in scope where the C export names model quantities: what `<math.h>`
/// defines (the functions the export calls, and every macro, in strict C99 and in GNU C,
/// as `gcc -dM -E -include math.h` lists them), GNU C's predefined `linux` and `unix`, and
/// the export's own locals. Its functions, types and macros start with `crane_` or
/// `CRANE_`, which [`is_reserved`] refuses.
pub const C_NAMES: &[&str] = &[
    // functions the export calls
    "sqrt",
    "fabs",
    "pow",
    "tanh",
    "exp",
    "isfinite",
    // macros of <math.h>
    "FP_ILOGB0",
    "FP_ILOGBNAN",
    "FP_INFINITE",
    "FP_NAN",
    "FP_NORMAL",
    "FP_SUBNORMAL",
    "FP_ZERO",
    "HUGE_VAL",
    "HUGE_VALF",
    "HUGE_VALL",
    "INFINITY",
    "MATH_ERREXCEPT",
    "MATH_ERRNO",
    "M_1_PI",
    "M_2_PI",
    "M_2_SQRTPI",
    "M_E",
    "M_LN10",
    "M_LN2",
    "M_LOG10E",
    "M_LOG2E",
    "M_PI",
    "M_PI_2",
    "M_PI_4",
    "M_SQRT1_2",
    "M_SQRT2",
    "NAN",
    "fpclassify",
    "isgreater",
    "isgreaterequal",
    "isinf",
    "isless",
    "islessequal",
    "islessgreater",
    "isnan",
    "isnormal",
    "isunordered",
    "math_errhandling",
    "signbit",
    // predefined in GNU C
    "linux",
    "unix",
    // locals and arguments of the exported functions
    "status",
    "by_coordinates",
    "by_velocities",
    "by_forces",
];

/// Names in scope in every Rust 2024 module: the prelude, and the crates of the extern
/// prelude that generated code names.
pub const RUST_PRELUDE: &[&str] = &[
    // std::prelude::rust_2024
    "Copy",
    "Send",
    "Sized",
    "Sync",
    "Unpin",
    "Drop",
    "Fn",
    "FnMut",
    "FnOnce",
    "AsyncFn",
    "AsyncFnMut",
    "AsyncFnOnce",
    "drop",
    "align_of",
    "align_of_val",
    "size_of",
    "size_of_val",
    "Box",
    "ToOwned",
    "Clone",
    "PartialEq",
    "PartialOrd",
    "Eq",
    "Ord",
    "AsRef",
    "AsMut",
    "Into",
    "From",
    "Default",
    "Iterator",
    "Extend",
    "IntoIterator",
    "DoubleEndedIterator",
    "ExactSizeIterator",
    "Option",
    "Some",
    "None",
    "Result",
    "Ok",
    "Err",
    "String",
    "ToString",
    "Vec",
    "TryFrom",
    "TryInto",
    "FromIterator",
    "Future",
    "IntoFuture",
    "Debug",
    "Hash",
    // crates of the extern prelude that generated code names
    "std",
    "core",
    "alloc",
    "nalgebra",
    "crane_models",
];

/// Identifiers the generated code binds or imports in the scope of model names: its
/// imports, types, generic parameter, arguments and locals. A model name equal to one of
/// these would shadow it or be shadowed by it, so the parser refuses them.
pub const GENERATED: &[&str] = &[
    // imports and items
    "lit",
    "zeros",
    "CoordinateInfo",
    "Interval",
    "LagrangianModel",
    "ParameterInfo",
    "RealField",
    "SimdRealField",
    "SMatrix",
    "SVector",
    "DMatrix",
    "InputInfo",
    "ModelError",
    "ForwardDynamicsDerivatives",
    "visual",
    "mass_factor",
    "ParameterValues",
    "Params",
    "Real",
    // arguments
    "params",
    "q",
    "qd",
    "qdd",
    "u",
    "values",
    // the outputs of the generated functions
    "mass",
    "coriolis",
    "coriolis_force",
    "gravity",
    "mass_dot",
    "stiffness",
    "tau",
    "dtau_dq",
    "dtau_dqd",
    "input",
    "forces",
    "dforces_dq",
    "dforces_dqd",
    "damping",
    "points",
];

/// Identifiers the generated code writes only after `.`, `::` or as a field, associated
/// item or attribute, where no model name can meet them; the emitter's test accepts them.
pub const MEMBERS: &[&str] = &[
    "crane_models",
    "runtime",
    "nalgebra",
    "ID",
    "NAME",
    "TITLE",
    "SOURCE",
    "COORDINATES",
    "PARAMETERS",
    "CHOLESKY_PATTERN",
    "params_from_slice",
    "new",
    "Deref",
    "Target",
    "deref",
    "ops",
    "forward_dynamics_derivatives",
    "solve_accelerations",
    "from_inverse_dynamics_derivatives",
    "root_of_squares",
    "reciprocal_root_of_squares",
    "MassCoriolisGravity",
    "MassCoriolisForceGravity",
    "StateJacobians",
    "by_coordinates",
    "by_velocities",
    "params_to_vec",
    "mass_matrix",
    "coriolis_matrix",
    "gravity_vector",
    "mass_matrix_dot",
    "mass_coriolis_gravity",
    "mass_coriolis_force_gravity",
    "gravity_jacobian",
    "kinetic_energy",
    "potential_energy",
    "inverse_dynamics",
    "inverse_dynamics_derivatives",
    "INPUTS",
    "input_matrix",
    "generalized_forces",
    "generalized_forces_derivatives",
    "dissipation",
    "damping_matrix",
    "visual_positions",
    // the view's scene (`visual::Scene`) and its parts
    "VISUAL",
    "Scene",
    "Link",
    "LinkKind",
    "Beam",
    "Rope",
    "Cable",
    "Body",
    "Shape",
    "Sphere",
    "Box",
    "Cylinder",
    "Size",
    "Metres",
    "Parameter",
    "points",
    "links",
    "bodies",
    "trace",
    "from",
    "to",
    "kind",
    "radius",
    "at",
    "shape",
    "WrongLength",
    "what",
    "expected",
    "found",
    "min",
    "max",
    "acts_on",
    "simd_abs",
    "simd_tanh",
    "simd_exp",
    "simd_signum",
    "len",
    "simd_sin_cos",
    "simd_sin",
    "simd_cos",
    "simd_sqrt",
    "simd_powi",
    "simd_powf",
    "pi",
    "simd_pi",
    "name",
    "unit",
    "doc",
    "actuated",
    "domain",
    "lower",
    "upper",
    "lower_inclusive",
    "upper_inclusive",
    "text",
    "default",
    "allow",
    "non_snake_case",
    "clippy",
    "all",
    "derive",
    "vec",
    "marker",
    "PhantomData",
    "_real",
    "NAN",
];

/// Whether `name` is a Rust keyword or primitive type name.
pub(crate) fn is_keyword(name: &str) -> bool {
    RUST_KEYWORDS.contains(&name)
}

/// Whether `name` belongs to the generated code: listed above, or of a form the emitter
/// makes up (`sin_x`, `cos_x`, `x_dot`, `x_ddot`, temporaries `t` and fields `p` followed by
/// digits, such as `t41157` and `p53119`), or to the C export (its names, and everything
/// it defines, which starts with `crane_` or `CRANE_`).
pub fn is_reserved(name: &str) -> bool {
    GENERATED.contains(&name)
        || RUST_PRELUDE.contains(&name)
        || C_NAMES.contains(&name)
        || name.starts_with("crane_")
        || name.starts_with("CRANE_")
        || name.starts_with("sin_")
        || name.starts_with("cos_")
        || name.ends_with("_dot")
        || name.ends_with("_ddot")
        || is_temporary(name)
}

/// Why a coordinate or parameter name is refused, or `None`. These become Rust locals
/// and fields in generated code, so they must also avoid the generated code's own names.
pub(crate) fn check_rust_name(name: &str) -> Option<String> {
    if let Some(why) = check_name(name) {
        return Some(why);
    }
    if RUST_PRELUDE.contains(&name) {
        return Some(format!(
            "`{name}` is a name of Rust's prelude, which the generated code uses; choose another name"
        ));
    }
    if is_reserved(name) {
        return Some(format!(
            "`{name}` is a name the generated code uses itself; choose another name"
        ));
    }
    None
}

/// Why a name is refused, or `None` when it is fine (any name in a model file).
pub(crate) fn check_name(name: &str) -> Option<String> {
    let mut chars = name.chars();
    let first_ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if !first_ok || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Some(format!(
            "`{name}` is not a valid name: use letters, digits and `_`, starting with a letter"
        ));
    }
    if name.len() > 64 {
        return Some(format!("`{name}` is longer than 64 characters"));
    }
    if RUST_KEYWORDS.contains(&name) {
        return Some(format!(
            "`{name}` is a Rust keyword and cannot name a model quantity"
        ));
    }
    if C_KEYWORDS.contains(&name) {
        return Some(format!(
            "`{name}` is a C keyword, and models are also exported as C; it cannot name a model quantity"
        ));
    }
    if crate::builtins::is_builtin(name) {
        return Some(format!("`{name}` is a built-in of the model language"));
    }
    if name.starts_with('_') {
        return Some(format!(
            "`{name}` starts with `_`, which is reserved for the generated code"
        ));
    }
    None
}

/// Temporaries in generated code are `t` followed by digits, and the fields of `Params`
/// computed from the parameters alone `p` followed by digits.
pub(crate) fn is_temporary(name: &str) -> bool {
    name.len() > 1
        && (name.starts_with('t') || name.starts_with('p'))
        && name[1..].chars().all(|c| c.is_ascii_digit())
}

/// Why a model type name is refused (must be UpperCamelCase), or `None`.
pub(crate) fn check_type_name(name: &str) -> Option<String> {
    let ok = name.chars().next().is_some_and(|c| c.is_ascii_uppercase())
        && name.chars().all(|c| c.is_ascii_alphanumeric())
        && name.len() <= 64;
    if !ok {
        return Some(format!(
            "model name `{name}` must be an UpperCamelCase identifier (letters and digits, starting upper case)"
        ));
    }
    if RUST_KEYWORDS.contains(&name) || is_reserved(name) {
        return Some(format!(
            "model name `{name}` is a name the generated code or Rust's prelude uses; choose another name"
        ));
    }
    None
}

/// Why a model id (file stem) is refused (must be snake_case), or `None`.
pub(crate) fn check_model_id(id: &str) -> Option<String> {
    let ok = id.chars().next().is_some_and(|c| c.is_ascii_lowercase())
        && id
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && id.len() <= 64;
    if !ok {
        return Some(format!(
            "model file name `{id}` must be snake_case (lower-case letters, digits, `_`), it names a Rust module"
        ));
    }
    if RUST_KEYWORDS.contains(&id) || id == "registry" || id == "mod" {
        return Some(format!("model file name `{id}` is reserved"));
    }
    if CRATES.contains(&id) {
        return Some(format!(
            "model file name `{id}` is the name of a crate that code using the models can see; a module of that name would make `{id}::...` ambiguous there, so choose another name"
        ));
    }
    None
}

/// Crates whose names a model module must not take: the standard ones, the workspace's own
/// and every direct dependency of a workspace crate (a test holds this list to the
/// manifests), and the ones a crate using `model!` is likeliest to have.
pub(crate) const CRATES: &[&str] = &[
    // the standard library and the compiler's built-in crates
    "std",
    "core",
    "alloc",
    "proc_macro",
    "test",
    // the workspace
    "build_tools",
    "crane_cli",
    "crane_derive",
    "crane_diagnostics",
    "crane_models",
    "crane_ocp",
    "crane_py",
    "crane_sim",
    "crane_tests",
    "inline_crane",
    // direct dependencies of the workspace's crates
    "clap",
    "clarabel",
    "csv",
    "dashu_base",
    "dashu_int",
    "dashu_ratio",
    "indexmap",
    "gif",
    "indicatif",
    "libloading",
    "nalgebra",
    "nalgebra_sparse",
    "num_bigint",
    "num_dual",
    "num_integer",
    "num_rational",
    "num_traits",
    "numpy",
    "parquet",
    "plotters",
    "prettyplease",
    "proc_macro2",
    "proptest",
    "pyo3",
    "quote",
    "serde",
    "serde_json",
    "simba",
    "similar",
    "rayon",
    "rustc_hash",
    "stacker",
    "strsim",
    "syn",
    "tempfile",
    "toml",
    "trybuild",
    "zip",
    // what numerical Rust code commonly depends on beside them
    "approx",
    "ndarray",
    "num",
    "num_complex",
    "rand",
    "thiserror",
    "anyhow",
    "wide",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_injection_and_keywords() {
        assert!(check_name("x0").is_none());
        assert!(check_name("m_p").is_none());
        assert!(check_name("fn").is_some());
        assert!(check_name("a;b").is_some());
        assert!(check_rust_name("t1").is_some());
        assert!(check_name("t1").is_none());
        assert!(check_rust_name("q").is_some());
        assert!(check_name("sin").is_some());
        assert!(check_rust_name("alpha_dot").is_some());
        assert!(check_name("").is_some());
        assert!(check_type_name("Crane}").is_some());
        assert!(check_type_name("Crane3d").is_none());
        assert!(check_model_id("knuckle_boom_crane").is_none());
        assert!(check_model_id("Bad-Name").is_some());
        assert!(check_model_id("nalgebra").is_some());
    }

    /// Every crate a workspace manifest depends on is a name no model file may take.
    #[test]
    fn every_dependency_of_the_workspace_is_a_reserved_model_id() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let workspace: toml::Table =
            toml::from_str(&std::fs::read_to_string(root.join("Cargo.toml")).unwrap()).unwrap();
        let members = workspace["workspace"]["members"].as_array().unwrap();
        let mut missing = Vec::new();
        for member in members {
            let dir = root.join(member.as_str().unwrap());
            let manifest: toml::Table =
                toml::from_str(&std::fs::read_to_string(dir.join("Cargo.toml")).unwrap()).unwrap();
            let name = manifest["package"]["name"]
                .as_str()
                .unwrap()
                .replace('-', "_");
            let mut names = vec![name];
            for table in ["dependencies", "dev-dependencies", "build-dependencies"] {
                if let Some(deps) = manifest.get(table).and_then(|t| t.as_table()) {
                    names.extend(deps.keys().map(|k| k.replace('-', "_")));
                }
            }
            for name in names {
                if check_model_id(&name).is_none() {
                    missing.push(format!("{name} (of {})", member.as_str().unwrap()));
                }
            }
        }
        assert!(missing.is_empty(), "add to names::CRATES: {missing:?}");
    }
}
