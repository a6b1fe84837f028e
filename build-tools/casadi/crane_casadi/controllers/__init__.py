"""The control laws for simulate.py: the papers' (one module each) and, in generic.py, lqr, pd and
nmpc for any model with inputs; each module has a ``LAWS`` dict (see simulate.Registry)."""
