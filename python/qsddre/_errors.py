"""Exceptions of the qsddre package.

Bad input raises a ValueError subclass whose text is the library's message,
the same text the command-line tools print after their name (riccati_solve,
regulation, ...). A solver's numerical failure raises RiccatiError carrying
the full report (or comes back in the report with check=False).
"""

from . import _qsddre

UnknownNameError = _qsddre.UnknownNameError  #: an unknown solver / controller / integrator name
ArrayError = _qsddre.ArrayError  #: an array of the wrong dimension or dtype
InputError = _qsddre.InputError  #: a scenario (file or dict) or other input the library rejects


class RiccatiError(RuntimeError):
    """A Riccati solve ended with a failure status; .report is the full report."""

    def __init__(self, report):
        self.report = report
        self.status = report["status"]
        super().__init__(f"{report['status']}: {report['message']}")


class RiccatiInputError(RiccatiError, ValueError):
    """The problem was rejected by the library's validation (shapes, NaN/Inf, R > 0, Q and F PSD)."""


class SolverFailure(Exception):
    """Raised by a Python-defined solver's solve() to report a failure status.

    status is a RiccatiStatus name (qsddre.riccati.STATUSES lists them, e.g.
    "not-converged"); the controller then applies its failure policy as for
    any C++ solver's failure.
    """

    def __init__(self, status, message):
        self.status = status
        self.message = message
        super().__init__(f"{status}: {message}")


def raise_for_report(report):
    """Raises the error a failed report stands for (nothing when it succeeded)."""
    if report["ok"]:
        return
    if report["input_error"]:
        raise RiccatiInputError(report)
    raise RiccatiError(report)
