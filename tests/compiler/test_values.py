"""compiler/values.py: `value` gives what dataclass(frozen=True, slots=True) gives, with its own __init__."""

from __future__ import annotations

import dataclasses

import pytest

from compiler.values import value


@value
class Point:
    x: float
    y: float = 0.0
    tags: tuple = dataclasses.field(default_factory=tuple)


@dataclasses.dataclass(frozen=True, slots=True)
class Reference:
    x: float
    y: float = 0.0
    tags: tuple = dataclasses.field(default_factory=tuple)


@pytest.mark.parametrize("args, kwargs", [((1.0,), {}), ((1.0, 2.0), {}), ((1.0,), {"tags": ("a",)}), ((), {"x": 3.0, "y": 4.0})])
def test_the_same_fields_defaults_equality_hash_and_repr_as_a_frozen_dataclass(args, kwargs):
    mine, reference = Point(*args, **kwargs), Reference(*args, **kwargs)
    assert dataclasses.astuple(mine) == dataclasses.astuple(reference)
    assert repr(mine) == repr(reference).replace("Reference", "Point")
    assert mine == Point(*args, **kwargs) and hash(mine) == hash(Point(*args, **kwargs))
    assert mine != Point(9.0)


def test_frozen_slotted_and_strict_about_arguments():
    point = Point(1.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        point.x = 2.0
    assert not hasattr(point, "__dict__")
    with pytest.raises(TypeError):
        Point()
    with pytest.raises(TypeError):
        Point(1.0, 2.0, (), 4.0)
    with pytest.raises(TypeError):
        Point(1.0, z=2.0)


def test_a_default_factory_is_called_for_each_object():
    @value
    class Bag:
        items: list = dataclasses.field(default_factory=list)

    assert Bag().items is not Bag().items
