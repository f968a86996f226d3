"""Capytaine RAOs of a box barge (slow; needs the ``hydro`` extra: pip install riser-cli[hydro]).

CI installs the extra for the slow run and sets ``RISER_REQUIRE_HYDRO=1``, so a missing
Capytaine fails there instead of skipping. The barge is 20 x 8 x 2 m, freely floating
(mass = displacement), meshed with 1.5 m panels (~150 panels and a lid) so a run takes
seconds.
"""

from __future__ import annotations

import importlib.util
import math
import os

import numpy as np
import pytest
import yaml

if importlib.util.find_spec("capytaine") is None:
    if os.environ.get("RISER_REQUIRE_HYDRO"):
        raise RuntimeError("RISER_REQUIRE_HYDRO is set but Capytaine is not installed")
    pytest.skip("needs the hydro extra (Capytaine)", allow_module_level=True)

from riser_cli.case import load_case
from riser_cli.case.rao_netcdf import read_rao_netcdf
from riser_cli.case.sea import read_rao_csv
from riser_cli.model.vessel import RAO_DOFS
from riser_cli.physics import hydrodynamics

pytestmark = pytest.mark.slow

L, B, T = 20.0, 8.0, 2.0
RHO, G = 1025.0, 9.80665
MASS = RHO * L * B * T
RADII = [0.35 * B, 0.25 * L, 0.26 * L]
#: Periods around the heave resonance (about 4 s) and two long waves.
PERIODS = [round(3.3 + 0.1 * i, 1) for i in range(16)] + [25.0, 40.0]


def _case(tmp_path):
    case = {
        "name": "box barge",
        "environment": {
            "water_depth": 6000.0,  # deeper than half the longest wavelength: deep water
            "water_density": RHO,
            "waves": {"type": "regular", "height": 2.0, "period": 10.0},
        },
        "vessel": {
            "motion": {
                "type": "rao",
                "raos": {
                    "hull": {
                        "box": {"length": L, "beam": B, "draught": T, "panel_size": 1.5},
                        "mass": MASS,
                        "centre_of_gravity": [0.0, 0.0, -0.5],
                        "radii_of_gyration": RADII,
                        "periods": PERIODS,
                        "headings": [0.0, 90.0],
                    }
                },
            }
        },
        "riser": {
            "top_tension": 8.0e6,
            "sections": [
                {"name": "pipe", "length": 6000.0, "outer_diameter": 0.5, "inner_diameter": 0.45}
            ],
        },
    }
    path = tmp_path / "barge.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def barge(tmp_path_factory):
    """The barge case loaded once (Capytaine runs, the cache is written)."""
    tmp_path = tmp_path_factory.mktemp("barge")
    path = _case(tmp_path)
    loaded = load_case(path)
    cache = tmp_path / loaded.resolved["vessel"]["motion"]["raos"]["from_file"]
    return path, loaded, cache


def test_heave_rao_tends_to_one_in_long_waves(barge):
    """A freely floating body follows the surface in waves much longer than itself: heave
    amplitude -> 1 m/m with no phase lag (within 1 % and 2 deg at 40 s, lambda = 125 L)."""
    _, loaded, _ = barge
    raos = loaded.case.vessel.motion.raos
    i = int(np.argmax(raos.periods))
    assert raos.periods[i] == 40.0
    for h in range(raos.headings.size):
        assert raos.amplitudes[h, i, 2] == pytest.approx(1.0, abs=0.01)
        assert abs(math.degrees(raos.phases[h, i, 2])) < 2.0


def test_heave_natural_period_matches_the_added_mass_estimate(barge):
    """The heave resonance of the computed RAOs, where the motion lags the heave force by a
    quarter period (arg(X3 / F3) = 90 deg: mass and stiffness cancel), is within 2 % of
    T_n = 2 pi sqrt((m + A33(w_n)) / (rho g A_wp)), iterated on w_n with Capytaine's A33
    (the cached file's added mass; A_wp = L B)."""
    _, _, cache = barge
    from scipy.io import netcdf_file

    with netcdf_file(cache, "r", mmap=False) as f:
        omega = np.array(f.variables["omega"].data, dtype=float)
        a33 = np.array(f.variables["added_mass"].data, dtype=float)[:, 2, 2]
        force = np.array(f.variables["excitation_force"].data, dtype=float)
        rao = np.array(f.variables["RAO"].data, dtype=float)
    f3 = force[0, :, 0, 2] + 1j * force[1, :, 0, 2]
    x3 = rao[0, :, 0, 2] + 1j * rao[1, :, 0, 2]
    order = np.argsort(omega)
    omega, a33, lag = omega[order], a33[order], np.angle(x3[order] / f3[order])
    c33 = RHO * G * L * B
    w_n = math.sqrt(c33 / (MASS + a33[0]))
    for _ in range(50):
        w_n = math.sqrt(c33 / (MASS + float(np.interp(w_n, omega, a33))))
    estimate = 2.0 * math.pi / w_n
    band = (omega > 2 * math.pi / 5.0) & (omega < 2 * math.pi / 3.2)
    w, phase = omega[band], lag[band]
    k = int(np.nonzero((phase[:-1] - math.pi / 2) * (phase[1:] - math.pi / 2) <= 0)[0][0])
    w_res = w[k] + (math.pi / 2 - phase[k]) * (w[k + 1] - w[k]) / (phase[k + 1] - phase[k])
    assert 2.0 * math.pi / w_res == pytest.approx(estimate, rel=0.02)
    assert 3.3 < estimate < 4.8


def test_second_load_reads_the_cache_without_capytaine(barge, monkeypatch):
    """The second load finds the cache: no BEM call (the solver is replaced by one that
    fails), the same model."""
    path, loaded, cache = barge
    assert cache.is_file()

    def no_bem(*args, **kwargs):
        raise AssertionError("the BEM solver ran")

    monkeypatch.setattr(hydrodynamics, "compute_hydrodynamics", no_bem)
    again = load_case(path)
    assert np.array_equal(
        again.case.vessel.motion.raos.amplitudes, loaded.case.vessel.motion.raos.amplitudes
    )
    assert again.case_hash == loaded.case_hash


def test_reader_on_a_capytaine_dataset_matches_capytaines_raos_in_csv(tmp_path):
    """A dataset made by Capytaine itself (fill_dataset with hydrostatics, written NetCDF3
    through xarray) read by the reader, from its coefficients (RAO variable dropped) and from
    its RAO variable, gives the RAOs of ``capytaine.post_pro.rao`` written to the project's
    CSV (phase lag = arg X, exp(-i w t))."""
    import capytaine as cpt
    import xarray as xr
    from capytaine.io.xarray import separate_complex_values
    from capytaine.post_pro.rao import rao

    mesh = cpt.mesh_parallelepiped(
        size=(L, B, T), center=(0, 0, -T / 2), resolution=(10, 4, 2), missing_sides={"top"}
    )
    body = cpt.FloatingBody(
        mesh=mesh,
        dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
        center_of_mass=(0, 0, -0.5),
        mass=MASS,
    )
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    periods = np.array([4.0, 6.0, 10.0])
    problems = xr.Dataset(
        coords={
            "omega": 2 * np.pi / periods,
            "wave_direction": [0.0, np.pi / 4],
            "radiating_dof": list(body.dofs),
            "water_depth": [np.inf],
            "rho": [RHO],
            "g": [G],
        }
    )
    data = cpt.BEMSolver().fill_dataset(problems, body, hydrostatics=True, progress_bar=False)
    motion = rao(data).transpose("omega", "wave_direction", "radiating_dof")
    lines = ["heading,period," + ",".join(f"{d}_amplitude,{d}_phase" for d in RAO_DOFS)]
    for j, beta in enumerate(motion.wave_direction.values):
        for i in np.argsort(2 * np.pi / motion.omega.values):
            period = 2 * np.pi / float(motion.omega.values[i])
            cells = [repr(math.degrees(beta)), repr(period)]
            for k in range(len(RAO_DOFS)):
                x = complex(motion.values[i, j, k])
                scale = 180 / math.pi if k >= 3 else 1.0
                cells += [repr(abs(x) * scale), repr(math.degrees(np.angle(x)))]
            lines.append(",".join(cells))
    (tmp_path / "capytaine.csv").write_text("\n".join(lines) + "\n")
    out = separate_complex_values(data)
    for name in ("radiating_dof", "influenced_dof"):
        out[name] = out[name].astype(str)
    out.drop_vars(["RAO"], errors="ignore").to_netcdf(tmp_path / "coeffs.nc", engine="scipy")
    with_rao = separate_complex_values(data.assign(RAO=motion))
    for name in ("radiating_dof", "influenced_dof"):
        with_rao[name] = with_rao[name].astype(str)
    with_rao.to_netcdf(tmp_path / "rao.nc", engine="scipy")
    expected, problems = read_rao_csv(str(tmp_path / "capytaine.csv"))
    assert problems == []
    for name in ("coeffs.nc", "rao.nc"):
        tables, problems = read_rao_netcdf(str(tmp_path / name), {})
        assert problems == []
        for got, want in zip(tables, expected, strict=True):
            assert got["heading"] == pytest.approx(want["heading"])
            assert got["periods"] == pytest.approx(want["periods"])
            for dof in ("surge", "heave", "pitch"):
                assert got[dof]["amplitude"] == pytest.approx(want[dof]["amplitude"], rel=1e-6)
                assert got[dof]["phase"] == pytest.approx(want[dof]["phase"], abs=1e-4)


def test_mesh_file_hull_gives_the_box_raos(tmp_path):
    """The same barge given as a WAMIT GDF panel file (``hull: {mesh: barge.gdf}``, the panels
    of the box mesh written out) gives the box's RAOs: heave, surge and pitch within 1 % at 4,
    6 and 10 s, well above the barge's first irregular frequency (about 2.6 s), where the box's
    lid and the mesh without one agree."""
    import capytaine as cpt

    mesh = cpt.mesh_parallelepiped(
        size=(L, B, T), center=(0, 0, -T / 2), resolution=(14, 6, 2), missing_sides={"top"}
    )
    panels = np.asarray(mesh.vertices)[np.asarray(mesh.faces)]
    lines = ["barge", f"1.0 {G}", "0 0", str(len(panels))]
    lines += [" ".join(f"{v:.9g}" for v in vertex) for panel in panels for vertex in panel]
    (tmp_path / "barge.gdf").write_text("\n".join(lines) + "\n")
    results = {}
    for name, hull in (
        ("box", {"box": {"length": L, "beam": B, "draught": T, "panel_size": 1.5}}),
        ("mesh", {"mesh": "barge.gdf"}),
    ):
        (tmp_path / name).mkdir()
        path = _case(tmp_path / name)
        case = yaml.safe_load(path.read_text())
        raos = case["vessel"]["motion"]["raos"]["hull"]
        raos.pop("box")
        raos.update(hull)
        raos["periods"], raos["headings"] = [4.0, 6.0, 10.0], [0.0]
        if name == "mesh":
            (tmp_path / name / "barge.gdf").write_text((tmp_path / "barge.gdf").read_text())
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        results[name] = load_case(path).case.vessel.motion.raos
    for k in (0, 2, 4):
        assert results["mesh"].amplitudes[0, :, k] == pytest.approx(
            results["box"].amplitudes[0, :, k], rel=1e-2, abs=1e-4
        )
