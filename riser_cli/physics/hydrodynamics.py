"""Vessel hydrodynamics with Capytaine: radiation, diffraction, hydrostatics and motion RAOs.

Capytaine (Ancellin & Dias 2019, "Capytaine: a Python-based linear potential flow solver",
JOSS 4(36) 1341) solves the linear potential-flow boundary-value problems of a floating body
by a constant-panel boundary element method. This module builds the body from a typed
:class:`Hull` (a box or a panel mesh given as arrays), asks Capytaine for the added mass,
radiation damping, excitation (Froude-Krylov + diffraction) and hydrostatic stiffness over the
hull's frequencies and headings, and solves the 6x6 equation of motion with a viscous roll
damping as a fraction of critical (:mod:`riser_cli.numerics.rao`). Everything is in
Capytaine's convention (time factor ``exp(-i w t)``, ``wave_direction`` = direction of travel,
rotations about the origin of the hull's axes); the case layer converts to the project's
tables. Capytaine is an optional extra (``pip install riser-cli[hydro]``) and is imported
inside :func:`compute_hydrodynamics` only. No file is read or written here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from riser_cli.numerics import rao as rao_kernel

#: DOF names as Capytaine spells them, in the project's order.
CAPYTAINE_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


class HydrodynamicsUnavailable(RuntimeError):
    """Capytaine is not installed (the ``hydro`` extra)."""


@dataclass(frozen=True)
class Hull:
    """A floating hull with its mass properties, for a Capytaine run (SI, radians).

    The hull's axes are the project's vessel axes: origin at the RAO origin on the mean water
    line (x = y = z = 0 is also the wave reference point), z up. Exactly one of ``box`` and
    ``vertices``/``faces`` is given.

    Attributes
    ----------
    mass : float
        Vessel mass [kg] (for a freely floating hull in equilibrium, its displacement).
    centre_of_gravity : tuple of float
        CoG (x, y, z) [m].
    radii_of_gyration : tuple of float
        (r_xx, r_yy, r_zz) about the CoG [m].
    periods : tuple of float
        Wave periods [s].
    headings : tuple of float
        Wave headings [rad], direction of travel.
    roll_damping : float
        Viscous roll damping, fraction of critical [-].
    box : tuple of float or None
        (length, beam, draught) of a rectangular barge centred on the origin [m].
    panel_size : float
        Target panel edge of the box mesh [m] (0: a tenth of the beam).
    vertices, faces : numpy.ndarray or None
        A panel mesh (n, 3) [m] and its quadrilateral/triangular faces (m, 4) (vertex
        indices, a triangle repeats its last vertex); the immersed part is kept.
    """

    mass: float
    centre_of_gravity: tuple[float, float, float]
    radii_of_gyration: tuple[float, float, float]
    periods: tuple[float, ...]
    headings: tuple[float, ...]
    roll_damping: float = 0.05
    box: tuple[float, float, float] | None = None
    panel_size: float = 0.0
    vertices: np.ndarray | None = None
    faces: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class HydroCoefficients:
    """Capytaine's coefficients of a hull and its motion RAOs (Capytaine's conventions).

    Attributes
    ----------
    omega : numpy.ndarray
        (n_w,) wave frequencies [rad/s], in the order of ``Hull.periods``.
    headings : numpy.ndarray
        (n_b,) wave directions [rad] (direction of travel).
    added_mass, damping : numpy.ndarray
        (n_w, 6, 6) added mass and radiation damping (row influenced, column radiating).
    excitation : numpy.ndarray
        (n_w, n_b, 6) complex excitation per unit wave amplitude, ``exp(-i w t)``.
    stiffness, mass_matrix, viscous_damping : numpy.ndarray
        (6, 6) hydrostatic stiffness (incl. the weight's term -m g z_G), rigid-body mass
        matrix about the origin, viscous roll damping.
    raos : numpy.ndarray
        (n_w, n_b, 6) complex motion RAOs [m/m, rad/m], ``exp(-i w t)``: ``arg`` is the lag.
    panels : int
        Number of panels of the immersed hull.
    capytaine_version : str
        Version of Capytaine that computed them.
    """

    omega: np.ndarray
    headings: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    excitation: np.ndarray
    stiffness: np.ndarray
    mass_matrix: np.ndarray
    viscous_damping: np.ndarray
    raos: np.ndarray
    panels: int
    capytaine_version: str


def capytaine_version() -> str | None:
    """The installed Capytaine's version, or None when the extra is not installed."""
    # the distribution's metadata: importing Capytaine itself takes a second or two
    from importlib import metadata

    try:
        return metadata.version("capytaine")
    except metadata.PackageNotFoundError:
        return None


def _box_mesh(cpt, hull: Hull):  # capytaine's types are not annotated
    """The wetted box (open at the waterline) and its lid just below the waterline."""
    length, beam, draught = hull.box  # type: ignore[misc]
    size = hull.panel_size if hull.panel_size > 0.0 else beam / 10.0
    nx, ny, nz = (max(2, math.ceil(d / size)) for d in (length, beam, draught))
    mesh = cpt.mesh_parallelepiped(
        size=(length, beam, draught),
        center=(0.0, 0.0, -draught / 2.0),
        resolution=(nx, ny, nz),
        missing_sides={"top"},
        name="box",
    )
    # mesh_rectangle's size and resolution are (y, x)
    lid = cpt.mesh_rectangle(
        size=(beam, length),
        center=(0.0, 0.0, -1e-3 * draught),
        resolution=(ny, nx),
        normal=(0.0, 0.0, -1.0),
        name="lid",
    )
    return mesh, lid


def compute_hydrodynamics(
    hull: Hull, water_density: float, gravity: float, water_depth: float
) -> HydroCoefficients:
    """Radiation, diffraction and hydrostatics of a hull with Capytaine, and its motion RAOs.

    A lid on the waterplane (Capytaine's ``generate_lid``, the extended boundary condition)
    removes the irregular frequencies of the interior problem, which for a 227 x 40 m box
    fall inside the wave band (near 6 s). Water deeper than half the longest wavelength is
    taken as infinite (deep-water Green function).

    Parameters
    ----------
    hull : Hull
        The hull, its mass properties, periods and headings.
    water_density : float
        rho [kg/m^3].
    gravity : float
        g [m/s^2].
    water_depth : float
        Water depth [m].

    Returns
    -------
    HydroCoefficients

    Raises
    ------
    HydrodynamicsUnavailable
        Capytaine is not installed.
    """
    try:
        import capytaine as cpt  # the optional extra
        import xarray as xr
    except ImportError as exc:
        raise HydrodynamicsUnavailable(
            "computing RAOs needs Capytaine: pip install riser-cli[hydro]"
        ) from exc
    if hull.box is not None:
        mesh, lid = _box_mesh(cpt, hull)
    else:
        mesh = cpt.Mesh(vertices=np.asarray(hull.vertices), faces=np.asarray(hull.faces))
        depth_of_hull = float(-np.min(np.asarray(hull.vertices)[:, 2]))
        lid = mesh.generate_lid(z=-1e-3 * max(depth_of_hull, 1.0))
        if lid.nb_faces == 0:
            lid = None
    centre = tuple(float(v) for v in hull.centre_of_gravity)
    body = cpt.FloatingBody(
        mesh=mesh,
        lid_mesh=lid,
        dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
        center_of_mass=centre,
        mass=float(hull.mass),
        name="hull",
    ).immersed_part()
    mass_matrix = rao_kernel.rigid_body_mass_matrix(hull.mass, centre, hull.radii_of_gyration)
    stiffness = np.asarray(
        body.compute_hydrostatic_stiffness(rho=water_density, g=gravity).values, dtype=float
    )
    omega = 2.0 * math.pi / np.asarray(hull.periods, dtype=float)
    longest = gravity * max(hull.periods) ** 2 / (2.0 * math.pi)
    depth = math.inf if water_depth > 0.5 * longest else float(water_depth)
    problems = xr.Dataset(
        coords={
            "omega": omega,
            "wave_direction": np.asarray(hull.headings, dtype=float),
            "radiating_dof": list(CAPYTAINE_DOFS),
            "water_depth": [depth],
            "rho": [water_density],
            "g": [gravity],
        }
    )
    data = cpt.BEMSolver().fill_dataset(problems, body, progress_bar=False)
    dofs = list(CAPYTAINE_DOFS)
    # Capytaine sorts its coordinates: select back the hull's order
    where = {"omega": omega, "wave_direction": np.asarray(hull.headings, dtype=float)}
    data = data.sel(omega=where["omega"]).sel(wave_direction=where["wave_direction"])
    added = data["added_mass"].sel(radiating_dof=dofs, influenced_dof=dofs)
    damping = data["radiation_damping"].sel(radiating_dof=dofs, influenced_dof=dofs)
    force = data["diffraction_force"] + data["Froude_Krylov_force"]
    added_v = np.asarray(added.transpose("omega", "influenced_dof", "radiating_dof").squeeze())
    damping_v = np.asarray(damping.transpose("omega", "influenced_dof", "radiating_dof").squeeze())
    force_v = np.asarray(
        force.sel(influenced_dof=dofs).transpose("omega", "wave_direction", "influenced_dof")
    ).reshape(omega.size, len(hull.headings), 6)
    added_v = added_v.reshape(omega.size, 6, 6)
    damping_v = damping_v.reshape(omega.size, 6, 6)
    order = np.argsort(omega)
    r = rao_kernel.ROLL
    viscous = np.zeros((6, 6))
    viscous[r, r] = rao_kernel.critical_damping_fraction(
        hull.roll_damping, omega[order], mass_matrix[r, r], added_v[order, r, r], stiffness[r, r]
    )
    raos = rao_kernel.motion_raos(
        omega, mass_matrix, added_v, damping_v, stiffness, force_v, viscous
    )
    return HydroCoefficients(
        omega=omega,
        headings=np.asarray(hull.headings, dtype=float),
        added_mass=added_v,
        damping=damping_v,
        excitation=force_v,
        stiffness=stiffness,
        mass_matrix=mass_matrix,
        viscous_damping=viscous,
        raos=raos,
        panels=int(body.mesh.nb_faces),
        capytaine_version=str(cpt.__version__),
    )
