"""RAOs from a Capytaine/xarray NetCDF dataset, converted to the project's conventions.

The dataset is the one Capytaine writes (``capytaine.io.xarray.save_dataset_as_netcdf``, or
``separate_complex_values(ds).to_netcdf(...)``): coordinates ``omega`` [rad/s],
``wave_direction`` [rad], ``radiating_dof`` / ``influenced_dof`` (DOF names ``Surge`` ...
``Yaw``), complex values split along a ``complex`` dimension (``re``, ``im``), and the
variables

- ``RAO`` (omega, wave_direction, radiating_dof): motion RAOs, used as they are; or
- ``added_mass``, ``radiation_damping`` (omega, influenced_dof, radiating_dof),
  ``excitation_force`` or ``diffraction_force`` + ``Froude_Krylov_force`` (omega,
  wave_direction, influenced_dof), ``hydrostatic_stiffness`` and the mass matrix (the file's
  ``inertia_matrix``, or the case's ``mass_matrix`` or ``mass`` + ``centre_of_gravity`` +
  ``radii_of_gyration``), from which the RAOs are solved (:mod:`riser_cli.numerics.rao`) with
  an optional viscous roll damping as a fraction of critical (``roll_damping``).

Conventions converted (docs/case-format.md "Conventions"): Capytaine's complex amplitudes go
with ``exp(-i w t)`` and its incident wave has elevation ``Re(exp(i (k (x cos b + y sin b) -
w t)))``, so ``wave_direction`` is the direction of travel (the project's heading) and
``arg(X)`` is already the phase lag behind the wave crest at x = y = 0; rotations are turned
from rad/m into deg/m, periods are ``2 pi / omega`` sorted increasing (omega = 0 and infinity
are dropped). The RAO origin is the dataset's ``rotation_center``, which must lie at
x = y = 0 (the project's RAO origin is also its wave reference point).

NetCDF3 files (``CDF\\x01``/``CDF\\x02``) are read with ``scipy.io.netcdf_file`` (base install);
NetCDF4/HDF5 files need xarray with an HDF5 engine (``pip install riser-cli[hydro]``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from riser_cli.case.errors import Problem
from riser_cli.model.vessel import RAO_DOFS
from riser_cli.numerics import rao as rao_kernel

#: NetCDF files larger than this are refused unread [bytes].
MAX_NETCDF_BYTES = 200_000_000
_ROTATIONS = ("roll", "pitch", "yaw")
#: RAOs below this [m/m, rad/m] are round-off and written as zero (amplitude and phase).
NEGLIGIBLE_RAO = 1e-9
_HINT_EXTRA = "pip install riser-cli[hydro] (xarray with an HDF5 engine) or write NetCDF3"


@dataclass(frozen=True)
class _Var:
    dims: tuple[str, ...]
    data: np.ndarray


class _FileError(Exception):
    """A problem that stops the reading (message and hint)."""

    def __init__(self, message: str, hint: str = "") -> None:
        super().__init__(message)
        self.hint = hint


def _decode_chars(data: np.ndarray) -> list[str]:
    """Strings of a NetCDF3 char array (last dimension = characters)."""
    array = np.asarray(data)
    if array.dtype.kind in "US":
        if array.ndim == 1 and array.dtype.itemsize == 1 and array.dtype.kind == "S":
            return [b"".join(array.tolist()).decode("utf-8").strip()]
        if array.ndim == 2:
            return [b"".join(row.tolist()).decode("utf-8").strip() for row in array]
        return [v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in array.tolist()]
    return [str(v) for v in array.tolist()]


def _read_netcdf3(path: str) -> dict[str, _Var]:
    from scipy.io import netcdf_file  # scipy only when a file is read

    out: dict[str, _Var] = {}
    with netcdf_file(path, "r", mmap=False) as handle:
        for name, var in handle.variables.items():
            data = np.array(var.data, copy=True)
            dims = tuple(var.dimensions)
            if data.dtype.kind == "S":
                # a char array: strings along its last (string<N>) dimension
                out[name] = _Var(dims[:1], np.array(_decode_chars(data), dtype=object))
                continue
            data = data.astype(float)
            fill = var._attributes.get("_FillValue")
            if fill is not None and not (isinstance(fill, float) and math.isnan(fill)):
                data = np.where(data == fill, np.nan, data)
            out[name] = _Var(dims, data)
    return out


def _read_xarray(path: str) -> dict[str, _Var]:
    try:
        import xarray  # the optional extra
    except ImportError as exc:
        raise _FileError(
            "the RAO file is NetCDF4/HDF5, which needs xarray (not installed)", _HINT_EXTRA
        ) from exc
    try:
        dataset = xarray.open_dataset(path)
    except (ValueError, OSError) as exc:
        raise _FileError(f"cannot open the NetCDF4/HDF5 file: {exc}", _HINT_EXTRA) from exc
    out: dict[str, _Var] = {}
    with dataset:
        for name in list(dataset.variables):
            var = dataset[name]
            values = np.asarray(var.values)
            if values.dtype.kind in "USO":
                out[str(name)] = _Var(
                    tuple(str(d) for d in var.dims), np.array([str(v) for v in values.ravel()])
                )
            elif values.dtype.kind == "c":
                # complex stored natively (h5netcdf invalid_netcdf): split as Capytaine does
                out[str(name)] = _Var(
                    ("complex",) + tuple(str(d) for d in var.dims),
                    np.stack([values.real, values.imag]),
                )
                out.setdefault("complex", _Var(("complex",), np.array(["re", "im"])))
            else:
                out[str(name)] = _Var(tuple(str(d) for d in var.dims), values.astype(float))
    return out


def _open(path: str) -> dict[str, _Var]:
    with open(path, "rb") as handle:
        magic = handle.read(4)
    if magic[:3] == b"CDF" and magic[3:4] in (b"\x01", b"\x02"):
        return _read_netcdf3(path)
    if magic == b"\x89HDF":
        return _read_xarray(path)
    raise _FileError(
        "the file is not NetCDF (neither NetCDF3 nor NetCDF4/HDF5)",
        "write it with xarray's to_netcdf (engine='scipy' for NetCDF3)",
    )


class _Dataset:
    """Variables of one dataset with complex values merged and DOFs in the project's order."""

    def __init__(self, variables: dict[str, _Var]) -> None:
        self.variables = variables
        complex_names = variables.get("complex")
        self.complex_index = (0, 1)
        if complex_names is not None:
            names = [str(v) for v in complex_names.data]
            if "re" in names and "im" in names:
                self.complex_index = (names.index("re"), names.index("im"))

    def has(self, name: str) -> bool:
        return name in self.variables

    def strings(self, name: str) -> list[str]:
        return [str(v) for v in self.variables[name].data]

    def array(self, name: str, dims: tuple[str, ...]) -> np.ndarray:
        """``name`` as a (complex, when split) array ordered as ``dims``; other dims of size 1
        are dropped."""
        var = self.variables[name]
        data, var_dims = var.data, list(var.dims)
        if "complex" in var_dims:
            axis = var_dims.index("complex")
            re, im = self.complex_index
            data = np.take(data, re, axis=axis) + 1j * np.take(data, im, axis=axis)
            var_dims.pop(axis)
        for dim in list(var_dims):
            if dim not in dims:
                axis = var_dims.index(dim)
                if data.shape[axis] != 1:
                    raise _FileError(
                        f"variable {name} has {data.shape[axis]} values along {dim}",
                        f"select one {dim} before writing the file (ds.sel({dim}=...))",
                    )
                data = np.take(data, 0, axis=axis)
                var_dims.pop(axis)
        missing = [d for d in dims if d not in var_dims]
        if missing:
            raise _FileError(f"variable {name} has no dimension {', '.join(missing)}")
        return np.transpose(data, [var_dims.index(d) for d in dims])

    def dof_index(self, coordinate: str) -> list[int]:
        """Project DOF index (surge 0 ... yaw 5) of each entry of a DOF coordinate."""
        if not self.has(coordinate):
            raise _FileError(f"the dataset has no {coordinate} coordinate")
        out = []
        for name in self.strings(coordinate):
            key = name.strip().lower()
            if key not in RAO_DOFS:
                raise _FileError(
                    f"{coordinate} {name!r} is not a rigid-body DOF",
                    "DOFs: " + ", ".join(d.capitalize() for d in RAO_DOFS),
                )
            out.append(RAO_DOFS.index(key))
        return out


def _matrix(dataset: _Dataset, name: str, rows: list[int], cols: list[int]) -> np.ndarray:
    """A (6, 6) matrix of the file in the project's DOF order (absent DOFs zero)."""
    values = np.real(dataset.array(name, ("influenced_dof", "radiating_dof")))
    out = np.zeros((6, 6))
    out[np.ix_(rows, cols)] = values
    return out


def _mass_matrix(dataset: _Dataset, options: dict, centre: np.ndarray, dofs: list[int]):
    """Mass matrix about the rotation centre: the case's, else the file's."""
    if options.get("mass_matrix") is not None:
        matrix = np.asarray(options["mass_matrix"], dtype=float)
        if matrix.shape != (6, 6):
            raise _FileError("mass_matrix must be 6 rows of 6 numbers")
        return matrix
    if options.get("mass") is not None:
        cog = np.asarray(options.get("centre_of_gravity", [0.0, 0.0, 0.0]), dtype=float)
        radii = options.get("radii_of_gyration")
        if radii is None:
            raise _FileError("the mass needs radii_of_gyration [rxx, ryy, rzz] with it")
        return rao_kernel.rigid_body_mass_matrix(
            float(options["mass"]), tuple(cog - centre), tuple(float(r) for r in radii)
        )
    if dataset.has("inertia_matrix"):
        return _matrix(dataset, "inertia_matrix", dofs, dofs)
    raise _FileError(
        "the dataset has no RAO and no inertia_matrix, and the case gives no mass",
        "raos: {file: ..., mass: ..., centre_of_gravity: [x, y, z], radii_of_gyration: [...]} "
        "or mass_matrix",
    )


def _solve(dataset: _Dataset, options: dict, omega: np.ndarray, centre: np.ndarray):
    """RAOs (n_w, n_beta, 6) solved from the coefficients of the file."""
    needed = ["added_mass", "radiation_damping", "hydrostatic_stiffness"]
    absent = [name for name in needed if not dataset.has(name)]
    has_excitation = dataset.has("excitation_force") or (
        dataset.has("diffraction_force") and dataset.has("Froude_Krylov_force")
    )
    if absent or not has_excitation:
        listed = absent + ([] if has_excitation else ["excitation_force"])
        raise _FileError(
            "the dataset has no RAO variable and lacks " + ", ".join(listed),
            "a Capytaine dataset from fill_dataset(..., hydrostatics=True), or one with RAO",
        )
    rows = dataset.dof_index("influenced_dof")
    cols = dataset.dof_index("radiating_dof")
    n_w = omega.size
    added = np.zeros((n_w, 6, 6))
    damping = np.zeros((n_w, 6, 6))
    grid = np.ix_(range(n_w), rows, cols)
    added[grid] = dataset.array("added_mass", ("omega", "influenced_dof", "radiating_dof")).real
    damping[grid] = dataset.array(
        "radiation_damping", ("omega", "influenced_dof", "radiating_dof")
    ).real
    dims = ("omega", "wave_direction", "influenced_dof")
    if dataset.has("excitation_force"):
        force = dataset.array("excitation_force", dims)
    else:
        force = dataset.array("diffraction_force", dims) + dataset.array(
            "Froude_Krylov_force", dims
        )
    excitation = np.zeros((n_w, force.shape[1], 6), dtype=complex)
    excitation[:, :, rows] = force
    stiffness = _matrix(dataset, "hydrostatic_stiffness", rows, cols)
    mass = _mass_matrix(dataset, options, centre, cols)
    present = sorted(set(rows) & set(cols))
    viscous = np.zeros((6, 6))
    fraction = float(options.get("roll_damping", 0.0) or 0.0)
    if fraction > 0.0 and rao_kernel.ROLL in present:
        r = rao_kernel.ROLL
        order = np.argsort(omega)
        viscous[r, r] = rao_kernel.critical_damping_fraction(
            fraction, omega[order], mass[r, r], added[order, r, r], stiffness[r, r]
        )
    # solve on the DOFs the file has (a heave-only dataset is a 1x1 system)
    sub = np.ix_(present, present)
    raos = np.zeros((n_w, force.shape[1], 6), dtype=complex)
    raos[:, :, present] = rao_kernel.motion_raos(
        omega,
        mass[sub],
        added[:, present][:, :, present],
        damping[:, present][:, :, present],
        stiffness[sub],
        excitation[:, :, present],
        viscous[sub],
    )
    return raos


def _wants_solve(options: dict) -> bool:
    return any(options.get(k) is not None for k in ("mass_matrix", "mass", "roll_damping"))


def raos_from_variables(variables: dict[str, _Var], options: dict) -> list[dict]:
    """Inline heading tables (the layout of ``case.sea.read_rao_csv``) from a dataset's
    variables; raises ``_FileError``."""
    dataset = _Dataset(variables)
    for name in ("omega", "wave_direction"):
        if not dataset.has(name):
            raise _FileError(f"the dataset has no {name} coordinate")
    omega = np.asarray(dataset.variables["omega"].data, dtype=float).ravel()
    directions = np.asarray(dataset.variables["wave_direction"].data, dtype=float).ravel()
    centre = np.zeros(3)
    if dataset.has("rotation_center"):
        centre = np.asarray(dataset.variables["rotation_center"].data, dtype=float).ravel()[:3]
        if np.hypot(centre[0], centre[1]) > 1e-9:
            raise _FileError(
                f"the rotation centre is at x = {centre[0]:g} m, y = {centre[1]:g} m",
                "the RAO origin is also the wave reference point (x = y = 0): put the hull's "
                "rotation centre (and the mesh origin) there",
            )
    if dataset.has("RAO") and not (_wants_solve(options) and dataset.has("added_mass")):
        if _wants_solve(options):
            raise _FileError(
                "the case gives mass or roll damping, but the dataset holds only RAOs",
                "remove mass, mass_matrix and roll_damping, or give a file with coefficients",
            )
        values = dataset.array("RAO", ("omega", "wave_direction", "radiating_dof"))
        raos = np.zeros((omega.size, directions.size, 6), dtype=complex)
        raos[:, :, dataset.dof_index("radiating_dof")] = values
    else:
        raos = _solve(dataset, options, omega, centre)
    keep = np.isfinite(omega) & (omega > 0.0)
    if not np.any(keep):
        raise _FileError("the dataset has no finite positive frequency")
    periods = 2.0 * math.pi / omega[keep]
    order = np.argsort(periods)
    periods, raos = periods[order], raos[keep][order]
    if np.any(np.diff(periods) <= 0.0):
        raise _FileError("the dataset lists a frequency twice")
    if not np.all(np.isfinite(raos)):
        raise _FileError("the RAOs are not finite (a singular equation of motion, or NaN data)")
    tables: list[dict[str, Any]] = []
    for j, beta in enumerate(directions):
        table: dict[str, Any] = {"heading": float(math.degrees(beta)), "periods": periods.tolist()}
        for k, dof in enumerate(RAO_DOFS):
            x = raos[:, j, k]
            # round-off of a DOF the heading does not excite (sway in head seas) is zero
            x = np.where(np.abs(x) < NEGLIGIBLE_RAO, 0.0, x)
            scale = math.degrees(1.0) if dof in _ROTATIONS else 1.0
            # exp(-i w t): x(t) = |X| cos(w t - arg X), so arg X is the phase lag
            table[dof] = {
                "amplitude": (np.abs(x) * scale).tolist(),
                "phase": np.degrees(np.angle(x)).tolist(),
            }
        tables.append(table)
    return tables


#: NetCDF RAO files read in this process: (path, mtime, size, options) -> (tables, problems); a
#: batch reads the file of its base case once, not once per variant.
_NETCDF_FILES: dict = {}
_NETCDF_FILES_SIZE = 8
_SOLVE_KEYS = ("mass_matrix", "mass", "centre_of_gravity", "radii_of_gyration", "roll_damping")


def read_rao_netcdf(path: str, options: dict | None = None) -> tuple[list[dict], list[Problem]]:
    """Inline heading tables of a Capytaine/xarray NetCDF RAO file, and the problems found.

    Parameters
    ----------
    path : str
        The NetCDF file.
    options : dict, optional
        The case's ``raos`` block (SI, already unit-converted): ``mass_matrix`` (6 x 6 about
        the rotation centre) or ``mass`` [kg], ``centre_of_gravity`` [m] (in the file's
        axes), ``radii_of_gyration`` [m]; ``roll_damping`` (fraction of critical). Any of
        them makes the reader solve the equation of motion from the file's coefficients.

    Memoised on the file's path, modification time and size and on these options (a copy is
    returned each time).

    Returns
    -------
    tuple
        (tables, problems): tables as :func:`riser_cli.case.sea.read_rao_csv` gives them
        (heading [deg, direction of travel], periods [s], amplitudes [m/m, deg/m], phase lags
        [deg]); problems name the file.
    """
    options = options or {}
    try:
        stat = os.stat(path)
    except OSError:
        stat = None
    relevant = {k: options.get(k) for k in _SOLVE_KEYS}
    key = (
        (os.path.abspath(path), stat.st_mtime_ns, stat.st_size, repr(sorted(relevant.items())))
        if stat
        else None
    )
    if key is not None and key in _NETCDF_FILES:
        tables, problems = _NETCDF_FILES[key]
        return _copy(tables), list(problems)
    tables, problems = _read(path, options)
    if key is not None:
        if len(_NETCDF_FILES) >= _NETCDF_FILES_SIZE:
            _NETCDF_FILES.pop(next(iter(_NETCDF_FILES)))
        _NETCDF_FILES[key] = (_copy(tables), tuple(problems))
    return tables, problems


def _copy(tables: list[dict]) -> list[dict]:
    """A copy of heading tables (numbers, lists of numbers, dicts of lists)."""
    return [
        {
            k: ({d: list(v) for d, v in value.items()} if isinstance(value, dict) else value)
            for k, value in table.items()
        }
        | {"periods": list(table["periods"])}
        for table in tables
    ]


def _read(path: str, options: dict) -> tuple[list[dict], list[Problem]]:
    if not os.path.isfile(path):
        return [], [
            Problem("no such RAO file", file=path, hint="the path is relative to the case file")
        ]
    if os.path.getsize(path) > MAX_NETCDF_BYTES:
        return [], [Problem(f"the RAO file is larger than {MAX_NETCDF_BYTES:,} bytes", file=path)]
    try:
        tables = raos_from_variables(_open(path), options)
    except _FileError as exc:
        return [], [Problem(str(exc), file=path, hint=exc.hint)]
    except (OSError, ValueError, TypeError, KeyError, IndexError) as exc:
        return [], [Problem(f"cannot read the NetCDF RAO file: {exc}", file=path)]
    return tables, []
