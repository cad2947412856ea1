"""Units of constants: each unit word, its kind and its factor to SI (angles to radians).

Used by `resolve` to convert every constant at compile time; per-step inputs are always SI with radians.
"""

from __future__ import annotations

import math

# kind -> {unit: factor to the SI unit of that kind}
UNITS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "km": 1000.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048, "nmi": 1852.0, "mi": 1609.344},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
    "velocity": {"m/s": 1.0, "km/h": 1.0 / 3.6, "kt": 1852.0 / 3600.0, "ft/s": 0.3048, "ft/min": 0.3048 / 60.0},
    "angular_velocity": {"rad/s": 1.0, "deg/s": math.pi / 180.0},
    "time": {"s": 1.0, "ms": 0.001, "min": 60.0, "h": 3600.0},
    "mass": {"kg": 1.0, "lb": 0.45359237, "t": 1000.0},
    "density": {"kg/m^3": 1.0, "slug/ft^3": 14.593902937206364 / 0.3048**3},
    "force": {"N": 1.0, "kN": 1000.0, "lbf": 4.4482216152605},
    "moment": {"N.m": 1.0, "kN.m": 1000.0, "lbf.ft": 4.4482216152605 * 0.3048},
    "circulation": {"m^2/s": 1.0, "ft^2/s": 0.3048**2},
    "area": {"m^2": 1.0, "ft^2": 0.3048**2},
    "lift_slope": {"per_rad": 1.0, "per_deg": 180.0 / math.pi},
    "frequency": {"Hz": 1.0, "kHz": 1000.0},
    "eddy_dissipation": {"m^2/s^3": 1.0, "cm^2/s^3": 1e-4},
    "pixel": {"px": 1.0},
    "magnetic_flux_density": {"T": 1.0, "uT": 1e-6, "nT": 1e-9},
}

# kind -> the name of its SI unit: the one table of SI units. Inputs are in these units, and the columns
# of describe and run name them.
SI_UNIT: dict[str, str] = {"length": "m", "angle": "rad", "velocity": "m/s", "angular_velocity": "rad/s", "time": "s",
           "mass": "kg", "density": "kg/m^3", "force": "N", "moment": "N.m", "circulation": "m^2/s", "lift_slope": "1/rad",
           "area": "m^2", "frequency": "Hz", "eddy_dissipation": "m^2/s^3", "pixel": "px", "magnetic_flux_density": "T",
           "dimensionless": "1"}

KIND_OF_UNIT: dict[str, str] = {unit: kind for kind, table in UNITS.items() for unit in table}

# Each SI unit as a product of powers of the base units, as FMI's <BaseUnit> spells it (kg, m, s, A, K,
# mol, cd, rad): the unit definitions of an FMU's modelDescription.xml.
SI_BASE_UNITS: dict[str, dict[str, int]] = {
    "m": {"m": 1}, "rad": {"rad": 1}, "m/s": {"m": 1, "s": -1}, "rad/s": {"s": -1, "rad": 1}, "s": {"s": 1},
    "kg": {"kg": 1}, "kg/m^3": {"kg": 1, "m": -3}, "N": {"kg": 1, "m": 1, "s": -2}, "N.m": {"kg": 1, "m": 2, "s": -2},
    "m^2/s": {"m": 2, "s": -1}, "1/rad": {"rad": -1}, "m^2": {"m": 2}, "Hz": {"s": -1}, "m^2/s^3": {"m": 2, "s": -3}, "1": {},
    "px": {}, "T": {"kg": 1, "s": -2, "A": -1},
}


# Spelled-out unit words that users write (lower case, singular and plural) -> the symbol the language
# takes: the did-you-mean of E308, whose string distance alone cannot link 'meters' to 'm'.
SPELLED_OUT: dict[str, str] = {
    **dict.fromkeys(("meter", "meters", "metre", "metres"), "m"),
    **dict.fromkeys(("kilometer", "kilometers", "kilometre", "kilometres"), "km"),
    **dict.fromkeys(("centimeter", "centimeters", "centimetre", "centimetres"), "cm"),
    **dict.fromkeys(("millimeter", "millimeters", "millimetre", "millimetres"), "mm"),
    **dict.fromkeys(("foot", "feet"), "ft"), **dict.fromkeys(("mile", "miles"), "mi"),
    **dict.fromkeys(("nm", "nautical_mile", "nautical_miles"), "nmi"),
    **dict.fromkeys(("degree", "degrees", "degs"), "deg"), **dict.fromkeys(("radian", "radians", "rads"), "rad"),
    **dict.fromkeys(("knot", "knots", "kts", "kn"), "kt"), **dict.fromkeys(("mps", "m/sec"), "m/s"),
    **dict.fromkeys(("kph", "kmh", "kmph"), "km/h"), **dict.fromkeys(("fps",), "ft/s"), **dict.fromkeys(("fpm",), "ft/min"),
    **dict.fromkeys(("deg/sec", "degrees/s", "dps"), "deg/s"), **dict.fromkeys(("rad/sec", "radians/s"), "rad/s"),
    **dict.fromkeys(("second", "seconds", "sec", "secs"), "s"), **dict.fromkeys(("minute", "minutes", "mins"), "min"),
    **dict.fromkeys(("hour", "hours", "hr", "hrs"), "h"),
    **dict.fromkeys(("kilogram", "kilograms", "kgs", "kilo", "kilos"), "kg"),
    **dict.fromkeys(("pound", "pounds", "lbs"), "lb"), **dict.fromkeys(("tonne", "tonnes", "ton", "tons"), "t"),
    **dict.fromkeys(("newton", "newtons"), "N"), **dict.fromkeys(("kilonewton", "kilonewtons"), "kN"),
    **dict.fromkeys(("newton_meter", "newton_meters", "newton_metre", "newton_metres", "n.m"), "N.m"),
}


def spelled_out(word: str, kind: str) -> str | None:
    """The symbol of a spelled-out unit word ('meters' -> 'm'), if it is a unit of `kind`."""
    symbol = SPELLED_OUT.get(word.lower())
    return symbol if symbol is not None and KIND_OF_UNIT.get(symbol) == kind else None


def listed_kind(kind: str) -> str:
    """'a length: m, km, cm, ...' for messages that name the component first."""
    return f"{'an' if kind[0] in 'aeiou' else 'a'} {kind.replace('_', ' ')}: {', '.join(UNITS[kind])}"


def describe_kind(kind: str) -> str:
    """'a length (m, km, cm, ...)' for messages."""
    if kind == "dimensionless":
        return "a plain number (no unit)"
    article = "an" if kind[0] in "aeiou" else "a"
    return f"{article} {kind.replace('_', ' ')} ({', '.join(UNITS[kind])})"
