"""The independent CasADi side of crane-lagrange.

Modules (each also a command: ``python3 build-tools/casadi/<module>.py``, or
``python3 -m crane_casadi.<module>`` once the package is installed):

- crosscheck: derives every model file with CasADi into tests/fixtures/casadi/ and, for
  the model files it is given, compares them with the generated code (``crane eval``);
- rust: that comparison, run through the ``crane`` command-line program;
- simulate: integrates the scenario files with CVODES into tests/fixtures/trajectories/;
- optimize: solves the optimal-control problems ocp/*.toml with IPOPT into tests/fixtures/ocp/;
- riccati_fixture: SciPy's Riccati solutions, tests/fixtures/riccati.json;
- care: those solutions refined by Newton-Kleinman steps, for the fixture and the LQR law;
- bench: the CasADi and SymPy side of the derivation benchmark;
- dynamics_c: CasADi's generated C of forward dynamics, for the dynamics benchmark;
- controllers: the control laws of the papers, and lqr, pd and nmpc for any model, for simulate.
"""
