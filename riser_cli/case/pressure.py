"""The contents pressures and wall allowances of a case: their two forms, checks and model values.

``riser.internal_pressure``, ``design_pressure``, ``shut_in_pressure`` and
``incidental_pressure`` are each a pressure at the top of the riser, or ``{pressure,
elevation}`` at a reference elevation; all of them share one reference elevation. A section's
``fabrication_tolerance`` is a plain fraction of the nominal wall (``0.125``) or a quantity
string: a length (``"1 mm"``) or a fraction with a unit (``"12.5 %"``). In the resolved case a
length is written as a string in metres (``"0.001 m"``), so it reads back as the same case.

Precedence with ``criteria.dnv_st_f201`` (docs/checks.md): ``riser.design_pressure`` is the
design pressure of every code; the criteria's ``design_pressure`` (at the top, DNV-ST-F201
only) is kept for cases without it, and the two given with different values are refused. The
criteria's ``fabrication_tolerance`` and ``corrosion_allowance`` apply to the DNV check of
every section; given together with a section's own, the case is refused (one place for one
datum).
"""

from __future__ import annotations

from riser_cli.case.errors import Problem
from riser_cli.case.units import UnitProblem, to_canonical
from riser_cli.case.yamlio import Marks

#: The pressure keys of ``riser:`` and the model field each fills.
PRESSURE_KEYS = (
    ("internal_pressure", "internal_pressure"),
    ("design_pressure", "design_pressure"),
    ("shut_in_pressure", "shut_in_pressure"),
    ("incidental_pressure", "incidental_pressure"),
)

#: Relative difference under which two given values of one datum agree.
_AGREE = 1e-9
#: Two reference elevations closer than this agree [m] (unit round-off, "-295.2756 ft").
_SAME_ELEVATION = 1e-3


def pressure_value(entry: object) -> tuple[float, float | None]:
    """``(pressure [Pa], reference elevation [m] or None)`` of a resolved pressure entry."""
    if isinstance(entry, dict):
        elevation = entry.get("elevation")
        return float(entry["pressure"]), None if elevation is None else float(elevation)
    return float(entry), None  # type: ignore[arg-type]


def fabrication_tolerance_of(value: object) -> tuple[float, float]:
    """``(length [m], fraction [-])`` of a section's ``fabrication_tolerance`` (one is 0).

    Raises
    ------
    UnitProblem
        A string that is neither a length nor a plain fraction.
    """
    if value is None:
        return 0.0, 0.0
    if isinstance(value, int | float):
        return 0.0, float(value)
    text = str(value).strip()
    for suffix in ("%", "percent"):
        if text.endswith(suffix):  # the case's units read a percent as a plain number
            return 0.0, to_canonical(text[: -len(suffix)], "dimensionless") / 100.0
    try:
        return 0.0, to_canonical(text, "dimensionless")
    except UnitProblem:
        pass
    try:
        return to_canonical(text, "m"), 0.0
    except UnitProblem as exc:
        raise UnitProblem(
            f"{text!r} is neither a length nor a fraction of the wall: {exc}"
        ) from None


def complete_pressure_defaults(doc: dict) -> None:
    """Write, in place, each section's fabrication tolerance in its resolved form: a fraction
    as a number, a length as a string in metres (a bad string is left for the checks)."""
    for section in doc["riser"]["sections"]:
        value = section.get("fabrication_tolerance")
        if not isinstance(value, str):
            continue
        try:
            length, fraction = fabrication_tolerance_of(value)
        except UnitProblem:
            continue
        section["fabrication_tolerance"] = f"{length!r} m" if length else fraction


def pressure_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Cross-field problems of the pressures, the top tension's kind and the wall allowances."""
    out: list[Problem] = []

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    riser = doc["riser"]
    reference: tuple[str, float] | None = None
    for key, _ in PRESSURE_KEYS:
        if key not in riser:
            continue
        _, elevation = pressure_value(riser[key])
        if elevation is None:
            continue
        if reference is None:
            reference = (key, elevation)
        elif abs(reference[1] - elevation) > _SAME_ELEVATION:
            add(
                f"{key} is given at elevation {elevation:g} m, {reference[0]} at "
                f"{reference[1]:g} m: the pressures share one reference elevation",
                ("riser", key, "elevation"),
                f"give every pressure at {reference[1]:g} m (or at the top, without elevation)",
            )
    if reference is not None:
        for key, _ in PRESSURE_KEYS:
            if key in riser and pressure_value(riser[key])[1] is None:
                add(
                    f"{key} is given at the top, {reference[0]} at elevation "
                    f"{reference[1]:g} m: the pressures share one reference elevation",
                    ("riser", key),
                    f"write {key}: {{pressure: ..., elevation: {reference[1]:g}}}",
                )
    given = {key: pressure_value(riser[key])[0] for key, _ in PRESSURE_KEYS if key in riser}
    for low, high in (
        ("internal_pressure", "design_pressure"),
        ("design_pressure", "incidental_pressure"),
    ):
        if low in given and high in given and given[high] < given[low]:
            add(
                f"{high} ({given[high]:g} Pa) is below {low} ({given[low]:g} Pa)",
                ("riser", high),
                "DNV-ST-F201: operating <= design <= incidental pressure; check the values "
                "and their units",
            )
    if riser.get("top_tension_kind") == "wall" and "top_tension" not in riser:
        add(
            "top_tension_kind: wall needs the top wall tension in top_tension",
            ("riser", "top_tension_kind"),
            "give top_tension, or leave out top_tension_kind (a computed top tension is effective)",
        )
    dnv = (doc.get("criteria") or {}).get("dnv_st_f201")
    if isinstance(dnv, dict):
        code_pressure = float(dnv.get("design_pressure", 0.0) or 0.0)
        if code_pressure and "design_pressure" in riser:
            own, elevation = pressure_value(riser["design_pressure"])
            if elevation is not None or abs(own - code_pressure) > _AGREE * max(own, 1.0):
                where = f" at elevation {elevation:g} m" if elevation is not None else ""
                add(
                    f"criteria.dnv_st_f201.design_pressure ({code_pressure:g} Pa at the top) "
                    f"contradicts riser.design_pressure ({own:g} Pa{where})",
                    ("criteria", "dnv_st_f201", "design_pressure"),
                    "give the design pressure once, as riser.design_pressure (every code takes it)",
                )
        if code_pressure and reference is not None and "design_pressure" not in riser:
            add(
                "criteria.dnv_st_f201.design_pressure is a pressure at the top, but the "
                f"riser's pressures are given at elevation {reference[1]:g} m",
                ("criteria", "dnv_st_f201", "design_pressure"),
                "give it as riser.design_pressure: {pressure: ..., elevation: ...}",
            )
        for key in ("fabrication_tolerance", "corrosion_allowance"):
            if not dnv.get(key):
                continue
            per_section = [
                index
                for index, section in enumerate(riser["sections"])
                if section.get(key) not in (None, 0, 0.0)
            ]
            if per_section:
                add(
                    f"criteria.dnv_st_f201.{key} and riser.sections[{per_section[0]}].{key} are both "
                    "given",
                    ("criteria", "dnv_st_f201", key),
                    f"give {key} per section (every strength check takes it) or only here "
                    "(the DNV check of every section), not both",
                )
    for index, section in enumerate(riser["sections"]):
        path = ("riser", "sections", index, "fabrication_tolerance")
        try:
            length, fraction = fabrication_tolerance_of(section.get("fabrication_tolerance"))
        except UnitProblem as exc:
            add(str(exc), path, "write a fraction of the wall (0.125) or a length ('1 mm')")
            continue
        if "inner_diameter" not in section:
            continue
        wall = 0.5 * (section["outer_diameter"] - section["inner_diameter"])
        if not 0.0 <= fraction < 1.0:
            add(f"fraction {fraction:g} of the wall is not between 0 and 1", path)
        allowance = length + fraction * wall + float(section.get("corrosion_allowance", 0.0))
        if wall > 0.0 and allowance >= wall:
            add(
                f"the fabrication tolerance and corrosion allowance ({allowance:.6g} m) take "
                f"the whole wall ({wall:.6g} m)",
                path if length or fraction else ("riser", "sections", index, "corrosion_allowance"),
                "check the values and their units (e.g. '1 mm', 0.125 of the wall)",
            )
    return out
