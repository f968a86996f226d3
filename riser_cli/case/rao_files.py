"""Vessel RAO files in the formats of the tools engineers use, converted to the project's
conventions once, here.

Every reader has the signature ``reader(path, options) -> (tables, problems)``: ``options`` is
the format's own mapping of the case (``vessel.motion.raos.<format>``, ``{}`` when absent) and
``tables`` are the inline heading tables of the case format (``raos.headings``), in the
project's conventions (docs/case-format.md, "Conventions"; docs/vessel-raos.md):

- one table per wave heading [deg], the direction of travel measured from +x toward +y;
- ``periods`` [s], increasing, the same for every heading;
- per DOF ``{"amplitude": [...], "phase": [...]}``: translations [m/m], rotations [deg/m]
  right-handed about +x, +y, +z, phase lags [deg] relative to the wave elevation at the RAO
  reference point (``a |R| cos(w t - phase)`` for a wave ``a cos(w t)`` there).

A reader may add ``"origin": [x, y, z]`` [m] to every table: the RAO reference point in the
vessel axes of the file (OrcaFlex's ``RAOOrigin``); the loader moves it to ``raos.origin`` and
the lever arm of the hang-off point becomes ``hang_off - origin``.

Problems name the RAO file and, where known, its line. :func:`read_rao_file` memoises every
format on the file's path, modification time, size and the options (a batch reads the file of
its base case once, not once per variant).
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Callable
from typing import Any

import yaml

from riser_cli.case.errors import Problem
from riser_cli.model.vessel import RAO_DOFS

#: A reader of one RAO file format: ``(path, options) -> (heading tables, problems)``.
RaoReader = Callable[[str, dict], tuple[list[dict], list[Problem]]]

#: RAO files larger than this are refused unread [bytes].
MAX_RAO_FILE_BYTES = 20_000_000
#: File suffixes (lower case) and the format each implies when ``raos.format`` is not given.
SUFFIX_FORMATS = {
    ".4": "wamit",
    ".yml": "orcaflex",
    ".yaml": "orcaflex",
    ".nc": "netcdf",
    ".nc4": "netcdf",
    ".cdf": "netcdf",
    ".csv": "csv",
}
#: Most problems one file reports (a wrong file would otherwise give one per line).
_MAX_PROBLEMS = 20

_ROTATIONS = ("roll", "pitch", "yaw")


def guess_format(name: str) -> str | None:
    """The format implied by the suffix of the file ``name``, None when the suffix says none."""
    return SUFFIX_FORMATS.get(os.path.splitext(name)[1].lower())


def _wrap_degrees(angle: float) -> float:
    """``angle`` [deg] in (-180, 180]."""
    wrapped = math.fmod(angle + 180.0, 360.0)
    wrapped = wrapped + 360.0 if wrapped <= 0.0 else wrapped
    return wrapped - 180.0


def _read_text(path: str) -> tuple[str | None, list[Problem]]:
    """The text of an RAO file, or the problem that stops it being read."""
    if not os.path.isfile(path):
        return None, [
            Problem("no such RAO file", file=path, hint="the path is relative to the case file")
        ]
    if os.path.getsize(path) > MAX_RAO_FILE_BYTES:
        return None, [
            Problem(f"the RAO file is larger than {MAX_RAO_FILE_BYTES:,} bytes", file=path)
        ]
    try:
        with open(path, encoding="utf-8-sig") as handle:
            return handle.read(), []
    except (OSError, UnicodeDecodeError) as exc:
        return None, [Problem(f"cannot read the RAO file: {exc}", file=path)]


# --- the project's CSV --------------------------------------------------------------------


def read_rao_csv_file(path: str, options: dict) -> tuple[list[dict], list[Problem]]:
    """Heading tables of an RAO file in the project's CSV layout (docs/case-format.md).

    One row per heading and period: ``heading`` [deg], ``period`` [s], then
    ``<dof>_amplitude`` [m/m or deg/m] and ``<dof>_phase`` [deg lag]; ``#`` lines are comments;
    a DOF without columns is absent (zero). Already in the project's conventions: no options.
    """
    text, problems = _read_text(path)
    if text is None:
        return [], problems
    rows = [
        (number, line)
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not rows:
        return [], [Problem("the RAO file has no header and no rows", file=path)]
    header_line, header_text = rows[0]
    header = [name.strip().lower() for name in next(csv.reader(io.StringIO(header_text)))]
    allowed = ["heading", "period"] + [f"{d}_{p}" for d in RAO_DOFS for p in ("amplitude", "phase")]
    unknown = [name for name in header if name not in allowed]
    missing = [name for name in ("heading", "period") if name not in header]
    if unknown or missing or len(set(header)) != len(header):
        text_bad = ", ".join(unknown) if unknown else "none"
        return [], [
            Problem(
                f"RAO header: unknown columns {text_bad}"
                + (f"; missing {', '.join(missing)}" if missing else "")
                + ("; repeated columns" if len(set(header)) != len(header) else ""),
                file=path,
                line=header_line,
                hint="columns: " + ", ".join(allowed),
            )
        ]
    tables: dict[float, dict] = {}
    for number, line in rows[1:]:
        cells = next(csv.reader(io.StringIO(line)))
        if len(cells) != len(header):
            problems.append(
                Problem(
                    f"{len(cells)} values, the header has {len(header)}", file=path, line=number
                )
            )
            continue
        try:
            values = {name: float(cell) for name, cell in zip(header, cells, strict=True)}
        except ValueError:
            problems.append(Problem("a value is not a number", file=path, line=number))
            continue
        table = tables.setdefault(values["heading"], {"heading": values["heading"], "periods": []})
        table["periods"].append(values["period"])
        for dof in RAO_DOFS:
            if f"{dof}_amplitude" in values or f"{dof}_phase" in values:
                entry = table.setdefault(dof, {"amplitude": [], "phase": []})
                entry["amplitude"].append(values.get(f"{dof}_amplitude", 0.0))
                entry["phase"].append(values.get(f"{dof}_phase", 0.0))
    if not tables and not problems:
        problems.append(Problem("the RAO file has a header but no rows", file=path))
    return list(tables.values()), problems


# --- WAMIT .4 ---------------------------------------------------------------------------


def _wamit_period(value: float, kind: str) -> float:
    """Wave period [s] of WAMIT's PER column: the period itself (IPEROUT = 1, the default)
    or the radian frequency [rad/s] (IPEROUT = 2)."""
    return value if kind == "period" else 2.0 * math.pi / value


def read_rao_wamit(path: str, options: dict) -> tuple[list[dict], list[Problem]]:
    """Heading tables of a WAMIT motion RAO file (``.4``), in the project's conventions.

    WAMIT User Manual (v7.4), section 5.2 (numeric output files): one line per period, heading
    and mode, ``PER BETA I Mod(Xi) Pha(Xi) Re(Xi) Im(Xi)``, with PER the period [s] (or the
    radian frequency [rad/s] with ``IPEROUT = 2``, section 4.7: ``options["period_kind"]``),
    BETA the wave heading [deg], I the mode 1-6 (surge, sway, heave, roll, pitch, yaw), the
    modulus and the phase [deg]. Conversions:

    - **Amplitude** (section 3.4): WAMIT's motions are nondimensional,
      ``Xi_bar = Xi / (A / L^n)`` with n = 0 for the translations and n = 1 for the rotations
      and L the length scale ULEN of the geometry file: translations are [m/m] as they stand,
      rotations [rad/m] = Xi_bar / ULEN (``options["length_scale"]``, default 1), written
      [deg/m].
    - **Phase** (section 3, equations 3.1-3.2): a WAMIT output is
      ``Re((U + iV) e^{i w t}) = |Xi| cos(w t + delta)`` with the incident wave
      ``Re(A e^{i w t}) = A cos(w t)`` at X = Y = 0: delta > 0 *leads* the wave. The
      project's phase is a lag, ``a |R| cos(w t - phi)``: phi = -delta.
    - **Heading** (section 3): BETA is the angle of the direction of propagation of the waves
      from the +X axis, positive toward +Y: the project's heading, unchanged.
    - **Rotations**: right-handed about the body's x, y, z (z up), as the project's.

    Lines at PER <= 0 (WAMIT's marks of zero and infinite period) are skipped: they are no
    wave. A first line that is not numbers is taken as a header (WAMIT's optional one).
    """
    kind = str(options.get("period_kind", "period"))
    scale = float(options.get("length_scale", 1.0))
    text, problems = _read_text(path)
    if text is None:
        return [], problems
    #: (heading, period) -> {mode: (amplitude, lead [deg])}
    values: dict[tuple[float, float], dict[int, tuple[float, float]]] = {}
    order: list[float] = []
    numbered = [(n, line.split()) for n, line in enumerate(text.splitlines(), start=1)]
    numbered = [(n, cells) for n, cells in numbered if cells]
    for index, (number, cells) in enumerate(numbered):

        def bad(message: str, hint: str = "", at: int = number) -> None:
            problems.append(Problem(message, file=path, line=at, hint=hint))

        try:
            numbers = [float(cell.replace("D", "E").replace("d", "e")) for cell in cells]
        except ValueError:
            if index == 0:
                continue  # a header line
            bad("a value is not a number", "WAMIT .4 lines are PER BETA I |Xi| phase Re Im")
            if len(problems) >= _MAX_PROBLEMS:
                break
            continue
        if len(numbers) < 7:
            bad(
                f"missing columns: {len(numbers)} values, a WAMIT .4 line has 7",
                "PER, BETA, I (mode), |Xi|, phase [deg], Re(Xi), Im(Xi)",
            )
        else:
            per, beta, mode, modulus, phase = numbers[:5]
            if not all(math.isfinite(v) for v in numbers[:7]):
                bad("a value is not finite")
            elif mode != int(mode) or not 1 <= mode <= 6:
                bad(
                    f"mode I = {mode:g} is not a rigid-body mode of one body (1 to 6)",
                    "write the .4 file of a single body without generalised modes",
                )
            elif modulus < 0.0:
                bad(f"a negative modulus |Xi| = {modulus:g}")
            elif per > 0.0:
                period = _wamit_period(per, kind)
                modes = values.setdefault((beta, period), {})
                if int(mode) in modes:
                    bad(f"mode {int(mode)} appears twice for PER {per:g}, BETA {beta:g}")
                modes[int(mode)] = (modulus, phase)
                if beta not in order:
                    order.append(beta)
        if len(problems) >= _MAX_PROBLEMS:
            break
    if problems:
        return [], problems
    if not values:
        return [], [Problem("the WAMIT file has no RAO lines at a positive period", file=path)]
    present = sorted({mode for modes in values.values() for mode in modes})
    tables: list[dict] = []
    for beta in order:
        periods = sorted(period for (b, period) in values if b == beta)
        table: dict[str, Any] = {"heading": beta, "periods": periods}
        for mode in present:
            dof = RAO_DOFS[mode - 1]
            amplitudes, lags = [], []
            for period in periods:
                entry = values[(beta, period)].get(mode)
                if entry is None:
                    problems.append(
                        Problem(
                            f"mode {mode} ({dof}) is missing at BETA {beta:g}, period "
                            f"{period:.6g} s while other lines have it",
                            file=path,
                        )
                    )
                    entry = (0.0, 0.0)
                modulus, lead = entry
                if dof in _ROTATIONS:
                    modulus = math.degrees(modulus / scale)
                amplitudes.append(modulus)
                lags.append(_wrap_degrees(-lead))
            table[dof] = {"amplitude": amplitudes, "phase": lags}
        tables.append(table)
    # WAMIT runs often cover half the circle of a symmetric hull (the ISX / ISY planes of its
    # geometry file); the case says which planes complete the headings
    planes = _WAMIT_SYMMETRIES[str(options.get("symmetry", "none"))]
    return _mirror(tables, planes), problems[:_MAX_PROBLEMS]


#: ``wamit.symmetry``: the vessel's planes of symmetry that complete a WAMIT file's headings.
_WAMIT_SYMMETRIES = {"none": (), "xz": ("xz",), "yz": ("yz",), "xz_yz": ("xz", "yz")}


# --- OrcaFlex vessel type (text data, YAML) -------------------------------------------------


class _Map(dict):
    """A YAML mapping that remembers its line (1-based)."""

    line: int | None = None


class _Seq(list):
    """A YAML sequence that remembers its line (1-based)."""

    line: int | None = None


class _LineLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """Safe loader whose mappings and sequences carry their line."""


def _construct_map(loader: yaml.SafeLoader, node: yaml.MappingNode) -> _Map:
    out = _Map(loader.construct_mapping(node, deep=True))
    out.line = node.start_mark.line + 1
    return out


def _construct_seq(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> _Seq:
    out = _Seq(loader.construct_sequence(node, deep=True))
    out.line = node.start_mark.line + 1
    return out


_LineLoader.add_constructor("tag:yaml.org,2002:map", _construct_map)
_LineLoader.add_constructor("tag:yaml.org,2002:seq", _construct_seq)

_DOF_NAMES = {dof: dof.capitalize() for dof in RAO_DOFS}
#: OrcaFlex's direction conventions (the vessel-type keys) whose default values make the RAOs
#: right-handed in vessel axes x forward, y port, z up; the other value flips the DOF's sign.
_ORCAFLEX_SIGNS = {
    "surge": ("SurgePositive", "forward", ("aft", "backward")),
    "sway": ("SwayPositive", "port", ("starboard",)),
    "heave": ("HeavePositive", "up", ("down",)),
    "roll": ("RollPositiveStarboard", "down", ("up",)),
    "pitch": ("PitchPositiveBow", "down", ("up",)),
    "yaw": ("YawPositiveBow", "port", ("starboard",)),
}
#: Phase reference of OrcaFlex's ``RAOPhaseRelativeToConvention``: the phase angle [deg] of the
#: wave ``a cos(w t)`` at that event, added to a lag measured from it to measure it from the crest.
_ORCAFLEX_PHASE_EVENTS = {
    "crest": 0.0,
    "trough": 180.0,
    "zero down-crossing": 90.0,
    "zero up-crossing": -90.0,
}
#: Reflections of OrcaFlex's ``Symmetry``: (heading map, DOFs whose sign flips).
_REFLECTIONS = {
    "xz": (lambda h: -h, ("sway", "roll", "yaw")),
    "yz": (lambda h: 180.0 - h, ("surge", "pitch", "yaw")),
}
_SYMMETRIES = {
    "none": (),
    "xz plane": ("xz",),
    "yz plane": ("yz",),
    "xz and yz planes": ("xz", "yz"),
}


def _number(value: object) -> float:
    """A table cell as a float (OrcaFlex writes ``Infinity``; YAML 1.1 reads ``1e-5`` as text)."""
    if isinstance(value, bool) or value is None:
        raise ValueError(value)
    if isinstance(value, int | float):
        return float(value)
    return float(str(value).strip())


def _named(items: object, name: object, what: str) -> tuple[dict | None, str]:
    """The mapping of ``items`` whose ``Name`` is ``name`` (the first when ``name`` is None)."""
    entries = [item for item in items if isinstance(item, dict)] if isinstance(items, list) else []
    if not entries:
        return None, f"the file has no {what}"
    if name is None:
        return entries[0], ""
    for entry in entries:
        if str(entry.get("Name")) == str(name):
            return entry, ""
    names = ", ".join(str(e.get("Name")) for e in entries)
    return None, f"no {what} named {name!r} (the file has {names})"


def _line(value: object) -> int | None:
    return getattr(value, "line", None)


def _mirror(tables: list[dict], planes: tuple[str, ...]) -> list[dict]:
    """``tables`` completed by the vessel's planes of symmetry (headings not given)."""
    out = list(tables)
    for plane in planes:
        heading_of, flipped = _REFLECTIONS[plane]
        have = [t["heading"] % 360.0 for t in out]
        for table in list(out):
            heading = heading_of(table["heading"]) % 360.0
            if any(math.isclose(heading, h, abs_tol=1e-6) for h in have):
                continue
            mirrored: dict[str, Any] = {"heading": heading, "periods": list(table["periods"])}
            for dof in RAO_DOFS:
                entry = table.get(dof)
                if entry is None:
                    continue
                shift = 180.0 if dof in flipped else 0.0
                mirrored[dof] = {
                    "amplitude": list(entry["amplitude"]),
                    "phase": [_wrap_degrees(p + shift) for p in entry["phase"]],
                }
            out.append(mirrored)
            have.append(heading)
    return out


def read_rao_orcaflex(path: str, options: dict) -> tuple[list[dict], list[Problem]]:
    """Heading tables of an OrcaFlex vessel type's displacement RAOs (text data, ``.yml``).

    Layout (OrcaFlex help, "Vessel types: Displacement RAOs" and "Vessel types: Conventions"):
    ``VesselTypes: [{Name, <conventions>, Draughts: [{Name, DisplacementRAOs: {RAOOrigin,
    PhaseOrigin, RAOs: [{RAODirection, "RAOPeriodOrFrequency, RAOSurgeAmp, RAOSurgePhase, ...,
    RAOYawPhase": [[...], ...]}]}}]}]``; a file holding one vessel type (a mapping with
    ``Draughts``) is read too. ``options``: ``vessel_type`` and ``draught`` by name (default
    the first of each). Conversions, from the vessel type's conventions:

    - ``WavesReferredToBy``: ``period (s)`` (default), ``frequency (rad/s)`` (T = 2 pi / w) or
      ``frequency (Hz)`` (T = 1 / f); rows at zero or infinite period are skipped.
    - ``RAOWaveUnit`` must be ``amplitude`` (response per unit wave amplitude);
      ``RAOResponseUnits``: rotations in ``degrees`` (default) or ``radians`` per metre.
    - ``RAOPhaseConvention``: ``lags`` (default, as the project) or ``leads`` (negated);
      ``RAOPhaseUnitsConvention``: ``degrees`` (default) or ``radians``;
      ``RAOPhaseRelativeToConvention``: ``crest`` (default, as the project), ``trough`` (+180),
      ``zero down-crossing`` (+90) or ``zero up-crossing`` (-90), measured to the crest.
    - Direction conventions ``SurgePositive forward``, ``SwayPositive port``, ``HeavePositive
      up``, ``RollPositiveStarboard down``, ``PitchPositiveBow down``, ``YawPositiveBow port``
      (the defaults) are the right-handed rotations about OrcaFlex's vessel axes (x forward,
      y port, z up) and the project's; the other value of each flips that DOF (+180 deg).
    - ``RAODirection`` is the direction the waves travel, from the vessel's +x toward +y
      (180 = head seas from the bow): the project's heading. ``Symmetry`` ``xz plane``,
      ``yz plane`` or ``xz and yz planes`` adds the mirrored headings the file leaves out
      (sway, roll, yaw change sign in the xz plane; surge, pitch, yaw in the yz plane).
    - ``RAOOrigin`` becomes the RAO reference point (``origin`` of every table); the phases
      must refer to it (``PhaseOrigin`` ``~`` or the RAO origin's x, y), since the project's
      wave reference point is the RAO origin.
    """
    text, problems = _read_text(path)
    if text is None:
        return [], problems

    def bad(message: str, line: int | None = None, hint: str = "") -> tuple[list, list[Problem]]:
        return [], [Problem(message, file=path, line=line, hint=hint)]

    try:
        doc = yaml.load(text, Loader=_LineLoader)  # noqa: S506 - a safe loader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        return bad(
            f"not a YAML file: {getattr(exc, 'problem', exc)}",
            mark.line + 1 if mark is not None else None,
        )
    if isinstance(doc, dict) and "VesselTypes" in doc:
        general = doc.get("General")
        if isinstance(general, dict) and str(general.get("UnitsSystem", "SI")) != "SI":
            return bad(
                f"UnitsSystem {general.get('UnitsSystem')} is not supported",
                _line(general),
                "export the model with UnitsSystem: SI",
            )
        vessel_types = doc["VesselTypes"]
        where = _line(vessel_types)
    elif isinstance(doc, dict) and "Draughts" in doc:
        vessel_types, where = [doc], _line(doc)
    else:
        return bad(
            "no VesselTypes in the file", None, "export the vessel type from OrcaFlex as text data"
        )
    vessel, message = _named(vessel_types, options.get("vessel_type"), "vessel type")
    if vessel is None:
        return bad(message, where, "set vessel.motion.raos.orcaflex.vessel_type")
    conventions = dict(vessel)
    if isinstance(vessel.get("Conventions"), dict):
        conventions.update(vessel["Conventions"])

    def convention(key: str, default: str, allowed: tuple[str, ...]) -> str:
        raw = conventions.get(key)
        value = default if raw is None else str(raw)
        if value.lower() not in allowed:
            problems.append(
                Problem(
                    f"{key}: {value} is not supported",
                    file=path,
                    line=_line(vessel),
                    hint="one of " + ", ".join(allowed),
                )
            )
        return value.lower()

    referred = convention(
        "WavesReferredToBy", "period (s)", ("period (s)", "frequency (rad/s)", "frequency (hz)")
    )
    convention("RAOWaveUnit", "amplitude", ("amplitude",))
    response = convention("RAOResponseUnits", "degrees", ("degrees", "radians"))
    lead = convention("RAOPhaseConvention", "lags", ("lags", "leads")) == "leads"
    phase_units = convention("RAOPhaseUnitsConvention", "degrees", ("degrees", "radians"))
    event = convention("RAOPhaseRelativeToConvention", "crest", tuple(_ORCAFLEX_PHASE_EVENTS))
    symmetry = convention("Symmetry", "None", tuple(_SYMMETRIES))
    signs = {}
    for dof, (key, default, others) in _ORCAFLEX_SIGNS.items():
        signs[dof] = 1.0 if convention(key, default, (default, *others)) == default else -1.0
    if problems:
        return [], problems
    draught, message = _named(vessel.get("Draughts"), options.get("draught"), "draught")
    if draught is None:
        return bad(message, _line(vessel), "set vessel.motion.raos.orcaflex.draught")
    displacement = draught.get("DisplacementRAOs")
    if not isinstance(displacement, dict):
        return bad(f"draught {draught.get('Name')!r} has no DisplacementRAOs", _line(draught))
    try:
        origin = [_number(v) for v in (displacement.get("RAOOrigin") or [0.0, 0.0, 0.0])]
        if len(origin) != 3:
            raise ValueError(origin)
    except (TypeError, ValueError):
        return bad("RAOOrigin is not [x, y, z]", _line(displacement))
    phase_origin = displacement.get("PhaseOrigin")
    if isinstance(phase_origin, list) and any(v is not None for v in phase_origin):
        try:
            given = [origin[i] if v is None else _number(v) for i, v in enumerate(phase_origin)]
        except (TypeError, ValueError):
            return bad("PhaseOrigin is not [x, y, z]", _line(displacement))
        if not all(math.isclose(given[i], origin[i], abs_tol=1e-9) for i in (0, 1)):
            return bad(
                f"PhaseOrigin {given} differs from RAOOrigin {origin} in x, y",
                _line(displacement),
                "the phases must refer to the RAO origin (PhaseOrigin: [~, ~, ~])",
            )
    raos = displacement.get("RAOs")
    if not isinstance(raos, list) or not raos:
        return bad("DisplacementRAOs has no RAOs", _line(displacement))
    columns_wanted = ["RAOPeriodOrFrequency"] + [
        f"RAO{_DOF_NAMES[d]}{part}" for d in RAO_DOFS for part in ("Amp", "Phase")
    ]
    tables: list[dict] = []
    phase_scale = 1.0 if phase_units == "degrees" else 180.0 / math.pi
    shift = _ORCAFLEX_PHASE_EVENTS[event]
    for item in raos:
        line = _line(item)
        if not isinstance(item, dict) or "RAODirection" not in item:
            return bad("an RAOs entry without RAODirection", line or _line(raos))
        table_key = next((k for k in item if str(k).startswith("RAOPeriodOrFrequency")), None)
        if table_key is None:
            return bad(
                f"RAODirection {item['RAODirection']}: no RAO table",
                line,
                "the table key is 'RAOPeriodOrFrequency, RAOSurgeAmp, RAOSurgePhase, ...'",
            )
        columns = [c.strip() for c in str(table_key).split(",")]
        missing = [c for c in columns_wanted if c not in columns]
        if missing:
            return bad(
                f"RAODirection {item['RAODirection']}: missing columns {', '.join(missing)}",
                line,
                "a displacement RAO table has " + ", ".join(columns_wanted),
            )
        at = {c: columns.index(c) for c in columns_wanted}
        try:
            heading = _number(item["RAODirection"])
        except ValueError:
            return bad(f"RAODirection {item['RAODirection']!r} is not a number", line)
        rows: list[tuple[float, list[float]]] = []
        for row in item[table_key] or []:
            row_line = _line(row) or line
            if not isinstance(row, list) or len(row) != len(columns):
                size = len(row) if isinstance(row, list) else 1
                problems.append(
                    Problem(
                        f"RAODirection {heading:g}: a row has {size} values for "
                        f"{len(columns)} columns",
                        file=path,
                        line=row_line,
                    )
                )
                continue
            try:
                cells = [_number(v) for v in row]
            except (TypeError, ValueError):
                problems.append(
                    Problem(
                        f"RAODirection {heading:g}: a value is not a number",
                        file=path,
                        line=row_line,
                    )
                )
                continue
            value = cells[at["RAOPeriodOrFrequency"]]
            if not (math.isfinite(value) and value > 0.0):
                continue  # the zero- or infinite-period limit: no wave
            if referred == "period (s)":
                period = value
            elif referred == "frequency (rad/s)":
                period = 2.0 * math.pi / value
            else:
                period = 1.0 / value
            rows.append((period, cells))
        if len(problems) >= _MAX_PROBLEMS:
            break
        if not rows and not problems:
            return bad(f"RAODirection {heading:g}: no row at a positive, finite period", line)
        rows.sort(key=lambda r: r[0])
        table: dict[str, Any] = {
            "heading": heading,
            "periods": [p for p, _ in rows],
            "origin": list(origin),
        }
        for dof in RAO_DOFS:
            name = _DOF_NAMES[dof]
            amplitudes, lags = [], []
            for _, cells in rows:
                amplitude = cells[at[f"RAO{name}Amp"]]
                if dof in _ROTATIONS and response == "radians":
                    amplitude = math.degrees(amplitude)
                phase = cells[at[f"RAO{name}Phase"]] * phase_scale
                lag = (-phase if lead else phase) + shift
                if signs[dof] < 0.0:
                    lag += 180.0
                amplitudes.append(amplitude)
                lags.append(_wrap_degrees(lag))
            table[dof] = {"amplitude": amplitudes, "phase": lags}
        tables.append(table)
    if problems:
        return [], problems[:_MAX_PROBLEMS]
    mirrored = _mirror(tables, _SYMMETRIES[symmetry])
    for table in mirrored:
        table["origin"] = list(origin)
    return mirrored, []


# --- NetCDF (Capytaine / xarray) ----------------------------------------------------------


def _read_rao_netcdf(path: str, options: dict) -> tuple[list[dict], list[Problem]]:
    """A Capytaine/xarray NetCDF dataset (:func:`riser_cli.case.rao_netcdf.read_rao_netcdf`),
    imported on use: xarray, when a NetCDF4 file needs it, is slow to import."""
    from riser_cli.case.rao_netcdf import read_rao_netcdf

    return read_rao_netcdf(path, options)


#: The readers by ``raos.format``.
RAO_READERS: dict[str, RaoReader] = {
    "csv": read_rao_csv_file,
    "wamit": read_rao_wamit,
    "orcaflex": read_rao_orcaflex,
    "netcdf": _read_rao_netcdf,
}


# --- the per-process cache ------------------------------------------------------------------

#: RAO files read in this process: (path, mtime, size, format, options) -> (tables, problems).
_RAO_FILES: dict = {}
_RAO_FILES_SIZE = 8


def _copy_tables(tables: list[dict]) -> list[dict]:
    """A copy of heading tables (dicts of numbers, lists of numbers and dicts of lists)."""
    out = []
    for table in tables:
        copied: dict[str, Any] = {}
        for key, value in table.items():
            if isinstance(value, dict):
                copied[key] = {k: list(v) for k, v in value.items()}
            elif isinstance(value, list):
                copied[key] = list(value)
            else:
                copied[key] = value
        out.append(copied)
    return out


def read_rao_file(
    path: str, fmt: str = "csv", options: dict | None = None
) -> tuple[list[dict], list[Problem]]:
    """Inline heading tables of the RAO file ``path`` in format ``fmt`` (a key of
    :data:`RAO_READERS`), in the project's conventions, and the problems found.

    Memoised on the file's path, modification time and size, the format and the options (a
    copy is returned each time).
    """
    options = dict(options or {})
    try:
        stat = os.stat(path)
    except OSError:
        stat = None
    key = (
        (os.path.abspath(path), stat.st_mtime_ns, stat.st_size, fmt, repr(sorted(options.items())))
        if stat
        else None
    )
    if key is not None and key in _RAO_FILES:
        tables, problems = _RAO_FILES[key]
        return _copy_tables(tables), list(problems)
    tables, problems = RAO_READERS[fmt](path, options)
    tables = [_plain(t) for t in tables]
    if key is not None:
        if len(_RAO_FILES) >= _RAO_FILES_SIZE:
            _RAO_FILES.pop(next(iter(_RAO_FILES)))
        _RAO_FILES[key] = (_copy_tables(tables), tuple(problems))
    return tables, problems


def _plain(value: Any) -> Any:
    """``value`` with plain dicts, lists and floats (no line-carrying YAML containers)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value
