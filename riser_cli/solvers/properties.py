"""Section properties and the static tension profile of the riser (no solving needed).

Effective tension ``T(s) = T_top - integral_0^s w ds`` (Kirk et al. 1979 eq 1, the term
``T0 - g mu_s x``; spec "Derived quantities"); wall tension and pressures as in
:mod:`riser_cli.physics.properties`.
"""

from __future__ import annotations

from dataclasses import dataclass

from riser_cli.model.analyses import PropertiesSettings
from riser_cli.model.case import Case
from riser_cli.model.diagnostics import Diagnostic
from riser_cli.physics.mesh import build_mesh
from riser_cli.physics.properties import (
    DiscreteRiser,
    SectionProperties,
    bottom_mass_weight,
    discretise,
    operating_tension_change,
    section_properties,
    total_effective_weight,
)

#: Stations of the tension profile when the case gives no mesh.
DEFAULT_ELEMENTS = 100


@dataclass(frozen=True)
class PropertiesResult:
    """Derived properties and the tension profile.

    Attributes
    ----------
    sections : tuple of SectionProperties
        One per section, in order.
    line : DiscreteRiser
        Properties, tension and pressures on the mesh.
    riser_weight : float
        Effective weight of the pipe [N] (bottom mass excluded).
    bottom_mass_weight : float
        Effective weight of the bottom mass [N].
    warnings : tuple of Diagnostic
    """

    sections: tuple[SectionProperties, ...]
    line: DiscreteRiser
    riser_weight: float
    bottom_mass_weight: float
    warnings: tuple[Diagnostic, ...] = ()

    @property
    def tension_ratio(self) -> float:
        """Top tension / effective weight of the riser, Kirk et al. 1979's T_r [-]."""
        return self.line.top_tension / self.riser_weight if self.riser_weight > 0 else float("inf")


def solve_properties(case: Case, settings: PropertiesSettings) -> PropertiesResult:
    """Evaluate section properties and the effective and wall tension along the riser."""
    riser, env = case.riser, case.environment
    mesh = build_mesh(riser, settings.mesh, default_elements=DEFAULT_ELEMENTS)
    line = discretise(riser, env, mesh)
    props = tuple(section_properties(s, riser.contents_density, env) for s in riser.sections)
    warnings = []
    if riser.top.position is not None and riser.bottom.position is not None:
        # a line laid out between two points: the vertical tension profile does not apply
        warnings.append(
            Diagnostic(
                "tension-profile-vertical",
                "the tension profile of the properties analysis is that of a vertical riser; "
                "this line is laid out between two end positions",
                "This warning appears because the line is not near-vertical; its tensions "
                "come from the lumped_mass analysis.",
                source="properties",
            )
        )
        return PropertiesResult(
            sections=props,
            line=line,
            riser_weight=total_effective_weight(riser, env),
            bottom_mass_weight=bottom_mass_weight(riser, env),
            warnings=tuple(warnings),
        )
    low = line.effective_tension <= 0.0
    if riser.bottom.connection == "free":
        low[-1] = False  # a free end carries only what hangs from it, zero with no bottom mass
    if low.any():
        s_low = mesh.nodes[low]
        thermal = operating_tension_change(riser, env)
        why = (
            f", {thermal / 1e3:.1f} kN of it from the restrained thermal growth"
            if thermal < 0.0
            else ""
        )
        warnings.append(
            Diagnostic(
                "non-positive-effective-tension",
                f"the effective tension is zero or negative from s = {s_low.min():.1f} m to "
                f"s = {s_low.max():.1f} m (minimum {line.effective_tension.min() / 1e3:.1f} kN"
                f"{why})",
                "This warning appears because a riser in effective compression buckles; raise "
                "the top tension or move buoyancy (API RP 16Q asks for positive tension "
                "everywhere); the Euler buckling check (checks.euler_buckling) rates the "
                "compressed length.",
                source="properties",
            )
        )
    return PropertiesResult(
        sections=props,
        line=line,
        riser_weight=total_effective_weight(riser, env),
        bottom_mass_weight=bottom_mass_weight(riser, env),
        warnings=tuple(warnings),
    )
