"""Unit strings in case files, through pint: ``"520 ft"`` -> 158.496 (m).

Case-file quantities are SI numbers except angles, headings and phases, which are degrees
(``docs/case-format.md``). A string with a unit is converted to that canonical unit here
and nowhere else.
"""

from __future__ import annotations

import functools
import re

import pint

_LEADING_NUMBER = re.compile(r"^\s*[-+]?(\d|\.\d)")


class UnitProblem(ValueError):
    """A unit string that cannot be read or has the wrong dimension."""


#: Extra units riser engineers write that pint does not define.
_EXTRA_DEFINITIONS = (
    "pound_per_gallon = pound / gallon = ppg",
    "metric_ton_force = 1000 * kilogram_force = tf",
    "te = tonne",
    "kips = kip",
)

#: Human names of the dimensions the case format uses, for error messages.
_DIMENSION_NAMES = {
    "[length]": "a length",
    "[mass] / [length] ** 3": "a density",
    "[length] / [time] ** 2": "an acceleration",
    "[length] / [time]": "a speed",
    "[time]": "a time",
    "[length] * [mass] / [time] ** 2": "a force",
    "[mass]": "a mass",
    "[mass] / [length]": "a mass per length",
    "[mass] / [length] / [time] ** 2": "a pressure or stress",
    "[mass] / [time] ** 2": "a stiffness per length (N/m) or force per length",
    "[length] ** 2 * [mass] / [time] ** 2": "a moment or rotational stiffness",
    "[length] ** 3": "a volume",
    "[length] ** 2": "an area",
    "[mass] / [length] / [time]": "a damping per area",
    "[length] ** 3 * [mass] / [time] ** 2": "a bending stiffness (N*m^2)",
    "dimensionless": "a plain number (or an angle)",
}


@functools.cache
def registry() -> pint.UnitRegistry:
    """The package's pint registry (created once)."""
    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=False)
    for definition in _EXTRA_DEFINITIONS:
        ureg.define(definition)
    return ureg


def dimension_name(unit: str) -> str:
    """Human description of the dimension of ``unit`` (``"m"`` -> ``"a length"``)."""
    dims = str(registry().Unit(unit).dimensionality)
    return _DIMENSION_NAMES.get(dims, f"a quantity of dimension {dims}")


@functools.lru_cache(maxsize=4096)  # batches convert the same strings once per variant
def to_canonical(text: str, unit: str) -> float:
    """Value of the string ``text`` in ``unit`` (the case format's canonical unit).

    Parameters
    ----------
    text : str
        A number with a unit, e.g. ``"16 in"``, ``"1.927e5 lbf"``, ``"0.1 rad"``; a bare number
        string is taken in ``unit``.
    unit : str
        Target unit in pint spelling, e.g. ``"m"``, ``"N*m/radian"``, ``"degree"``.

    Raises
    ------
    UnitProblem
        Unknown unit, not a quantity, or a dimension other than that of ``unit``.
    """
    ureg = registry()
    if not _LEADING_NUMBER.match(text):
        raise UnitProblem(f"{text!r} is not a number with a unit (write e.g. '16 in')")
    try:
        quantity = ureg.Quantity(text.strip())
    except pint.UndefinedUnitError as exc:
        raise UnitProblem(f"unknown unit {_undefined_name(exc)!r} in {text!r}") from None
    except (pint.PintError, ValueError, TypeError, AttributeError, SyntaxError, KeyError):
        raise UnitProblem(f"{text!r} is not a number with a unit") from None
    if not isinstance(quantity, pint.Quantity):
        quantity = ureg.Quantity(quantity, "")
    target = ureg.Unit(unit)
    if quantity.dimensionless and not target.dimensionality:
        # plain numbers and angles: "0.1 rad" -> degrees; a bare "5" means 5 of the target unit
        if quantity.unitless:
            return float(quantity.magnitude)
        return float(quantity.to(target).magnitude)
    if quantity.unitless:
        return float(quantity.magnitude)
    try:
        return float(quantity.to(target).magnitude)
    except pint.DimensionalityError:
        got = dimension_name(str(quantity.units))
        raise UnitProblem(
            f"{text!r} is {got}, but {dimension_name(unit)} ({unit}) is needed here"
        ) from None


def _undefined_name(exc: pint.UndefinedUnitError) -> str:
    names = getattr(exc, "unit_names", None)
    if isinstance(names, list | tuple) and names:
        return str(names[0])
    return str(names or exc)
