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
    Block,
    Column,
    FigureRef,
    KeyFigures,
    Paragraph,
    Presentation,
    Table,
    TableBlock,
    TextTable,
)
from riser_cli.physics.properties import (
    circle_area,
    operating_tension_change,
    pipe_pressures,
    reference_pressure,
    restraint_stiffness,
    section_drag_coefficient,
    temperature_change,
)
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


def _thermal(case: Case) -> tuple[float, float, float, float] | None:
    """(contents temperature [K], dT [K], k_s [N/m], dT_op [N]) of a case with a contents
    temperature, else None."""
    riser, env = case.riser, case.environment
    if riser.contents_temperature is None:
        return None
    return (
        riser.contents_temperature,
        temperature_change(riser, env),
        restraint_stiffness(riser, env),
        operating_tension_change(riser, env),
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
    thermal = _thermal(case)
    if thermal is not None:
        # only with a contents temperature: the summary of other cases is unchanged
        summary[summary_key("", "operating_tension_change")] = float(
            to_output(thermal[3], "operating_tension_change")
        )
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
    report: tuple[Block, ...] = (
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
                ("Top wall tension", line.wall_tension[0], "wall_tension"),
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
    thermal = _thermal(case)
    if thermal is not None:
        contents, d_temp, k_s, change = thermal
        report += (
            Paragraph(
                "The riser was installed at the sea temperature and operates with the wall at "
                "the contents temperature. The ends resist its axial growth (thermal, and "
                "Poisson / end-cap) with the stiffness k_s of the pipe and the top restraint "
                "in series; the effective tension changes by dT_op = -k_s integral d_eps ds "
                "everywhere (0 when the top holds a constant tension). The tensions above "
                "include it; the top tension of the case is the installed one.",
                lead="Temperature.",
            ),
            KeyFigures(
                rows=(
                    ("Contents temperature", contents, "temperature"),
                    ("Sea temperature", case.environment.sea_temperature, "temperature"),
                    ("Temperature rise dT", d_temp, "temperature_change"),
                    ("Restraint stiffness k_s", k_s, "restraint_stiffness"),
                    ("Change of effective tension dT_op", change, "operating_tension_change"),
                    ("Installed top tension", case.riser.top_tension, "effective_tension"),
                )
            ),
        )
    pressures = () if laid_out else _pressure_cases(case, line)
    return Presentation(
        tables=(stations, per_section), figures=(figure,), report=report + pressures
    )


def _pressure_cases(case: Case, line) -> tuple:
    """The contents pressure of each load case at the reference, the top and the bottom, and
    the wall tension at the top with it (a report table, when the case gives a pressure)."""
    riser = case.riser
    given = {
        "operating": True,
        "design": riser.design_pressure is not None,
        "shut_in": riser.shut_in_pressure is not None,
        "incidental": riser.incidental_pressure is not None,
    }
    if riser.internal_pressure == 0.0 and not any(list(given.values())[1:]):
        return ()
    ends = np.array([line.elevation[0], line.elevation[-1]])
    inner_top = circle_area(line.inner_diameter[0])
    rows = []
    for load_case, shown in given.items():
        if not shown:
            continue
        p_in, _ = pipe_pressures(ends, riser, case.environment, load_case)
        wall_top = line.wall_tension[0] + (p_in[0] - line.internal_pressure[0]) * inner_top
        rows.append(
            (
                load_case.replace("_", "-"),
                f"{reference_pressure(riser, load_case) / 1e6:.4g} MPa",
                f"{p_in[0] / 1e6:.4g} MPa",
                f"{p_in[1] / 1e6:.4g} MPa",
                f"{to_output(wall_top, 'wall_tension'):.6g} kN",
            )
        )
    where = "the top" if riser.pressure_elevation is None else f"z = {riser.pressure_elevation:g} m"
    return (
        TextTable(
            headers=(
                "load case",
                f"pressure at {where}",
                "at the top",
                "at the bottom",
                "top wall tension",
            ),
            rows=tuple(rows),
            title="Contents pressure by load case (effective tension unchanged)",
        ),
    )


ANALYSIS = Analysis(
    name=NAME,
    title=TITLE,
    settings=PropertiesSettings,
    solve=solve,
    assess=assess,
    present=present,
)
