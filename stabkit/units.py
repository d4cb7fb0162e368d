"""Quantities with units at the input boundary.

Design files and the command line give physical values as strings such as ``"10 um"``,
``"22 cSt"`` or ``"500000 rpm"``. :func:`parse_quantity` turns them into SI floats once, so
that everything inside stabkit works in SI; :func:`format_quantity` goes the other way for
output.

Units
-----
Every unit in :data:`UNITS` has a factor to SI and dimension exponents over (m, kg, s, K).
Angles are dimensionless (``deg`` has the factor pi/180, ``rad`` and ``rev`` are pure
numbers), so rotational speeds and frequencies both come out in rad/s: ``rpm`` has the
factor 2 pi/60 and ``Hz`` the factor 2 pi. ``degC`` is affine and may only stand alone
(``"40 degC"`` is 313.15 K).

Compound units are products of units separated by spaces, ``*``, ``.`` or ``·``; a ``/``
puts everything up to the next ``/`` in the denominator (``"N s/m"`` is N s m^-1,
``"kg/m/s"`` is kg m^-1 s^-1). Exponents are written ``m^2``, ``m**2`` or ``m2``.
"""

from __future__ import annotations

import difflib
import json
import math
import numbers
import re
from dataclasses import dataclass
from typing import Any

from .errors import InputError

__all__ = ["KINDS", "UNITS", "Kind", "parse_quantity", "format_quantity", "quote"]

Dims = tuple[int, int, int, int]
"""Dimension exponents over (m, kg, s, K)."""

_NONE: Dims = (0, 0, 0, 0)
_M: Dims = (1, 0, 0, 0)
_KG: Dims = (0, 1, 0, 0)
_S: Dims = (0, 0, 1, 0)
_K: Dims = (0, 0, 0, 1)
_PER_S: Dims = (0, 0, -1, 0)
_N: Dims = (1, 1, -2, 0)
_PA: Dims = (-1, 1, -2, 0)
_PA_S: Dims = (-1, 1, -1, 0)
_M2_S: Dims = (2, 0, -1, 0)
_W: Dims = (2, 1, -3, 0)

_RPM = 2.0 * math.pi / 60.0
_HZ = 2.0 * math.pi

UNITS: dict[str, tuple[float, Dims]] = {
    # length
    "nm": (1e-9, _M), "um": (1e-6, _M), "µm": (1e-6, _M), "μm": (1e-6, _M),
    "mm": (1e-3, _M), "cm": (1e-2, _M), "m": (1.0, _M),
    # mass
    "mg": (1e-6, _KG), "g": (1e-3, _KG), "kg": (1.0, _KG),
    # time
    "us": (1e-6, _S), "µs": (1e-6, _S), "μs": (1e-6, _S), "ms": (1e-3, _S), "s": (1.0, _S),
    "min": (60.0, _S),
    # angle (dimensionless)
    "rad": (1.0, _NONE), "deg": (math.pi / 180.0, _NONE), "rev": (2.0 * math.pi, _NONE),
    # rotational speed and frequency [rad/s]
    "rpm": (_RPM, _PER_S), "krpm": (1e3 * _RPM, _PER_S),
    "Hz": (_HZ, _PER_S), "kHz": (1e3 * _HZ, _PER_S),
    # force
    "mN": (1e-3, _N), "N": (1.0, _N), "kN": (1e3, _N),
    # pressure
    "Pa": (1.0, _PA), "kPa": (1e3, _PA), "MPa": (1e6, _PA), "GPa": (1e9, _PA), "bar": (1e5, _PA),
    "mPa": (1e-3, _PA), "uPa": (1e-6, _PA), "µPa": (1e-6, _PA), "μPa": (1e-6, _PA),
    # dynamic viscosity (poise, centipoise)
    "P": (0.1, _PA_S), "cP": (1e-3, _PA_S),
    # kinematic viscosity (stokes, centistokes)
    "St": (1e-4, _M2_S), "cSt": (1e-6, _M2_S),
    # temperature (degC is affine and handled apart)
    "K": (1.0, _K),
    # power
    "mW": (1e-3, _W), "W": (1.0, _W), "kW": (1e3, _W),
}
"""Known units: name -> (factor to SI, dimension exponents over m, kg, s, K)."""

_CELSIUS = ("degC", "°C")
_CELSIUS_OFFSET = 273.15


@dataclass(frozen=True)
class Kind:
    """A kind of quantity that a field may hold.

    Parameters
    ----------
    dims : tuple of int
        Dimension exponents over (m, kg, s, K).
    noun : str
        The kind with its article, as used in messages ("a mass").
    si_unit : str
        The SI unit in which values of this kind are held.
    example : str
        A typical value as a user would write it ("6.67 g").
    """

    dims: Dims
    noun: str
    si_unit: str
    example: str

    @property
    def example_unit(self) -> str:
        """The unit of :attr:`example` ("g" for "6.67 g")."""
        return _split_number(self.example)[1]


KINDS: dict[str, Kind] = {
    "length": Kind(_M, "a length", "m", "10 um"),
    "mass": Kind(_KG, "a mass", "kg", "6.67 g"),
    "stiffness": Kind((0, 1, -2, 0), "a stiffness", "N/m", "0.472 N/um"),
    "damping": Kind((0, 1, -1, 0), "a damping coefficient", "N s/m", "17 N s/m"),
    "speed": Kind(_PER_S, "a rotational speed", "rad/s", "500000 rpm"),
    "frequency": Kind(_PER_S, "a frequency", "rad/s", "1000 Hz"),
    "dynamic_viscosity": Kind(_PA_S, "a dynamic viscosity", "Pa s", "1.85e-5 Pa s"),
    "kinematic_viscosity": Kind(_M2_S, "a kinematic viscosity", "m^2/s", "22 cSt"),
    "density": Kind((-3, 1, 0, 0), "a density", "kg/m^3", "860 kg/m^3"),
    "pressure": Kind(_PA, "a pressure", "Pa", "1 bar"),
    "temperature": Kind(_K, "a temperature", "K", "40 degC"),
    "angle": Kind(_NONE, "an angle", "rad", "36 deg"),
    "time": Kind(_S, "a time", "s", "10 ms"),
    "power": Kind(_W, "a power", "W", "50 W"),
    "dimensionless": Kind(_NONE, "a plain number", "", "0.5"),
}
"""Quantity kinds accepted by :func:`parse_quantity`."""

_DIMENSION_NAMES: dict[Dims, str] = {
    _NONE: "dimensionless", _M: "length", _KG: "mass", _S: "time", _K: "temperature",
    _PER_S: "speed or frequency", (0, 1, -2, 0): "stiffness", (0, 1, -1, 0): "damping",
    _N: "force", _PA: "pressure", _PA_S: "dynamic viscosity", _M2_S: "kinematic viscosity",
    (-3, 1, 0, 0): "density", _W: "power",
}

_NUMBER = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$",
                     re.DOTALL)
_FACTOR = re.compile(r"^(?P<name>°?[^\W\d_]+)(?:\^(?P<power>[+-]?\d+)|(?P<digit>\d+))?$")
_PRODUCT = re.compile(r"[\s*.·]+")


class _UnitError(Exception):
    """A unit string that cannot be read; ``args[0]`` says why, as a clause."""


def quote(value: Any) -> str:
    """Show a user's value in a message: strings in double quotes, lists as in TOML.

    Parameters
    ----------
    value : Any
        The value as read from the user.

    Returns
    -------
    str
        A one-line rendering (newlines in strings are escaped).
    """
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(quote(v) for v in value) + "]"
    return repr(value)


def _split_number(text: str) -> tuple[str, str] | None:
    """Split "0.472 N/um" into ("0.472", "N/um"); None if it does not start with a number."""
    match = _NUMBER.match(text)
    return (match.group(1), match.group(2)) if match else None


def _parse_factor(token: str) -> tuple[float, Dims]:
    """Factor to SI and dimensions of one factor of a product, such as "m^2" or "um"."""
    match = _FACTOR.match(token)
    if match is None or match.group("name") not in UNITS:
        name = match.group("name") if match else token
        if name in _CELSIUS:
            raise _UnitError(f'"{name}" is affine and can only stand alone, as in "40 degC"')
        hint = difflib.get_close_matches(name, UNITS, n=1)
        suggestion = f', did you mean "{hint[0]}"?' if hint else ""
        raise _UnitError(f'"{token}" is not a known unit{suggestion}')
    factor, dims = UNITS[match.group("name")]
    power = int(match.group("power") or match.group("digit") or 1)
    return factor**power, tuple(power * d for d in dims)


def _parse_unit(unit: str) -> tuple[float, Dims]:
    """Factor to SI and dimensions of a (compound) unit; "" is the pure number 1.

    Raises
    ------
    _UnitError
        When a factor is not a known unit or the expression is malformed.
    """
    unit = re.sub(r"\s*\^\s*", "^", unit.replace("**", "^"))
    factor, dims = 1.0, _NONE
    for i, group in enumerate(unit.split("/")):
        tokens = [t for t in _PRODUCT.split(group.strip()) if t]
        if i > 0 and not tokens:
            raise _UnitError('"/" is not followed by a unit')
        if tokens == ["1"]:
            continue
        sign = 1 if i == 0 else -1
        for token in tokens:
            f, d = _parse_factor(token)
            factor *= f**sign
            dims = tuple(a + sign * b for a, b in zip(dims, d))
    return factor, dims


def _dimension_name(dims: Dims) -> str:
    """Name of a dimension ("length"), or its SI base units ("dimension m^2 kg")."""
    if dims in _DIMENSION_NAMES:
        return _DIMENSION_NAMES[dims]
    parts = [b if e == 1 else f"{b}^{e}" for b, e in zip(("m", "kg", "s", "K"), dims) if e]
    return "dimension " + " ".join(parts)


def _parse_number(value: numbers.Real, kind: Kind, field: str) -> float:
    """A bare number, taken as SI."""
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise InputError(f"{field}: {quote(value)} is not finite; "
                         f'expected {kind.noun}, e.g. "{kind.example}".')
    return number


def _parse_text(text: str, kind: Kind, field: str) -> float:
    """A string "number unit" converted to SI."""
    split = _split_number(text)
    if split is None:
        what = "a number" if not kind.si_unit else "a quantity"
        wanted = "a plain number" if not kind.si_unit else "a number and a unit"
        raise InputError(f'{field}: {quote(text)} is not {what}; '
                         f'expected {wanted}, e.g. "{kind.example}".')
    number, unit = split[0], " ".join(split[1].split())
    value = float(number)
    if not math.isfinite(value):
        raise InputError(f"{field}: {quote(text)} is not finite; "
                         f'expected {kind.noun}, e.g. "{kind.example}".')
    example = f"{number} {kind.example_unit}".strip()
    if not kind.si_unit:
        if unit:
            raise InputError(f"{field}: {quote(text)} has unit {unit} but a plain number "
                             f'is expected (e.g. "{number}").')
        return value
    if not unit:
        raise InputError(f"{field}: {quote(text)} has no unit but {kind.noun} is expected "
                         f'(e.g. "{example}").')
    if unit in _CELSIUS:
        factor, offset, dims = 1.0, _CELSIUS_OFFSET, _K
    else:
        try:
            factor, dims = _parse_unit(unit)
        except _UnitError as err:
            raise InputError(f'{field}: unknown unit "{unit}" in {quote(text)} ({err}); '
                             f'expected {kind.noun}, e.g. "{example}".') from None
        offset = 0.0
    if dims != kind.dims:
        raise InputError(f"{field}: {quote(text)} has unit {unit} ({_dimension_name(dims)}) "
                         f'but {kind.noun} is expected (e.g. "{example}").')
    result = value * factor + offset
    if not math.isfinite(result):
        raise InputError(f"{field}: {quote(text)} is not finite in SI units; "
                         f'expected {kind.noun}, e.g. "{kind.example}".')
    return result


def parse_quantity(text: str | float, kind: str | Kind, field: str) -> float:
    """Convert a user's quantity to an SI float.

    Parameters
    ----------
    text : str or float
        A string "number unit" ("0.472 N/um", "40 degC"), or a bare number, which is taken
        as already in SI units. For the kind "dimensionless" the string is a plain number.
    kind : str or Kind
        One of the keys of :data:`KINDS` ("length", "mass", "stiffness", "speed", ...), or a
        :class:`Kind` of one's own (a design file's "force").
    field : str
        Name of the field, used in error messages ("rotor.mass").

    Returns
    -------
    float
        The value in SI units: m, kg, N/m, N s/m, rad/s (speed and frequency), Pa s, m^2/s,
        kg/m^3, Pa, K, rad, s, W, or the plain number.

    Raises
    ------
    InputError
        When the value is not a number with a known unit of the expected kind, or is NaN or
        infinite; the message is one sentence naming the field, the value and what was
        expected.
    ValueError
        When ``kind`` is not a known kind (a programming error).

    Examples
    --------
    >>> parse_quantity("0.14 N/um", "stiffness", "support.stiffness")
    140000.0
    >>> round(parse_quantity("500000 rpm", "speed", "operating.speed"), 4)
    52359.8776
    """
    if isinstance(kind, Kind):
        spec = kind
    elif kind in KINDS:
        spec = KINDS[kind]
    else:
        raise ValueError(f"unknown quantity kind {kind!r}; known kinds: {', '.join(KINDS)}.")
    if isinstance(text, numbers.Real) and not isinstance(text, bool):
        return _parse_number(text, spec, field)
    if isinstance(text, str):
        return _parse_text(text, spec, field)
    wanted = "a plain number" if not spec.si_unit else "a number and a unit"
    raise InputError(f"{field}: {quote(text)} is not a quantity; "
                     f'expected {wanted}, e.g. "{spec.example}".')


def _significant(value: float, digits: int = 4) -> str:
    """A number with ``digits`` significant figures, in positional notation when short."""
    if value == 0 or not math.isfinite(value):
        return f"{value:g}"
    exponent = math.floor(math.log10(abs(value)))
    if -3 <= exponent < 6:
        ndigits = digits - 1 - exponent
        text = f"{round(value, ndigits):.{max(0, ndigits)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    return f"{value:.{digits}g}"


def format_quantity(value: float, unit: str) -> str:
    """Write an SI value in a chosen unit, to 4 significant figures.

    Parameters
    ----------
    value : float
        The value in SI units (rad/s for speeds, K for temperatures).
    unit : str
        The unit to write it in ("N/um", "rpm", "degC"); "" for a plain number.

    Returns
    -------
    str
        The value and unit, e.g. ``format_quantity(4.72e5, "N/um") == "0.472 N/um"``.

    Raises
    ------
    InputError
        When ``unit`` is not a known unit.
    """
    if unit in _CELSIUS:
        return f"{_significant(value - _CELSIUS_OFFSET)} {unit}"
    try:
        factor, _ = _parse_unit(unit)
    except _UnitError as err:
        raise InputError(f'unit: unknown unit "{unit}" ({err}).') from None
    return f"{_significant(value / factor)} {unit}".strip()
