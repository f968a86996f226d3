"""The ``properties`` analysis: section properties and the tension profile (solve), the summary
and the envelope of pressures and tensions (assess), tables and the tension plot (present)."""

from __future__ import annotations

import numpy as np

from riser_cli.checks.envelope import properties_envelope
from riser_cli.model.analyses import PropertiesSettings
from riser_cli.model.case import Case
from riser_cli.model.quantities import summary_key, to_output
from riser_cli.model.results import (
    Assessment,
    Column,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Table,
    TableBlock,
)
from riser_cli.physics.properties import section_drag_coefficient
from riser_cli.pipeline.layout import along_riser
from riser_cli.pipeline.registry import Analysis, StepProgress
from riser_cli.solvers.properties import PropertiesResult, solve_properties

NAME = "properties"
TITLE = "Section properties and tension"
#: Columns of the section table that repeat the case's input (the rest is derived).
_INPUT_COLUMNS = frozenset(
    {
        "section",
        "length",
        "outer_diameter",
        "inner_diameter",
        "drag_diameter",
        "buoyancy_diameter",
        "drag_coefficient",
        "added_mass_coefficient",
        "yield_strength",
        "structural_mass",
    }
)


def solve(
    case: Case, settings: PropertiesSettings, progress: StepProgress | None
) -> PropertiesResult:
    """Section properties, weights and the tension profile of the riser hanging vertically."""
    return solve_properties(case, settings)


def _laid_out(case: Case) -> bool:
    """True for a line laid out between two points (catenary, lazy wave): it is not at
    z = top z - s, and its z, pressures and tensions come from the lumped-mass analysis."""
    return case.riser.top.position is not None and case.riser.bottom.position is not None


def assess(
    case: Case,
    settings: PropertiesSettings,
    result: PropertiesResult,
    progress: StepProgress | None,
) -> Assessment:
    """Tensions and weights for the summary, and the envelope of the vertical riser's pressures
    and tensions for the design checks (none for a line laid out between two points)."""
    line = result.line
    tension = line.effective_tension
    summary = {
        summary_key("top", "effective_tension"): float(to_output(tension[0], "effective_tension")),
        summary_key("bottom", "effective_tension"): float(
            to_output(tension[-1], "effective_tension")
        ),
        summary_key("min", "effective_tension"): float(
            to_output(tension.min(), "effective_tension")
        ),
        summary_key("top", "wall_tension"): float(to_output(line.wall_tension[0], "wall_tension")),
        summary_key("bottom", "wall_tension"): float(
            to_output(line.wall_tension[-1], "wall_tension")
        ),
        summary_key("riser", "weight"): float(to_output(result.riser_weight, "weight")),
        summary_key("bottom_mass", "weight"): float(to_output(result.bottom_mass_weight, "weight")),
        summary_key("riser", "length"): float(case.riser.length),
        "tension_ratio": float(result.tension_ratio),
    }
    envelopes = () if _laid_out(case) else (properties_envelope(line, case.riser),)
    return Assessment(summary=summary, envelopes=envelopes, warnings=result.warnings)


def present(
    case: Case, settings: PropertiesSettings, result: PropertiesResult, assessment: Assessment
) -> Presentation:
    """Station and section tables, the tension plot and the report section."""
    line = result.line
    mesh = line.mesh
    names = tuple(s.name for s in case.riser.sections)
    # a node takes the properties of the element below it; the bottom node those above it
    node_elem = np.minimum(np.arange(mesh.nodes.size), mesh.n_elements - 1)
    # a line laid out between two points has no elevation in this table, and its tension is
    # drawn against arc length
    laid_out = _laid_out(case)
    elevation = () if laid_out else (Column("elevation", line.elevation),)
    stations = Table(
        name="properties",
        title="Properties and tension along the riser",
        description="One row per station (mesh node); a node on a section boundary shows the "
        "section below it.",
        columns=(
            Column("station", tuple(str(i) for i in range(mesh.nodes.size))),
            Column("arc_length", mesh.nodes),
            *elevation,
            Column("section", tuple(names[i] for i in mesh.element_section[node_elem])),
            # the local tube at the node (a taper's, not its element mean)
            Column("outer_diameter", line.node_tube(node_elem)[0]),
            Column("inner_diameter", line.node_tube(node_elem)[1]),
            Column("bending_stiffness", line.bending_stiffness[node_elem]),
            Column("dynamic_mass", line.dynamic_mass[node_elem]),
            Column("effective_weight", line.effective_weight[node_elem]),
            Column("effective_tension", line.effective_tension),
            Column("wall_tension", line.wall_tension),
            Column("internal_pressure", line.internal_pressure),
            Column("external_pressure", line.external_pressure),
        ),
    )
    sections = case.riser.sections
    props = result.sections
    per_section = Table(
        name="properties_sections",
        title="Section properties",
        description="One row per section; masses and weights per length below MWL.",
        columns=(
            Column("section", names),
            Column("length", np.array([s.length for s in sections])),
            Column("outer_diameter", np.array([s.outer_diameter for s in sections])),
            Column("inner_diameter", np.array([s.inner_diameter for s in sections])),
            Column("steel_area", np.array([p.steel_area for p in props])),
            Column("inner_area", np.array([p.inner_area for p in props])),
            Column("second_moment", np.array([p.second_moment for p in props])),
            Column("bending_stiffness", np.array([p.bending_stiffness for p in props])),
            Column("axial_stiffness", np.array([p.axial_stiffness for p in props])),
            Column("structural_mass", np.array([p.structural_mass for p in props])),
            Column("contents_mass", np.array([p.contents_mass for p in props])),
            Column("added_mass", np.array([p.added_mass for p in props])),
            Column("dynamic_mass", np.array([p.dynamic_mass_submerged for p in props])),
            Column("effective_weight", np.array([p.effective_weight_submerged for p in props])),
            Column(
                "section_weight",
                np.array(
                    [
                        p.effective_weight_submerged * s.length
                        for p, s in zip(props, sections, strict=True)
                    ]
                ),
            ),
            Column("drag_diameter", np.array([s.drag_diameter for s in sections])),
            Column("buoyancy_diameter", np.array([s.buoyancy_diameter for s in sections])),
            Column("drag_coefficient", np.array([section_drag_coefficient(s) for s in sections])),
            Column(
                "added_mass_coefficient", np.array([s.added_mass_coefficient for s in sections])
            ),
            Column(
                "yield_strength",
                np.array([s.yield_strength if s.yield_strength else np.nan for s in sections]),
            ),
        ),
    )
    tension = line.effective_tension
    position = mesh.nodes if laid_out else line.elevation
    figure = along_riser(
        "properties_tension",
        "Tension profile of the line hanging vertically"
        if laid_out
        else "Static tension along the riser",
        "effective_tension",
        [("effective tension", tension, position), ("wall tension", line.wall_tension, position)],
        against="arc_length" if laid_out else "elevation",
        label="Tension",
        limits=((0.0, "zero tension"),),
    )
    report = (
        Paragraph(
            "Derived properties follow the case-format formulas: dynamic mass "
            "m = m_s + rho_c A_i + Ca rho_w pi/4 D_b^2, effective weight "
            "w = g (m_s + rho_c A_i - rho_w pi/4 D_b^2) below MWL (no buoyancy above it), "
            "effective tension T(s) = T_top - integral of w, and wall tension "
            "T_wall = T_eff + p_i A_i - p_o A_o."
        ),
        KeyFigures(
            rows=(
                ("Top effective tension", tension[0], "effective_tension"),
                ("Bottom effective tension", tension[-1], "effective_tension"),
                ("Minimum effective tension", tension.min(), "effective_tension"),
                ("Effective weight of the riser", result.riser_weight, "weight"),
                ("Effective weight of the bottom mass", result.bottom_mass_weight, "weight"),
                ("Tension ratio T_top / weight", result.tension_ratio, "tension_ratio"),
                ("Riser length", case.riser.length, "length"),
            )
        ),
        TableBlock(
            per_section,
            headers=tuple(c.header for c in per_section.columns if c.quantity in _INPUT_COLUMNS),
            title="Sections: input data",
        ),
        TableBlock(
            per_section,
            headers=tuple(
                c.header
                for c in per_section.columns
                if c.quantity == "section" or c.quantity not in _INPUT_COLUMNS
            ),
            title="Sections: derived properties (per length below MWL)",
        ),
        FigureRef(figure.name),
    )
    return Presentation(tables=(stations, per_section), figures=(figure,), report=report)


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=PropertiesSettings,
    solve=solve,
    assess=assess,
    present=present,
)
