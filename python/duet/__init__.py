"""duet: two-arm tabletop rearrangement planning (Shome et al.) and its LP/MILP/TSP engine.

Problems (read_problem, generate_picker, or built from Problem, Arm, Object, Obstacle,
Costs), solve / compare / check, and the engine (lp, milp, tsp on an LpModel, an MPS
file or a NumPy matrix). Statuses are strings. Ctrl-C during a call stops it and raises
KeyboardInterrupt. Errors: duet.Error, duet.InputError (file, pointer, reason, value).
See docs/python.md.
"""
from ._duet import *  # noqa: F401,F403
from ._duet import __doc__ as _native_doc  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]
