"""Cross-field checks the schema cannot express, and load-time physics warnings.

Errors (returned as :class:`Problem`) stop the run; warnings (:class:`Diagnostic`) are reported
and the run goes on.
"""

from __future__ import annotations

import math

from riser_cli.case.criteria import current_distribution_problems
from riser_cli.case.errors import Problem
from riser_cli.case.yamlio import Marks
from riser_cli.model.analyses import LumpedMassSettings, MeshSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.mesh import MAX_ELEMENTS, MeshTooLargeError, element_count
from riser_cli.physics.properties import (
    bottom_mass_weight,
    compression_point,
    total_effective_weight,
)

#: Section lengths must add up to the end-to-end span within this [m] (or 1e-6 of it).
SPAN_TOLERANCE = 1.0e-3


def structural_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Problems of geometry and ends, on the completed (resolved) case dict."""
    out: list[Problem] = []

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    env, riser = doc["environment"], doc["riser"]
    depth = env["water_depth"]
    for index, section in enumerate(riser["sections"]):
        where = ("riser", "sections", index)
        od = section["outer_diameter"]
        if "inner_diameter" not in section:
            add(
                "the section has neither inner_diameter nor wall_thickness",
                where,
                "give the bore diameter (inner_diameter, 0 for a solid line) or the wall "
                "thickness (wall_thickness)",
            )
            continue
        id_ = section["inner_diameter"]
        thickness = section.get("wall_thickness")
        if thickness is not None and id_ < 0.0:
            add(
                f"wall thickness {thickness:.6g} m is more than half the outer diameter {od:.6g} m",
                where + ("wall_thickness",),
                "check the wall thickness and its unit (e.g. 0.75 in, 19.05 mm)",
            )
            continue
        if thickness is not None and abs(od - 2.0 * thickness - id_) > 1e-6 * max(od, 1.0):
            add(
                f"inner diameter {id_:.6g} m and wall thickness {thickness:.6g} m disagree: "
                f"the outer diameter {od:.6g} m less twice the wall is {od - 2 * thickness:.6g} m",
                where + ("wall_thickness",),
                "give one of the two, or make them agree",
            )
        if id_ >= od:
            add(
                f"inner diameter {id_:.6g} m is not smaller than the outer diameter {od:.6g} m",
                ("riser", "sections", index, "inner_diameter"),
                "the bore must be smaller than the pipe: check the two diameters and their units",
            )
        taper = section.get("taper")
        if taper is not None:
            _taper_problems(taper, section, where + ("taper",), add)
    top, bottom = riser["top"], riser["bottom"]
    if top["connection"] == "free":
        add(
            "the top end cannot be free",
            ("riser", "top", "connection"),
            "use pinned, fixed or flex_joint at the top",
        )
    for name, end in (("top", top), ("bottom", bottom)):
        table = end.get("moment_angle")
        if table:
            angles = [row[0] for row in table]
            moments = [row[1] for row in table]
            if any(b <= a for a, b in zip(angles, angles[1:], strict=False)):
                add("moment_angle angles must increase row by row", ("riser", name, "moment_angle"))
            if any(b < a for a, b in zip(moments, moments[1:], strict=False)):
                add("moment_angle moments must not decrease", ("riser", name, "moment_angle"))
    if top["elevation"] <= -depth:
        add(
            f"the top (z = {top['elevation']:.6g} m) is at or below the sea bed (z = {-depth:.6g} m)",
            ("riser", "top", "elevation"),
        )
    if bottom["elevation"] < -depth - SPAN_TOLERANCE:
        add(
            f"the bottom (z = {bottom['elevation']:.6g} m) is below the sea bed (z = {-depth:.6g} m)",
            ("riser", "bottom", "elevation"),
            "the bottom elevation defaults to -water_depth",
        )
    length = sum(section["length"] for section in riser["sections"])
    for name, end in (("top", top), ("bottom", bottom)):
        if "position" in end and abs(end["elevation"] - end["position"][2]) > SPAN_TOLERANCE:
            add(
                f"riser.{name}.elevation ({end['elevation']:.6g} m) differs from the z of "
                f"riser.{name}.position ({end['position'][2]:.6g} m)",
                ("riser", name, "elevation"),
                "give the position alone (its z is the elevation)",
            )
    hang_off = top.get("angle") is not None
    for key in ("angle", "azimuth"):
        if key in bottom:
            add(
                f"{key} is a key of riser.top (the hang-off), not of the bottom",
                ("riser", "bottom", key),
                "give riser.top.angle (and azimuth) for a catenary's hang-off angle",
            )
    if "azimuth" in top and not hang_off:
        add(
            "riser.top.azimuth goes with riser.top.angle",
            ("riser", "top", "azimuth"),
            "give the hang-off angle, or give both end positions instead",
        )
    if hang_off:
        if bottom["connection"] == "free":
            add(
                "a hang-off angle needs the bottom on the sea bed, not free",
                ("riser", "top", "angle"),
                "the anchor of a catenary is pinned (or fixed) on the sea bed",
            )
        elif abs(bottom["elevation"] + depth) > SPAN_TOLERANCE:
            add(
                f"a hang-off angle needs the bottom on the sea bed (z = {-depth:.6g} m), not at "
                f"z = {bottom['elevation']:.6g} m",
                ("riser", "bottom", "elevation"),
                "leave riser.bottom.elevation out (it defaults to -water_depth)",
            )
        if riser.get("attachments"):
            add(
                "the hang-off angle is solved for a plain catenary: no attachments",
                ("riser", "top", "angle"),
                "for a lazy wave or a line with clumps give both end positions instead",
            )
    has_positions = "position" in top and "position" in bottom
    if hang_off:
        pass  # the anchor follows from the angle (build.set_hang_off)
    elif has_positions:
        chord = math.dist(top["position"], bottom["position"])
        # a taut line may be shorter than the distance between its ends (it is stretched
        # into place), but not by more than any line stretches (20 %)
        if length < chord / 1.2:
            add(
                f"the sections are {length:.6g} m long in all, much shorter than the "
                f"{chord:.6g} m between the end positions (a {chord / length - 1:.0%} stretch)",
                ("riser", "sections"),
                "lengthen the sections or move the ends closer",
            )
    else:
        span = top["elevation"] - bottom["elevation"]
        if span <= 0.0:
            add(
                f"the bottom (z = {bottom['elevation']:.6g} m) is not below the top "
                f"(z = {top['elevation']:.6g} m)",
                ("riser", "bottom", "elevation"),
            )
        elif abs(length - span) > max(SPAN_TOLERANCE, 1e-6 * span):
            add(
                f"the section lengths add up to {length:.6g} m, but the riser spans {span:.6g} m "
                f"from the top (z = {top['elevation']:.6g} m) to the bottom "
                f"(z = {bottom['elevation']:.6g} m)",
                ("riser", "sections"),
                "make the lengths add up to the span, or set riser.top.elevation / "
                "riser.bottom.elevation",
            )
    offset = (doc.get("vessel") or {}).get("offset", 0.0)
    if isinstance(offset, int | float) and abs(offset) >= length:
        add(
            f"the vessel offset {offset:.6g} m is as long as the riser ({length:.6g} m) or "
            "longer: the top cannot be moved that far",
            ("vessel", "offset"),
            "vessel.offset is the mean horizontal offset of the top [m], usually a few per "
            "cent of the water depth; check its value and unit",
        )
    if (
        "top_tension" not in riser
        and bottom["connection"] != "free"
        and not has_positions
        and not hang_off
    ):
        add(
            "missing required key 'top_tension'",
            ("riser",),
            "the effective tension at the top [N] is needed unless the bottom end is free",
        )
    current = env.get("current")
    if current and current["profile"]["type"] == "table":
        depths = [row[0] for row in current["profile"]["points"]]
        if any(b <= a for a, b in zip(depths, depths[1:], strict=False)):
            add(
                "current table depths must increase row by row",
                ("environment", "current", "profile", "points"),
            )
    for name, options in doc.get("analyses", {}).items():
        options = options or {}
        if "elements" in options and "element_length" in options:
            add(
                "give either elements or element_length, not both",
                ("analyses", name, "element_length"),
            )
        if "segments" in options and ("elements" in options or "element_length" in options):
            add(
                "give one of segments, elements or element_length",
                ("analyses", name, "segments"),
            )
        for index, s in enumerate(options.get("history_arc_lengths") or []):
            if s > length * (1.0 + 1e-9):
                add(
                    f"arc length {s:.6g} m is beyond the end of the line ({length:.6g} m)",
                    ("analyses", name, "history_arc_lengths", index),
                )
    for index, support in enumerate(riser.get("supports") or []):
        _support_problems(support, top["elevation"], length, ("riser", "supports", index), add)
    if riser.get("supports") and has_positions:
        add(
            "lateral supports need a near-vertical riser, but this line is laid out between "
            "two end positions",
            ("riser", "supports"),
            "a support acts toward the vertical axis of the undisplaced riser; remove the "
            "supports or the end positions",
        )
    out += _natural_frequency_problems(doc, marks, filename)
    out += _viv_problems(doc, marks, filename)
    out += attachment_problems(doc, marks, filename)
    out += step_problems(doc, marks, filename)
    return out


def _taper_problems(taper: dict, section: dict, where: tuple, add) -> None:
    """Problems of a section's ``taper`` (lower-end values); reported through ``add``."""
    od, id_ = taper["outer_diameter"], taper["inner_diameter"]
    thickness = taper.get("wall_thickness")
    if thickness is not None and abs(od - 2.0 * thickness - id_) > 1e-6 * max(od, 1.0):
        add(
            f"the taper's inner diameter {id_:.6g} m and wall thickness {thickness:.6g} m "
            f"disagree (outer diameter less twice the wall: {od - 2 * thickness:.6g} m)",
            where + ("wall_thickness",),
            "give one of the two, or make them agree",
        )
    elif id_ < 0.0 or id_ >= od:
        key = "wall_thickness" if thickness is not None else "inner_diameter"
        add(
            f"the taper's inner diameter {id_:.6g} m is not between 0 and its outer "
            f"diameter {od:.6g} m",
            where + (key,),
            "the lower-end bore must be smaller than the lower-end pipe: check the values and "
            "their units",
        )
    for key in ("axial_stiffness", "bending_stiffness"):
        if key in section:
            add(
                f"a tapered section cannot give {key}: it follows the local tube",
                where,
                f"remove {key} or the taper (split the taper into uniform sections instead)",
            )


def _support_problems(support: dict, top_elevation: float, length: float, where, add) -> None:
    """Problems of one ``riser.supports`` entry; reported through ``add``."""
    if "arc_length" not in support:
        add(
            "the support has neither elevation nor arc_length",
            where,
            "give where the support acts: elevation (z, negative below MWL) or arc_length",
        )
        return
    s = support["arc_length"]
    if "elevation" in support and abs(top_elevation - support["elevation"] - s) > 1e-6:
        add(
            f"the support's elevation {support['elevation']:.6g} m and arc length {s:.6g} m "
            f"disagree (arc length = top elevation - elevation = "
            f"{top_elevation - support['elevation']:.6g} m)",
            where + ("arc_length",),
            "give one of the two",
        )
        return
    if not 0.0 <= s <= length * (1.0 + 1e-9):
        key = "elevation" if "elevation" in support else "arc_length"
        add(
            f"the support at arc length {s:.6g} m is off the riser (0 to {length:.6g} m)",
            where + (key,),
            "supports act between the top and the bottom end",
        )
    if support.get("gap", 0.0) > 0.0 and support.get("rotational_stiffness", 0.0) > 0.0:
        add(
            "a support with a contact gap cannot have a rotational stiffness",
            where + ("rotational_stiffness",),
            "a gapped support (a guide with clearance) restrains no rotation; give the "
            "rotational stiffness only for a support without gap",
        )


def attachment_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Attachments must lie on the line and say where they are."""
    out: list[Problem] = []
    riser = doc["riser"]
    length = sum(section["length"] for section in riser["sections"])
    for index, a in enumerate(riser.get("attachments", [])):
        base = ("riser", "attachments", index)

        def add(message: str, key: str | None, hint: str = "", base=base) -> None:
            path = base + ((key,) if key else ())
            out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

        point = "arc_length" in a
        spread = "from" in a and "to" in a
        if a["type"] != "tether" and point == spread:
            add(
                "give either arc_length (a point) or from and to (a length)",
                None,
                "a clump or buoy sits at one arc length or is spread over a range",
            )
        for key in ("arc_length", "from", "to"):
            if key in a and a[key] > length * (1.0 + 1e-9):
                add(f"{key} {a[key]:.6g} m is beyond the end of the line ({length:.6g} m)", key)
        if spread and a["from"] >= a["to"]:
            add(f"from ({a['from']:.6g} m) must be below to ({a['to']:.6g} m)", "to")
    return out


#: Vessel offsets beyond this fraction of the water depth are warned about [-].
OFFSET_WARNING = 0.2

#: Most time steps a time-domain or lumped-mass run may ask for (a 3-hour storm at 1 ms); the
#: default step of either is at most 0.1 s, so a duration alone is checked against it.
MAX_TIME_STEPS = 10_000_000
#: Default time step [s] of the time-domain and lumped-mass analyses at the most.
_DEFAULT_STEP_AT_MOST = 0.1


def step_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Time-stepping analyses asking for more than :data:`MAX_TIME_STEPS` steps.

    A typo in a duration or a time step (``1e9`` s, ``1e-6`` s) would otherwise run for days
    or fill the memory; the schema can bound each number but not their ratio.
    """
    out: list[Problem] = []
    for name in ("time_domain", "lumped_mass"):
        options = doc.get("analyses", {}).get(name) or {}
        duration, step = options.get("duration"), options.get("time_step")
        if duration is None:
            continue
        steps = duration / (step if step else _DEFAULT_STEP_AT_MOST)
        if steps > MAX_TIME_STEPS:
            path = ("analyses", name, "duration")
            out.append(
                Problem(
                    f"{duration:.6g} s of simulation at "
                    + (
                        f"a {step:.6g} s time step"
                        if step
                        else "the default time step (at most 0.1 s)"
                    )
                    + f" is {steps:.3g} steps, more than {MAX_TIME_STEPS:.0e}",
                    path=path,
                    line=marks.line(path),
                    hint="check the units of duration and time_step; a 3-hour storm is 10800 s, a "
                    "time step 0.01 to 0.1 s",
                    file=filename,
                )
            )
    return out


def _natural_frequency_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Sweep and reference options the schema cannot check (one of two keys, unique names)."""
    options = doc.get("analyses", {}).get("natural_frequency") or {}
    out: list[Problem] = []
    base = ("analyses", "natural_frequency")

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    for issue in _sweep_problems(options, base, ("tension_ratios", "top_tensions"), "1.0, 1.5"):
        add(*issue)
    names: set[str] = set()
    for index, ref in enumerate(options.get("references", [])):
        path = base + ("references", index)
        if "tension_ratio" in ref and "top_tension" in ref:
            add(
                "give tension_ratio or top_tension, not both",
                path + ("top_tension",),
                "leave both out to compare at the case's own top tension",
            )
        name = ref.get("name") or f"reference_{index + 1}"
        if name in names:
            add(f"reference name {name!r} is used twice", path + ("name",), "names must differ")
        names.add(name)
    return out


def _sweep_problems(
    options: dict, base: tuple, keys: tuple[str, str], example: str
) -> list[tuple[str, tuple, str]]:
    """A ``sweep`` block gives exactly one of its two lists."""
    sweep = options.get("sweep")
    if sweep is None or len(sweep) == 1:
        return []
    return [
        (
            f"give the sweep as {keys[0]} or {keys[1]} (one of the two)",
            base + ("sweep",),
            f"e.g. sweep: {{{keys[0]}: [{example}]}}",
        )
    ]


def _lift_table_problems(table, path: tuple) -> list[tuple[str, tuple, str]]:
    amplitudes = [row[0] for row in table]
    if any(b <= a for a, b in zip(amplitudes, amplitudes[1:], strict=False)):
        return [("the A/D of a lift table must increase row by row", path, "")]
    if table[-1][1] != 0.0:
        return [
            (
                f"the lift table ends at a coefficient of {table[-1][1]:g}, not 0",
                path,
                "end the table with the self-limited amplitude, e.g. [0.9, 0.0]: the power "
                "balance needs the A/D above which the vortex force takes energy out",
            )
        ]
    return []


def _viv_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """VIV options the schema cannot check: one sweep list, lift tables, probabilities."""
    out: list[Problem] = []

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    for index, section in enumerate(doc["riser"]["sections"]):
        if section.get("lift_table"):
            for issue in _lift_table_problems(
                section["lift_table"], ("riser", "sections", index, "lift_table")
            ):
                add(*issue)
    options = (doc.get("analyses") or {}).get("viv")
    if options is None:
        return out
    base = ("analyses", "viv")
    for key in ("lift_table", "inline_lift_table"):
        if key in options:
            for issue in _lift_table_problems(options[key], base + (key,)):
                add(*issue)
    for issue in _sweep_problems(options, base, ("surface_speeds", "scale_factors"), "0.2, 0.5"):
        add(*issue)
    bins = options.get("current_distribution") or []
    for issue in current_distribution_problems(bins, base + ("current_distribution",), whole=False):
        add(*issue)
    return out


def mesh_problems(case: Case, doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Refuse meshes larger than the limit before anything is allocated."""
    out = []
    for name, options in doc.get("analyses", {}).items():
        options = options or {}
        # the lumped-mass line reads `segments` as its element count (graded with `refine`)
        settings = (
            LumpedMassSettings.from_options(options).mesh
            if name == "lumped_mass"
            else MeshSettings.from_options(options)
        )
        try:
            counts = element_count(case.riser, settings, default_elements=100)
        except MeshTooLargeError as exc:
            key = "element_length" if "element_length" in options else "elements"
            path = ("analyses", name, key)
            out.append(
                Problem(
                    str(exc),
                    path=path,
                    line=marks.line(path),
                    hint=f"use at most {MAX_ELEMENTS:,} elements (a longer element_length)",
                    file=filename,
                )
            )
            continue
        if name == "lumped_mass":
            out += _lumped_mass_size_problems(options, sum(counts), marks, filename)
    return out


#: Most segments of a lumped-mass line: the statics of a 10,000-segment line take seconds, and
#: each time step costs about 3 microseconds per segment (``docs/reliability.md``).
LUMPED_MASS_MAX_SEGMENTS = 10_000
#: Most segments x time steps of one lumped-mass run (about an hour and a half of stepping).
LUMPED_MASS_MAX_WORK = 2e9


def _lumped_mass_size_problems(
    options: dict, segments: int, marks: Marks, filename: str
) -> list[Problem]:
    """A lumped-mass line finer, or a run longer, than the solver can meet in reasonable time."""
    key = next((k for k in ("segments", "element_length", "elements") if k in options), None)
    base = ("analyses", "lumped_mass")
    if segments > LUMPED_MASS_MAX_SEGMENTS:
        path = base + (key,) if key else base
        return [
            Problem(
                f"{segments:,} segments; the lumped-mass solver takes at most "
                f"{LUMPED_MASS_MAX_SEGMENTS:,}",
                path=path,
                line=marks.line(path),
                hint="a few hundred segments resolve a riser or mooring line; refine with "
                "fewer, longer segments",
                file=filename,
            )
        ]
    duration, step = options.get("duration") or 0.0, options.get("time_step") or 0.1
    work = segments * duration / step
    if work > LUMPED_MASS_MAX_WORK:
        path = base + ("duration",)
        return [
            Problem(
                f"{segments:,} segments over {duration / step:,.0f} time steps is "
                f"{work:.3g} segment-steps, more than {LUMPED_MASS_MAX_WORK:.0e} (hours of "
                "computing)",
                path=path,
                line=marks.line(path),
                hint="use fewer segments, a larger time_step or a shorter duration",
                file=filename,
            )
        ]
    return []


def tension_problems(case: Case, doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """The static effective tension must not be negative anywhere (the riser would buckle)."""
    riser, env = case.riser, case.environment
    out: list[Problem] = []
    if riser.top.position is not None and riser.bottom.position is not None:
        # a line laid out between two points is not a vertical riser: its statics (and any
        # compression) are found by the lumped-mass analysis
        return out
    if riser.bottom.connection == "free":
        expected = total_effective_weight(riser, env) + bottom_mass_weight(riser, env)
        if not math.isclose(riser.top_tension, expected, rel_tol=1e-3):
            path = ("riser", "top_tension")
            out.append(
                Problem(
                    f"with a free bottom end the top tension must carry the weight below, "
                    f"{expected / 1e3:.6g} kN, but it is {riser.top_tension / 1e3:.6g} kN",
                    path=path,
                    line=marks.line(path),
                    hint="remove top_tension (it is then computed) or correct it",
                    file=filename,
                )
            )
            return out
    weight = total_effective_weight(riser, env)
    s_zero = compression_point(riser, env)
    if s_zero is not None and riser.top_tension < weight * (1.0 - 1e-12):
        # the top tension does not carry the riser: compression from s_zero (a dip of the
        # tension inside a riser that ends in tension is a warning of the properties analysis)
        path = ("riser", "top_tension")
        out.append(
            Problem(
                f"the riser would be in compression at s = {s_zero:.2f} m "
                f"(z = {riser.top.elevation - s_zero:.2f} m): the top tension "
                f"{riser.top_tension / 1e3:.6g} kN is below the effective weight of the riser, "
                f"{weight / 1e3:.6g} kN",
                path=path,
                line=marks.line(path),
                hint="raise top_tension (API RP 16Q: effective tension positive everywhere) or "
                "lighten the riser (buoyancy, lighter contents)",
                file=filename,
            )
        )
    return out


def vessel_problems(case: Case, doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """The offsets of the load-case set are magnitudes (not negative), and a TLP cannot move off
    further than its tendons reach (the set-down l - sqrt(l^2 - x^2) needs x < l), at its
    offset or at any offset of the set."""
    vessel = case.vessel
    offsets: list[tuple[tuple[str, ...], float]] = [(("vessel", "offset"), abs(vessel.offset))]
    if vessel.offsets is not None:
        offsets += [
            (("vessel", "offsets", key), value)
            for key in ("near", "far", "cross")
            if (value := getattr(vessel.offsets, key)) is not None
        ]
    out = [
        Problem(
            f"the offset {value:.6g} m is negative",
            path=path,
            line=marks.line(path),
            hint="give the magnitude: near, far and cross set the direction",
            file=filename,
        )
        for path, value in offsets[1:]
        if value < 0.0
    ]
    if vessel.tlp is None:
        return out
    length = vessel.tlp.tendon_length
    return out + [
        Problem(
            f"the offset {value:.6g} m is not below the TLP's tendon length {length:.6g} m",
            path=path,
            line=marks.line(path),
            hint="check vessel.tlp.tendon_length and the offset (a TLP moves off by a few per "
            "cent of the depth)",
            file=filename,
        )
        for path, value in offsets
        if value >= length
    ]


def load_warnings(doc: dict, raw: dict) -> list[Diagnostic]:
    """Physics doubts visible in the case itself."""
    out: list[Diagnostic] = []
    riser_raw = raw.get("riser", {}) if isinstance(raw.get("riser"), dict) else {}
    for index, section in enumerate(doc["riser"]["sections"]):
        given = (
            riser_raw.get("sections", [{}])[index]
            if index < len(riser_raw.get("sections", []))
            else {}
        )
        if (
            isinstance(given, dict)
            and "drag_diameter" not in given
            and section["buoyancy_diameter"] > section["outer_diameter"] * (1 + 1e-9)
        ):
            out.append(
                Diagnostic(
                    "drag-diameter-default",
                    f"riser.sections[{index}] ({section['name']}) has buoyancy diameter "
                    f"{section['buoyancy_diameter']:.4g} m but no drag_diameter, so drag is taken "
                    f"on the outer diameter {section['outer_diameter']:.4g} m",
                    "This warning appears because buoyancy modules usually carry the drag; set "
                    "drag_diameter to the module diameter if they do.",
                )
            )
    current = doc["environment"].get("current")
    if current:
        profile_raw = raw.get("environment", {}).get("current", {}).get("profile", {})
        kind = current["profile"]["type"]
        used = {
            "uniform": {"surface_speed"},
            "linear": {"surface_speed", "seabed_speed"},
            "power_law": {"surface_speed", "exponent"},
            "table": {"points"},
        }[kind]
        for key in sorted(set(profile_raw) - used - {"type"}):
            out.append(
                Diagnostic(
                    "unused-key",
                    f"environment.current.profile.{key} is ignored for a {kind} profile",
                    "Remove it, or change the profile type.",
                )
            )
    offset = (doc.get("vessel") or {}).get("offset", 0.0)
    depth = doc["environment"]["water_depth"]
    if isinstance(offset, int | float) and abs(offset) > OFFSET_WARNING * depth:
        out.append(
            Diagnostic(
                "large-offset",
                f"vessel.offset is {offset:.6g} m, {100 * abs(offset) / depth:.3g} % of the "
                f"water depth ({depth:.6g} m)",
                f"This warning appears above {100 * OFFSET_WARNING:.0f} % of the depth: drilling "
                "risers disconnect within about 5 to 10 %. Check the value and its unit.",
            )
        )
    contents = doc["riser"]["contents_density"]
    if contents > 0 and all(s["inner_diameter"] == 0 for s in doc["riser"]["sections"]):
        out.append(
            Diagnostic(
                "contents-in-solid-line",
                "contents_density is given but every section is solid (inner_diameter 0)",
                "The contents have no bore to fill and are ignored.",
            )
        )
    return out
