"""From the normalised case dict to the typed model, with the defaults that depend on other keys.

The normalised dict (units converted, schema defaults filled) is completed here with the
defaults that depend on other values (drag diameter = outer diameter, bottom elevation = sea
bed, ...). The completed dict is the *resolved case*: it is written to ``case.resolved.yaml``,
hashed for provenance, and the only input of :func:`build_case`. Angles stay in degrees in the
resolved case (the case-format convention) and become radians in the model.
"""

from __future__ import annotations

import math
from dataclasses import replace

from riser_cli.case.criteria import (
    build_criteria,
    build_fatigue,
    build_outputs,
    complete_criteria_defaults,
)
from riser_cli.case.pressure import (
    PRESSURE_KEYS,
    complete_pressure_defaults,
    fabrication_tolerance_of,
    pressure_value,
)
from riser_cli.case.sea import build_motion, build_waves
from riser_cli.case.units import to_canonical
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
    Support,
    Taper,
)
from riser_cli.model.vessel import OffsetSet, Tensioner, Tlp, Vessel
from riser_cli.physics.lumped_line import estimated_top_tension, hang_off_catenary
from riser_cli.physics.properties import (
    effective_from_wall_tension,
    free_hanging_top_tension,
    tube_area,
)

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
        taper = section.get("taper")
        if taper is not None:
            # lower-end values: a diameter the section gives stays constant, a default one
            # follows the outer diameter down the taper
            if "inner_diameter" not in taper and "wall_thickness" in taper:
                taper["inner_diameter"] = taper["outer_diameter"] - 2.0 * taper["wall_thickness"]
            taper.setdefault("inner_diameter", section["inner_diameter"])
            buoyancy = section.get("buoyancy_diameter", taper["outer_diameter"])
            taper.setdefault("buoyancy_diameter", buoyancy)
            taper.setdefault(
                "drag_diameter", section.get("drag_diameter", taper["buoyancy_diameter"])
            )
        section.setdefault("mass_per_length", section["density"] * steel_area)
        section.setdefault("buoyancy_diameter", od)
        section.setdefault("drag_diameter", od)
    for index, support in enumerate(riser.get("supports") or []):
        support.setdefault("name", f"support {index + 1}")
        if "arc_length" not in support and "elevation" in support:
            # a near-vertical riser: s = top elevation - z (docs/case-format.md, axes)
            support["arc_length"] = top["elevation"] - support["elevation"]
    analyses = doc.setdefault("analyses", {})
    if "properties" not in analyses:
        # properties always runs, first
        doc["analyses"] = {"properties": {}, **analyses}
    complete_criteria_defaults(doc)
    complete_pressure_defaults(doc)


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
    vessel = build_vessel(doc.get("vessel", {}), env.water_depth)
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
    """The typed :class:`Case` of a resolved case dict (a top wall tension converted to the
    effective tension once, :func:`riser_cli.physics.properties.effective_from_wall_tension`)."""
    environment = build_environment(doc["environment"])
    riser = build_riser(doc["riser"], doc.get("vessel", {}))
    if riser.top_tension_kind == "wall":
        effective = effective_from_wall_tension(riser.top_tension, riser, environment)
        riser = replace(riser, top_tension=effective)
    return Case(
        name=doc["name"],
        description=doc.get("description", ""),
        environment=environment,
        vessel=build_vessel(doc.get("vessel", {}), doc["environment"]["water_depth"]),
        riser=riser,
        analyses=build_analyses(doc.get("analyses", {})),
        criteria=build_criteria(doc.get("criteria")),
        fatigue=build_fatigue(_fatigue_options(doc.get("fatigue"))),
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


def _fatigue_options(fatigue: dict | None) -> dict | None:
    """The ``fatigue:`` block with its current profiles built (the one parser of a current
    distribution, shared with the VIV analysis)."""
    if not fatigue or not fatigue.get("current_profiles"):
        return fatigue
    return {
        **fatigue,
        "current_profiles": current_distribution_options(fatigue["current_profiles"]),
    }


def current_distribution_options(bins: list) -> list[dict]:
    """The entries of a long-term current distribution (``analyses.viv.current_distribution``,
    ``fatigue.current_profiles``) with their own profiles built as the environment's, ready for
    :meth:`riser_cli.model.environment.CurrentBin.from_options`."""
    return [
        {**b, "profile": build_current_profile(b["profile"])} if "profile" in b else b for b in bins
    ]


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
        sea_temperature=env.get("sea_temperature", 277.15),
    )


def _length(value: float | str) -> float:
    """A length [m] from a number or a unit string (keys under ``anyOf``, which the schema walk
    does not convert)."""
    return to_canonical(value, "m") if isinstance(value, str) else float(value)


def _offset_magnitude(value: float | str, water_depth: float) -> float:
    """An offset [m]: a length, or ``"5 %"`` of the water depth."""
    if isinstance(value, str) and value.strip().endswith("%"):
        return float(value.strip()[:-1]) / 100.0 * water_depth
    return _length(value)


def build_tensioner(tensioner: dict) -> Tensioner:
    """Tensioner from its resolved dict; ``stroke_limit`` is one number for both ways or
    ``{up, down}``."""
    options = {k: v for k, v in tensioner.items() if k != "stroke_limit"}
    limit = tensioner.get("stroke_limit")
    if isinstance(limit, dict):
        up = _length(limit["up"]) if "up" in limit else None
        down = _length(limit["down"]) if "down" in limit else None
    elif limit is not None:
        up = down = _length(limit)
    else:
        up = down = None
    return Tensioner(**options, stroke_limit_up=up, stroke_limit_down=down)


def build_offsets(offsets: dict, water_depth: float) -> OffsetSet:
    """The near/far/cross load-case set (offsets in m or % of the depth, heading in degrees)."""
    magnitudes = {
        key: _offset_magnitude(offsets[key], water_depth)
        for key in ("near", "far", "cross")
        if key in offsets
    }
    heading = offsets.get("heading")
    return OffsetSet(**magnitudes, heading=None if heading is None else heading * _DEG)


def build_vessel(vessel: dict, water_depth: float = math.inf) -> Vessel:
    """Vessel from its resolved dict (``water_depth`` [m] for offsets in % of it)."""
    motion = build_motion(vessel["motion"]) if "motion" in vessel else None
    tensioner = build_tensioner(vessel["tensioner"]) if "tensioner" in vessel else Tensioner()
    tlp = vessel.get("tlp")
    offsets = vessel.get("offsets")
    return Vessel(
        offset=vessel.get("offset", 0.0),
        offset_heading=vessel.get("offset_heading", 0.0) * _DEG,
        motion=motion,
        tensioner=tensioner,
        tlp=Tlp(tendon_length=_length(tlp["tendon_length"])) if tlp else None,
        offsets=build_offsets(offsets, water_depth) if offsets else None,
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


def axial_restraint_stiffness(riser: dict, vessel: dict | None) -> float:
    """Stiffness of the top's restraint against the riser's axial growth [N/m].

    ``riser.axial_restraint: fixed`` holds the length (infinite); ``tensioner`` (the default)
    is the vessel's tensioner: a linear one resists with what its dynamics see,
    ``compensator_factor * stiffness``, a constant-tension one not at all (0). A free bottom
    end lets the riser grow whatever holds the top (0).
    """
    if riser.get("bottom", {}).get("connection") == "free":
        return 0.0
    if riser.get("axial_restraint", "tensioner") == "fixed":
        return math.inf
    tensioner = (vessel or {}).get("tensioner") or {}
    if tensioner.get("type", "constant") != "linear":
        return 0.0
    return float(tensioner.get("compensator_factor", 1.0)) * float(tensioner.get("stiffness", 0.0))


def build_riser(riser: dict, vessel: dict | None = None) -> Riser:
    """Riser from its resolved dict (``vessel``: the resolved vessel block, for the axial
    restraint of a linear tensioner; None = no tensioner spring)."""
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
            thermal_expansion=s.get("thermal_expansion", 1.17e-5),
            poisson_ratio=s.get("poisson_ratio", 0.3),
            **_wall_allowances(s),
            taper=_taper(s.get("taper")),
            sn_curve=s.get("sn_curve"),
        )
        for s in riser["sections"]
    )
    pressures: dict = {}
    for key, field in PRESSURE_KEYS:
        if key in riser:
            pressures[field], elevation = pressure_value(riser[key])
            if elevation is not None:
                pressures["pressure_elevation"] = elevation
    return Riser(
        **pressures,
        top_tension_kind=riser.get("top_tension_kind", "effective"),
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
        contents_temperature=riser.get("contents_temperature"),
        axial_restraint_stiffness=axial_restraint_stiffness(riser, vessel),
        supports=tuple(
            Support(
                name=x["name"],
                arc_length=x["arc_length"],
                lateral_stiffness=x["lateral_stiffness"],
                rotational_stiffness=x.get("rotational_stiffness", 0.0),
                gap=x.get("gap", 0.0),
            )
            for x in riser.get("supports") or []
        ),
    )


def _taper(taper: dict | None) -> Taper | None:
    if taper is None:
        return None
    return Taper(
        outer_diameter=taper["outer_diameter"],
        inner_diameter=taper["inner_diameter"],
        buoyancy_diameter=taper["buoyancy_diameter"],
        drag_diameter=taper["drag_diameter"],
    )


def _wall_allowances(section: dict) -> dict:
    """The section's corrosion allowance and fabrication tolerance (a length and a fraction
    of the wall, one of them zero) as :class:`Section` keywords."""
    length, fraction = fabrication_tolerance_of(section.get("fabrication_tolerance"))
    return {
        "corrosion_allowance": section.get("corrosion_allowance", 0.0),
        "fabrication_tolerance": length,
        "fabrication_tolerance_fraction": fraction,
    }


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
        bins = current_distribution_options(options["current_distribution"])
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
