"""RAOs of a hull computed with Capytaine once, cached as a NetCDF3 file next to the case.

``vessel.motion.raos: {hull: {...}}`` (docs/hydrodynamics.md) is turned into inline heading
tables here: the hull inputs (dimensions or the mesh file's bytes, mass properties, periods,
headings, water density, gravity, depth) are hashed; a cached file with the same key (and,
when Capytaine is installed, computed by the same Capytaine version) is read with
:func:`riser_cli.case.rao_netcdf.read_rao_netcdf` without Capytaine; otherwise
:func:`riser_cli.physics.hydrodynamics.compute_hydrodynamics` runs and its dataset is written
atomically (a temporary file renamed into place) in Capytaine's NetCDF layout, NetCDF3, so the
base install reads it. Without Capytaine and without a cache the case gets a Problem naming
the extra to install.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from collections.abc import Callable
from typing import Any

import numpy as np

from riser_cli.case.errors import Problem
from riser_cli.case.rao_netcdf import read_rao_netcdf
from riser_cli.physics import hydrodynamics

#: Folder of the default cache files, next to the case file.
CACHE_FOLDER = ".riser-cache"
#: Default periods [s] when the hull gives none: 3 to 30 s, evenly spaced in frequency.
DEFAULT_PERIODS = {"min": 3.0, "max": 30.0, "count": 28}
#: Default headings [deg].
DEFAULT_HEADINGS = tuple(float(h) for h in range(0, 360, 15))
_HINT = "pip install riser-cli[hydro] (Capytaine), or give raos.file with computed RAOs"


def hull_periods(hull: dict) -> list[float]:
    """The hull's periods [s]: a list, or ``{min, max, count}`` evenly spaced in frequency."""
    given = hull.get("periods", DEFAULT_PERIODS)
    if isinstance(given, list):
        return sorted(float(p) for p in given)
    omega = np.linspace(2.0 * math.pi / given["max"], 2.0 * math.pi / given["min"], given["count"])
    return sorted((2.0 * math.pi / omega).tolist())


def _base(case_file: str) -> str:
    return os.path.dirname(case_file) if case_file and not case_file.startswith("<") else ""


def hull_key(hull: dict, environment: dict, case_file: str) -> tuple[str, list[Problem]]:
    """Hash of the hull inputs (the cache key) and the problems (a missing mesh file)."""
    # the inputs with their defaults, so a raw and a resolved hull give the same key
    inputs: dict = {
        "box": {k: float(v) for k, v in hull.get("box", {}).items()},
        "mass": float(hull["mass"]),
        "centre_of_gravity": [float(v) for v in hull.get("centre_of_gravity", (0, 0, 0))],
        "radii_of_gyration": [float(v) for v in hull["radii_of_gyration"]],
        "roll_damping": float(hull.get("roll_damping", 0.05)),
    }
    inputs["periods"] = hull_periods(hull)
    inputs["headings"] = [float(h) for h in hull.get("headings", DEFAULT_HEADINGS)]
    inputs["water_density"] = float(environment["water_density"])
    inputs["gravity"] = float(environment.get("gravity", 9.80665))
    inputs["water_depth"] = float(environment["water_depth"])
    if "mesh" in hull:
        path = os.path.join(_base(case_file), hull["mesh"])
        try:
            with open(path, "rb") as handle:
                inputs["mesh_sha256"] = hashlib.sha256(handle.read()).hexdigest()
        except OSError as exc:
            return "", [Problem(f"cannot read the hull mesh: {exc}", file=path)]
    text = json.dumps(inputs, sort_keys=True, default=float)
    return hashlib.sha256(text.encode()).hexdigest()[:16], []


def cache_path(raos: dict, key: str, case_file: str) -> str:
    """Where the hull's RAOs are cached: ``raos.cache``, else ``.riser-cache/hull-<key>.nc``."""
    name = raos.get("cache") or os.path.join(CACHE_FOLDER, f"hull-{key}.nc")
    return name if os.path.isabs(name) else os.path.join(_base(case_file), name)


def _stored_attributes(path: str) -> dict[str, str]:
    from scipy.io import netcdf_file  # scipy only when a cache is looked at

    try:
        with netcdf_file(path, "r", mmap=False) as handle:
            return {
                k: (v.decode() if isinstance(v, bytes) else str(v))
                for k, v in handle._attributes.items()
            }
    except (OSError, ValueError, TypeError):
        return {}


def _chars(strings: list[str]) -> np.ndarray:
    width = max(len(s) for s in strings)
    return np.array([[c.encode() for c in s.ljust(width, "\0")] for s in strings], dtype="S1")


def write_dataset(
    path: str,
    coefficients: hydrodynamics.HydroCoefficients,
    attrs: dict,
    read: Callable[[str], Any] | None = None,
) -> Any:
    """Write Capytaine's coefficients and RAOs in its NetCDF layout as NetCDF3, atomically.

    The layout is that of ``capytaine.io.xarray.save_dataset_as_netcdf`` (complex values along
    a ``complex`` dimension ``re``/``im``), so Capytaine and xarray read it too. ``read``, when
    given, reads the written file before it takes the place of ``path`` and its answer is
    returned: the caller gets the RAOs it computed even when another process writes another
    hull to the same ``path`` at the same time.
    """
    from scipy.io import netcdf_file  # scipy only when a cache is written

    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    c = coefficients
    dofs = list(hydrodynamics.CAPYTAINE_DOFS)
    handle, temporary = tempfile.mkstemp(prefix=".hull-", suffix=".nc.tmp", dir=folder)
    os.close(handle)
    try:
        with netcdf_file(temporary, "w", version=2) as out:
            out.createDimension("omega", c.omega.size)
            out.createDimension("wave_direction", c.headings.size)
            out.createDimension("radiating_dof", 6)
            out.createDimension("influenced_dof", 6)
            out.createDimension("complex", 2)
            out.createDimension("string5", 5)
            out.createDimension("string2", 2)
            out.createDimension("space_coordinate", 3)
            for name, value in attrs.items():
                setattr(out, name, str(value))

            def put(name: str, dims: tuple[str, ...], data: np.ndarray, kind: str = "d"):
                var = out.createVariable(name, kind, dims)
                var[:] = data
                return var

            put("omega", ("omega",), c.omega).units = "rad/s"
            put("period", ("omega",), 2.0 * math.pi / c.omega).units = "s"
            put("wave_direction", ("wave_direction",), c.headings).units = "rad"
            put("radiating_dof", ("radiating_dof", "string5"), _chars(dofs), "c")
            put("influenced_dof", ("influenced_dof", "string5"), _chars(dofs), "c")
            put("complex", ("complex", "string2"), _chars(["re", "im"]), "c")
            put("rotation_center", ("space_coordinate",), np.zeros(3))
            matrix = ("omega", "influenced_dof", "radiating_dof")
            put("added_mass", matrix, c.added_mass)
            put("radiation_damping", matrix, c.damping)
            pair = ("influenced_dof", "radiating_dof")
            put("hydrostatic_stiffness", pair, c.stiffness)
            put("inertia_matrix", pair, c.mass_matrix)
            put("viscous_damping", pair, c.viscous_damping)
            split = ("complex", "omega", "wave_direction")
            force = np.stack([c.excitation.real, c.excitation.imag])
            put("excitation_force", split + ("influenced_dof",), force)
            put("RAO", split + ("radiating_dof",), np.stack([c.raos.real, c.raos.imag]))
        os.chmod(temporary, 0o644)  # mkstemp's 0600 would hide the cache from other users
        answer = read(temporary) if read is not None else None
        os.replace(temporary, path)
        return answer
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def _hull_model(hull: dict, environment: dict, case_file: str) -> hydrodynamics.Hull:
    """The typed hull (SI, radians); a mesh file is read through Capytaine's mesh reader."""
    vertices = faces = None
    box = None
    if "box" in hull:
        b = hull["box"]
        box = (float(b["length"]), float(b["beam"]), float(b["draught"]))
    else:
        import capytaine  # the optional extra (only reached when it is installed)

        mesh = capytaine.load_mesh(os.path.join(_base(case_file), hull["mesh"]))
        vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    return hydrodynamics.Hull(
        mass=float(hull["mass"]),
        centre_of_gravity=tuple(float(v) for v in hull.get("centre_of_gravity", (0, 0, 0))),  # type: ignore[arg-type]
        radii_of_gyration=tuple(float(v) for v in hull["radii_of_gyration"]),  # type: ignore[arg-type]
        periods=tuple(hull_periods(hull)),
        headings=tuple(math.radians(float(h)) for h in hull.get("headings", DEFAULT_HEADINGS)),
        roll_damping=float(hull.get("roll_damping", 0.05)),
        box=box,
        panel_size=float(hull.get("box", {}).get("panel_size", 0.0)),
        vertices=vertices,
        faces=faces,
    )


def hull_raos(
    raos: dict, environment: dict, case_file: str, path: tuple = ()
) -> tuple[list[dict], str, list[Problem]]:
    """Inline heading tables of ``raos.hull``: from the cache, else computed and cached.

    Returns (tables, cache file as given or relative to the case file, problems).
    """
    hull = raos["hull"]
    if ("box" in hull) == ("mesh" in hull):
        return [], "", [Problem("the hull needs exactly one of box and mesh", path=path)]
    key, problems = hull_key(hull, environment, case_file)
    if problems:
        return [], "", problems
    target = cache_path(raos, key, case_file)
    shown = raos.get("cache") or os.path.join(CACHE_FOLDER, f"hull-{key}.nc")
    version = hydrodynamics.capytaine_version()
    if os.path.isfile(target):
        stored = _stored_attributes(target)
        if stored.get("riser_hull_key") == key and (
            version is None or stored.get("capytaine_version") == version
        ):
            tables, problems = read_rao_netcdf(target, {})
            return tables, shown, problems
    if version is None:
        return (
            [],
            shown,
            [
                Problem(
                    "the hull's RAOs are not cached (no "
                    f"{shown} with these hull inputs) and Capytaine is not installed",
                    path=path,
                    hint=_HINT,
                )
            ],
        )
    model = _hull_model(hull, environment, case_file)
    coefficients = hydrodynamics.compute_hydrodynamics(
        model,
        float(environment["water_density"]),
        float(environment.get("gravity", 9.80665)),
        float(environment["water_depth"]),
    )
    tables, problems = write_dataset(
        target,
        coefficients,
        {
            "riser_hull_key": key,
            "capytaine_version": coefficients.capytaine_version,
            "roll_damping": model.roll_damping,
            "panels": coefficients.panels,
            "source": "riser-cli hull RAOs computed with Capytaine (case/hydro_cache.py)",
        },
        read=lambda written: read_rao_netcdf(written, {}),
    )
    return tables, shown, problems
