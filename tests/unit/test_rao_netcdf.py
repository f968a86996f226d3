"""NetCDF (Capytaine/xarray layout) RAO files, the 6x6 RAO kernel and the hull-RAO cache.

The NetCDF3 files here are written by the test with ``scipy.io.netcdf_file`` in the layout
Capytaine's ``save_dataset_as_netcdf`` writes (complex values split along a ``complex``
dimension ``re``/``im``, DOF names as character arrays), so the default run needs no
Capytaine; the files Capytaine itself produces are read in
tests/verification/test_capytaine_raos.py (slow, the ``hydro`` extra).
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from scipy.io import netcdf_file

from riser_cli.case import CaseError, hydro_cache, load_case
from riser_cli.case.rao_netcdf import read_rao_netcdf
from riser_cli.case.sea import read_rao_csv
from riser_cli.model.vessel import RAO_DOFS, RaoMotion
from riser_cli.numerics import rao as rao_kernel
from riser_cli.physics import hydrodynamics

DOFS = [d.capitalize() for d in RAO_DOFS]
PERIODS = np.array([5.0, 10.0, 20.0])
HEADINGS_DEG = np.array([0.0, 90.0, 180.0])


def _chars(strings):
    width = max(len(s) for s in strings)
    return np.array([[c.encode() for c in s.ljust(width, "\0")] for s in strings], dtype="S1")


def _write(path, variables, omega, directions, attrs=None):
    """A NetCDF3 file in Capytaine's layout: ``variables`` maps name -> (dims, array), complex
    arrays are split along ``complex``; ``omega`` in the order given (Capytaine sorts it
    increasing, which the reader must undo into increasing periods)."""
    with netcdf_file(path, "w", version=2) as out:
        out.createDimension("omega", len(omega))
        out.createDimension("wave_direction", len(directions))
        out.createDimension("radiating_dof", 6)
        out.createDimension("influenced_dof", 6)
        out.createDimension("complex", 2)
        out.createDimension("string5", 5)
        out.createDimension("string2", 2)
        for name, value in (attrs or {}).items():
            setattr(out, name, value)
        out.createVariable("omega", "d", ("omega",))[:] = omega
        out.createVariable("wave_direction", "d", ("wave_direction",))[:] = directions
        out.createVariable("radiating_dof", "c", ("radiating_dof", "string5"))[:] = _chars(DOFS)
        out.createVariable("influenced_dof", "c", ("influenced_dof", "string5"))[:] = _chars(DOFS)
        out.createVariable("complex", "c", ("complex", "string2"))[:] = _chars(["re", "im"])
        for name, (dims, data) in variables.items():
            data = np.asarray(data)
            if np.iscomplexobj(data):
                dims, data = ("complex",) + tuple(dims), np.stack([data.real, data.imag])
            out.createVariable(name, "d", dims)[:] = data


def _csv(path, periods, headings_deg, raos):
    """The same RAOs in the project's CSV: m/m, deg/m, phase lags in degrees (exp(-i w t):
    the lag is arg X)."""
    header = ["heading", "period"] + [f"{d}_{p}" for d in RAO_DOFS for p in ("amplitude", "phase")]
    lines = [",".join(header)]
    for j, h in enumerate(headings_deg):
        for i, T in enumerate(periods):
            row = [f"{h:.17g}", f"{T:.17g}"]
            for k, dof in enumerate(RAO_DOFS):
                x = raos[i, j, k]
                scale = 180.0 / math.pi if dof in ("roll", "pitch", "yaw") else 1.0
                row += [f"{abs(x) * scale:.17g}", f"{math.degrees(np.angle(x)):.17g}"]
            lines.append(",".join(row))
    path.write_text("\n".join(lines) + "\n")


def _assert_same_tables(a, b):
    assert [t["heading"] for t in a] == pytest.approx([t["heading"] for t in b])
    for ta, tb in zip(a, b, strict=True):
        assert ta["periods"] == pytest.approx(tb["periods"])
        for dof in RAO_DOFS:
            assert ta[dof]["amplitude"] == pytest.approx(tb[dof]["amplitude"], rel=1e-9, abs=1e-12)
            assert ta[dof]["phase"] == pytest.approx(tb[dof]["phase"], rel=1e-9, abs=1e-9)


def _some_raos():
    rng = np.random.default_rng(3)
    shape = (PERIODS.size, HEADINGS_DEG.size, 6)
    return rng.uniform(0.01, 1.0, shape) * np.exp(1j * rng.uniform(-3.0, 3.0, shape))


def test_rao_variable_reads_as_the_same_csv(tmp_path):
    """A dataset with the RAO variable, frequencies stored increasing (as Capytaine does): the
    reader gives the CSV's tables (periods increasing, headings in degrees, rotations in deg/m,
    phase lag = arg X of Capytaine's exp(-i w t))."""
    raos = _some_raos()
    omega = 2.0 * math.pi / PERIODS
    order = np.argsort(omega)
    _write(
        tmp_path / "raos.nc",
        {"RAO": (("omega", "wave_direction", "radiating_dof"), raos[order])},
        omega[order],
        np.radians(HEADINGS_DEG),
    )
    _csv(tmp_path / "raos.csv", PERIODS, HEADINGS_DEG, raos)
    from_nc, problems = read_rao_netcdf(str(tmp_path / "raos.nc"), {})
    assert problems == []
    from_csv, problems = read_rao_csv(str(tmp_path / "raos.csv"))
    assert problems == []
    _assert_same_tables(from_nc, from_csv)


def _heave_roll_system():
    """Coefficients of a system whose RAOs have a closed form: diagonal mass, added mass,
    damping and stiffness, excitation only in heave and roll."""
    m, a33, b33, c33 = 2.0e6, 1.0e6, 3.0e5, 1.5e7
    i44, a44, c44 = 4.0e8, 1.0e8, 2.5e8
    omega = 2.0 * math.pi / PERIODS
    n = omega.size
    added = np.zeros((n, 6, 6))
    damping = np.zeros((n, 6, 6))
    for k in range(6):
        added[:, k, k] = 1.0e5  # every DOF some added mass (no singular surge/sway/yaw rows)
        damping[:, k, k] = 1.0e3
    added[:, 2, 2], damping[:, 2, 2], added[:, 3, 3] = a33, b33, a44
    damping[:, 3, 3] = 0.0
    stiffness = np.diag([0.0, 0.0, c33, c44, 0.0, 0.0])
    force = np.zeros((n, HEADINGS_DEG.size, 6), dtype=complex)
    force[:, :, 2] = c33 * np.exp(0.3j)
    force[:, :, 3] = 1.0e7
    mass = np.diag([m, m, m, i44, i44, i44])
    return omega, mass, added, damping, stiffness, force, (m, a33, b33, c33, i44, a44, c44)


def test_coefficients_are_solved_with_the_closed_form_and_roll_damping(tmp_path):
    """Without RAO: added mass, damping, excitation and stiffness with the case's mass
    (mass, centre of gravity at the origin, radii of gyration) give heave X = F / (C -
    w^2 (m + A) - i w B) and, with 10 % of critical roll damping and no radiation roll
    damping, roll X = F / (C - w^2 (I + A) - i w 0.2 sqrt(C (I + A))) (single-DOF closed
    forms; A is constant, so w_n needs no iteration)."""
    omega, mass, added, damping, stiffness, force, consts = _heave_roll_system()
    m, a33, b33, c33, i44, a44, c44 = consts
    _write(
        tmp_path / "coeffs.nc",
        {
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), added),
            "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), damping),
            "excitation_force": (("omega", "wave_direction", "influenced_dof"), force),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), stiffness),
        },
        omega,
        np.radians(HEADINGS_DEG),
    )
    radius = math.sqrt(i44 / m)
    options = {"mass": m, "radii_of_gyration": [radius] * 3, "roll_damping": 0.1}
    tables, problems = read_rao_netcdf(str(tmp_path / "coeffs.nc"), options)
    assert problems == []
    w = omega
    heave = force[:, 0, 2] / (c33 - w**2 * (m + a33) - 1j * w * b33)
    b_roll = 0.1 * 2.0 * math.sqrt(c44 * (i44 + a44))
    roll = force[:, 0, 3] / (c44 - w**2 * (i44 + a44) - 1j * w * b_roll)
    table = tables[0]
    assert table["periods"] == pytest.approx(PERIODS.tolist())
    assert table["heave"]["amplitude"] == pytest.approx(np.abs(heave).tolist(), rel=1e-10)
    assert table["heave"]["phase"] == pytest.approx(np.degrees(np.angle(heave)).tolist())
    assert table["roll"]["amplitude"] == pytest.approx(np.degrees(np.abs(roll)).tolist())
    assert table["surge"]["amplitude"] == [0.0, 0.0, 0.0]
    # the file's own inertia_matrix is the default mass matrix
    _write(
        tmp_path / "with_inertia.nc",
        {
            "added_mass": (("omega", "influenced_dof", "radiating_dof"), added),
            "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), damping),
            "diffraction_force": (("omega", "wave_direction", "influenced_dof"), 0.25 * force),
            "Froude_Krylov_force": (("omega", "wave_direction", "influenced_dof"), 0.75 * force),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), stiffness),
            "inertia_matrix": (("influenced_dof", "radiating_dof"), mass),
        },
        omega,
        np.radians(HEADINGS_DEG),
    )
    own, problems = read_rao_netcdf(str(tmp_path / "with_inertia.nc"), {"roll_damping": 0.1})
    assert problems == []
    _assert_same_tables(own, tables)


def test_mass_matrix_of_an_offset_centre_of_gravity():
    """Newman's rigid-body mass matrix: the coupling m z_G between surge and pitch, and the
    parallel-axis term m z_G^2 in roll; symmetric."""
    M = rao_kernel.rigid_body_mass_matrix(1000.0, (0.0, 0.0, -2.0), (3.0, 4.0, 5.0))
    assert np.allclose(M, M.T)
    assert M[0, 4] == pytest.approx(-2000.0)  # surge force from pitch acceleration: m z_G
    assert M[1, 3] == pytest.approx(2000.0)
    assert M[3, 3] == pytest.approx(1000.0 * (9.0 + 4.0))


def test_case_reads_a_netcdf_rao_file(minimal, write_case, tmp_path):
    """``raos: {file: raos.nc}``: the loader reads the dataset (format from the suffix) and the
    model is that of the same RAOs in CSV."""
    raos = _some_raos()
    omega = 2.0 * math.pi / PERIODS
    _write(
        tmp_path / "raos.nc",
        {"RAO": (("omega", "wave_direction", "radiating_dof"), raos)},
        omega,
        np.radians(HEADINGS_DEG),
    )
    _csv(tmp_path / "raos.csv", PERIODS, HEADINGS_DEG, raos)
    minimal["environment"]["waves"] = {"type": "regular", "height": 4.0, "period": 10.0}
    minimal["vessel"] = {"motion": {"type": "rao", "raos": {"file": "raos.nc"}}}
    nc = load_case(write_case(minimal, "a.yaml")).case.vessel.motion
    minimal["vessel"] = {"motion": {"type": "rao", "raos": {"file": "raos.csv"}}}
    csv = load_case(write_case(minimal, "b.yaml")).case.vessel.motion
    assert isinstance(nc, RaoMotion) and isinstance(csv, RaoMotion)
    assert np.allclose(nc.raos.amplitudes, csv.raos.amplitudes, rtol=1e-12)
    assert np.allclose(nc.raos.phases, csv.raos.phases, atol=1e-12)


def test_bad_files_are_problems(tmp_path):
    """Not NetCDF, NetCDF4/HDF5 without an engine, a dataset lacking coefficients, a rotation
    centre away from the wave reference point: each a Problem naming the file, no exception."""
    (tmp_path / "text.nc").write_text("heading,period\n")
    _, problems = read_rao_netcdf(str(tmp_path / "text.nc"), {})
    assert problems and "not NetCDF" in problems[0].message
    (tmp_path / "h5.nc").write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 64)
    _, problems = read_rao_netcdf(str(tmp_path / "h5.nc"), {})
    assert problems and "riser-cli[hydro]" in problems[0].hint
    omega = 2.0 * math.pi / PERIODS
    added = np.zeros((3, 6, 6))
    _write(
        tmp_path / "short.nc",
        {"added_mass": (("omega", "influenced_dof", "radiating_dof"), added)},
        omega,
        [0.0],
    )
    _, problems = read_rao_netcdf(str(tmp_path / "short.nc"), {})
    assert problems and "radiation_damping" in problems[0].message
    assert problems[0].file.endswith("short.nc")


# --- the hull cache, without Capytaine --------------------------------------------------------


def _hull_case(minimal):
    minimal["environment"]["waves"] = {"type": "regular", "height": 2.0, "period": 10.0}
    minimal["vessel"] = {
        "motion": {
            "type": "rao",
            "raos": {
                "hull": {
                    "box": {"length": 20, "beam": 8, "draught": 2},
                    "mass": 328000,
                    "radii_of_gyration": [2.8, 5.0, 5.2],
                    "periods": [5, 10, 20],
                    "headings": [0, 90, 180],
                }
            },
        }
    }
    return minimal


def test_hull_without_capytaine_or_cache_is_a_problem(minimal, write_case, monkeypatch):
    """No cache and no Capytaine: a CaseError at raos.hull that says what to install."""
    monkeypatch.setattr(hydrodynamics, "capytaine_version", lambda: None)
    with pytest.raises(CaseError) as info:
        load_case(write_case(_hull_case(minimal)))
    text = str(info.value)
    assert "Capytaine is not installed" in text and "riser-cli[hydro]" in text
    assert "vessel.motion.raos.hull" in text


def test_hull_cache_is_read_without_a_bem_run(minimal, write_case, tmp_path, monkeypatch):
    """A cache file with the hull's key is read (no Capytaine call: the solver is replaced by
    one that fails); inputs that change the key miss it."""
    monkeypatch.setattr(hydrodynamics, "capytaine_version", lambda: None)

    def no_bem(*args, **kwargs):
        raise AssertionError("the BEM solver ran")

    monkeypatch.setattr(hydrodynamics, "compute_hydrodynamics", no_bem)
    doc = _hull_case(minimal)
    hull = doc["vessel"]["motion"]["raos"]["hull"]
    environment = {"water_density": 1025.0, "gravity": 9.80665, "water_depth": 100.0}
    key, _ = hydro_cache.hull_key(hull, environment, str(tmp_path / "case.yaml"))
    omega, mass, added, damping, stiffness, force, _ = _heave_roll_system()
    raos = rao_kernel.motion_raos(omega, mass, added, damping, stiffness, force)
    coefficients = hydrodynamics.HydroCoefficients(
        omega=omega,
        headings=np.radians(HEADINGS_DEG),
        added_mass=added,
        damping=damping,
        excitation=force,
        stiffness=stiffness,
        mass_matrix=mass,
        viscous_damping=np.zeros((6, 6)),
        raos=raos,
        panels=0,
        capytaine_version="test",
    )
    target = hydro_cache.cache_path({}, key, str(tmp_path / "case.yaml"))
    # the writer's own read sees its own file before it replaces the cache (so a process whose
    # cache path another process writes at the same time still gets its own hull's RAOs)
    seen = []

    def read(path):
        seen.append((path, os.path.exists(target)))
        return "answer"

    assert (
        hydro_cache.write_dataset(target, coefficients, {"riser_hull_key": key}, read) == "answer"
    )
    assert seen and seen[0][0] != target and seen[0][1] is False and os.path.isfile(target)
    loaded = load_case(write_case(doc, "case.yaml"))
    motion = loaded.case.vessel.motion
    assert isinstance(motion, RaoMotion)
    assert motion.raos.amplitudes[0, :, 2] == pytest.approx(np.abs(raos[:, 0, 2]))
    assert loaded.resolved["vessel"]["motion"]["raos"]["from_file"].startswith(".riser-cache")
    hull["mass"] = 330000  # another hull: another key, no cache, no Capytaine
    with pytest.raises(CaseError):
        load_case(write_case(doc, "case.yaml"))
