"""Failures of an analysis on a valid case: the solver could not give an answer.

A case that passes every input check can still be one a solver cannot handle: a stiffness
matrix that is singular in floating point (an extreme but allowed diameter, modulus or
tension), an eigenvalue iteration or a Newton iteration that does not converge, numbers that
leave floating-point range. These are neither bugs nor file mistakes the loader could name; they
are reported as :class:`AnalysisError`, which says which analysis failed, what happened and what
to change, and the command line turns it into exit code 2 (bad input) instead of "a bug".
"""

from __future__ import annotations


class AnalysisError(RuntimeError):
    """An analysis failed on a valid case (the base of every solver failure).

    Parameters
    ----------
    message : str
        What happened, with numbers.
    analysis : str
        The analysis key (``static``, ``natural_frequency``, ...); the pipeline fills it in when
        the solver does not know it.
    hint : str
        What to change in the case.
    file : str
        The case file (the pipeline fills it in).
    """

    def __init__(self, message: str, analysis: str = "", hint: str = "", file: str = ""):
        super().__init__(message)
        self.message = message
        self.analysis = analysis
        self.hint = hint
        self.file = file

    def in_analysis(self, analysis: str, file: str = "") -> AnalysisError:
        """This error, naming ``analysis`` and ``file`` if it names none yet."""
        self.analysis = self.analysis or analysis
        self.file = self.file or file
        return self

    def __str__(self) -> str:
        where = f"{self.analysis}: " if self.analysis else ""
        return where + self.message + (f" ({self.hint})" if self.hint else "")
