"""The documented Python API: what ``riser`` does on the command line, from a script.

``import riser_cli as riser`` gives these functions (docs/python-api.md)::

    case = riser.load_case("cases/api2j-500-20-1.yaml")   # or a dict, or YAML text
    case2 = riser.vary(case, {"riser.top_tension": "2.1e6 N", "vessel.offset": 30.0})
    res = riser.run(case2, only=["static", "natural_frequency"])   # writes nothing
    res.summary             # what summary.json holds
    res.results["static"]   # the solver's typed result, SI arrays
    res.checks              # design checks and fatigue, typed
    res.write("results/x")  # the files ``riser run`` writes
    table = riser.run_batch("my-load-cases.yaml")   # a batch or Monte Carlo: DataFrame

Every function validates as the command line does and raises :class:`CaseError` for bad
input (the same messages ``riser`` prints); a solver that fails on a valid case raises
:class:`AnalysisError` (or a subclass).
"""

from __future__ import annotations

import copy
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

from riser_cli.case import CaseError, LoadedCase, Problem
from riser_cli.case import load_case as _load_case_file
from riser_cli.case.loader import load_case_text, resolve
from riser_cli.case.yamlio import Marks
from riser_cli.model.checks import DesignChecks
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.results import Assessment, CaseResults

if TYPE_CHECKING:
    import pandas as pd

    from riser_cli.pipeline.run import CaseAssessment
    from riser_cli.pipeline.run import ProgressHook as AnalysisProgress
    from riser_cli.pipeline.run import StepProgressHook as StepProgress

__all__ = ["RunResult", "load_case", "run", "run_batch", "vary"]


def load_case(source: str | os.PathLike | Mapping[str, Any], name: str | None = None) -> LoadedCase:
    """Load and validate a case: a case file, a dict of case-file keys, or YAML text.

    Parameters
    ----------
    source : str, path or mapping
        A path to a ``.yaml`` case file; a mapping with the keys of a case file (values as a
        case file accepts them: numbers in the case units or unit strings such as
        ``"16 in"``); or the YAML text of a case (a string holding a line break that names
        no file).
    name : str, optional
        What messages call the case when it is not a file (default ``<dict>`` or ``<text>``).

    Returns
    -------
    LoadedCase
        ``.case`` is the typed model (SI inside), ``.resolved`` the resolved case (every
        default filled in), ``.case_hash`` its SHA-256, ``.warnings`` the load-time doubts.

    Raises
    ------
    CaseError
        Every problem found, each with the YAML path, the line (for files and text), what is
        wrong and what is allowed: the messages ``riser validate`` prints.
    """
    if isinstance(source, Mapping):
        raw = copy.deepcopy(dict(source))
        return resolve(raw, None, name or "<dict>")
    if isinstance(source, str) and "\0" in source:
        raise CaseError([Problem("a case file name cannot hold a NUL character")])
    if _is_yaml_text(source):
        return load_case_text(str(source), name or "<text>")
    if not isinstance(source, str | os.PathLike):
        raise CaseError(
            [
                Problem(
                    f"a case is a file path, a dict or YAML text, not {type(source).__name__}",
                    hint="pass the path of a .yaml file, a dict of case keys or YAML text",
                )
            ]
        )
    return _load_case_file(source)


def vary(case: LoadedCase, changes: Mapping[str, Any]) -> LoadedCase:
    """A copy of ``case`` with the values at dotted paths changed, validated anew.

    Parameters
    ----------
    case : LoadedCase
        From :func:`load_case` (or an earlier :func:`vary`).
    changes : mapping of str to value
        Dotted case paths with ``[i]`` list indices, as batches write them
        (``"riser.sections[0].outer_diameter"``), and any value a case file accepts there
        (a number in the case unit, or a unit string such as ``"2.1e6 N"``).

    Returns
    -------
    LoadedCase
        Every load-time check has run again on the changed case (schema, units, ranges,
        cross-field checks): it is exactly the case a file with these values would give.

    Raises
    ------
    CaseError
        A path that is not a dotted case path or that runs through a missing list item, or a
        value the case file would refuse (the message names the path and what is allowed).
    """
    from dataclasses import replace

    from riser_cli.case.paths import PathError, parse_path, set_path

    if not isinstance(case, LoadedCase):
        raise CaseError(
            [
                Problem(
                    f"vary takes a loaded case, not {type(case).__name__}",
                    hint="load it first: riser.vary(riser.load_case(path), {...})",
                )
            ]
        )
    if not isinstance(changes, Mapping):
        raise CaseError(
            [
                Problem(
                    f"the changes are a mapping of dotted paths to values, not "
                    f"{type(changes).__name__}",
                    hint='e.g. {"vessel.offset": 30.0}',
                )
            ]
        )
    if not case.raw:
        raise CaseError(
            [Problem("this case holds no case-file data to vary", hint="load it with load_case")]
        )
    raw = copy.deepcopy(case.raw)
    problems: list[Problem] = []
    varied = []
    for key, value in changes.items():
        if not isinstance(key, str):
            problems.append(Problem(f"{key!r} is not a dotted case path (a string)"))
            continue
        try:
            path = parse_path(key)
            set_path(raw, path, copy.deepcopy(value))
            varied.append(path)
        except PathError as exc:
            problems += [replace(p, file=p.file or case.source) for p in exc.problems]
    if problems:
        raise CaseError(problems)
    return resolve(raw, _without(case.marks, varied), case.source)


def _without(marks: Marks | None, varied: list[tuple]) -> Marks | None:
    """The line marks of a case without those at and below the varied paths (their values are
    no longer the file's, and a message must not point at a line that holds another value)."""
    if marks is None:
        return None

    def kept(path: tuple) -> bool:
        return not any(path[: len(v)] == v for v in varied)

    return Marks(
        values={p: line for p, line in marks.values.items() if kept(p)},
        keys={p: line for p, line in marks.keys.items() if kept(p)},
    )


@dataclass(frozen=True)
class RunResult:
    """The results of :func:`run`: typed, laid out, not yet written.

    Attributes
    ----------
    case : LoadedCase
        The case that ran.
    assessed : CaseAssessment
        Every analysis' settings, typed solver result and assessment, and the checks.
    laid_out : CaseResults
        What the report writers render (tables, figures, report blocks).
    written : list of Path
        The files of the last :meth:`write` (empty before).
    """

    case: LoadedCase
    assessed: CaseAssessment
    laid_out: CaseResults
    written: list[Path] = field(default_factory=list, compare=False)

    @cached_property
    def summary(self) -> dict:
        """The dict ``summary.json`` holds: same keys and numbers (``files`` lists the files
        once :meth:`write` has run, and is empty before)."""
        from riser_cli.reports.summary_json import summary_dict

        return summary_dict(self.laid_out, [p.name for p in self.written])

    @property
    def results(self) -> dict[str, Any]:
        """The solvers' typed results by analysis name, arrays in SI units.

        ``static`` is a :class:`~riser_cli.solvers.static.StaticAnalysis` (``.first`` is the
        :class:`~riser_cli.solvers.static.StaticResult` of the first method, ``.results``
        each method's); ``natural_frequency`` a
        :class:`~riser_cli.solvers.natural_frequency.NaturalFrequencyResult`;
        ``frequency_domain`` a
        :class:`~riser_cli.solvers.frequency_domain.FrequencyDomainResult`; ``time_domain``
        a :class:`~riser_cli.solvers.time_domain.TimeDomainResult`; ``lumped_mass`` a
        :class:`~riser_cli.solvers.lumped_mass.LumpedMassResult`; ``properties`` and
        ``operability`` theirs (docs/python-api.md lists them all).
        """
        return {r.name: r.result for r in self.assessed.runs}

    @property
    def assessments(self) -> dict[str, Assessment]:
        """Each analysis' assessment: summary, envelopes, fatigue, warnings (typed)."""
        return {r.name: r.assessment for r in self.assessed.runs}

    @property
    def checks(self) -> DesignChecks:
        """The design checks (utilisation per station of every code and analysis) and the
        fatigue (damage, life and utilisation per station)."""
        return self.assessed.checks

    @property
    def warnings(self) -> tuple[Diagnostic, ...]:
        """Load-time and analysis warnings, as ``riser run`` prints them."""
        return self.laid_out.all_warnings()

    @property
    def passed(self) -> bool:
        """False when a design check failed, or was not evaluated unless the case says
        ``criteria: {not_evaluated: ignore}``: what ``riser run --fail-on-check`` exits 1 on."""
        return not self.laid_out.failed_checks(self.case.case.criteria.not_evaluated)

    def write(self, directory: str | os.PathLike, plots: bool = True) -> list[Path]:
        """Write exactly the files ``riser run`` writes into ``directory``, as a whole.

        The directory is checked first as the command line checks ``--out`` (a directory
        holding other files than riser results, or the case file, is refused with a
        :class:`CaseError`), then replaced atomically.

        Returns
        -------
        list of Path
            The files written.
        """
        from riser_cli.pipeline import case_inputs, check_output_directory, write_results

        check_output_directory(directory, case_inputs(self.case), option="directory")
        files = write_results(self.laid_out, directory, plots=plots)
        self.written[:] = files
        self.__dict__.pop("summary", None)  # ``files`` changed
        return files


def run(
    case: LoadedCase | str | os.PathLike | Mapping[str, Any],
    only: Sequence[str] | None = None,
    progress: AnalysisProgress | None = None,
    step_progress: StepProgress | None = None,
) -> RunResult:
    """Run the analyses of a case, writing nothing.

    Parameters
    ----------
    case : LoadedCase, path, mapping or YAML text
        A loaded case, or anything :func:`load_case` takes.
    only : sequence of str, optional
        Run these analyses alone (``properties`` always runs first); one the case does not
        list runs with its default settings. Default: the case's ``analyses:``.
    progress : callable, optional
        ``progress(case name, analysis, index, count)`` as each analysis starts.
    step_progress : callable, optional
        ``step_progress(analysis, done, total)`` while an analysis that steps in time runs
        (simulated seconds of the time domain), e.g. for a progress bar.

    Returns
    -------
    RunResult

    Raises
    ------
    CaseError
        Bad input found while loading or while an analysis sets up.
    AnalysisError
        A solver failed (its subclasses name the analysis and what to change).
    """
    from riser_cli.pipeline.run import assess_loaded, present_assessment

    loaded = case if isinstance(case, LoadedCase) else load_case(case)
    if isinstance(only, str):
        only = [only]
    assessed = assess_loaded(loaded, only, progress, step_progress)
    return RunResult(loaded, assessed, present_assessment(assessed))


def run_batch(
    case: str | os.PathLike | LoadedCase | Mapping[str, Any],
    workers: int | None = None,
    scheduler: str | None = None,
    out: str | os.PathLike | None = None,
    restart: bool = False,
    plots: bool = False,
) -> pd.DataFrame:
    """Run (or resume) the batch or Monte Carlo analysis of a case; the batch table.

    Parameters
    ----------
    case : path, LoadedCase, mapping or YAML text
        A case with a ``batch:`` block or ``analyses.monte_carlo``.
    workers : int, optional
        Worker processes (default: as the case says, else automatic).
    scheduler : str, optional
        Address of a dask scheduler (``tcp://host:8786``) to run the variants on.
    out : path, optional
        Results directory (store, ``batch.csv``, report): a batch run there again resumes.
        Default: a temporary directory, removed afterwards.
    restart : bool
        Discard the store of an earlier batch in ``out`` first.
    plots : bool
        Write the PNG figures into ``out``.

    Returns
    -------
    pandas.DataFrame
        One row per variant, the columns of ``batch.csv`` (``variant``, ``label``,
        ``status``, each varied key, each kept summary value with its unit in the name...).
        ``attrs["summary"]`` holds the batch's summary.json; with Monte Carlo,
        ``attrs["monte_carlo"]`` its statistics (``analyses.monte_carlo`` of the summary).

    Raises
    ------
    CaseError
        Bad case or batch, or a store in ``out`` that holds another batch.
    """
    import json

    import pandas as pd

    from riser_cli.batch import RunOptions
    from riser_cli.batch import run_batch as _run_batch
    from riser_cli.case.batch import BatchSource

    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, int) or workers < 1
    ):
        raise CaseError(
            [
                Problem(
                    f"workers must be a whole number of at least 1, not {workers!r}",
                    hint="give workers=1 for one process, or leave it out for the case's setting",
                )
            ]
        )
    source: str | os.PathLike | BatchSource
    if isinstance(case, str | os.PathLike) and not _is_yaml_text(case):
        source = case
    else:
        loaded = case if isinstance(case, LoadedCase) else load_case(case)
        if not loaded.raw:
            raise CaseError([Problem("this case holds no case-file data to run as a batch")])
        source = BatchSource(
            loaded=loaded,
            raw=loaded.raw,
            marks=loaded.marks or Marks(),
            filename=loaded.source,
        )
    with tempfile.TemporaryDirectory(prefix="riser-batch-") as scratch:
        directory = Path(out) if out is not None else Path(scratch) / "batch"
        options = RunOptions(
            out=directory, workers=workers, scheduler=scheduler, restart=restart, plots=plots
        )
        _run_batch(source, options)
        # the first line is the provenance comment of every CSV file riser writes
        table = pd.read_csv(directory / "batch.csv", skiprows=1)
        summary = json.loads((directory / "summary.json").read_text())
    table.attrs["summary"] = summary
    monte_carlo = summary.get("analyses", {}).get("monte_carlo")
    if monte_carlo is not None:
        table.attrs["monte_carlo"] = monte_carlo
    return table


def _is_yaml_text(source: object) -> bool:
    """A string with a line break and a ``key:`` that names no existing file is YAML text."""
    if not isinstance(source, str) or "\n" not in source or ":" not in source:
        return False
    try:
        return not os.path.lexists(source)
    except (OSError, ValueError):  # too long, or a NUL byte: not a file name
        return True
