"""Unit strings in case files, through pint: ``"520 ft"`` -> 158.496 (m).

Case-file quantities are SI numbers except angles, headings and phases, which are degrees
(``docs/case-format.md``). A string with a unit is converted to that canonical unit here
and nowhere else.

A quantity string is read as a number and a unit name before pint sees it, with a short
grammar (:data:`_QUANTITY`): a plain decimal number, then unit names joined by ``*``, ``/`` or
a space, each with an optional small integer power (``ft**3``, ``m^2``). pint's own parser
evaluates arithmetic (``10**10**10 m`` never ends) and reaches Python attributes, so nothing
else is passed to it; the text is at most :data:`MAX_LENGTH` characters.
"""

from __future__ import annotations

import functools
import math
import re
import sys

# pint imports dask when it is installed (the ``dask`` extra), for dask arrays riser never gives
# it, and that import is a sixth of ``riser validate``'s start: pint is imported with dask
# hidden; dask stays importable afterwards (batches on a cluster import it themselves)
_HIDE_DASK = "dask" not in sys.modules
if _HIDE_DASK:
    sys.modules["dask"] = None  # type: ignore[assignment]  # ``import dask`` fails
try:
    import pint  # noqa: E402
finally:
    if _HIDE_DASK and sys.modules.get("dask", 0) is None:
        del sys.modules["dask"]

_LEADING_NUMBER = re.compile(r"^\s*[-+]?(\d|\.\d)")
#: Longest quantity string accepted [characters].
MAX_LENGTH = 64
#: Most unit names in one quantity string (``kN*m/deg`` has three).
MAX_FACTORS = 6
_NAME = r"[A-Za-z_\u00b5\u00b0%][A-Za-z_]*"
_POWER = r"(?:\s*(?:\*\*|\^)\s*[-+]?[1-4])?"
_FACTOR = _NAME + _POWER
_UNIT = rf"(?:1\s*/\s*)?{_FACTOR}(?:(?:\s*[*/]\s*|\s+){_FACTOR})*"
#: A quantity string: a decimal number and, optionally, a unit.
_QUANTITY = re.compile(
    rf"\s*(?P<number>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?P<unit>{_UNIT})?\s*"
)
_NAMES = re.compile(_NAME)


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
    "[temperature]": "a temperature",
    "1 / [temperature]": "a thermal expansion coefficient (1/K)",
}


@functools.cache
def registry() -> pint.UnitRegistry:
    """The package's pint registry (created once)."""
    ureg: pint.UnitRegistry = pint.UnitRegistry(autoconvert_offset_to_baseunit=False)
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
        raise UnitProblem(f"{_shown(text)} is not a number with a unit (write e.g. '16 in')")
    if len(text) > MAX_LENGTH:
        raise UnitProblem(
            f"{_shown(text)} is {len(text)} characters long; a number with a unit is at most "
            f"{MAX_LENGTH}"
        )
    match = _QUANTITY.fullmatch(text)
    if match is None:
        raise UnitProblem(
            f"{_shown(text)} is not a number with a unit: write a plain number and unit names "
            "joined by * or /, e.g. '16 in', '64 lb/ft**3' (no arithmetic)"
        )
    magnitude = float(match.group("number"))
    if not math.isfinite(magnitude):
        raise UnitProblem(f"{_shown(text)}: the number is not finite")
    unit_text = match.group("unit") or ""
    if len(_NAMES.findall(unit_text)) > MAX_FACTORS:
        raise UnitProblem(f"{_shown(text)} has more than {MAX_FACTORS} unit names")
    try:
        quantity = ureg.Quantity(magnitude, unit_text.replace("^", "**"))
    except pint.UndefinedUnitError as exc:
        raise UnitProblem(f"unknown unit {_undefined_name(exc)!r} in {text!r}") from None
    except (pint.PintError, ValueError, TypeError, AttributeError, SyntaxError, KeyError):
        raise UnitProblem(f"{text!r} is not a number with a unit") from None
    try:
        value = _converted(quantity, text, unit)
    except (OverflowError, ZeroDivisionError):
        value = math.inf
    if not math.isfinite(value):
        raise UnitProblem(f"{text!r} is out of range once converted to {unit or 'a number'}")
    return value


def _shown(text: str) -> str:
    return repr(text) if len(text) <= 40 else repr(text[:37] + "...")


def _converted(quantity, text: str, unit: str) -> float:
    ureg = registry()
    if not isinstance(quantity, pint.Quantity):
        quantity = ureg.Quantity(quantity, "")
    target = ureg.Unit(unit)
    # a bare number has no unit at all; pint also calls "5 %" unitless, but it is 0.05
    bare = quantity.unitless and str(quantity.units) == "dimensionless"
    if quantity.dimensionless and not target.dimensionality:
        # plain numbers and angles: "0.1 rad" -> degrees; a bare "5" means 5 of the target unit
        if bare:
            return float(quantity.magnitude)
        return float(quantity.to(target).magnitude)
    if bare:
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
