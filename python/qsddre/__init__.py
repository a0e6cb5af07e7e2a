"""qsddre: finite-horizon state-dependent Riccati control of a quadrotor.

    import qsddre
    K, report = qsddre.riccati.solve(A, B, Q, R, F, horizon_s=2.0)
    flight = qsddre.fly("experiments/scenarios/regulation.json", controller="sddre")

Submodules: riccati (solvers, CARE, Python-defined solvers), plant (plants,
SDC factorisations, quaternions); fly() and riccati_accuracy() run the
closed loop and the accuracy study. See python/README.md.
"""

import os as _os

from . import _qsddre, plant, riccati
from ._errors import (ArrayError, InputError, RiccatiError, RiccatiInputError, SolverFailure,
                      UnknownNameError)

_experiments = _qsddre.experiments


def builtin_scenario(name):
    """Path of a scenario shipped with the source tree (e.g. "regulation")."""
    return _os.path.join(_experiments.builtin_scenario_directory(), name + ".json")


def fly(scenario, controller="sddre", solver=None, translation_solver=None, orientation_solver=None,
        integrator=None, csv=False):
    """One closed-loop flight; returns a dict.

    scenario: a scenario file path or a dict with the same keys as the JSON
    (validated by the library: InputError names the offending key).
    solver sets both subsystems' Riccati solver (translation_solver /
    orientation_solver one each); integrator overrides the scenario's.
    Result: status, message, metrics (position_error_mm, energy, ...),
    solver_failures, wall_time_s, control_steps, columns (name -> numpy
    array, the time series the experiments write as CSV) and, with csv=True,
    csv: that CSV text exactly as the experiment binaries write it.
    """
    return _experiments.fly(scenario, controller, solver, translation_solver, orientation_solver, integrator,
                            bool(csv))


def riccati_accuracy(solvers, quick=True):
    """The riccati_accuracy study for the named solvers (registered Python
    solvers included): rows (solver, problem, horizon_s, relative_error,
    status, ...) against the long double reference, the summary as markdown
    and the full table as CSV."""
    return _experiments.riccati_accuracy(list(solvers), bool(quick))


__all__ = ["riccati", "plant", "fly", "riccati_accuracy", "builtin_scenario", "RiccatiError", "RiccatiInputError",
           "InputError", "ArrayError", "UnknownNameError", "SolverFailure"]
