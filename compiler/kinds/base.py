"""The parts that records of several registries share: a component with its unit kind and run-time
domain, and how describe and run read one representation of a query's result."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Component:
    """One value of a coordinate or orientation kind, in the order the file gives them."""

    name: str
    unit: str  # unit kind (compiler/kinds/units.py), its SI unit is the unit of the input
    domain: str  # run-time domain of an input (compiler/kinds/domains.py); '' when checked otherwise (a quaternion)
    # A constant is checked against that domain at compile time too (E310), with this reason ('' for none);
    # None: only inputs are (a bounded angle is where a value from another convention is the likely mistake).
    constant_check: str | None = None


@dataclass(frozen=True)
class Read:
    """One column of a representation: its name, unit kind, and the accessor of the value."""

    column: str  # the column's last part: 'range', 'r11'
    unit: str  # unit kind
    accessor: str  # a data member ('range') or, when `call`, a member function ('x'); '' for a matrix entry
    call: bool = False
    index: tuple[int, int] | None = None  # a matrix entry: (row, column), from 0


@dataclass(frozen=True)
class Reader:
    """How describe and run read a result in one representation: each Read applies to the result, or to
    `method()` of it ('spherical'), or to `function(result)` ('worldc::geodetic')."""

    reads: tuple[Read, ...]
    method: str = ""
    function: str = ""
