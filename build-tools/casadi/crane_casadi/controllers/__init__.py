"""The papers' control laws for simulate.py: each module has a ``LAWS`` dict (see simulate.Registry)."""
