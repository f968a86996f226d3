"""From the normalised case dict to the typed model, with the defaults that depend on other keys.

The normalised dict (units converted, schema defaults filled) is completed here with the
defaults that depend on other values (drag diameter = outer diameter, bottom elevation = sea
bed, ...). The completed dict is the *resolved case*: it is written to ``case.resolved.yaml``,
hashed for provenance, and the only input of :func:`build_case`. Angles stay in degrees in the
resolved case (the case-format convention) and become radians in the model.
"""

from __future__ import annotations

import math

from riser_cli.case.criteria import (
    build_criteria,
    build_fatigue,
    build_outputs,
    complete_criteria_defaults,
)
from riser_cli.case.sea import build_motion, build_waves
from riser_cli.model.analyses import SETTINGS_CLASSES, Analyses
from riser_cli.model.case import Case
from riser_cli.model.environment import Current, CurrentProfile, Environment, Seabed
from riser_cli.model.riser import (
    Attachment,
    BottomMass,
    EndConnection,
    Riser,
    Section,
    Strakes,
)
from riser_cli.model.vessel import Tensioner, Vessel
from riser_cli.physics.lumped_line import estimated_top_tension, hang_off_catenary
from riser_cli.physics.properties import free_hanging_top_tension, tube_area

_DEG = math.pi / 180.0


def complete_defaults(doc: dict) -> None:
    """Fill in, in place, the defaults of the normalised case that depend on other keys."""
    env = doc["environment"]
    riser = doc["riser"]
    top = riser.setdefault("top", {})
    bottom = riser.setdefault("bottom", {})
    for end in (top, bottom):
        if end.get("connection") == "rotational_stiffness":
            end["connection"] = "flex_joint"
        if "connection" not in end:
            has_spring = "rotational_stiffness" in end or "moment_angle" in end
            end["connection"] = "flex_joint" if has_spring else "pinned"
        if end["connection"] == "flex_joint":
            end.setdefault("rotational_stiffness", 0.0)
    for end in (top, bottom):
        # an end given by its position has that elevation
        if "position" in end:
            end.setdefault("elevation", end["position"][2])
    top.setdefault("elevation", 0.0)
    length = sum(section["length"] for section in riser["sections"])
    if bottom["connection"] == "free":
        bottom.setdefault("elevation", top["elevation"] - length)
    else:
        bottom.setdefault("elevation", -env["water_depth"])
    riser.setdefault("contents_surface_elevation", top["elevation"])
    for index, section in enumerate(riser["sections"]):
        section.setdefault("name", f"section {index + 1}")
        od = section["outer_diameter"]
        if "inner_diameter" not in section and "wall_thickness" in section:
            section["inner_diameter"] = od - 2.0 * section["wall_thickness"]
        if "inner_diameter" not in section:
            continue  # neither: refused by structural_problems
        steel_area = tube_area(od, max(section["inner_diameter"], 0.0))
        section.setdefault("mass_per_length", section["density"] * steel_area)
        section.setdefault("buoyancy_diameter", od)
        section.setdefault("drag_diameter", od)
    analyses = doc.setdefault("analyses", {})
    if "properties" not in analyses:
        # properties always runs, first
        doc["analyses"] = {"properties": {}, **analyses}
    complete_criteria_defaults(doc)


def set_free_hanging_tension(doc: dict) -> None:
    """For a free bottom end without ``top_tension``: the weight hanging below the top."""
    riser = doc["riser"]
    if riser["bottom"]["connection"] == "free" and "top_tension" not in riser:
        env = build_environment(doc["environment"])
        provisional = build_riser({**riser, "top_tension": 1.0})
        riser["top_tension"] = free_hanging_top_tension(provisional, env)


def set_line_top_tension(doc: dict) -> None:
    """For a line given by both end positions without ``top_tension``: an elastic-catenary
    estimate of it (the lumped-mass statics find the true value; the vertical-riser analyses
    use this one)."""
    riser = doc["riser"]
    if (
        "top_tension" in riser
        or "position" not in riser["top"]
        or "position" not in riser["bottom"]
    ):
        return
    env = build_environment(doc["environment"])
    provisional = build_riser({**riser, "top_tension": 1.0})
    vessel = build_vessel(doc.get("vessel", {}))
    riser["top_tension"] = estimated_top_tension(provisional, env, vessel)


#: Relative agreement of a restated anchor position or top tension with the hang-off solution
#: (a resolved case restates both; anything further off contradicts the angle).
HANG_OFF_AGREEMENT = 1.0e-6


def set_hang_off(doc: dict) -> list[tuple[str, tuple, str]]:
    """For ``riser.top.angle``: the anchor position and the top tension of the catenary.

    The elastic catenary with sea-bed contact of the line hanging at the angle
    (:func:`riser_cli.physics.lumped_line.hang_off_catenary`) gives the layback; the anchor
    goes that far from the hang-off along ``azimuth`` on the sea bed, the top gets its
    position (``[0, 0, elevation]`` unless given) and ``top_tension`` the catenary's. A
    ``top_tension`` or ``riser.bottom.position`` already in the case must agree with them (a
    resolved case restates them); otherwise they contradict the angle.

    Returns
    -------
    list of (message, YAML path, hint)
        Problems; the doc is completed only when there are none.
    """
    riser = doc["riser"]
    top = riser["top"]
    if top.get("angle") is None:
        return []
    env = build_environment(doc["environment"])
    provisional = build_riser({**riser, "top_tension": 1.0})
    angle = top["angle"] * _DEG
    where = ("riser", "top", "angle")
    try:
        solution = hang_off_catenary(provisional, env, angle)
    except ValueError as exc:
        return [
            (
                f"no catenary hangs at {top['angle']:.6g} deg from the top: {exc}",
                where,
                "a smaller angle (or a longer line) reaches the sea bed; every section must be "
                "heavier than water",
            )
        ]
    azimuth = top.get("azimuth", 0.0) * _DEG
    x0, y0 = (top["position"][0], top["position"][1]) if "position" in top else (0.0, 0.0)
    anchor = [
        x0 + solution.layback * math.cos(azimuth),
        y0 + solution.layback * math.sin(azimuth),
        -env.water_depth,
    ]
    problems: list[tuple[str, tuple, str]] = []
    given = riser["bottom"].get("position")
    scale = max(solution.layback, env.water_depth)
    if given is not None and math.dist(given, anchor) > HANG_OFF_AGREEMENT * scale:
        problems.append(
            (
                f"riser.bottom.position {list(given)} contradicts the hang-off angle, which puts "
                f"the anchor at [{anchor[0]:.6g}, {anchor[1]:.6g}, {anchor[2]:.6g}] "
                f"(layback {solution.layback:.6g} m)",
                ("riser", "bottom", "position"),
                "give the angle or the bottom position, not both",
            )
        )
    tension = riser.get("top_tension")
    if tension is not None and abs(tension - solution.top_tension) > (
        HANG_OFF_AGREEMENT * solution.top_tension
    ):
        problems.append(
            (
                f"top_tension {tension:.6g} N contradicts the hang-off angle, for which the "
                f"catenary's top tension is {solution.top_tension:.6g} N",
                ("riser", "top_tension"),
                "give the angle or the top tension, not both",
            )
        )
    if problems:
        return problems
    top.setdefault("position", [0.0, 0.0, top["elevation"]])
    riser["bottom"]["position"] = anchor
    riser["top_tension"] = solution.top_tension
    return []


def build_case(doc: dict) -> Case:
    """The typed :class:`Case` of a resolved case dict."""
    return Case(
        name=doc["name"],
        description=doc.get("description", ""),
        environment=build_environment(doc["environment"]),
        vessel=build_vessel(doc.get("vessel", {})),
        riser=build_riser(doc["riser"]),
        analyses=build_analyses(doc.get("analyses", {})),
        criteria=build_criteria(doc.get("criteria")),
        fatigue=build_fatigue(doc.get("fatigue")),
        outputs=build_outputs(doc.get("outputs")),
    )


def build_current_profile(p: dict) -> CurrentProfile:
    """A current profile from its resolved dict (table directions in degrees)."""
    points = p.get("points", [])
    directions = None
    if points and all(len(row) == 3 for row in points):
        directions = tuple(row[2] * _DEG for row in points)
    return CurrentProfile(
        type=p["type"],
        surface_speed=p.get("surface_speed", 0.0),
        seabed_speed=p.get("seabed_speed", 0.0),
        exponent=p.get("exponent", 1.0 / 7.0),
        depths=tuple(row[0] for row in points),
        speeds=tuple(row[1] for row in points),
        directions=directions,
    )


def build_environment(env: dict) -> Environment:
    """Environment from its resolved dict."""
    current = None
    if "current" in env:
        c = env["current"]
        profile = build_current_profile(c["profile"])
        current = Current(heading=c.get("heading", 0.0) * _DEG, profile=profile)
    waves = None
    if "waves" in env:
        waves = build_waves(env["waves"])
    seabed = Seabed(**env["seabed"]) if "seabed" in env else Seabed()
    return Environment(
        water_depth=env["water_depth"],
        water_density=env["water_density"],
        gravity=env["gravity"],
        current=current,
        waves=waves,
        seabed=seabed,
    )


def build_vessel(vessel: dict) -> Vessel:
    """Vessel from its resolved dict."""
    motion = build_motion(vessel["motion"]) if "motion" in vessel else None
    tensioner = Tensioner(**vessel["tensioner"]) if "tensioner" in vessel else Tensioner()
    return Vessel(
        offset=vessel.get("offset", 0.0),
        offset_heading=vessel.get("offset_heading", 0.0) * _DEG,
        motion=motion,
        tensioner=tensioner,
    )


def _end(end: dict) -> EndConnection:
    table = end.get("moment_angle")
    position = end.get("position")
    return EndConnection(
        connection=end["connection"],
        elevation=end["elevation"],
        rotational_stiffness=end.get("rotational_stiffness", 0.0),
        moment_angle=tuple((a * _DEG, m) for a, m in table) if table else None,
        position=tuple(position) if position else None,
        angle=end["angle"] * _DEG if end.get("angle") is not None else None,
        azimuth=end.get("azimuth", 0.0) * _DEG,
    )


def build_riser(riser: dict) -> Riser:
    """Riser from its resolved dict."""
    sections = tuple(
        Section(
            name=s["name"],
            length=s["length"],
            outer_diameter=s["outer_diameter"],
            inner_diameter=s["inner_diameter"],
            youngs_modulus=s["youngs_modulus"],
            density=s["density"],
            mass_per_length=s["mass_per_length"],
            drag_diameter=s["drag_diameter"],
            drag_coefficient=s["drag_coefficient"],
            added_mass_coefficient=s["added_mass_coefficient"],
            buoyancy_diameter=s["buoyancy_diameter"],
            yield_strength=s.get("yield_strength"),
            axial_stiffness=s.get("axial_stiffness"),
            bending_stiffness=s.get("bending_stiffness"),
            tangential_drag_coefficient=s["tangential_drag_coefficient"],
            tangential_added_mass_coefficient=s["tangential_added_mass_coefficient"],
            axial_damping=s.get("axial_damping", 0.0),
            strakes=Strakes(**s["strakes"]) if s.get("strakes") is not None else None,
            lift_table=(
                tuple((float(a), float(c)) for a, c in s["lift_table"])
                if s.get("lift_table")
                else None
            ),
            sn_curve=s.get("sn_curve"),
        )
        for s in riser["sections"]
    )
    return Riser(
        top_tension=riser["top_tension"],
        top=_end(riser["top"]),
        bottom=_end(riser["bottom"]),
        contents_density=riser["contents_density"],
        contents_surface_elevation=riser["contents_surface_elevation"],
        sections=sections,
        bottom_mass=BottomMass(
            mass=riser["bottom_mass"],
            volume=riser["bottom_mass_volume"],
            added_mass_coefficient=riser["bottom_mass_added_mass_coefficient"],
        ),
        attachments=tuple(_attachment(a, i) for i, a in enumerate(riser.get("attachments", []))),
    )


def _attachment(a: dict, index: int) -> Attachment:
    anchor = a.get("anchor")
    return Attachment(
        type=a["type"],
        name=a.get("name", f"{a['type']} {index + 1}"),
        arc_length=a.get("arc_length"),
        start=a.get("from"),
        end=a.get("to"),
        mass=a.get("mass", 0.0),
        volume=a.get("volume", 0.0),
        added_mass_coefficient=a.get("added_mass_coefficient", 1.0),
        drag_area=a.get("drag_area", 0.0),
        anchor=tuple(anchor) if anchor else None,
        stiffness=a.get("stiffness", 0.0),
        length=a.get("length", 0.0),
    )


def model_units(name: str, options: dict) -> dict:
    """An analysis block in model units: the case file's conventions that are not SI (the
    operability offset in percent of the depth, its iso-angle lines in degrees) converted, and
    the VIV current distribution's own profiles built as the environment's are."""
    if name == "viv" and options.get("current_distribution"):
        bins = [
            {**b, "profile": build_current_profile(b["profile"])} if "profile" in b else b
            for b in options["current_distribution"]
        ]
        return {**options, "current_distribution": bins}
    if name != "operability":
        return options
    out = dict(options)
    if out.get("max_offset") is not None:
        out["max_offset"] = float(out["max_offset"]) / 100.0
    if out.get("iso_angles") is not None:
        out["iso_angles"] = [float(a) * _DEG for a in out["iso_angles"]]
    return out


def build_analyses(analyses: dict) -> Analyses:
    """Settings of every analysis listed, in order (each class builds itself from its block
    in model units)."""
    return Analyses(
        items=tuple(
            SETTINGS_CLASSES[name].from_options(model_units(name, opts or {}))
            for name, opts in analyses.items()
        )
    )
