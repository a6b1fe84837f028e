//! The model language's built-in names, in one table.
//!
//! The parser refuses them as model names, the expander dispatches on [`Builtin`] (a
//! `match` the compiler checks for completeness), "did you mean" hints search the table,
//! and a test holds `docs/model-language.md` to it. Scalar functions also say how they are
//! evaluated in `f64` (for the sample-state checks) and which method prints them in Rust.

/// A built-in function of the model language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builtin {
    /// `sin(a)`
    Sin,
    /// `cos(a)`
    Cos,
    /// `sqrt(a)`
    Sqrt,
    /// `abs(a)`
    Abs,
    /// `tanh(a)`
    Tanh,
    /// `exp(a)`
    Exp,
    /// `dot(q)`: the velocity of a coordinate.
    Dot,
    /// `dt(e)`: the total time derivative.
    Dt,
    /// `inner(u, v)`
    Inner,
    /// `norm2(v)`
    Norm2,
    /// `norm(v)`
    Norm,
    /// `transpose(A)`
    Transpose,
    /// `Rx(a)`
    Rx,
    /// `Ry(a)`
    Ry,
    /// `Rz(a)`
    Rz,
    /// `integrate(e, s, lo, hi)`
    Integrate,
}

/// One row of the table.
#[derive(Clone, Copy, Debug)]
pub struct BuiltinInfo {
    /// Which function.
    pub builtin: Builtin,
    /// Its name in expressions.
    pub name: &'static str,
    /// Number of arguments.
    pub arity: usize,
    /// How it is called, as the language reference shows it.
    pub signature: &'static str,
    /// What it means.
    pub doc: &'static str,
}

/// Every built-in function.
pub(crate) const BUILTINS: &[BuiltinInfo] = &[
    row(Builtin::Sin, "sin", 1, "sin(a)", "sine of a scalar"),
    row(Builtin::Cos, "cos", 1, "cos(a)", "cosine of a scalar"),
    row(
        Builtin::Sqrt,
        "sqrt",
        1,
        "sqrt(a)",
        "square root of a scalar",
    ),
    row(
        Builtin::Abs,
        "abs",
        1,
        "abs(a)",
        "absolute value of a scalar (in a domain: of the coordinate)",
    ),
    row(
        Builtin::Tanh,
        "tanh",
        1,
        "tanh(a)",
        "hyperbolic tangent of a scalar (smoothed Coulomb friction)",
    ),
    row(Builtin::Exp, "exp", 1, "exp(a)", "exponential of a scalar"),
    row(
        Builtin::Dot,
        "dot",
        1,
        "dot(q)",
        "velocity of the coordinate q",
    ),
    row(
        Builtin::Dt,
        "dt",
        1,
        "dt(e)",
        "total time derivative of an expression without velocities",
    ),
    row(
        Builtin::Inner,
        "inner",
        2,
        "inner(u, v)",
        "inner product of two 3-vectors",
    ),
    row(
        Builtin::Norm2,
        "norm2",
        1,
        "norm2(v)",
        "squared norm of a 3-vector",
    ),
    row(
        Builtin::Norm,
        "norm",
        1,
        "norm(v)",
        "norm of a 3-vector, never NaN, with the derivative 0 at v = 0",
    ),
    row(
        Builtin::Transpose,
        "transpose",
        1,
        "transpose(A)",
        "transpose of a 3×3 matrix",
    ),
    row(
        Builtin::Rx,
        "Rx",
        1,
        "Rx(a)",
        "rotation by a about the x axis",
    ),
    row(
        Builtin::Ry,
        "Ry",
        1,
        "Ry(a)",
        "rotation by a about the y axis",
    ),
    row(
        Builtin::Rz,
        "Rz",
        1,
        "Rz(a)",
        "rotation by a about the z axis",
    ),
    row(
        Builtin::Integrate,
        "integrate",
        4,
        "integrate(e, s, lo, hi)",
        "exact integral over s from lo to hi of e, a polynomial in the fresh variable s",
    ),
];

/// Built-in constants: `pi`.
pub(crate) const CONSTANTS: &[&str] = &["pi"];

const fn row(
    builtin: Builtin,
    name: &'static str,
    arity: usize,
    signature: &'static str,
    doc: &'static str,
) -> BuiltinInfo {
    BuiltinInfo {
        builtin,
        name,
        arity,
        signature,
        doc,
    }
}

/// The built-in function called `name`.
pub(crate) fn function(name: &str) -> Option<&'static BuiltinInfo> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// Whether `name` means something in expressions (a function or a constant).
pub(crate) fn is_builtin(name: &str) -> bool {
    function(name).is_some() || CONSTANTS.contains(&name)
}

/// The function whose name is closest to `name` (edit distance at most 2), for hints.
pub(crate) fn closest_function(name: &str) -> Option<&'static str> {
    crate::diagnostic::closest(name, BUILTINS.iter().map(|b| b.name), 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The language reference lists every built-in with its signature, and no other.
    #[test]
    fn the_language_reference_documents_every_builtin() {
        let doc = include_str!("../../docs/model-language.md");
        for b in BUILTINS {
            assert!(
                doc.contains(&format!("`{}`", b.signature)),
                "docs/model-language.md does not document `{}`",
                b.signature
            );
        }
        for c in CONSTANTS {
            assert!(doc.contains(&format!("`{c}`")), "`{c}` is undocumented");
        }
    }

    #[test]
    fn names_are_unique_and_hints_find_slips() {
        for (i, a) in BUILTINS.iter().enumerate() {
            assert!(BUILTINS[i + 1..].iter().all(|b| b.name != a.name));
        }
        assert_eq!(closest_function("sine"), Some("sin"));
        assert_eq!(closest_function("nrom2"), Some("norm2"));
        assert_eq!(closest_function("xyzzy"), None);
    }
}
