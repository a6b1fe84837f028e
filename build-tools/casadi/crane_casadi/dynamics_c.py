#!/usr/bin/env python3
"""CasADi's generated C for forward dynamics and its Jacobian, for the dynamics benchmark.

For each model file, builds M, C, G with crosscheck.py's own parser and derivation, then

    qdd = solve(M, tau - C qd - G)            (CasADi's symbolic solve on SX)
    J   = jacobian(qdd, [q; qd])              (N x 2N)

and generates one C function per model, as a CasADi user would for an optimal-control
solver, with common subexpressions eliminated (the `cse` option):

    int fdj_<id>(const double** arg, double** res, long long int* iw, double* w, int mem);

arg = (q[N], qd[N], tau[N], p[K]), res = (qdd[N], J[N x 2N] column-major, dense). Prints
one JSON object: per model id, the C file, N, K and the work sizes sz_arg, sz_res, sz_iw,
sz_w the generated code reports.

Usage: dynamics_c.py --out DIR MODEL.toml ...
"""

import argparse
import json
import re
import sys
from pathlib import Path

import casadi as ca

from crane_casadi import crosscheck

CODEGEN_OPTIONS: dict[str, str | bool] = {"with_header": False, "casadi_real": "double", "casadi_int": "long long int"}


def forward_dynamics_jacobian(path: Path) -> tuple[str, ca.Function, int, int]:
    file = crosscheck.read_model(path)
    model = crosscheck.build_model(file)
    M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
    n = model.q.numel()
    tau = ca.SX.sym("tau", n)
    qdd = ca.solve(M, tau - ca.mtimes(C, model.qd) - G)
    jacobian = ca.jacobian(qdd, ca.vertcat(model.q, model.qd))
    name = f"fdj_{file.model_id}"
    function = ca.Function(
        name,
        [model.q, model.qd, tau, model.p],
        [ca.densify(qdd), ca.densify(jacobian)],
        ["q", "qd", "tau", "p"],
        ["qdd", "J"],
        {"cse": True},
    )
    return file.model_id, function, n, model.p.numel()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("models", nargs="+", type=Path)
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    report: dict[str, dict[str, object]] = {}
    for path in args.models:
        model_id, function, n, k = forward_dynamics_jacobian(path)
        generator = ca.CodeGenerator(f"fdj_{model_id}.c", CODEGEN_OPTIONS)
        generator.add(function)
        generator.generate(f"{args.out}/")
        c_file = args.out / f"fdj_{model_id}.c"
        text = c_file.read_text(encoding="utf-8")
        body = re.search(rf"int fdj_{re.escape(model_id)}_work\([^)]*\) \{{(.*?)\n\}}", text, re.S)
        if body is None:
            raise RuntimeError(f"{c_file}: CasADi's C has no function fdj_{model_id}_work")
        sizes = dict(re.findall(r"if \((sz_\w+)\) \*\1 = (\d+);", body[1]))
        report[model_id] = {
            "c_file": str(c_file),
            "n": n,
            "k": k,
            **{key: int(sizes[key]) for key in ("sz_arg", "sz_res", "sz_iw", "sz_w")},
            "instructions": function.n_instructions(),
        }
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
