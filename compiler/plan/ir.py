"""The vocabulary of the plan: typed values, expressions and statements, without any C++ text.

The planner decides what is computed, from what, into which member and in which order; these nodes
record those decisions. How each node is written in C++ is decided in one place, the emitter's
spelling (`compiler/emit/spell.py`), which also checks that every operation named here has a spelling.

Names (members, locals, typedefs) are identifiers decided by the plan (`compiler/naming.py` makes them);
operations and types are words of this vocabulary (`compose_rotations`, `Mat3`), not C++.
"""

from __future__ import annotations

from ..values import value


# --- types --------------------------------------------------------------------------------------------
@value
class FrameTag:
    """The type that stands for a frame; `qualified` outside the world's namespace (run's driver)."""

    name: str
    qualified: bool = False


@value
class SurfaceTag:
    name: str


@value
class Type:
    """A runtime type by its vocabulary name (`Mat3`, `Position`, `Spanwise`), with its arguments:
    frame tags, other types, or a whole number (a size)."""

    name: str
    args: tuple = ()


def T(name: str, *args) -> Type:
    return Type(name, tuple(args))


MAT3, VEC3, TWIST = T("Mat3"), T("Vec3"), T("Twist")


@value
class Param:
    """A parameter of a generated function: `form` is 'value', 'ref' (a reference the function writes),
    'const_ref' or 'const_pointer' / 'pointer' (an array)."""

    type: Type
    name: str
    form: str = "const_ref"


@value
class Variable:
    """A declared variable: a member of a per-frame input struct or of the View, or one of run's driver."""

    type: Type
    name: str
    comment: str = ""


# --- expressions --------------------------------------------------------------------------------------
@value
class Member:
    """A member of the generated object (View, World): its name."""

    name: str


@value
class Local:
    """A local variable or a parameter of the function being planned."""

    name: str


@value
class Input:
    """A field of the step's Inputs: inputs.GROUP.FIELD[.SUBFIELD...]."""

    path: tuple[str, ...]


@value
class Number:
    value: float


@value
class Integer:
    value: int
    suffix: str = ""  # 'unsigned_long' for a seed


@value
class Text:
    """A string literal of ASCII text (names shown in a Status)."""

    value: str


@value
class Word:
    """A named constant of the runtime: a family ('wind', 'aero') and the word (`lamb_oseen`, `cosine`)."""

    family: str
    word: str


@value
class Zero:
    """The zero of a type (Vec3, Twist, Wrench), or the identity when `type` is Mat3."""

    type: Type


@value
class Transposed:
    of: object


@value
class Call:
    """A runtime function by its vocabulary name, e.g. Call('compose_rotations', (a, b))."""

    function: str
    args: tuple = ()


@value
class Method:
    """obj.name(args): a method of a runtime value (`at`, `rotated`, `set`, `strip`)."""

    obj: object
    name: str
    args: tuple = ()


@value
class Field:
    """obj.name: a data member of a runtime value (`linear`, `latitude`)."""

    obj: object
    name: str


@value
class Element:
    """obj(row, column) of a matrix, or obj[index] of an array (`subscript`)."""

    obj: object
    index: tuple
    subscript: bool = False


@value
class Invoke:
    """A function the generated code defines itself (`make_aero_A()`, `step_1_(inputs)`)."""

    name: str
    args: tuple = ()


@value
class Make:
    """A value of `type` built from `args` (a constructor)."""

    type: Type
    args: tuple = ()


@value
class Braced:
    """An aggregate initializer {a, b, ...}."""

    items: tuple


@value
class Binary:
    """left op right, op one of '+', '-', '*'."""

    op: str
    left: object
    right: object


# --- statements ---------------------------------------------------------------------------------------
@value
class Store:
    """`call` with `target` as its last argument: the runtime's in-place form of a function whose
    result generated code keeps in a member (see plan._stored)."""

    target: object
    call: Call
    comment: str = ""


@value
class Assign:
    """target = value, or target op= value for op '+' or '-'."""

    target: object
    value: object
    op: str = ""
    comment: str = ""


@value
class Declare:
    """const TYPE name = value (an array when `array`)."""

    type: Type
    name: str
    value: object
    array: bool = False
    const: bool = True
    reference: bool = False  # a const reference to `value`


@value
class Do:
    """An expression evaluated for its effect (a call that writes through its arguments)."""

    value: object
    comment: str = ""


@value
class Return:
    value: object = None


@value
class Loop:
    """for i in [0, count): body."""

    count: object
    body: tuple


@value
class UnlessOk:
    """The statements run when `status` holds an error."""

    status: object
    body: tuple


@value
class Comment:
    text: str


def lines(statement) -> int:
    """The lines a statement takes when printed: what splits long bodies (plan.BODY_LIMIT)."""
    kind = type(statement)
    if kind is Loop or kind is UnlessOk:
        return 2 + sum(lines(s) for s in statement.body)
    return 1


def walk(node):
    """Every node inside `node`, itself included, depth first: what decisions about a body read (does it
    read the inputs?), instead of reading them back from printed text."""
    stack = [node]
    while stack:
        item = stack.pop()
        yield item
        kind = type(item)
        if kind is tuple or kind is list:
            stack.extend(reversed(item))
        else:
            fields = _FIELDS.get(kind)
            if fields is None:
                fields = _FIELDS[kind] = tuple(getattr(kind, "__dataclass_fields__", ()))
            stack.extend([getattr(item, f) for f in reversed(fields)])


_FIELDS: dict[type, tuple[str, ...]] = {str: (), int: (), float: (), bool: (), type(None): ()}


def reads_inputs(node) -> bool:
    return any(isinstance(item, Input) or (isinstance(item, Local) and item.name == "inputs") for item in walk(node))
