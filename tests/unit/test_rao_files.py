"""RAO files from WAMIT (.4) and OrcaFlex (vessel type text data): read, converted once to the
project's conventions, and equal to the same RAOs written as the project's CSV.

Each test writes its file from the published layout of the format (WAMIT User Manual section
5.2 and equations 3.1-3.2; OrcaFlex help "Vessel types: Displacement RAOs" and "Conventions")
with the *source's* conventions applied by hand, independently of the reader: WAMIT phases are
leads and rotations nondimensional by ULEN, OrcaFlex rotations may be radians, phases leads in
radians, periods as frequencies. The comparison is with the CSV model (RaoTable) and with the
top motion of the same case in a random sea between the two headings (interpolated).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from riser_cli.case import CaseError, load_case
from riser_cli.case.rao_files import read_rao_file
from riser_cli.model.vessel import RAO_DOFS
from riser_cli.physics.sea_state import wave_components
from riser_cli.physics.vessel_motion import top_motion

PERIODS = (5.0, 8.0, 12.0, 20.0)
HEADINGS = (0.0, 150.0)
#: The reference RAOs: (heading, period index, dof) -> (amplitude [m/m or deg/m], lag [deg]).
REFERENCE = {
    (h, i, dof): (
        0.05 + 0.1 * (i + 1) * (j + 1) * (1.0 + h / 300.0),
        ((-170.0 + 37.0 * i + 23.0 * j + 0.3 * h + 180.0) % 360.0) - 180.0,
    )
    for h in HEADINGS
    for i in range(len(PERIODS))
    for j, dof in enumerate(RAO_DOFS)
}
ROTATIONS = ("roll", "pitch", "yaw")
ULEN = 40.0


def _csv() -> str:
    header = ["heading", "period"] + [f"{d}_{p}" for d in RAO_DOFS for p in ("amplitude", "phase")]
    lines = ["# reference RAOs", ",".join(header)]
    for h in HEADINGS:
        for i, period in enumerate(PERIODS):
            cells = [f"{h:g}", f"{period:g}"]
            for dof in RAO_DOFS:
                amplitude, lag = REFERENCE[(h, i, dof)]
                cells += [repr(amplitude), repr(lag)]
            lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


def _wamit(frequency: bool = False, drop_column: int | None = None) -> str:
    """A .4 file: per period, heading and mode ``PER BETA I Mod Pha Re Im`` (Pha a lead [deg];
    rotations nondimensionalised by A/ULEN)."""
    lines = []
    for i, period in reversed(list(enumerate(PERIODS))):  # WAMIT writes in input order
        for h in HEADINGS:
            for j, dof in enumerate(RAO_DOFS):
                amplitude, lag = REFERENCE[(h, i, dof)]
                modulus = math.radians(amplitude) * ULEN if dof in ROTATIONS else amplitude
                lead = -lag
                re, im = (
                    modulus * math.cos(math.radians(lead)),
                    modulus * math.sin(math.radians(lead)),
                )
                per = 2.0 * math.pi / period if frequency else period
                cells = [f"{per:14.7E}", f"{h:14.7E}", f"{j + 1:6d}"] + [
                    f"{v:14.7E}" for v in (modulus, lead, re, im)
                ]
                if drop_column is not None and (i, h, j) == (1, HEADINGS[1], 2):
                    del cells[drop_column]
                lines.append(" ".join(cells))
    return "\n".join(lines) + "\n"


def _orcaflex(origin=(5.0, 0.0, -2.0), symmetry="None", headings=HEADINGS) -> str:
    """An OrcaFlex model's text data with two vessel types, the second with two draughts; the
    RAOs of 'Semi' / 'Operating' in frequency (rad/s), rotations in radians, phases leads in
    radians relative to the crest, and a row at infinite frequency."""
    columns = ["RAOPeriodOrFrequency"] + [
        f"RAO{d.capitalize()}{p}" for d in RAO_DOFS for p in ("Amp", "Phase")
    ]
    raos = []
    for h in headings:
        rows = []
        for i, period in enumerate(PERIODS):
            row = [2.0 * math.pi / period]
            for dof in RAO_DOFS:
                amplitude, lag = REFERENCE[(h, i, dof)]
                row += [math.radians(amplitude) if dof in ROTATIONS else amplitude]
                row += [math.radians(-lag)]
            rows.append(row)
        # OrcaFlex's infinite-frequency row (zero period): a limit, not a wave, to be skipped
        rows.append([math.inf] + [0.0] * 12)
        raos.append({"RAODirection": h, ", ".join(columns): rows})
    dummy = {"RAOOrigin": [0, 0, 0], "PhaseOrigin": [None, None, None], "RAOs": raos[:1]}
    doc = {
        "General": {"UnitsSystem": "SI"},
        "VesselTypes": [
            {"Name": "Barge", "Draughts": [{"Name": "Draught1", "DisplacementRAOs": dummy}]},
            {
                "Name": "Semi",
                "WavesReferredToBy": "frequency (rad/s)",
                "RAOResponseUnits": "radians",
                "RAOWaveUnit": "amplitude",
                "RAOPhaseConvention": "leads",
                "RAOPhaseUnitsConvention": "radians",
                "RAOPhaseRelativeToConvention": "crest",
                "SurgePositive": "forward",
                "SwayPositive": "port",
                "HeavePositive": "up",
                "RollPositiveStarboard": "down",
                "PitchPositiveBow": "down",
                "YawPositiveBow": "port",
                "Symmetry": symmetry,
                "Draughts": [
                    {"Name": "Transit", "DisplacementRAOs": dummy},
                    {
                        "Name": "Operating",
                        "DisplacementRAOs": {
                            "RAOOrigin": list(origin),
                            "PhaseOrigin": [None, None, None],
                            "RAOs": raos,
                        },
                    },
                ],
            },
        ],
    }
    return "%YAML 1.1\n# Type: Model\n---\n" + yaml.safe_dump(doc, sort_keys=False)


def _case(minimal, raos, hang_off=(10.0, 0.0, -5.0)):
    minimal["environment"]["waves"] = {
        "type": "jonswap",
        "height": 4.0,
        "period": 10.0,
        "heading": 40.0,
        "period_range": [5.0, 20.0],
    }
    minimal["vessel"] = {"motion": {"type": "rao", "hang_off": list(hang_off), "raos": raos}}
    return minimal


def _load(minimal, write_case, tmp_path, name, text, raos, hang_off=(10.0, 0.0, -5.0)):
    (tmp_path / name).write_text(text)
    return load_case(write_case(_case(minimal, {"file": name, **raos}, hang_off), name + ".yaml"))


def _same_motion(a, b) -> None:
    """Equal RAO tables and equal top motion (translation, slope) in the case's sea."""
    ta, tb = a.case.vessel.motion.raos, b.case.vessel.motion.raos
    assert np.allclose(ta.headings, tb.headings) and np.allclose(ta.periods, tb.periods)
    assert np.allclose(ta.amplitudes, tb.amplitudes, rtol=1e-6, atol=1e-12)
    gap = (ta.phases - tb.phases + math.pi) % (2 * math.pi) - math.pi
    assert np.abs(gap).max() < 1e-6
    assert a.case.vessel.motion.hang_off == pytest.approx(b.case.vessel.motion.hang_off)
    components = wave_components(a.case.environment.waves, a.case.environment)
    ma = top_motion(a.case.vessel, components, components.omega)
    mb = top_motion(b.case.vessel, components, components.omega)
    assert np.abs(ma.translation).max() > 0.01
    assert np.allclose(ma.translation, mb.translation, rtol=1e-6, atol=1e-9)
    assert np.allclose(ma.slope, mb.slope, rtol=1e-6, atol=1e-12)


@pytest.fixture
def from_csv(minimal, write_case, tmp_path):
    import copy

    return _load(copy.deepcopy(minimal), write_case, tmp_path, "raos.csv", _csv(), {})


@pytest.mark.parametrize("frequency", [False, True], ids=["period", "frequency"])
def test_wamit_file_equals_the_csv(minimal, write_case, tmp_path, from_csv, frequency):
    """A .4 file (suffix -> wamit) with ULEN 40 m, leads, periods in reverse order (and as
    radian frequencies with period_kind) builds the CSV's model and the same top motion."""
    options = {"wamit": {"length_scale": ULEN}}
    if frequency:
        options["wamit"]["period_kind"] = "frequency"
    loaded = _load(minimal, write_case, tmp_path, "vessel.4", _wamit(frequency), options)
    assert loaded.resolved["vessel"]["motion"]["raos"]["from_file"] == "vessel.4"
    _same_motion(loaded, from_csv)


def test_wamit_lead_is_the_projects_lag(tmp_path):
    """Property of the phase convention: WAMIT's motion Re((Re + i Im) e^{i w t}) (eq. 3.1,
    from the Re/Im columns) equals the project's a |R| cos(w t - phi) of the converted table,
    at every time, for leads all around the circle."""
    rng = np.random.default_rng(18)
    t = np.linspace(0.0, 10.0, 41)
    omega = 2.0 * math.pi / 10.0
    for lead in rng.uniform(-180.0, 180.0, 8):
        modulus = float(rng.uniform(0.1, 2.0))
        re, im = modulus * math.cos(math.radians(lead)), modulus * math.sin(math.radians(lead))
        path = tmp_path / f"lead{lead:.3f}.4"
        path.write_text(f"10.0 0.0 3 {modulus} {lead} {re} {im}\n")
        tables, problems = read_rao_file(str(path), "wamit", {})
        assert not problems
        heave = tables[0]["heave"]
        ours = heave["amplitude"][0] * np.cos(omega * t - math.radians(heave["phase"][0]))
        wamit = np.real((re + 1j * im) * np.exp(1j * omega * t))
        assert np.allclose(ours, wamit, atol=1e-12)


def test_orcaflex_vessel_type_equals_the_csv(minimal, write_case, tmp_path, from_csv):
    """The OrcaFlex draught 'Operating' of vessel type 'Semi' (frequencies, radians, leads)
    builds the CSV's model; its RAOOrigin (5, 0, -2) becomes raos.origin and the hang-off point
    given in vessel axes, (15, 0, -7), has the CSV case's lever arm (10, 0, -5)."""
    options = {"orcaflex": {"vessel_type": "Semi", "draught": "Operating"}}
    loaded = _load(
        minimal, write_case, tmp_path, "vessel.yml", _orcaflex(), options, (15.0, 0.0, -7.0)
    )
    raos = loaded.resolved["vessel"]["motion"]["raos"]
    assert raos["origin"] == [5.0, 0.0, -2.0] and raos["from_file"] == "vessel.yml"
    _same_motion(loaded, from_csv)


def test_wamit_symmetry_completes_the_headings(tmp_path):
    """wamit.symmetry xz_yz: headings 0 and 150 deg of a hull symmetric in both planes give
    0, 150, 180 (yz of 0), 210 (xz of 150), 30 (yz of 150) and 330 (yz of 210) deg; the
    fore-aft mirror of 150
    (30 deg) has surge, pitch and yaw reversed (180 deg) and the rest as they are; without
    the option only the file's headings."""
    path = tmp_path / "v.4"
    path.write_text(_wamit())
    plain, problems = read_rao_file(str(path), "wamit", {"length_scale": ULEN})
    assert not problems and sorted(t["heading"] % 360.0 for t in plain) == [0.0, 150.0]
    tables, problems = read_rao_file(
        str(path), "wamit", {"length_scale": ULEN, "symmetry": "xz_yz"}
    )
    assert not problems
    by_heading = {round(t["heading"] % 360.0, 9): t for t in tables}
    assert set(by_heading) == {0.0, 30.0, 150.0, 180.0, 210.0, 330.0}
    given, mirrored = by_heading[150.0], by_heading[30.0]
    for dof in RAO_DOFS:
        assert mirrored[dof]["amplitude"] == pytest.approx(given[dof]["amplitude"])
        flip = 180.0 if dof in ("surge", "pitch", "yaw") else 0.0
        gap = (np.array(mirrored[dof]["phase"]) - np.array(given[dof]["phase"]) - flip) % 360.0
        assert np.minimum(gap, 360.0 - gap).max() < 1e-9, dof


def test_orcaflex_symmetry_adds_the_mirrored_headings(tmp_path):
    """xz-plane symmetry: heading 150 gives 210 with sway, roll, yaw reversed (180 deg) and
    surge, heave, pitch as they are; heading 0 lies on the plane and is not repeated."""
    path = tmp_path / "v.yml"
    path.write_text(_orcaflex(symmetry="xz plane"))
    tables, problems = read_rao_file(str(path), "orcaflex", {"vessel_type": "Semi"})
    assert not problems
    # the first draught 'Transit' has heading 0 only; read the second
    tables, problems = read_rao_file(
        str(path), "orcaflex", {"vessel_type": "Semi", "draught": "Operating"}
    )
    by_heading = {t["heading"] % 360.0: t for t in tables}
    assert sorted(by_heading) == [0.0, 150.0, 210.0]
    given, mirrored = by_heading[150.0], by_heading[210.0]
    for dof in RAO_DOFS:
        assert mirrored[dof]["amplitude"] == pytest.approx(given[dof]["amplitude"])
        flip = 180.0 if dof in ("sway", "roll", "yaw") else 0.0
        gap = (np.array(mirrored[dof]["phase"]) - np.array(given[dof]["phase"]) - flip) % 360.0
        assert np.minimum(gap, 360.0 - gap).max() < 1e-9, dof


@pytest.mark.parametrize(
    "name, text, options, message, line",
    [
        ("v.4", _wamit(drop_column=5), {}, "missing columns: 6 values", 33),
        ("v.4", _wamit().replace(" 3 ", " 9 ", 1), {}, "mode I = 9", 3),
        ("v.yml", _orcaflex(), {"orcaflex": {"vessel_type": "Spar"}}, "no vessel type named", 7),
        (
            "v.yml",
            _orcaflex(),
            {"orcaflex": {"vessel_type": "Semi", "draught": "Survival"}},
            "no draught named 'Survival'",
            None,
        ),
        (
            "v.yml",
            _orcaflex().replace("RAOYawPhase", "RAOYawPhaze"),
            {"orcaflex": {"vessel_type": "Semi"}},
            "missing columns RAOYawPhase",
            None,
        ),
        (
            "v.yml",
            _orcaflex().replace("RAOPhaseConvention: leads", "RAOPhaseConvention: sideways"),
            {"orcaflex": {"vessel_type": "Semi"}},
            "RAOPhaseConvention: sideways is not supported",
            None,
        ),
        ("v.nc", "", {}, "the file is not NetCDF", None),
    ],
    ids=[
        "wamit-columns",
        "wamit-mode",
        "orcaflex-type",
        "orcaflex-draught",
        "orcaflex-columns",
        "orcaflex-convention",
        "netcdf",
    ],
)
def test_bad_rao_files_name_the_file_and_line(
    minimal, write_case, tmp_path, name, text, options, message, line
):
    with pytest.raises(CaseError) as info:
        _load(minimal, write_case, tmp_path, name, text, options)
    found = [p for p in info.value.problems if message in p.message]
    assert found, info.value
    assert found[0].file.endswith(name)
    if line is not None:
        assert found[0].line == line, found[0]
    else:
        assert found[0].line is not None or name.endswith(".nc")


def test_unknown_suffix_asks_for_the_format(minimal, write_case, tmp_path):
    """A file whose suffix names no format is an error at raos.file, with its line; giving
    ``format`` reads it."""
    with pytest.raises(CaseError) as info:
        _load(minimal, write_case, tmp_path, "vessel.out", _wamit(), {})
    problem = next(p for p in info.value.problems if "cannot tell the format" in p.message)
    assert problem.path == ("vessel", "motion", "raos", "file") and problem.line is not None
    assert "format" in problem.hint
    loaded = _load(
        minimal, write_case, tmp_path, "vessel.out", _wamit(), {"format": "wamit"}, (10, 0, -5)
    )
    assert loaded.case.vessel.motion.raos.headings.size == 2
