"""Format-neutral results: tables, figures and report blocks that the report writers render.

An analysis turns its typed solver result into an :class:`AnalysisOutput`; the writers in
:mod:`riser_cli.reports` (CSV, Markdown, JSON, PNG, xlsx) render it without doing any physics.
Numbers in tables and figures are SI; the writers convert them with
:mod:`riser_cli.model.quantities`. Summary values are already in output units, under keys that
carry the unit (``top_effective_tension_kN``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from riser_cli.model.checks import FatigueAssessment, StationEnvelope
from riser_cli.model.criteria import Outputs
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.quantities import QUANTITIES, column_name


@dataclass(frozen=True)
class Column:
    """One column of a table.

    Attributes
    ----------
    quantity : str
        Key of :data:`riser_cli.model.quantities.QUANTITIES`.
    values : ndarray or tuple of str
        SI values (numbers) or labels (text).
    statistic : str or None
        ``min``, ``max``, ``mean``, ``std``, ``amplitude``... inserted before the unit.
    label : str or None
        Header used as it is, for tables whose columns are not quantities of the table
        (batch inputs and responses); use it with the quantity ``value``, whose numbers are
        written unconverted.
    """

    quantity: str
    values: np.ndarray | tuple
    statistic: str | None = None
    label: str | None = None

    def __post_init__(self) -> None:
        if self.quantity not in QUANTITIES:
            raise KeyError(f"quantity {self.quantity!r} is not in riser_cli.model.quantities")

    @property
    def header(self) -> str:
        """CSV header ``<quantity>[_<statistic>]_<unit>`` (or :attr:`label`)."""
        if self.label:
            return self.label
        return column_name(self.quantity, self.statistic)

    @property
    def is_text(self) -> bool:
        """True for label columns."""
        return isinstance(self.values, tuple)


@dataclass(frozen=True)
class Table:
    """A table written as ``<name>.csv`` (and a sheet of the workbook).

    Attributes
    ----------
    name : str
        File stem, e.g. ``properties`` or ``natural_frequency_modes``.
    title : str
        Human title.
    columns : tuple of Column
        Equal lengths.
    description : str
        One sentence on what a row is.
    """

    name: str
    title: str
    columns: tuple[Column, ...]
    description: str = ""

    def __post_init__(self) -> None:
        lengths = {len(c.values) for c in self.columns}
        if len(lengths) > 1:
            raise ValueError(f"table {self.name!r}: columns of different lengths {sorted(lengths)}")

    @property
    def n_rows(self) -> int:
        """Number of rows."""
        return len(self.columns[0].values) if self.columns else 0

    def column(self, header: str) -> Column:
        """Column by CSV header."""
        for c in self.columns:
            if c.header == header:
                return c
        raise KeyError(header)


@dataclass(frozen=True)
class Series:
    """One line of a figure: SI values.

    ``kind`` says how it is drawn: ``line`` (default), ``scatter`` (markers), ``histogram``
    (``x`` holds the samples, drawn as a probability density; ``y`` is unused), ``bar``
    (heights ``y`` at positions ``x``), ``contourf`` (filled contours of ``z`` over the grid
    ``x`` by ``y``, with a colour bar) or ``contour`` (contour lines of ``z`` at ``levels``,
    labelled).
    """

    label: str
    x: np.ndarray
    y: np.ndarray
    style: str = "-"
    kind: str = "line"
    z: np.ndarray | None = None
    z_quantity: str = "value"
    levels: tuple[float, ...] = ()


@dataclass(frozen=True)
class Figure:
    """A plot, rendered to ``<name>.png``.

    Attributes
    ----------
    name : str
        File stem.
    title : str
    x_quantity, y_quantity : str
        Quantities of the axes (units from the quantity table).
    series : tuple of Series
    x_label, y_label : str
        Axis labels without unit; default the quantity description.
    vertical_lines, horizontal_lines : tuple of (value SI, label)
        Limits or markers drawn across the plot.
    x_tick_labels : tuple of str
        Names of the categories at x = 0, 1, 2... (bar charts).
    x_log : bool
        Logarithmic x axis (quantities spanning decades, e.g. fatigue lives).
    """

    name: str
    title: str
    x_quantity: str
    y_quantity: str
    series: tuple[Series, ...]
    x_label: str = ""
    y_label: str = ""
    vertical_lines: tuple[tuple[float, str], ...] = ()
    horizontal_lines: tuple[tuple[float, str], ...] = ()
    x_tick_labels: tuple[str, ...] = ()
    x_log: bool = False


@dataclass(frozen=True)
class Strong:
    """Emphasised words inside a paragraph or a text cell (a verdict, a lead-in)."""

    text: str


@dataclass(frozen=True)
class Code:
    """A name the user types (a case key, a file, an analysis) inside a paragraph or cell."""

    text: str


#: A run of text: plain words, emphasised words or a typed name. Only the report writers know
#: how each is marked up (Markdown ``**...**`` and backticks, say).
Inline = str | Strong | Code
#: Text of a paragraph or of a text cell: one plain string or a sequence of runs.
Text = str | tuple[Inline, ...]


def plain_text(text: Text) -> str:
    """The words of ``text`` without mark-up (for logs and tests)."""
    if isinstance(text, str):
        return text
    return "".join(part if isinstance(part, str) else part.text for part in text)


@dataclass(frozen=True)
class Paragraph:
    """Text in the report, no mark-up: ``lead`` (shown emphasised) then ``text``.

    ``text`` is a plain string or a tuple of runs (:data:`Inline`) for emphasised words and
    typed names; the report writer marks them up.
    """

    text: Text
    lead: str = ""


@dataclass(frozen=True)
class Notes:
    """A list of short points (assumptions, notes of the checks)."""

    items: tuple[Text, ...]
    title: str = "Notes"


@dataclass(frozen=True)
class TextTable:
    """A small table of text cells shown in the report only (no CSV file): case data, the
    check verdicts. Numbers are already formatted with their units."""

    headers: tuple[str, ...]
    rows: tuple[tuple[Text, ...], ...]
    title: str = ""

    def __post_init__(self) -> None:
        if any(len(row) != len(self.headers) for row in self.rows):
            raise ValueError(f"text table {self.title!r}: a row has not {len(self.headers)} cells")


@dataclass(frozen=True)
class KeyFigures:
    """A two-column table of named values: (label, SI value, quantity)."""

    rows: tuple[tuple[str, float, str], ...]
    title: str = "Key figures"


@dataclass(frozen=True)
class TableBlock:
    """A table shown in the report (first ``max_rows`` rows, all when None).

    ``headers`` selects the columns shown, by CSV header (None = all); ``title`` replaces the
    table's title (the file stays the table's).
    """

    table: Table
    max_rows: int | None = None
    headers: tuple[str, ...] | None = None
    title: str | None = None


@dataclass(frozen=True)
class FigureRef:
    """A figure placed in the report."""

    name: str


Block = Paragraph | Notes | TextTable | KeyFigures | TableBlock | FigureRef


@dataclass(frozen=True)
class ModeShapeFile:
    """Mode shapes on equal segments for VIV programs, written as ``<name>.mds`` (SHEAR7).

    Attributes
    ----------
    name : str
        File stem.
    angular_frequencies : ndarray, shape (n_modes,)
        [rad/s].
    position : ndarray, shape (n_points,)
        x/L of each point from the file's origin, 0 to 1 [-].
    displacement, slope, curvature : ndarray, shape (n_modes, n_points)
        Mode shape normalised to max |v| = 1 [-], dv/dx [1/m], d2v/dx2 [1/m^2] (SI).
    description : str
        What the origin is and how the shapes were obtained (for the report).
    """

    name: str
    angular_frequencies: np.ndarray
    position: np.ndarray
    displacement: np.ndarray
    slope: np.ndarray
    curvature: np.ndarray
    description: str = ""


@dataclass(frozen=True)
class Assessment:
    """What an analysis concludes, typed and without layout: the numbers batches keep.

    Attributes
    ----------
    summary : dict
        Values for ``summary.json`` under ``analyses.<name>``, in output units.
    envelopes : tuple of StationEnvelope
        Extremes per station that the design checks consume (``criteria:``).
    fatigue : tuple of FatigueAssessment
        Long-term fatigue per station (``fatigue:``).
    warnings : tuple of Diagnostic
        Physics doubts of the solve and of the assessment.
    """

    summary: dict
    envelopes: tuple[StationEnvelope, ...] = ()
    fatigue: tuple[FatigueAssessment, ...] = ()
    warnings: tuple[Diagnostic, ...] = ()


@dataclass(frozen=True)
class Presentation:
    """How an analysis is laid out: files and the report section, no new numbers.

    Attributes
    ----------
    tables, figures : tuple
        Files to write (``<name>.csv``, ``<name>.png``).
    report : tuple of Block
        The report section, in order.
    mode_files : tuple of ModeShapeFile
        Mode shapes for VIV programs (``.mds`` files).
    """

    tables: tuple[Table, ...] = ()
    figures: tuple[Figure, ...] = ()
    report: tuple[Block, ...] = ()
    mode_files: tuple[ModeShapeFile, ...] = ()


@dataclass(frozen=True)
class AnalysisOutput:
    """What one analysis gives to the writers.

    Attributes
    ----------
    name : str
        Analysis key (``properties``, ``natural_frequency``, ...).
    title : str
        Section title in the report.
    summary : dict
        Values for ``summary.json`` under ``analyses.<name>``, in output units.
    tables, figures : tuple
        Files to write.
    report : tuple of Block
        The report section, in order.
    warnings : tuple of Diagnostic
    wall_time_s : float
        Time the analysis took [s].
    envelopes : tuple of StationEnvelope
        Extremes per station that the design checks consume (``criteria:``).
    mode_files : tuple of ModeShapeFile
        Mode shapes for VIV programs (``.mds`` files).
    fatigue : tuple of FatigueAssessment
        Long-term fatigue per station that the fatigue section lays out (``fatigue:``).
    """

    name: str
    title: str
    summary: dict
    tables: tuple[Table, ...] = ()
    figures: tuple[Figure, ...] = ()
    report: tuple[Block, ...] = ()
    warnings: tuple[Diagnostic, ...] = ()
    wall_time_s: float = 0.0
    envelopes: tuple[StationEnvelope, ...] = ()
    mode_files: tuple[ModeShapeFile, ...] = ()
    fatigue: tuple[FatigueAssessment, ...] = ()

    @classmethod
    def of(
        cls,
        name: str,
        title: str,
        assessment: Assessment,
        presentation: Presentation | None = None,
        wall_time_s: float = 0.0,
    ) -> AnalysisOutput:
        """The output of an assessment and its layout (none: the summary alone)."""
        shown = presentation or Presentation()
        return cls(
            name=name,
            title=title,
            summary=assessment.summary,
            tables=shown.tables,
            figures=shown.figures,
            report=shown.report,
            warnings=assessment.warnings,
            wall_time_s=wall_time_s,
            envelopes=assessment.envelopes,
            mode_files=shown.mode_files,
            fatigue=assessment.fatigue,
        )


@dataclass(frozen=True)
class CaseResults:
    """Everything written for one case.

    Attributes
    ----------
    case_name : str
    source : str
        Case file.
    case_hash : str
        SHA-256 of the resolved case.
    resolved : dict
        The resolved case (written to ``case.resolved.yaml``).
    description : str
    outputs : tuple of AnalysisOutput
        In the order run.
    warnings : tuple of Diagnostic
        Load-time warnings (the analyses carry their own).
    version : str
        Tool version.
    created : str
        ISO 8601 time of the run.
    checks : dict
        ``checks`` of summary.json: one entry per design code (output units).
    check_output : AnalysisOutput or None
        The design-check section (tables, figure, report blocks), after the analyses.
    output_options : Outputs
        Optional outputs the case asks for (``outputs:``).
    case_data : AnalysisOutput or None
        The case-data section of the report (environment, vessel, riser), before the analyses.
    overview : AnalysisOutput or None
        The summary at the top of the report (verdict of every check, the analyses run).
    envelope_output : AnalysisOutput or None
        The response envelopes of every analysis with the limits, before the checks.
    fatigue_output : AnalysisOutput or None
        The fatigue section (``fatigue.csv``...), after the checks.
    """

    case_name: str
    source: str
    case_hash: str
    resolved: dict
    outputs: tuple[AnalysisOutput, ...]
    version: str
    created: str
    description: str = ""
    warnings: tuple[Diagnostic, ...] = field(default_factory=tuple)
    checks: dict = field(default_factory=dict)
    check_output: AnalysisOutput | None = None
    output_options: Outputs = Outputs()
    case_data: AnalysisOutput | None = None
    overview: AnalysisOutput | None = None
    envelope_output: AnalysisOutput | None = None
    fatigue_output: AnalysisOutput | None = None

    def all_outputs(self) -> tuple[AnalysisOutput, ...]:
        """The analyses' outputs, then the envelope, design-check and fatigue sections."""
        extra = (self.envelope_output, self.check_output, self.fatigue_output)
        return self.outputs + tuple(o for o in extra if o is not None)

    @property
    def checks_passed(self) -> bool:
        """False when a design check failed or was not evaluated (nothing shown to pass)."""
        return not self.failed_checks()

    def failed_checks(self, not_evaluated: str = "fail") -> list[str]:
        """Codes (and ``fatigue``) that make ``--fail-on-check`` exit 1.

        A check fails when its ``pass`` is False. With ``not_evaluated="fail"`` (the case's
        ``criteria: {not_evaluated:}``) a check that was not evaluated (``pass`` null), or
        one with criteria that no analysis evaluated (``not_evaluated`` listed), counts too;
        ``"ignore"`` counts only real failures. A missing ``pass`` is never a pass.
        """
        out = []
        for code, entry in self.checks.items():
            verdict = entry.get("pass")
            if verdict is False:
                out.append(code)
            elif not_evaluated != "ignore" and (verdict is None or entry.get("not_evaluated")):
                out.append(code)
        return out

    def case_file_name(self) -> str:
        """Base name of the case file."""
        return self.source.replace("\\", "/").rsplit("/", 1)[-1]

    def all_warnings(self) -> tuple[Diagnostic, ...]:
        """Load-time and analysis warnings together."""
        return self.warnings + tuple(w for o in self.all_outputs() for w in o.warnings)

    def output(self, name: str) -> AnalysisOutput:
        """The output of analysis ``name``."""
        for o in self.outputs:
            if o.name == name:
                return o
        raise KeyError(name)
