"""Lumped-mass line kernel: nodal forces, mass and Jacobians of a 3-D line (no package imports).

The line is a chain of ``n`` nodes joined by ``n - 1`` straight elastic segments (van den Boom,
Dekker & van Elsacker, OTC 5531, 1987, section 2, the DYNFLX model). Node positions ``x`` and
velocities ``v`` have shape (n, 3); z is up. Per node j the equation of motion is

    M_j(x) a_j = F_j(x, v, t)

with the 3x3 nodal mass M_j: the lumped structural and contents mass times I plus the normal and
tangential added mass of the two half segments, each transformed to global axes with its own
direction t (OTC 5531 eq 2: ``a_n (I - t t^T) + a_t t t^T``). F_j collects (OTC 5531 eq 1 list):

- segment tension (eqs 3-6): strain ``e = l / L0 - 1``, tension ``T = EA e + BA de/dt`` along t;
  segments flagged ``no_compression`` (chain, wire) go slack at e < 0;
- bending (eqs 14-22): at node j the angle ``phi`` between segments j-1 and j gives the moment
  ``M = phi / (L0_{j-1}/(2 EI_{j-1}) + L0_j/(2 EI_j))`` (eq 18) about the normal to both
  segments; the shear forces on the three nodes are the exact gradient of the hinge energy
  ``k phi^2 / 2``, so they are moment / segment length normal to each segment (eqs 21-22) and
  conserve energy. An end may carry a hinge against a fixed direction (clamped end through a
  fictitious element of zero length held in the end's orientation; flex joint in series);
- fluid forces (eqs 8-11): Morison drag in local axes on the relative velocity averaged over the
  segment's two nodes, normal ``1/2 rho Cdn D L0 |u_n| u_n`` and tangential
  ``1/2 rho Cdt D L0 |u_t| u_t`` on the same reference area D L0 (the paper's note under eq 9),
  and the fluid-acceleration (Froude-Krylov plus added-mass) force; half of each segment's
  force goes to each of its nodes;
- weight and buoyancy of the wetted fraction of each segment (and of point attachments);
- sea-floor contact: a vertical linear spring with damping per node (section 2, "Sea floor
  forces"), plus regularised Coulomb friction along and across the line (dynamics only);
- tethers: linear springs from a node to a fixed point that go slack when shorter than their
  length ("Buoys and Tether");
- lateral supports: horizontal springs at a node toward a fixed vertical axis, acting beyond a
  radial gap g: ``F = -k max(0, r - g) e`` with r the horizontal distance from the axis and e
  its direction (a guide or keel joint with clearance; no vertical force).

Jacobians ``dF/dx`` and ``dF/dv`` are returned as node-pair 3x3 blocks for offsets -reach..reach
(reach 2 with bending, 1 without), ready for banded factorisation: the paper solves its
tension iteration with the Thomas algorithm on the tridiagonal system; here the full Newton
matrix ``c_a M - dF/dx - c_v dF/dv`` is block-banded and factorised with LAPACK ``dgbtrf``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg.lapack import dgbtrf, dgbtrs

_EYE = np.eye(3)
_SMALL_ANGLE = 1.0e-4


@dataclass
class LineArrays:
    """Per-segment and per-node data of a line (SI units).

    Per-segment arrays have shape (n - 1,), per-node arrays (n,).

    Attributes
    ----------
    unstretched_length : ndarray
        L0 per segment [m].
    axial_stiffness, axial_damping : ndarray
        EA [N] and BA [N*s] per segment (tension = EA e + BA de/dt).
    no_compression : ndarray of bool
        Segments that go slack instead of carrying compression.
    hinge_stiffness : ndarray
        Per node, bending hinge stiffness k_j [N*m/rad] between segments j-1 and j (OTC 5531
        eq 18); ends 0.
    end_stiffness : tuple of float
        Hinge stiffness at the top and bottom against a fixed direction [N*m/rad].
    end_direction : tuple of (3,) ndarray or None
        Fixed tangent (along increasing s) the end hinges act against.
    mass_per_length : ndarray
        Structural mass in air per length, distributed attachments included [kg/m].
    contents_mass_per_length : ndarray
        Contents mass per length below the contents level [kg/m].
    displaced_area : ndarray
        Displaced area per length [m^2] (pi/4 D_b^2 plus distributed buoyancy volume / length).
    normal_drag, tangential_drag : ndarray
        Cdn * D and Cdt * D per segment [m] (drag force 1/2 rho (C D) L0 |u| u).
    normal_added_area, tangential_added_area : ndarray
        Ca_n * displaced area and Ca_t * displaced area [m^2].
    point_mass, point_volume, point_added_mass_coefficient, point_drag_area : ndarray
        Per node lumped attachments: mass [kg], displaced volume [m^3], Ca [-], Cd A [m^2].
    tether_node, tether_anchor, tether_stiffness, tether_length : ndarray
        Tethers: node index (k,), fixed point (k, 3) [m], stiffness (k,) [N/m], length (k,) [m].
    support_node, support_axis, support_stiffness, support_gap : ndarray
        Lateral supports: node index (k,), horizontal position of the axis (k, 2) [m],
        stiffness (k,) [N/m], radial gap (k,) [m].
    water_density, gravity : float
        [kg/m^3], [m/s^2].
    surface_level, contents_level : float
        z of the mean water level (0) and of the contents' free surface [m].
    seabed_level : float
        z of the sea bed [m].
    seabed_stiffness, seabed_damping : float
        Per m of line per m of penetration [N/m/m] and per m of line [N*s/m/m].
    lateral_friction, axial_friction : float
        Coulomb coefficients across and along the line [-].
    friction_velocity : float
        Regularisation speed of the friction [m/s].
    """

    unstretched_length: np.ndarray
    axial_stiffness: np.ndarray
    axial_damping: np.ndarray
    no_compression: np.ndarray
    hinge_stiffness: np.ndarray
    mass_per_length: np.ndarray
    contents_mass_per_length: np.ndarray
    displaced_area: np.ndarray
    normal_drag: np.ndarray
    tangential_drag: np.ndarray
    normal_added_area: np.ndarray
    tangential_added_area: np.ndarray
    point_mass: np.ndarray
    point_volume: np.ndarray
    point_added_mass_coefficient: np.ndarray
    point_drag_area: np.ndarray
    water_density: float
    gravity: float
    seabed_level: float
    seabed_stiffness: float = 0.0
    seabed_damping: float = 0.0
    lateral_friction: float = 0.0
    axial_friction: float = 0.0
    friction_velocity: float = 0.01
    surface_level: float = 0.0
    contents_level: float = 0.0
    end_stiffness: tuple[float, float] = (0.0, 0.0)
    end_direction: tuple[np.ndarray | None, np.ndarray | None] = (None, None)
    tether_node: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    tether_anchor: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    tether_stiffness: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tether_length: np.ndarray = field(default_factory=lambda: np.zeros(0))
    support_node: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    support_axis: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    support_stiffness: np.ndarray = field(default_factory=lambda: np.zeros(0))
    support_gap: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        # constants of the evaluation, computed once
        L0 = self.unstretched_length
        ell = np.zeros(L0.size + 1)
        ell[:-1] += 0.5 * L0
        ell[1:] += 0.5 * L0
        self._node_length = ell
        self._hinges = np.nonzero(self.hinge_stiffness[1:-1] > 0.0)[0] + 1
        self._has_points = bool(np.any(self.point_mass > 0.0) or np.any(self.point_volume > 0.0))
        self._has_point_drag = bool(np.any(self.point_drag_area > 0.0))
        self._has_contents = bool(np.any(self.contents_mass_per_length > 0.0))
        w = self.gravity * (self.mass_per_length + self.contents_mass_per_length)
        self._contact_depth = max(float(np.max(w)) / max(self.seabed_stiffness, 1e-30), 1e-6)

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.unstretched_length.size + 1)

    @property
    def reach(self) -> int:
        """Node offset of the widest Jacobian block (2 with bending, 1 without)."""
        return 2 if self._hinges.size or any(k > 0.0 for k in self.end_stiffness) else 1

    @property
    def node_length(self) -> np.ndarray:
        """Length of line each node stands for, half of each adjacent segment [m]."""
        return self._node_length


@dataclass
class Evaluation:
    """Forces and their derivatives at one state.

    Attributes
    ----------
    force : ndarray, shape (n, 3)
        Total force on every node [N] (prescribed nodes included).
    mass : ndarray, shape (n, 3, 3) or None
        Nodal mass matrices [kg] (None when only M a was asked for).
    dfdx, dfdv : ndarray, shape (2 reach + 1, n, 3, 3) or None
        ``dfdx[reach + d, i] = dF_i / dx_{i+d}`` [N/m] and the same for velocities [N*s/m].
    tension : ndarray, shape (n - 1,)
        Segment effective tension [N].
    strain : ndarray, shape (n - 1,)
        Segment strain [-].
    tangent : ndarray, shape (n - 1, 3)
        Unit vector of each segment.
    angle : ndarray, shape (n,)
        Hinge angle at each node [rad] (ends: against the end direction, 0 without one).
    moment : ndarray, shape (n,)
        Bending moment magnitude at each node [N*m].
    seabed_force : ndarray, shape (n,)
        Vertical sea-floor reaction [N].
    tether_tension : ndarray, shape (k,)
        [N].
    inertia : ndarray, shape (n, 3) or None
        M a for the accelerations passed in [N].
    """

    force: np.ndarray
    mass: np.ndarray | None
    tension: np.ndarray
    strain: np.ndarray
    tangent: np.ndarray
    angle: np.ndarray
    moment: np.ndarray
    seabed_force: np.ndarray
    tether_tension: np.ndarray
    dfdx: np.ndarray | None = None
    dfdv: np.ndarray | None = None
    matrix: np.ndarray | None = None
    inertia: np.ndarray | None = None


def fraction_below(z0: np.ndarray, z1: np.ndarray, level) -> np.ndarray:
    """Fraction of each straight segment from z0 to z1 that lies below ``level`` [-].

    ``level`` is one z for all segments or one per segment (an instantaneous water surface).
    """
    lo, hi = np.minimum(z0, z1), np.maximum(z0, z1)
    if np.all(hi <= level):
        return np.ones_like(lo)
    if np.all(lo >= level):
        return np.zeros_like(lo)
    span = np.maximum(hi - lo, 1e-12)
    frac = np.clip((level - lo) / span, 0.0, 1.0)
    return np.where(hi - lo > 1e-12, frac, (lo < level).astype(float))


def _outer(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., :, None] * b[..., None, :]


def _theta_functions(c: np.ndarray, s: np.ndarray):
    """theta, f = theta / sin(theta) and f' = df/dcos(theta), stable at small angles."""
    theta = np.arctan2(s, c)
    small = theta < _SMALL_ANGLE
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(small, 1.0 + theta**2 / 6.0, theta / s)
        fp = np.where(small, -1.0 / 3.0 - 2.0 * theta**2 / 15.0, (theta * c - s) / s**3)
    return theta, f, fp


def _cross_norm(u: np.ndarray, w: np.ndarray) -> np.ndarray:
    """|u x w| row by row (faster than numpy.cross for (n, 3) arrays)."""
    cx = u[:, 1] * w[:, 2] - u[:, 2] * w[:, 1]
    cy = u[:, 2] * w[:, 0] - u[:, 0] * w[:, 2]
    cz = u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]
    return np.sqrt(cx * cx + cy * cy + cz * cz)


def _hinge(u, w, la, lb, k, hessian=True):
    """Gradients and Hessian blocks of the hinge energy k theta^2 / 2 between directions u, w.

    ``u`` is the direction of vector a (length la), ``w`` of vector b (length lb). Returns
    theta, g_a = dE/da, g_b = dE/db and H_aa, H_ab, H_bb (arrays over hinges; None without
    ``hessian``). With c = cos(theta), f = theta / sin(theta): g_a = -k f h_a, h_a =
    (w - c u) / la = dc/da, and H_aa = -k (f' h_a h_a^T + f dh_a/da), H_ab = -k (f' h_a h_b^T +
    f P_u P_w / (la lb)), P the projections normal to u and w.
    """
    c = np.clip(np.einsum("ij,ij->i", u, w), -1.0, 1.0)
    s = _cross_norm(u, w)
    theta, f, fp = _theta_functions(c, s)
    ha = (w - c[:, None] * u) / la[:, None]
    hb = (u - c[:, None] * w) / lb[:, None]
    kf = k * f
    ga = -kf[:, None] * ha
    gb = -kf[:, None] * hb
    if not hessian:
        return theta, ga, gb, None, None, None
    pu = _EYE - _outer(u, u)
    pw = _EYE - _outer(w, w)
    dha = -(_outer(u, ha) + _outer(ha, u)) / la[:, None, None] - (c / la**2)[:, None, None] * pu
    dhb = -(_outer(w, hb) + _outer(hb, w)) / lb[:, None, None] - (c / lb**2)[:, None, None] * pw
    kf3, kfp = kf[:, None, None], (k * fp)[:, None, None]
    haa = -(kfp * _outer(ha, ha) + kf3 * dha)
    hbb = -(kfp * _outer(hb, hb) + kf3 * dhb)
    hab = -(kfp * _outer(ha, hb) + kf3 * (pu @ pw) / (la * lb)[:, None, None])
    return theta, ga, gb, haa, hab, hbb


def evaluate(
    line: LineArrays,
    x: np.ndarray,
    v: np.ndarray,
    fluid_velocity: np.ndarray | None = None,
    fluid_acceleration: np.ndarray | None = None,
    jacobian: bool = True,
    friction: bool = True,
    slack_stiffness: float = 0.0,
    newton: tuple[float, float] | None = None,
    acceleration: np.ndarray | None = None,
    surface_elevation: np.ndarray | None = None,
) -> Evaluation:
    """Nodal forces, masses and (optionally) Jacobians of the line at state (x, v).

    Parameters
    ----------
    line : LineArrays
    x, v : ndarray, shape (n, 3)
        Node positions [m] and velocities [m/s].
    fluid_velocity, fluid_acceleration : ndarray, shape (n, 3), optional
        Water particle velocity (current plus waves) [m/s] and acceleration [m/s^2] at the
        nodes; zero when absent.
    jacobian : bool
        Also return dF/dx and dF/dv blocks (``dfdx``, ``dfdv``).
    friction : bool
        Include sea-bed friction (off in statics: friction depends on the path).
    slack_stiffness : float
        Fraction of EA that slack segments keep in the Jacobian only (not in the forces), and
        1 % of that as their geometric stiffness, so that a static Newton iteration through
        slack states stays regular.
    newton : (c_a, c_v), optional
        Return instead (in ``matrix``) the Newton matrix ``c_a M - dF/dx - c_v dF/dv`` of an
        implicit step whose acceleration and velocity change by c_a and c_v per unit move
        (faster than forming dF/dx and dF/dv apart).
    acceleration : ndarray, shape (n, 3), optional
        Nodal accelerations [m/s^2]: the inertia forces M a are returned in ``inertia``, and
        without ``jacobian`` or ``newton`` the mass matrices themselves are not formed (a time
        step's residual needs only M a).
    surface_elevation : ndarray, shape (n,), optional
        Wave elevation above ``surface_level`` over each node [m]: segments are then wetted
        (buoyancy, added mass, fluid forces) to the instantaneous surface, the mean of their
        two nodes' values, and point attachments to their node's; default the still surface.
        Its derivative with respect to the positions is left out of the Jacobian.
    """
    n = x.shape[0]
    rho, g = line.water_density, line.gravity
    L0 = line.unstretched_length
    reach = line.reach
    want = jacobian or newton is not None
    force = np.zeros((n, 3))
    # Jacobian pieces by pattern (see _assemble): opposite-sign segment forces (tension),
    # same-sign segment forces depending on the segment vector (drag), forces depending on the
    # segment-mean velocity (drag), node diagonals, and full bending blocks
    x_opp: np.ndarray | None = None
    v_opp: np.ndarray | None = None
    x_same: np.ndarray | None = None
    v_avg: np.ndarray | None = None
    x_diag = np.zeros((n, 3, 3)) if want else None
    v_diag = np.zeros((n, 3, 3)) if want else None
    bend: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []

    # --- axial tension (OTC 5531 eqs 3-7)
    d = x[1:] - x[:-1]
    length = np.sqrt(np.einsum("ij,ij->i", d, d))
    t = d / length[:, None]
    dv = v[1:] - v[:-1]
    strain = length / L0 - 1.0
    strain_rate = np.einsum("ij,ij->i", t, dv) / L0
    taut = ~line.no_compression | (strain > 0.0)
    elastic = np.where(taut, line.axial_stiffness * strain, 0.0)
    damping = np.where(taut, line.axial_damping * strain_rate, 0.0)
    tension = elastic + damping
    pull = tension[:, None] * t
    force[:-1] += pull
    force[1:] -= pull
    need_mass = want or acceleration is None
    if want or need_mass:
        tt = _outer(t, t)
        ptt = _EYE - tt
    if want:
        ea_eff = np.where(taut, 1.0, slack_stiffness) * line.axial_stiffness
        geo = elastic
        if slack_stiffness > 0.0:
            # a floor on the geometric stiffness keeps slack (zero tension) segments regular
            geo = np.where(elastic > 0.0, elastic, 1e-2 * slack_stiffness * line.axial_stiffness)
        x_opp = (ea_eff / L0)[:, None, None] * tt + (geo / length)[:, None, None] * ptt
        v_opp = (np.where(taut, line.axial_damping, 0.0) / L0)[:, None, None] * tt

    # --- bending hinges (OTC 5531 eqs 14-22)
    angle = np.zeros(n)
    moment = np.zeros(n)
    kh = line.hinge_stiffness
    j = line._hinges
    if j.size:
        theta, ga, gb, haa, hab, hbb = _hinge(
            t[j - 1], t[j], length[j - 1], length[j], kh[j], hessian=want
        )
        angle[j] = theta
        moment[j] = kh[j] * theta
        force[j - 1] += ga
        force[j] += gb - ga
        force[j + 1] -= gb
        if want:
            bend.append((j, haa, hab, hbb))
    for end, (k_end, direction) in enumerate(
        zip(line.end_stiffness, line.end_direction, strict=True)
    ):
        if k_end <= 0.0 or direction is None:
            continue
        e = np.asarray(direction, dtype=float)[None, :]
        one, ke = np.ones(1), np.array([k_end])
        if end == 0:
            # fixed direction e before segment 0 (vector a fixed, b = segment 0)
            theta, _, gb, _, _, hbb = _hinge(e, t[:1], one, length[:1], ke, hessian=want)
            angle[0], moment[0] = theta[0], k_end * theta[0]
            force[0] += gb[0]
            force[1] -= gb[0]
            if x_opp is not None:  # that is, want
                x_opp = x_opp.copy()
                x_opp[0] += hbb[0]
        else:
            theta, ga, _, haa, _, _ = _hinge(t[-1:], e, length[-1:], one, ke, hessian=want)
            angle[-1], moment[-1] = theta[0], k_end * theta[0]
            force[-2] += ga[0]
            force[-1] -= ga[0]
            if x_opp is not None:  # that is, want
                x_opp = x_opp.copy()
                x_opp[-1] += haa[0]

    # --- weight, buoyancy, added mass, fluid forces per segment
    z = x[:, 2]
    if surface_elevation is None:
        node_surface = line.surface_level
        wet = fraction_below(z[:-1], z[1:], line.surface_level)
    else:
        node_surface = line.surface_level + np.asarray(surface_elevation, dtype=float)
        wet = fraction_below(z[:-1], z[1:], 0.5 * (node_surface[:-1] + node_surface[1:]))
    full = fraction_below(z[:-1], z[1:], line.contents_level) if line._has_contents else 0.0
    seg_mass = (line.mass_per_length + line.contents_mass_per_length * full) * L0
    seg_weight = g * (seg_mass - rho * line.displaced_area * L0 * wet)
    force[:-1, 2] -= 0.5 * seg_weight
    force[1:, 2] -= 0.5 * seg_weight
    an = rho * line.normal_added_area * L0 * wet
    at = rho * line.tangential_added_area * L0 * wet
    node_mass = np.zeros(n)
    node_mass[:-1] += 0.5 * seg_mass
    node_mass[1:] += 0.5 * seg_mass
    mass: np.ndarray | None = None
    if need_mass:
        seg_added = 0.5 * (an[:, None, None] * ptt + at[:, None, None] * tt)
        mass = np.zeros((n, 3, 3))
        mass[:-1] += seg_added
        mass[1:] += seg_added
    inertia: np.ndarray | None = None
    if acceleration is not None:
        # M a without forming M: half of each segment's added mass acts on each of its nodes'
        # accelerations, split into parts normal and along the segment
        inertia = np.zeros((n, 3))
        for part, target in (
            (acceleration[:-1], slice(None, -1)),
            (acceleration[1:], slice(1, None)),
        ):
            at_t = np.einsum("ij,ij->i", part, t)
            normal = part - at_t[:, None] * t
            inertia[target] += 0.5 * (an[:, None] * normal + (at * at_t)[:, None] * t)

    u_f = fluid_velocity
    mean_v = 0.5 * (v[:-1] + v[1:])
    rel = -mean_v if u_f is None else 0.5 * (u_f[:-1] + u_f[1:]) - mean_v
    ut = np.einsum("ij,ij->i", rel, t)
    un = rel - ut[:, None] * t
    un_mag = np.sqrt(np.einsum("ij,ij->i", un, un))
    cn = 0.5 * rho * line.normal_drag * L0 * wet
    ct = 0.5 * rho * line.tangential_drag * L0 * wet
    abs_ut = np.abs(ut)
    f_drag = (cn * un_mag)[:, None] * un + (ct * abs_ut * ut)[:, None] * t
    if fluid_acceleration is not None:
        acc = 0.5 * (fluid_acceleration[:-1] + fluid_acceleration[1:])
        vol = rho * line.displaced_area * L0 * wet
        acc_t = np.einsum("ij,ij->i", acc, t)
        acc_n = acc - acc_t[:, None] * t
        f_drag += (vol + an)[:, None] * acc_n + ((vol + at) * acc_t)[:, None] * t
    half_drag = 0.5 * f_drag
    force[:-1] += half_drag
    force[1:] += half_drag
    if want and (np.any(cn > 0.0) or np.any(ct > 0.0)):
        safe = np.maximum(un_mag, 1e-12)[:, None, None]
        nn = np.where(un_mag[:, None, None] > 1e-12, _outer(un, un) / safe, 0.0)
        cnu = (cn * un_mag)[:, None, None]
        # derivative of the segment drag with respect to the relative velocity; the nodes move
        # the relative velocity by -1/2 each and take half the force each
        d_rel = cnu * ptt + cn[:, None, None] * nn + (2.0 * ct * abs_ut)[:, None, None] * tt
        v_avg = -0.25 * d_rel
        # derivative through the segment direction: d un / dt = -(u.t) I - t u^T
        tu = _outer(t, rel)
        dun_dt = -ut[:, None, None] * _EYE - tu
        dfn_dt = cnu * dun_dt + cn[:, None, None] * (nn @ dun_dt)
        dft_dt = ct[:, None, None] * (
            2.0 * abs_ut[:, None, None] * tu + (abs_ut * ut)[:, None, None] * _EYE
        )
        x_same = 0.5 * (dfn_dt + dft_dt) @ (ptt / length[:, None, None])

    # --- point attachments (clump weights, buoys, bottom mass)
    if line._has_points:
        pv = line.point_volume
        submerged = z < node_surface
        force[:, 2] -= g * (line.point_mass - rho * pv * submerged)
        node_mass += line.point_mass
        added = line.point_added_mass_coefficient * rho * pv * submerged
        if fluid_acceleration is not None:
            # Froude-Krylov and added-mass force of the water's acceleration, (1 + Ca) rho V a
            force += (rho * pv * submerged + added)[:, None] * fluid_acceleration
        if mass is not None:
            mass += added[:, None, None] * _EYE
        if inertia is not None:
            inertia += added[:, None] * acceleration
    if line._has_point_drag:
        cda = line.point_drag_area * (z < node_surface)
        ur = -v if u_f is None else u_f - v
        um = np.sqrt(np.einsum("ij,ij->i", ur, ur))
        cp = 0.5 * rho * cda
        force += (cp * um)[:, None] * ur
        if v_diag is not None:  # that is, want
            uu = np.where(
                um[:, None, None] > 1e-12,
                _outer(ur, ur) / np.maximum(um, 1e-12)[:, None, None],
                0.0,
            )
            v_diag -= (cp * um)[:, None, None] * _EYE + cp[:, None, None] * uu
    if mass is not None:
        idx = np.arange(3)
        mass[:, idx, idx] += node_mass[:, None]
    if inertia is not None and acceleration is not None:  # one is None when the other is
        inertia += node_mass[:, None] * acceleration

    # --- sea-floor springs with damping, and friction
    seabed_force = np.zeros(n)
    if line.seabed_stiffness > 0.0:
        pen = line.seabed_level - z
        contact = pen > 0.0
        if contact.any():
            ell = line._node_length
            # spring and damping build up over the first few millimetres of penetration (the
            # static sinking of the line, its weight over the spring), so that the contact force
            # and its slope are continuous at touch-down: a Newton iteration then does not
            # cycle across it. The spring force is k p^2 / (2 delta) below delta and
            # k (p - delta/2) beyond; the contact never pulls.
            depth = line._contact_depth
            ramp = np.clip(pen / depth, 0.0, 1.0) * contact
            k_line = line.seabed_stiffness * ell
            spring = (
                k_line * np.where(pen < depth, 0.5 * pen**2 / depth, pen - 0.5 * depth) * contact
            )
            cz = line.seabed_damping * ell * ramp
            fz = spring - cz * v[:, 2]
            pulls = fz < 0.0
            fz = np.where(pulls, 0.0, fz)
            seabed_force = fz
            force[:, 2] += fz
            dn = None
            if x_diag is not None and v_diag is not None:  # that is, want
                partial = (ramp < 1.0) & contact
                dk = k_line * ramp - line.seabed_damping * ell * v[:, 2] * partial / depth
                x_diag[:, 2, 2] -= np.where(pulls, 0.0, dk)
                v_diag[:, 2, 2] -= np.where(pulls, 0.0, cz)
                # dN/dz and dN/dv_z, through which the friction depends on the vertical motion
                dn = (-np.where(pulls, 0.0, dk), -np.where(pulls, 0.0, cz))
            if friction and (line.axial_friction > 0.0 or line.lateral_friction > 0.0):
                _friction(line, force, x_diag, v_diag, t, v, fz * contact, dn)

    # --- tethers
    tether_tension = np.zeros(line.tether_node.size)
    if line.tether_node.size:
        jt = line.tether_node
        dt_ = x[jt] - line.tether_anchor
        lt = np.linalg.norm(dt_, axis=1)
        et = dt_ / lt[:, None]
        stretch = lt - line.tether_length
        tight = stretch > 0.0
        tether_tension = np.where(tight, line.tether_stiffness * stretch, 0.0)
        np.add.at(force, jt, -tether_tension[:, None] * et)
        if x_diag is not None:  # that is, want
            ee = _outer(et, et)
            kt = (line.tether_stiffness * tight)[:, None, None] * ee + (tether_tension / lt)[
                :, None, None
            ] * (_EYE - ee)
            np.add.at(x_diag, jt, -kt)

    # --- lateral supports (horizontal, beyond the gap)
    if line.support_node.size:
        js = line.support_node
        dh = x[js, :2] - line.support_axis
        r = np.hypot(dh[:, 0], dh[:, 1])
        safe = np.where(r > 0.0, r, 1.0)
        eh = dh / safe[:, None]
        stretch = np.maximum(r - line.support_gap, 0.0)
        push = line.support_stiffness * stretch
        np.add.at(force[:, :2], js, -push[:, None] * eh)
        if x_diag is not None:
            ee = eh[:, :, None] * eh[:, None, :]
            touching = (stretch > 0.0)[:, None, None]
            ks = touching * (
                line.support_stiffness[:, None, None] * ee
                + (push / safe)[:, None, None] * (np.eye(2) - ee)
            )
            block = np.zeros((js.size, 3, 3))
            block[:, :2, :2] = ks
            np.add.at(x_diag, js, -block)

    ev = Evaluation(
        force=force,
        mass=mass,
        tension=tension,
        strain=strain,
        tangent=t,
        angle=angle,
        moment=moment,
        seabed_force=seabed_force,
        tether_tension=tether_tension,
        inertia=inertia,
    )
    if jacobian:
        ev.dfdx = _assemble(reach, n, x_opp, x_same, None, x_diag, bend, 1.0)
        ev.dfdv = _assemble(reach, n, v_opp, None, v_avg, v_diag, [], 1.0)
    if newton is not None:
        if x_opp is None or v_opp is None or x_diag is None or v_diag is None or mass is None:
            raise AssertionError("the Newton matrix needs the Jacobian pieces and the masses")
        c_a, c_v = newton
        opp = -x_opp if c_v == 0.0 else -x_opp - c_v * v_opp
        diag = -x_diag if c_v == 0.0 else -x_diag - c_v * v_diag
        if c_a != 0.0:
            diag = diag + c_a * mass
        avg = None if v_avg is None or c_v == 0.0 else -c_v * v_avg
        same = None if x_same is None else -x_same
        ev.matrix = _assemble(reach, n, opp, same, avg, diag, bend, -1.0)
    return ev


def _assemble(reach, n, opp, same, avg, diag, bend, bend_sign):
    """Node-pair blocks (2 reach + 1, n, 3, 3) from segment-pattern pieces.

    For segment k between nodes k and k+1: ``opp`` B adds -B, +B / +B, -B (force +f on k, -f
    on k+1, f depending on d = x_{k+1} - x_k); ``same`` G adds -G, +G / -G, +G (the same force
    on both nodes); ``avg`` Q adds Q to all four (a force shared by both nodes depending on
    their mean); ``diag`` adds node blocks; ``bend`` holds hinge Hessians (added times
    ``-bend_sign``... see below: with bend_sign 1 the result is dF/dx, with -1 it is -dF/dx).
    """
    out = np.zeros((2 * reach + 1, n, 3, 3))
    c, up, lo = out[reach], out[reach + 1], out[reach - 1]
    if opp is not None:
        c[:-1] -= opp
        c[1:] -= opp
        up[:-1] += opp
        lo[1:] += opp
    if same is not None:
        c[:-1] -= same
        c[1:] += same
        up[:-1] += same
        lo[1:] -= same
    if avg is not None:
        c[:-1] += avg
        c[1:] += avg
        up[:-1] += avg
        lo[1:] += avg
    if diag is not None:
        c += diag
    for j, haa, hab, hbb in bend:
        # dF/dx = -Hessian of the hinge energy over nodes (j-1, j, j+1)
        hba = np.swapaxes(hab, 1, 2)
        s = -bend_sign
        pairs = (
            (-1, -1, haa),
            (0, 0, haa - hab - hba + hbb),
            (1, 1, hbb),
            (-1, 0, hab - haa),
            (0, 1, hab - hbb),
            (-1, 1, -hab),
        )
        for p, q, b in pairs:
            out[reach + q - p, j + p] += s * b
            if p != q:
                out[reach + p - q, j + q] += s * np.swapaxes(b, 1, 2)
    return out


def _horizontal_tangent(t: np.ndarray, n: int) -> np.ndarray:
    """Unit horizontal direction of the line at each node (mean of its segments; 0 if vertical)."""
    tn = np.zeros((n, 3))
    tn[:-1] += t
    tn[1:] += t
    tn[:, 2] = 0.0
    norm = np.linalg.norm(tn, axis=1)
    return np.where(norm[:, None] > 1e-12, tn / np.maximum(norm, 1e-12)[:, None], 0.0)


def limit_friction_step(
    line: LineArrays, x: np.ndarray, v: np.ndarray, dx: np.ndarray, c_v: float
) -> np.ndarray:
    """A Newton correction ``dx`` of an implicit step with no sliding velocity jumping across zero.

    Beyond the regularisation speed v_c the friction of :func:`_friction` is nearly constant, so
    a Newton step from there does not see it and can carry a node's sliding velocity to the far
    side of zero, from where the next step carries it back: the iteration cycles (with an
    amplitude of about mu N over the inertia's m c_a / c_v), whatever the time step. Where the
    velocity after the correction, ``v + c_v dx`` (``c_v = dv/dq`` of the scheme), would change
    sign along or across the line coming from beyond v_c, that component of the correction is
    cut to bring it to zero instead: inside the band, where the law is steep and its slope
    guides the next step (Newton on the sigmoid converges from its inflection point).

    Parameters
    ----------
    line : LineArrays
    x, v : ndarray, shape (n, 3)
        Positions [m] and velocities [m/s] of the current iterate.
    dx : ndarray, shape (n, 3)
        Newton correction of the positions [m].
    c_v : float
        Change of the velocities per unit change of the positions [1/s].

    Returns
    -------
    ndarray, shape (n, 3)
        The correction, limited (a new array; ``dx`` itself when nothing is cut).
    """
    if line.seabed_stiffness <= 0.0 or max(line.axial_friction, line.lateral_friction) <= 0.0:
        return dx
    contact = x[:, 2] < line.seabed_level
    if not contact.any():
        return dx
    d = x[1:] - x[:-1]
    th = _horizontal_tangent(d / np.linalg.norm(d, axis=1)[:, None], x.shape[0])
    vc = line.friction_velocity
    vh, dvh = v.copy(), c_v * dx
    vh[:, 2] = dvh[:, 2] = 0.0
    va = np.einsum("ij,ij->i", vh, th)
    dva = np.einsum("ij,ij->i", dvh, th)
    vl = vh - va[:, None] * th
    dvl = dvh - dva[:, None] * th
    cut_a = contact & (line.axial_friction > 0.0) & (np.abs(va) > vc) & (va * (va + dva) < 0.0)
    lat2 = np.einsum("ij,ij->i", vl, vl)
    cut_l = (
        contact
        & (line.lateral_friction > 0.0)
        & (lat2 > vc * vc)
        & (np.einsum("ij,ij->i", vl, vl + dvl) < 0.0)
    )
    if not (cut_a.any() or cut_l.any()):
        return dx
    out = dx.copy()
    # new sliding velocity component zero: correction -v / c_v in place of the step's own
    out[cut_a] -= ((dva[cut_a] + va[cut_a]) / c_v)[:, None] * th[cut_a]
    out[cut_l] -= (dvl[cut_l] + vl[cut_l]) / c_v
    return out


def _friction(line, force, x_diag, v_diag, t, v, normal, dn):
    """Regularised Coulomb friction on nodes in contact (along and across the line).

    ``F = -mu N g(v)`` with ``g(v) = v / sqrt(|v|^2 + v_c^2)`` per direction: Coulomb above the
    regularisation speed v_c, viscous below it (so the implicit schemes see a smooth law).
    With ``dn = (dN/dz, dN/dv_z)`` per node the Jacobian blocks get the derivatives with respect
    to the horizontal velocity and, through the normal force N, to the vertical position and
    velocity (so dF/dv is exact, and nodes touching down take fewer Newton iterations); the
    dependence on the line's direction is left out of dF/dx.
    """
    th = _horizontal_tangent(t, v.shape[0])
    vh = v.copy()
    vh[:, 2] = 0.0
    va = np.einsum("ij,ij->i", vh, th)
    vl = vh - va[:, None] * th
    c2 = line.friction_velocity**2
    ra = np.sqrt(va**2 + c2)
    vl2 = np.einsum("ij,ij->i", vl, vl)
    rl = np.sqrt(vl2 + c2)
    fa = line.axial_friction * normal
    fl = line.lateral_friction * normal
    # friction per unit normal force
    unit = (line.axial_friction * va / ra)[:, None] * th
    unit += (line.lateral_friction / rl)[:, None] * vl
    force -= normal[:, None] * unit
    if dn is not None:
        tth = _outer(th, th)
        plat = _EYE - tth
        plat[:, 2, :] = 0.0
        plat[:, :, 2] = 0.0
        v_diag -= (fa * c2 / ra**3)[:, None, None] * tth
        v_diag -= (fl / rl)[:, None, None] * (plat - _outer(vl, vl) / (rl**2)[:, None, None])
        dn_dz, dn_dvz = dn
        x_diag[:, :, 2] -= unit * dn_dz[:, None]
        v_diag[:, :, 2] -= unit * dn_dvz[:, None]


def potential_energy(line: LineArrays, x: np.ndarray) -> float:
    """Potential energy of the conservative forces [J] (energy checks).

    Strain energy of the segments (slack segments store none), hinge energy, gravity and
    buoyancy of fully submerged or fully dry segments and point attachments, sea-bed springs
    and tethers. Buoyancy of segments crossing the water line is taken at the current wetted
    fraction (exact only away from the surface).
    """
    L0 = line.unstretched_length
    d = x[1:] - x[:-1]
    length = np.linalg.norm(d, axis=1)
    strain = length / L0 - 1.0
    taut = ~line.no_compression | (strain > 0.0)
    energy = float(np.sum(np.where(taut, 0.5 * line.axial_stiffness * strain**2 * L0, 0.0)))
    t = d / length[:, None]
    kh = line.hinge_stiffness
    j = np.nonzero(kh[1:-1] > 0.0)[0] + 1
    if j.size:
        c = np.clip(np.einsum("ij,ij->i", t[j - 1], t[j]), -1.0, 1.0)
        s = _cross_norm(t[j - 1], t[j])
        energy += float(np.sum(0.5 * kh[j] * np.arctan2(s, c) ** 2))
    for end, (k_end, direction) in enumerate(
        zip(line.end_stiffness, line.end_direction, strict=True)
    ):
        if k_end > 0.0 and direction is not None:
            seg = t[0] if end == 0 else t[-1]
            c_end = float(np.clip(np.dot(seg, direction), -1.0, 1.0))
            s_end = float(np.linalg.norm(np.cross(seg, direction)))
            energy += 0.5 * k_end * np.arctan2(s_end, c_end) ** 2
    z = x[:, 2]
    g, rho = line.gravity, line.water_density
    wet = fraction_below(z[:-1], z[1:], line.surface_level)
    full = fraction_below(z[:-1], z[1:], line.contents_level)
    seg_weight = g * (
        (line.mass_per_length + line.contents_mass_per_length * full) * L0
        - rho * line.displaced_area * L0 * wet
    )
    energy += float(np.sum(seg_weight * 0.5 * (z[:-1] + z[1:])))
    submerged = z < line.surface_level
    energy += float(np.sum(g * (line.point_mass - rho * line.point_volume * submerged) * z))
    if line.seabed_stiffness > 0.0:
        # integral of the smoothed spring law of evaluate()
        pen = np.maximum(line.seabed_level - z, 0.0)
        dep = line._contact_depth
        per = np.where(
            pen < dep, pen**3 / (6.0 * dep), 0.5 * pen**2 - 0.5 * dep * pen + dep**2 / 6.0
        )
        energy += float(np.sum(line.seabed_stiffness * line.node_length * per))
    if line.tether_node.size:
        lt = np.linalg.norm(x[line.tether_node] - line.tether_anchor, axis=1)
        stretch = np.maximum(lt - line.tether_length, 0.0)
        energy += float(np.sum(0.5 * line.tether_stiffness * stretch**2))
    if line.support_node.size:
        dh = x[line.support_node, :2] - line.support_axis
        stretch = np.maximum(np.hypot(dh[:, 0], dh[:, 1]) - line.support_gap, 0.0)
        energy += float(np.sum(0.5 * line.support_stiffness * stretch**2))
    return energy


def kinetic_energy(mass: np.ndarray, v: np.ndarray) -> float:
    """Kinetic energy 1/2 v^T M v of nodal mass blocks (n, 3, 3) [J]."""
    return float(0.5 * np.einsum("ni,nij,nj->", v, mass, v))


class BandedMatrix:
    """Block-banded Newton matrices of a line in LAPACK general band storage.

    DOF ``3 i + c`` is component c of node i. A block ``blocks[reach + d, i]`` couples node i
    to node i + d; the half bandwidth is ``3 reach + 2``. Prescribed DOFs get identity rows so
    that their corrections are zero.
    """

    def __init__(self, n_nodes: int, reach: int, prescribed: np.ndarray):
        self.n_nodes = n_nodes
        self.reach = reach
        self.size = 3 * n_nodes
        self.kl = self.ku = 3 * reach + 2
        rows, cols, src = [], [], []
        flat = np.arange((2 * reach + 1) * n_nodes * 9).reshape(2 * reach + 1, n_nodes, 3, 3)
        for off in range(-reach, reach + 1):
            i = np.arange(max(0, -off), min(n_nodes, n_nodes - off))
            for a in range(3):
                for b in range(3):
                    r = 3 * i + a
                    c = 3 * (i + off) + b
                    rows.append(self.kl + self.ku + r - c)
                    cols.append(c)
                    src.append(flat[reach + off, i, a, b])
        self._rows = np.concatenate(rows)
        self._cols = np.concatenate(cols)
        self._src = np.concatenate(src)
        self.prescribed = np.asarray(prescribed, dtype=bool).reshape(-1)
        fixed = np.nonzero(self.prescribed)[0]
        pr, pc = [], []
        for row in fixed.tolist():
            c = np.arange(max(0, row - self.kl), min(self.size, row + self.ku + 1))
            pr.append(self.kl + self.ku + row - c)
            pc.append(c)
        self._prow = np.concatenate(pr) if pr else np.zeros(0, dtype=int)
        self._pcol = np.concatenate(pc) if pc else np.zeros(0, dtype=int)
        self._fixed = fixed
        self._lu = None
        self._piv = None

    def factor(self, blocks: np.ndarray) -> bool:
        """Assemble ``blocks`` (2 reach + 1, n, 3, 3) and LU-factorise; False if singular."""
        ab = np.zeros((2 * self.kl + self.ku + 1, self.size))
        ab[self._rows, self._cols] = blocks.reshape(-1)[self._src]
        ab[self._prow, self._pcol] = 0.0
        ab[self.kl + self.ku, self._fixed] = 1.0
        lu, piv, info = dgbtrf(ab, self.kl, self.ku)
        if info != 0:
            self._lu = None
            return False
        self._lu, self._piv = lu, piv
        return True

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """Solve with the last factorisation; ``rhs`` (n, 3), prescribed entries ignored."""
        b = rhs.reshape(-1).copy()
        b[self._fixed] = 0.0
        x, info = dgbtrs(self._lu, self.kl, self.ku, b, self._piv)
        if info != 0:
            raise np.linalg.LinAlgError("banded solve failed")
        return x.reshape(-1, 3)


# ----------------------------------------------------------------------------- integrators


class GeneralizedAlpha:
    """Generalized-alpha time integration (Chung & Hulbert 1993) in the form of Arnold & Bruls
    (2007), equilibrium at t_{n+1} with an algorithmic acceleration ``a``::

        q_{n+1} = q_n + h v_n + h^2 (1/2 - beta) a_n + h^2 beta a_{n+1}
        v_{n+1} = v_n + h (1 - gamma) a_n + h gamma a_{n+1}
        (1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) qdd_{n+1} + alpha_f qdd_n

    with ``alpha_m = (2 rho - 1)/(rho + 1)``, ``alpha_f = rho/(rho + 1)``,
    ``gamma = 1/2 + alpha_f - alpha_m``, ``beta = (gamma + 1/2)^2 / 4``: second order, with the
    spectral radius ``rho`` at infinite frequency setting the numerical damping (1 = none, the
    trapezoidal rule; 0 = asymptotic annihilation).
    """

    def __init__(self, h: float, spectral_radius: float, q0, v0, qdd0):
        rho = float(spectral_radius)
        self.h = h
        self.alpha_m = (2.0 * rho - 1.0) / (rho + 1.0)
        self.alpha_f = rho / (rho + 1.0)
        self.gamma = 0.5 + self.alpha_f - self.alpha_m
        self.beta = 0.25 * (self.gamma + 0.5) ** 2
        self.q, self.v, self.qdd = q0.copy(), v0.copy(), qdd0.copy()
        self.a = qdd0.copy()
        self.c_a = (1.0 - self.alpha_m) / ((1.0 - self.alpha_f) * h * h * self.beta)
        self.c_v = self.gamma / (h * self.beta)

    def predict(self) -> np.ndarray:
        """Starting guess for q_{n+1} (constant algorithmic acceleration)."""
        h = self.h
        return self.q + h * self.v + h * h * 0.5 * self.a

    def rates(self, q: np.ndarray):
        """v_{n+1} and qdd_{n+1} for a trial q_{n+1}."""
        h, b, gm = self.h, self.beta, self.gamma
        a_new = (q - self.q - h * self.v - h * h * (0.5 - b) * self.a) / (h * h * b)
        v = self.v + h * (1.0 - gm) * self.a + h * gm * a_new
        qdd = ((1.0 - self.alpha_m) * a_new + self.alpha_m * self.a - self.alpha_f * self.qdd) / (
            1.0 - self.alpha_f
        )
        return v, qdd

    def commit(self, q: np.ndarray, v: np.ndarray, qdd: np.ndarray) -> None:
        """Accept the step (q, v, qdd at t_{n+1})."""
        h, b = self.h, self.beta
        self.a = (q - self.q - h * self.v - h * h * (0.5 - b) * self.a) / (h * h * b)
        self.q, self.v, self.qdd = q.copy(), v.copy(), qdd.copy()


class Houbolt:
    """Houbolt's implicit scheme (Houbolt 1950; Bathe & Wilson 1976, the paper's ref [1]):
    backward differences through four positions::

        qdd_{n+1} = (2 q_{n+1} - 5 q_n + 4 q_{n-1} - q_{n-2}) / h^2
        v_{n+1}   = (11 q_{n+1} - 18 q_n + 9 q_{n-1} - 2 q_{n-2}) / (6 h)

    started from rest (q_{-1} = q_{-2} = q_0), second order and strongly damped at high
    frequency, as used in DYNFLX (OTC 5531 eqs 4-5).
    """

    def __init__(self, h: float, q0):
        self.h = h
        self.hist = [q0.copy(), q0.copy(), q0.copy()]  # q_n, q_{n-1}, q_{n-2}
        self.v = np.zeros_like(q0)
        self.qdd = np.zeros_like(q0)
        self.c_a = 2.0 / h**2
        self.c_v = 11.0 / (6.0 * h)

    @property
    def q(self) -> np.ndarray:
        """Latest accepted positions."""
        return self.hist[0]

    def predict(self) -> np.ndarray:
        """Quadratic extrapolation of the last three positions."""
        q0, q1, q2 = self.hist
        return 3.0 * q0 - 3.0 * q1 + q2

    def rates(self, q: np.ndarray):
        """v_{n+1} and qdd_{n+1} for a trial q_{n+1}."""
        q0, q1, q2 = self.hist
        h = self.h
        v = (11.0 * q - 18.0 * q0 + 9.0 * q1 - 2.0 * q2) / (6.0 * h)
        qdd = (2.0 * q - 5.0 * q0 + 4.0 * q1 - q2) / (h * h)
        return v, qdd

    def commit(self, q: np.ndarray, v: np.ndarray, qdd: np.ndarray) -> None:
        """Accept the step."""
        self.hist = [q.copy(), self.hist[0], self.hist[1]]
        self.v, self.qdd = v.copy(), qdd.copy()
