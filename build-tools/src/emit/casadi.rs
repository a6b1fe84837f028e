//! Emit stage, CasADi: a model's C behind CasADi's external-function ABI.
//!
//! In: the parsed model. Out: the text of `<id>_casadi.c`, which calls the functions of
//! `<id>.h` (see [`super::c`]) and defines two functions in CasADi's calling convention
//! (`f(arg, res, iw, w, mem)` with `_n_in`, `_n_out`, `_name_in`, `_name_out`,
//! `_sparsity_in`, `_sparsity_out` and `_work`):
//!
//! - `crane_<id>_ode(x, u) -> xdot`, the explicit ODE ẋ = (q̇, q̈) of x = (q, q̇) under the
//!   inputs u, with q̈ = M⁻¹(τ(q, q̇, u) − C q̇ − G);
//! - `jac_crane_<id>_ode(x, u, out_xdot) -> (jac_xdot_x, jac_xdot_u)`, its Jacobian from the
//!   derived ∂ID/∂q, ∂ID/∂q̇, ∂τ/∂q, ∂τ/∂q̇ and B, which CasADi finds by the `jac_` prefix
//!   and uses instead of differentiating `crane_<id>_ode` itself.
//!
//! The parameters are the model file's values, fixed when the file is written: the
//! derivation gives no derivatives by the parameters, so they are not an input whose
//! Jacobian CasADi could ask for.

use crate::parse::ModelFile;

/// A CasADi sparsity pattern (compressed column) of a dense `rows` × `columns` matrix, or
/// of one with no structural nonzeros, as C initialiser text.
fn sparsity(rows: usize, columns: usize, dense: bool) -> String {
    let mut entries = vec![rows, columns];
    entries.extend((0..=columns).map(|c| if dense { c * rows } else { 0 }));
    if dense {
        for _ in 0..columns {
            entries.extend(0..rows);
        }
    }
    let text: Vec<String> = entries.iter().map(usize::to_string).collect();
    format!("{{{}}}", text.join(", "))
}

/// The text of `<id>_casadi.c` for `model`, whose C header is `<id>.h`.
pub fn emit_casadi(model: &ModelFile, header: &str) -> String {
    let id = &model.id;
    let prefix = format!("crane_{id}");
    let n = model.coordinates.len();
    let m = model.input_names().len();
    let parameters = model.parameters.len();
    let f = format!("{prefix}_ode");
    let values = if parameters == 0 {
        "double values[1];".to_owned()
    } else {
        format!("double values[{parameters}];")
    };
    let u_size = m.max(1);
    let template = include_str!("casadi.c.in");
    let body = template
        .replace("@HEADER_NAME@", header)
        .replace(
            "@INPUT_ARGUMENT@",
            if m == 0 { "input[0]" } else { "input" },
        )
        .replace("@PREFIX@", &prefix)
        .replace("@F@", &f)
        .replace("@N@", &n.to_string())
        .replace("@TWO_N@", &(2 * n).to_string())
        .replace("@M@", &m.to_string())
        .replace("@U_SIZE@", &u_size.to_string())
        .replace("@VALUES@", &values)
        .replace("@SPARSITY_X@", &sparsity(2 * n, 1, true))
        .replace("@SPARSITY_U@", &sparsity(m, 1, true))
        .replace("@SPARSITY_NOMINAL@", &sparsity(2 * n, 1, false))
        .replace("@SPARSITY_BY_X@", &sparsity(2 * n, 2 * n, true))
        .replace("@SPARSITY_BY_U@", &sparsity(2 * n, m, true));
    format!("{}{body}", super::c::generated_mark(&model.path))
}

#[cfg(test)]
mod tests {
    use super::sparsity;

    #[test]
    fn sparsity_patterns_are_compressed_columns() {
        assert_eq!(sparsity(2, 1, true), "{2, 1, 0, 2, 0, 1}");
        assert_eq!(sparsity(2, 2, true), "{2, 2, 0, 2, 4, 0, 1, 0, 1}");
        assert_eq!(sparsity(3, 1, false), "{3, 1, 0, 0}");
        assert_eq!(sparsity(0, 1, true), "{0, 1, 0, 0}");
    }
}
