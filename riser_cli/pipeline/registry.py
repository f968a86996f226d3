"""The one registry of analyses: what each declares, and how the run calls it.

An analysis is an :class:`Analysis` entry in its own module of :mod:`riser_cli.pipeline.analyses`:

- ``settings``: its frozen settings class (:mod:`riser_cli.model.analyses`), built from the
  case options by the class itself (``Settings.from_options(options)``); its defaults are the
  dataclass defaults, and a test shows the case schema's defaults equal them;
- ``solve(case, settings, progress)``: the solver call, typed model in, typed result out (the
  result :func:`riser_cli.run` hands to scripts as ``results[name]``);
- ``assess(case, settings, result, progress)``: the numbers a batch keeps, typed and without
  layout: :class:`~riser_cli.model.results.Assessment` (summary, envelopes for the design
  checks, fatigue, warnings), or a subclass with the analysis' own typed extras;
- ``present(case, settings, result, assessment)``: tables, figures and report blocks
  (:class:`~riser_cli.model.results.Presentation`); only ``riser run`` and
  :meth:`riser_cli.RunResult.write` call it.

``progress(done, total)`` is given to analyses with ``reports_progress`` (simulated seconds of a
time-domain run); others get None.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Generic, TypeVar, cast

from riser_cli.model.analyses import AnalysisSettings
from riser_cli.model.case import Case
from riser_cli.model.results import Assessment, Presentation

S = TypeVar("S")
R = TypeVar("R")
#: ``progress(done, total)`` while an analysis steps.
StepProgress = Callable[[float, float], None]


@dataclass(frozen=True)
class Analysis(Generic[S, R]):
    """One analysis of the registry (see the module text for the contract of each part).

    Attributes
    ----------
    name : str
        Key under ``analyses:`` of the case file, and of ``summary.json``.
    title : str
        Section title of the report.
    settings : type
        Frozen settings class with a ``from_options(options: dict)`` class method.
    solve, assess, present : callable
        The three steps.
    reports_progress : bool
        True when ``solve`` and ``assess`` step in time and report progress.
    """

    name: str
    title: str
    settings: type[S]
    solve: Callable[[Case, S, StepProgress | None], R]
    assess: Callable[[Case, S, R, StepProgress | None], Assessment]
    present: Callable[[Case, S, R, Any], Presentation]
    reports_progress: bool = False

    def default_settings(self) -> S:
        """The settings of a case that lists the analysis without options."""
        settings = cast("type[AnalysisSettings]", self.settings)
        return cast(S, settings.from_options({}))
