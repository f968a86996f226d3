"""The stress columns of ``static.csv`` recomputed by hand from the same file.

A uniform pinned riser with its top 12 m above MWL, mud inside, a 0.5 m/s current and an 8 m
offset runs through ``riser run``; at a few stations the test takes the file's arc length,
elevation, effective tension and bending moment and recomputes, from the section and the
densities written out below (not the code's section properties):

- pressures: ``p_o = rho_w g max(0, -z)`` (sea outside, below MWL), ``p_i = rho_c g
  max(0, z_c - z)`` (mud column from its free surface z_c: the top by default, or 40 m below
  MWL);
- wall tension ``T_wall = T_eff + p_i A_i - p_o A_o`` (Sparks 1984) and axial stress
  ``sigma_a = T_wall / A_s``;
- bending stress ``sigma_b = M D_o / (2 I)`` (Kirk et al. 1979 eq 33);
- Lame hoop stress at the outer radius, written in the form that follows from Lame at r = r_o,
  ``sigma_h = (2 p_i r_i^2 - p_o (r_o^2 + r_i^2)) / (r_o^2 - r_i^2)``, and radial ``-p_o``;
- Lame hoop stress at the inner radius ``sigma_h,i = (p_i (r_o^2 + r_i^2) - 2 p_o r_o^2) /
  (r_o^2 - r_i^2)``, radial ``-p_i``, bending ``M D_i / (2 I)`` there;
- von Mises of (sigma_a +- sigma_b, sigma_h, sigma_r) at both fibres, the largest (API RP
  2RD): near the bottom, where the mud's overpressure is largest and the moment small, the
  inner fibre's.

The effective tension column itself is checked against ``T_top - w_air min(s, 12) - w_wet
max(0, s - 12)``. Tolerance 1e-9 relative (with an absolute floor of 1e-9 of the column's
largest value, for the zero pressures at the top): the file carries 10 significant digits, so
the rounding of inputs and outputs is below 2e-10; a wrong area, radius or sign moves the
values by far more.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from riser_cli.cli.app import app

G, RHO_W, RHO_C = 9.80665, 1025.0, 1300.0
DEPTH, TOP_Z = 300.0, 12.0
OD, ID, M_S, T_TOP = 0.5334, 0.4826, 350.0, 2.5e6
R_O, R_I = OD / 2, ID / 2
A_S = math.pi / 4 * (OD**2 - ID**2)
A_I, A_O = math.pi / 4 * ID**2, math.pi / 4 * OD**2
I_2 = math.pi / 64 * (OD**4 - ID**4)


def _case(contents_surface):
    riser = {
        "top_tension": T_TOP,
        "top": {"elevation": TOP_Z, "connection": "pinned"},
        "bottom": {"connection": "pinned"},
        "contents_density": RHO_C,
        "sections": [
            {
                "name": "joints",
                "length": DEPTH + TOP_Z,
                "outer_diameter": OD,
                "inner_diameter": ID,
                "youngs_modulus": 207e9,
                "mass_per_length": M_S,
            }
        ],
    }
    if contents_surface is not None:
        riser["contents_surface_elevation"] = contents_surface
    return {
        "name": "stress check",
        "environment": {
            "water_depth": DEPTH,
            "water_density": RHO_W,
            "current": {"heading": 0, "profile": {"type": "uniform", "surface_speed": 0.5}},
        },
        "vessel": {"offset": 8.0, "offset_heading": 30.0},
        "riser": riser,
        "analyses": {"static": {"methods": ["fe"]}},
    }


def _von_mises(a, h, r):
    return np.sqrt(0.5 * ((a - h) ** 2 + (h - r) ** 2 + (r - a) ** 2))


@pytest.mark.parametrize("contents_surface", [None, -40.0])
def test_static_csv_stresses_by_hand(tmp_path, contents_surface):
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(_case(contents_surface), sort_keys=False), encoding="utf-8")
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    table = pd.read_csv(out / "static.csv", comment="#")
    s = table["arc_length_m"].to_numpy()
    z = table["elevation_m"].to_numpy()
    z_c = TOP_Z if contents_surface is None else contents_surface
    bending_col = table["bending_stress_MPa"].to_numpy() * 1e6
    picks = {
        0,  # the top, in air: no sea pressure, the mud column starts here (default)
        int(np.argmin(np.abs(z))),  # MWL
        int(np.argmin(np.abs(z + 40.0))),  # the lowered mud surface
        len(s) // 2,
        int(np.argmax(bending_col)),
        len(s) - 1,  # the bottom: largest pressures
    }
    rows = table.iloc[sorted(picks)]
    assert len(rows) == 6
    s, z = rows["arc_length_m"].to_numpy(), rows["elevation_m"].to_numpy()
    t_eff = rows["effective_tension_kN"].to_numpy() * 1e3
    moment = rows["bending_moment_kNm"].to_numpy() * 1e3

    def close(column, expected, scale=1.0):
        actual = rows[column].to_numpy() / scale
        floor = 1e-9 * np.abs(table[column].to_numpy() / scale).max()
        assert actual == pytest.approx(expected, rel=1e-9, abs=floor), column

    close("elevation_m", TOP_Z - s)
    w_air = G * (M_S + RHO_C * A_I)
    w_wet = G * (M_S + RHO_C * A_I - RHO_W * A_O)
    close(
        "effective_tension_kN",
        T_TOP - w_air * np.minimum(s, TOP_Z) - w_wet * np.maximum(0.0, s - TOP_Z),
        1e-3,
    )
    p_o = RHO_W * G * np.maximum(0.0, -z)
    p_i = RHO_C * G * np.maximum(0.0, z_c - z)
    t_wall = t_eff + p_i * A_I - p_o * A_O
    close("wall_tension_kN", t_wall, 1e-3)
    axial = t_wall / A_S
    close("axial_stress_MPa", axial, 1e-6)
    bending = moment * OD / (2 * I_2)
    close("bending_stress_MPa", bending, 1e-6)
    hoop = (2 * p_i * R_I**2 - p_o * (R_O**2 + R_I**2)) / (R_O**2 - R_I**2)
    close("hoop_stress_MPa", hoop, 1e-6)
    radial = -p_o
    close("radial_stress_MPa", radial, 1e-6)
    vm_outer = np.maximum(
        _von_mises(axial + bending, hoop, radial), _von_mises(axial - bending, hoop, radial)
    )
    hoop_in = (p_i * (R_O**2 + R_I**2) - 2 * p_o * R_O**2) / (R_O**2 - R_I**2)
    bending_in = moment * (2 * R_I) / (2 * I_2)
    vm_inner = np.maximum(
        _von_mises(axial + bending_in, hoop_in, -p_i), _von_mises(axial - bending_in, hoop_in, -p_i)
    )
    close("von_mises_stress_MPa", np.maximum(vm_outer, vm_inner), 1e-6)
    assert (vm_inner > vm_outer).any() and (vm_outer > vm_inner).any()  # both fibres govern
    # the premise: the stations see bending, both pressures and (second case) no mud at the top
    assert bending.max() > 5e6 and p_o.max() > 2e6 and p_i.max() > 2e6
    assert (p_i[0] == 0.0) and (contents_surface is None or p_i[z > -40.0].max() == 0.0)
