"""Waves and vessel motion in the case: RAO and wave-record files, cross-field checks, model
building, warnings.

The RAO files (the project's CSV, WAMIT, OrcaFlex: :mod:`riser_cli.case.rao_files`, which
converts each to the project's conventions) and the wave-record CSV files are read here,
relative to the case file's directory, and their contents are put inline into the resolved case
(so the case hash covers them and solvers never read files).

RAO CSV layout (one row per heading and period; lines starting with ``#`` are comments)::

    heading,period,surge_amplitude,surge_phase,heave_amplitude,heave_phase,pitch_amplitude,...
    0,4.0,0.01,90,0.02,10,0.05,95

with heading [deg], period [s], translation amplitudes [m/m], rotation amplitudes [deg/m] and
phase lags [deg]; a DOF without columns is zero; every heading lists the same periods.

Wave record CSV (``environment.waves: {type: record, file: ...}``): a header ``time,elevation``
and one row per sample, time [s] uniformly spaced and increasing, elevation [m] at the wave
reference point; ``#`` lines are comments.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import os

import numpy as np

from riser_cli.case.errors import Problem
from riser_cli.case.rao_files import guess_format, read_rao_file
from riser_cli.case.yamlio import Marks
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.model.environment import Spreading, Waves
from riser_cli.model.vessel import RAO_DOFS, HarmonicComponent, HarmonicMotion, RaoMotion, RaoTable
from riser_cli.numerics import wave_record
from riser_cli.physics import sea_state
from riser_cli.physics.vessel_motion import heading_gap

_DEG = math.pi / 180.0
_ROTATIONS = ("roll", "pitch", "yaw")
#: A spectrum may put this fraction of its energy outside the RAO periods without a warning.
RAO_ENERGY_TOLERANCE = 1.0e-3
#: Wave record files larger than this are refused unread [bytes].
MAX_RECORD_FILE_BYTES = 50_000_000
#: Wave types a multi-directional sea (a list of wave blocks) may combine.
_PARTITION_TYPES = ("jonswap", "pierson_moskowitz", "spectrum_table")
#: Fewest samples of a wave record.
MIN_RECORD_SAMPLES = 16
#: Keys of ``environment.waves`` a record does not use (those without a schema default, which
#: the resolved case holds only when the user wrote them).
_NOT_FOR_RECORDS = ("height", "period", "gamma", "spectrum")


def _raos(doc: dict) -> dict | None:
    motion = doc.get("vessel", {}).get("motion")
    if isinstance(motion, dict) and motion.get("type") == "rao":
        return motion.get("raos")
    return None


def _rao_file_path(name: str, case_file: str) -> str:
    if os.path.isabs(name):
        return name
    base = os.path.dirname(case_file) if case_file and not case_file.startswith("<") else ""
    return os.path.join(base, name)


def read_rao_csv(path: str) -> tuple[list[dict], list[Problem]]:
    """Inline heading tables of an RAO CSV file, and the problems found (file and line).

    Memoised on the file's path, modification time and size (a copy is returned each time).
    """
    return read_rao_file(path, "csv", {})


def expand_rao_file(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Replace ``raos.file`` by the inline tables it holds (in place)."""
    raos = _raos(doc)
    if raos is None:
        return []
    path = ("vessel", "motion", "raos")
    has_file, has_inline = "file" in raos, "headings" in raos
    if has_file + has_inline + ("hull" in raos) != 1:
        return [
            Problem(
                "give one source of RAOs (a file, inline headings or a hull), not both"
                if has_file or has_inline
                else "the RAOs need a file, inline headings or a hull",
                path=path,
                line=marks.line(path),
                hint="raos: {file: raos.csv}, raos: {headings: [...]} or raos: {hull: {box: ...}}",
                file=filename,
            )
        ]
    if "hull" in raos:
        # computed with Capytaine once, then read from the cache (issue 18)
        from riser_cli.case.hydro_cache import hull_raos

        tables, cached, problems = hull_raos(raos, doc["environment"], filename, path + ("hull",))
        problems = [
            dataclasses.replace(
                p, line=p.line or marks.line(path + ("hull",)), file=p.file or filename
            )
            for p in problems
        ]
        raos.pop("hull")
        raos.pop("cache", None)
        raos["headings"] = tables
        raos["from_file"] = cached
        return problems
    if not has_file:
        return []
    name = raos.pop("file")
    fmt = raos.get("format") or guess_format(name)
    if fmt is None:
        where = path + ("file",)
        return [
            Problem(
                f"cannot tell the format of the RAO file {name!r} from its suffix",
                path=where,
                line=marks.line(where),
                hint="add format: wamit | orcaflex | netcdf | csv",
                file=filename,
            )
        ]
    # the NetCDF reader takes the whole block (the vessel's mass properties sit beside file)
    options = raos if fmt == "netcdf" else raos.get(fmt) or {}
    tables, problems = read_rao_file(_rao_file_path(name, filename), fmt, options)
    # a file's RAO origin (OrcaFlex's RAOOrigin) becomes raos.origin, once
    origins = [t.pop("origin") for t in tables if "origin" in t]
    if origins:
        if "origin" in raos and not np.allclose(raos["origin"], origins[0]):
            where = path + ("origin",)
            problems.append(
                Problem(
                    f"raos.origin {raos['origin']} differs from the file's RAO origin {origins[0]}",
                    path=where,
                    line=marks.line(where),
                    hint="remove raos.origin: the file gives it",
                    file=filename,
                )
            )
        raos["origin"] = origins[0]
    raos["headings"] = tables
    raos["from_file"] = name
    return problems


def _wave_record(doc: dict) -> dict | None:
    waves = doc.get("environment", {}).get("waves")
    if isinstance(waves, dict) and waves.get("type") == "record":
        return waves
    return None


def read_wave_record_csv(path: str) -> tuple[dict | None, list[Problem]]:
    """``{"time": [...], "elevation": [...]}`` of a wave record CSV file, and the problems found."""
    if not os.path.isfile(path):
        return None, [
            Problem(
                "no such wave record file", file=path, hint="the path is relative to the case file"
            )
        ]
    if os.path.getsize(path) > MAX_RECORD_FILE_BYTES:
        return None, [
            Problem(
                f"the wave record file is larger than {MAX_RECORD_FILE_BYTES:,} bytes", file=path
            )
        ]
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except (OSError, UnicodeDecodeError) as exc:
        return None, [Problem(f"cannot read the wave record file: {exc}", file=path)]
    rows = [
        (number, line)
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not rows:
        return None, [Problem("the wave record file has no header and no rows", file=path)]
    header_line, header_text = rows[0]
    header = [name.strip().lower() for name in next(csv.reader(io.StringIO(header_text)))]
    if sorted(header) != ["elevation", "time"]:
        return None, [
            Problem(
                f"wave record header: {', '.join(header) or 'empty'}",
                file=path,
                line=header_line,
                hint="the header is time,elevation (time [s], elevation [m])",
            )
        ]
    i_t, i_e = header.index("time"), header.index("elevation")
    times: list[float] = []
    elevations: list[float] = []
    problems: list[Problem] = []
    for number, line in rows[1:]:
        cells = next(csv.reader(io.StringIO(line)))
        if len(cells) != 2:
            problems.append(
                Problem(f"{len(cells)} values, the header has 2", file=path, line=number)
            )
            continue
        try:
            t, e = float(cells[i_t]), float(cells[i_e])
        except ValueError:
            problems.append(Problem("a value is not a number", file=path, line=number))
            continue
        if not (math.isfinite(t) and math.isfinite(e)):
            problems.append(Problem("a value is not finite", file=path, line=number))
            continue
        times.append(t)
        elevations.append(e)
        if len(problems) > 20:
            break
    return {"time": times, "elevation": elevations}, problems


def expand_wave_record(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Replace ``environment.waves.file`` of a wave record by the samples it holds (in place)."""
    waves = _wave_record(doc)
    if waves is None:
        return []
    path = ("environment", "waves")
    has_file, has_inline = "file" in waves, "record" in waves
    if has_file == has_inline:
        return [
            Problem(
                "give the wave record either as a file or inline, not both"
                if has_file
                else "a wave record needs a file or an inline record",
                path=path,
                line=marks.line(path),
                hint="waves: {type: record, file: waves.csv} or record: {time: [...], elevation: [...]}",
                file=filename,
            )
        ]
    if not has_file:
        return []
    name = waves.pop("file")
    record, problems = read_wave_record_csv(_rao_file_path(name, filename))
    if record is not None and not problems:
        waves["record"] = record
        waves["from_file"] = name
    return problems


def _record_problems(waves: dict) -> list[tuple[str, tuple, str]]:
    """(message, path below environment.waves, hint) of an inline wave record."""
    out: list[tuple[str, tuple, str]] = []
    record = waves.get("record") or {}
    times, elevations = record.get("time", []), record.get("elevation", [])
    where = waves.get("from_file")
    origin = f" (from {where})" if where else ""
    if len(times) != len(elevations):
        out.append(
            (
                f"the record has {len(times)} times and {len(elevations)} elevations{origin}",
                ("record",),
                "",
            )
        )
        return out
    if len(times) < MIN_RECORD_SAMPLES:
        out.append(
            (
                f"the record has {len(times)} samples{origin}; at least {MIN_RECORD_SAMPLES} are needed",
                ("record", "time"),
                "",
            )
        )
        return out
    try:
        wave_record.uniform_step(np.asarray(times, dtype=float))
    except ValueError as exc:
        out.append(
            (
                f"{exc}{origin}",
                ("record", "time"),
                "resample the record to a constant time step before use",
            )
        )
    if np.ptp(np.asarray(elevations, dtype=float)) <= 0.0:
        out.append((f"the record's elevation is constant{origin}", ("record", "elevation"), ""))
    return out


def sea_problems(doc: dict, marks: Marks, filename: str) -> list[Problem]:
    """Cross-field problems of the waves and the vessel motion (after the RAO file is read)."""
    out: list[Problem] = []

    def add(message: str, path: tuple, hint: str = "") -> None:
        out.append(Problem(message, path=path, line=marks.line(path), hint=hint, file=filename))

    raw = doc["environment"].get("waves")
    blocks: list[tuple[tuple, dict]] = []
    if isinstance(raw, list):
        blocks = [(("environment", "waves", i), block) for i, block in enumerate(raw)]
        for here, block in blocks:
            if block["type"] not in _PARTITION_TYPES:
                add(
                    f"a multi-directional sea combines spectra; a {block['type']} wave cannot be "
                    "one of its partitions",
                    here + ("type",),
                    "give each partition as jonswap, pierson_moskowitz or spectrum_table",
                )
    elif raw:
        blocks = [(("environment", "waves"), raw)]
    for base, waves in blocks:
        if "spreading" in waves and waves["type"] not in _PARTITION_TYPES:
            add(
                f"a {waves['type']} wave cannot be spread over directions",
                base + ("spreading",),
                "spreading applies to a spectrum (jonswap, pierson_moskowitz, spectrum_table); "
                "remove it",
            )
        spread = waves.get("spreading") or {}
        other = {"cos2s": "n", "cosn": "s"}.get(spread.get("type", ""))
        if other is not None and other in spread:
            add(
                f"spreading.{other} does not belong to {spread['type']} spreading",
                base + ("spreading", other),
                "cos2s takes s, cosn takes n",
            )
        if "seed" in spread and spread.get("discretisation", "equal_energy") != "random":
            add(
                "spreading.seed is used only by discretisation: random",
                base + ("spreading", "seed"),
                "remove it, or set discretisation: random",
            )
        if "period_range" in waves:
            short, long_ = waves["period_range"]
            if not short < long_:
                add(
                    "period_range must be [shortest, longest] with shortest < longest",
                    base + ("period_range",),
                )
        if waves["type"] == "record" and "record" in waves:
            for message, below, hint in _record_problems(waves):
                add(message, base + below, hint)
        if waves["type"] == "spectrum_table":
            points = waves["spectrum"]["points"]
            freqs = [row[0] for row in points]
            if any(b <= a for a, b in zip(freqs, freqs[1:], strict=False)):
                add("spectrum frequencies must increase row by row", base + ("spectrum", "points"))
            if all(row[1] <= 0.0 for row in points):
                add("the spectrum table holds no energy", base + ("spectrum", "points"))
    raos = _raos(doc)
    if raos is not None:
        base = ("vessel", "motion", "raos", "headings")
        reference = None
        seen: list[float] = []
        if not raos.get("headings"):
            add("the RAO table has no headings", ("vessel", "motion", "raos"))
        for index, table in enumerate(raos.get("headings", [])):
            here = base + (index,)
            periods = table["periods"]
            if any(b <= a for a, b in zip(periods, periods[1:], strict=False)):
                add("RAO periods must increase", here + ("periods",))
            for dof in RAO_DOFS:
                entry = table.get(dof)
                if entry is None:
                    continue
                for key in ("amplitude", "phase"):
                    values = entry.get(key)
                    if values is not None and len(values) != len(periods):
                        add(
                            f"{dof} {key} has {len(values)} values for {len(periods)} periods",
                            here + (dof, key),
                        )
            heading = table["heading"] % 360.0
            if any(math.isclose(heading, h, abs_tol=1e-9) for h in seen):
                add(f"heading {table['heading']:g} deg appears twice", here + ("heading",))
            seen.append(heading)
            if reference is None:
                reference = periods
            elif len(periods) != len(reference) or not np.allclose(periods, reference, rtol=1e-9):
                add(
                    f"heading {table['heading']:g} deg lists other periods than the first heading",
                    here + ("periods",),
                    "every heading must list the same periods (interpolate them before)",
                )
    return out


def build_spreading(spread: dict) -> Spreading:
    """Spreading model from the resolved ``spreading`` dict (angles in degrees)."""
    kind = spread["type"]
    return Spreading(
        type=kind,
        exponent=float(spread["s"] if kind == "cos2s" else spread["n"]),
        directions=int(spread.get("directions", 9)),
        discretisation=spread.get("discretisation", "equal_energy"),
        seed=None if spread.get("seed") is None else int(spread["seed"]),
        max_angle=None if spread.get("max_angle") is None else float(spread["max_angle"]) * _DEG,
        frequencies=spread.get("frequencies", "distinct"),
    )


def build_waves(w: dict | list) -> Waves:
    """Waves model from the resolved ``environment.waves`` dict (angles in degrees), or a
    combined sea from a list of them (:class:`~riser_cli.model.environment.Waves`,
    ``partitions``: Hs the root sum of squares, Tp and heading of the largest partition)."""
    if isinstance(w, list):
        partitions = tuple(build_waves(block) for block in w)
        main = max(partitions, key=lambda p: p.height)
        return Waves(
            type="combined",
            height=math.sqrt(sum(p.height**2 for p in partitions)),
            period=main.period,
            heading=main.heading,
            components=sum(p.components for p in partitions),
            seed=main.seed,
            partitions=partitions,
        )
    frequencies: tuple[float, ...] = ()
    densities: tuple[float, ...] = ()
    record_time: tuple[float, ...] = ()
    record_elevation: tuple[float, ...] = ()
    height, period = w.get("height"), w.get("period")
    if w["type"] == "record":
        record_time = tuple(float(v) for v in w["record"]["time"])
        record_elevation = tuple(float(v) for v in w["record"]["elevation"])
        dt = wave_record.uniform_step(np.asarray(record_time))
        omega, amplitude, _, _ = wave_record.record_components(record_elevation, dt)
        height = 4.0 * float(np.std(record_elevation))
        m0, m1 = float(np.sum(amplitude**2)), float(np.sum(amplitude**2 * omega))
        period = 2.0 * math.pi * m0 / m1 if m1 > 0.0 else math.inf
    if w["type"] == "spectrum_table":
        table = w["spectrum"]
        scale = 2.0 * math.pi if table.get("frequency_unit", "rad/s") == "Hz" else 1.0
        # S(f) df = S(w) dw with w = 2 pi f: S(w) = S(f) / (2 pi)
        frequencies = tuple(row[0] * scale for row in table["points"])
        densities = tuple(row[1] / scale for row in table["points"])
        height, period = sea_state.table_height_and_period(frequencies, densities)
    if height is None or period is None:
        # the schema requires both for regular and parametric-spectrum waves
        raise ValueError(f"{w['type']} waves need a height and a period")
    period_range = tuple(w["period_range"]) if "period_range" in w else None
    return Waves(
        type=w["type"],
        height=height,
        period=period,
        heading=w.get("heading", 0.0) * _DEG,
        gamma=w.get("gamma"),
        components=int(w.get("components", 200)),
        seed=int(w.get("seed", 1)),
        discretisation=w.get("discretisation", "equal_energy"),
        period_range=period_range,
        table_frequencies=frequencies,
        table_densities=densities,
        record_time=record_time,
        record_elevation=record_elevation,
        record_source=w.get("from_file", "inline") if w["type"] == "record" else "",
        record_taper=w.get("taper") if w["type"] == "record" else None,
        spreading=build_spreading(w["spreading"]) if w.get("spreading") else None,
    )


def build_rao_table(raos: dict) -> RaoTable:
    """RAO table (SI, radians, headings sorted) from the resolved inline tables."""
    tables = sorted(raos["headings"], key=lambda t: t["heading"] % 360.0)
    periods = np.asarray(tables[0]["periods"], dtype=float)
    amplitudes = np.zeros((len(tables), periods.size, 6))
    phases = np.zeros_like(amplitudes)
    for i, table in enumerate(tables):
        for j, dof in enumerate(RAO_DOFS):
            entry = table.get(dof)
            if entry is None:
                continue
            scale = _DEG if dof in _ROTATIONS else 1.0
            amplitudes[i, :, j] = np.asarray(entry["amplitude"], dtype=float) * scale
            if entry.get("phase") is not None:
                phases[i, :, j] = np.asarray(entry["phase"], dtype=float) * _DEG
    return RaoTable(
        headings=np.array([(t["heading"] % 360.0) * _DEG for t in tables]),
        periods=periods,
        amplitudes=amplitudes,
        phases=phases,
        source=raos.get("from_file", "inline"),
    )


def build_motion(m: dict) -> HarmonicMotion | RaoMotion:
    """Top motion model from the resolved ``vessel.motion`` dict."""
    if m.get("type") == "rao":
        # the lever arm from the RAO reference point: hang_off and raos.origin are in the
        # same vessel axes (origin default 0: hang_off relative to the RAO origin)
        origin = m["raos"].get("origin", (0.0, 0.0, 0.0))
        hang_off = tuple(
            float(v) - float(o)
            for v, o in zip(m.get("hang_off", (0.0, 0.0, 0.0)), origin, strict=True)
        )
        return RaoMotion(raos=build_rao_table(m["raos"]), hang_off=hang_off)  # type: ignore[arg-type]

    def component(key: str) -> HarmonicComponent:
        if key not in m:
            return HarmonicComponent()
        return HarmonicComponent(m[key]["amplitude"], m[key].get("phase", 0.0) * _DEG)

    return HarmonicMotion(
        period=m.get("period"),
        surge=component("surge"),
        sway=component("sway"),
        heave=component("heave"),
    )


def _sea_headings(waves: Waves) -> list[float]:
    """Directions [rad] of a sea for the RAO coverage warning: each partition's heading, and for
    a spread one its equal-energy directions (random directions have the same spread)."""
    from riser_cli.numerics.spreading import discretise_directions

    out = []
    for part in waves.partitions if waves.type == "combined" else (waves,):
        spread = part.spreading
        if spread is None or spread.directions <= 1:
            out.append(part.heading)
            continue
        offsets = discretise_directions(
            spread.type, spread.exponent, int(spread.directions), "equal_energy", spread.max_angle
        )
        out.extend(float(part.heading + o) for o in offsets)
    return out


def consistency_warnings(case: Case, doc: dict) -> list[Diagnostic]:
    """``waves:`` / ``vessel:`` consistency: RAOs that do not cover the sea state, unused keys."""
    out: list[Diagnostic] = []
    waves = case.environment.waves
    motion = case.vessel.motion
    raw_waves = doc["environment"].get("waves") or {}
    if waves is not None and waves.type == "spectrum_table":
        for key in ("height", "period", "gamma"):
            if key in raw_waves:
                out.append(
                    Diagnostic(
                        "unused-key",
                        f"environment.waves.{key} is ignored for a spectrum table",
                        "The table's own Hs = 4 sqrt(m0) and peak period are used; remove the key.",
                    )
                )
    if waves is not None and waves.type != "record":
        for key in ("file", "record", "taper"):
            if key in raw_waves:
                out.append(
                    Diagnostic(
                        "unused-key",
                        f"environment.waves.{key} is ignored for {waves.type} waves",
                        "It belongs to a wave record (type: record); remove the key.",
                    )
                )
    if waves is not None and waves.type == "record":
        for key in _NOT_FOR_RECORDS:
            if key in raw_waves:
                out.append(
                    Diagnostic(
                        "unused-key",
                        f"environment.waves.{key} is ignored for a wave record",
                        "The record's own elevations make the sea; remove the key.",
                    )
                )
    raw_motion = doc.get("vessel", {}).get("motion") or {}
    if isinstance(motion, RaoMotion):
        for key in ("period", "surge", "sway", "heave"):
            if key in raw_motion:
                out.append(
                    Diagnostic(
                        "unused-key",
                        f"vessel.motion.{key} is ignored for RAO motion",
                        "Remove it, or use type: harmonic.",
                    )
                )
    elif isinstance(motion, HarmonicMotion):
        for key in ("hang_off", "raos"):
            if key in raw_motion:
                out.append(
                    Diagnostic(
                        "unused-key",
                        f"vessel.motion.{key} is ignored for harmonic motion",
                        "Remove it, or use type: rao.",
                    )
                )
    if not isinstance(motion, RaoMotion) or waves is None:
        return out
    table = motion.raos
    t_lo, t_hi = float(table.periods[0]), float(table.periods[-1])
    if waves.type == "regular":
        if not (t_lo - 1e-9 <= waves.period <= t_hi + 1e-9):
            out.append(
                Diagnostic(
                    "rao-period-outside-table",
                    f"the regular wave period {waves.period:.4g} s lies outside the RAO table "
                    f"({t_lo:.4g} s to {t_hi:.4g} s)",
                    "This warning appears because the RAOs are not defined there and the "
                    "nearest tabulated period is used; extend the RAO table.",
                )
            )
    else:
        grid, density = sea_state.spectrum_grid(waves)
        periods = 2.0 * math.pi / grid
        outside = (periods < t_lo * (1 - 1e-9)) | (periods > t_hi * (1 + 1e-9))
        total = float(np.sum(density))
        fraction = float(np.sum(density[outside])) / total if total > 0 else 0.0
        if fraction > RAO_ENERGY_TOLERANCE:
            out.append(
                Diagnostic(
                    "rao-spectrum-outside-table",
                    f"{100 * fraction:.2g} % of the wave energy lies at periods outside the RAO "
                    f"table ({t_lo:.4g} s to {t_hi:.4g} s)",
                    "This warning appears because the RAOs are not defined there and the "
                    "nearest tabulated period is used; extend the RAO table or set "
                    "waves.period_range.",
                )
            )
    # every direction of the sea: each partition's heading, spread over its directions
    uncovered = []
    for heading in _sea_headings(waves):
        gap = heading_gap(table.headings, heading)
        near = float(np.min(np.abs((table.headings - heading + math.pi) % (2 * math.pi) - math.pi)))
        if near > _DEG * 1e-6 and gap > math.pi / 2 + 1e-12:
            uncovered.append((heading, gap))
    if uncovered:
        heading, gap = max(uncovered, key=lambda item: item[1])
        where = (
            "the table has one heading"
            if table.headings.size == 1
            else f"the table headings around it are {math.degrees(gap):.0f} deg apart"
        )
        what = (
            f"the wave heading {math.degrees(heading):.4g} deg"
            if len(uncovered) == 1 and not waves.is_short_crested
            else f"{len(uncovered)} wave directions of the sea (the widest gap at "
            f"{math.degrees(heading) % 360:.4g} deg)"
        )
        out.append(
            Diagnostic(
                "rao-heading-coverage",
                f"{what} {'is' if what.startswith('the') else 'are'} not in the RAO table and "
                f"{where}",
                "This warning appears because the RAOs are interpolated over a wide heading "
                "interval (or used for every heading); add RAOs for the wave directions (a "
                "spread sea's reach the spread's width either side of its heading).",
            )
        )
    return out
