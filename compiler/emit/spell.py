"""Emit, spelling: how each node of the plan's vocabulary (compiler/plan/ir.py) is written in C++.

The one place that knows the runtime's C++ names: every function, type and word the plan uses has its
entry here, and a node without one is a bug (KeyError), so the vocabulary cannot drift silently.
Statements are spelled as lines without indentation; blocks (loops, ifs) indent their bodies.
"""

from __future__ import annotations

from .. import naming as cpp
from ..kinds import wind_models
from ..plan import ir
from ..kinds import coordinates, orientations, queries, sensors

# Runtime functions, by vocabulary name.
_NAMESPACE_OF_FUNCTION = {
    "worldc": ("add_vectors", "chain_twist", "check_latitude", "check_unit_quaternion", "check_within", "compose_positions",
               "compose_rotations", "ned_frame_at", "ned_velocity_from_geodetic_rates", "negate_vector", "normalized", "relative_position", "relative_rotation",
               "relative_twist", "rotate", "rotate_back", "subtract_vectors", "to_vec3", "transform_point", "translate_point",
               "transport_rate_ned"),
    "worldc::wind": tuple(f for m in wind_models.MODELS.values() for f in m.functions),
    "worldc::sensors": ("boresight_angle",),
}
FUNCTIONS = {name: f"{namespace}::{name}" for namespace, names in _NAMESPACE_OF_FUNCTION.items() for name in names}
FUNCTIONS.update({"aero_section": "worldc::aero::section", "aero_check_shape": "worldc::aero::check_shape",
                  "aero_reference": "worldc::aero::reference"})
# A coordinate or orientation kind's functions are its registry entry's: KIND.maker, KIND.to_cartesian,
# KIND.to_rotation, KIND.reader (the function that reads a result in that representation).
for _kinds in (coordinates.KINDS, orientations.KINDS):
    for _kind in _kinds.values():
        FUNCTIONS.update({f"{_kind.name}.{what}": spelled for what, spelled in (
            ("maker", _kind.maker), ("to_cartesian", getattr(_kind, "to_cartesian", "")),
            ("to_rotation", getattr(_kind, "to_rotation", "")), ("reader", _kind.reader.function if _kind.reader else ""))
            if spelled})

# Runtime types, by vocabulary name ('wind' types come from the wind model's entry).
_NAMESPACE_OF_TYPE = {
    "worldc": ("AngularVelocity", "GeodeticRates", "Mat3", "Orientation", "Point", "PointOf", "Pose", "Position", "RelativeWindAt", "Status", "History", "StepClock",
               "Twist", "TwistOf", "Vec3", "Velocity", "WindAt", "Wrench", "WrenchAt"),
    "worldc::aero": ("LiftingLine", "Section", "Spanwise", "SurfaceSpec"),
    "worldc::wind": tuple(t for m in wind_models.MODELS.values() for t in m.types) + wind_models.USER_TYPES,
}
TYPES = {name: f"{namespace}::{name}" for namespace, names in _NAMESPACE_OF_TYPE.items() for name in names}
TYPES.update({"double": "double", "size": "std::size_t", "unsigned_long": "unsigned long"})
# The runtime types that query kinds introduce (their registry entries').
TYPES.update({name: spelled for kind in queries.KINDS.values() for name, spelled in kind.types})
# The type of an input of a coordinate or orientation kind is named after the kind (its registry entry's).
TYPES.update({kind.name: kind.runtime_type for kinds in (coordinates.KINDS, orientations.KINDS)
              for kind in kinds.values() if kind.runtime_type})

# Named constants of the runtime: (family, word).
WORDS = {("aero", "cosine"): "worldc::aero::cosine", ("aero", "uniform"): "worldc::aero::uniform",
         ("aero", "fixed"): "worldc::aero::fixed_wake", ("aero", "aligned"): "worldc::aero::aligned_wake"}
WORDS.update({("wind", w): f"worldc::wind::{w}" for m in wind_models.MODELS.values() for w in m.words})

_PRECEDENCE = {"*": 2, "+": 1, "-": 1}
_SUFFIX = {"": "", "unsigned_long": "ul"}


class Speller:
    """Spells nodes for one world: qualified frame tags name its namespace."""

    def __init__(self, namespace: str) -> None:
        self.namespace = namespace

    # --- types ---------------------------------------------------------------------------------------
    def type(self, node) -> str:
        if isinstance(node, ir.FrameTag):
            return f"{self.namespace}::frame::{node.name}" if node.qualified else cpp.tag(node.name)
        if isinstance(node, ir.SurfaceTag):
            return f"surface::{node.name}"
        if isinstance(node, int):
            return str(node)
        if node.name == "wind":  # a model's runtime class, with its capacity when it is a template
            spelled = wind_models.MODELS[node.args[0]].cpp_class
            return f"{spelled}<{', '.join(str(a) for a in node.args[1:])}>" if len(node.args) > 1 else spelled
        if node.name == "sensor":  # a sensor's runtime class, by its keyword and model
            return sensors.SENSORS[node.args[0]].models[node.args[1]].cpp_class
        if node.name == "user":  # a type of the user's header, by its qualified name's parts
            return "::".join(node.args)
        name = TYPES[node.name]
        return f"{name}<{', '.join(self.type(a) for a in node.args)}>" if node.args else name

    def declaration(self, variable: ir.Variable) -> str:
        """`TYPE name;` (an array `T name[N];`), without the comment."""
        if variable.type.name == "array":
            element, size = variable.type.args
            return f"{self.type(element)} {variable.name}[{size}];"
        return f"{self.type(variable.type)} {variable.name};"

    def parameter(self, param: ir.Param) -> str:
        spelled = self.type(param.type)
        return {"value": f"{spelled} {param.name}", "ref": f"{spelled}& {param.name}",
                "const_ref": f"const {spelled}& {param.name}", "const_pointer": f"const {spelled}* {param.name}",
                "pointer": f"{spelled}* {param.name}"}[param.form]

    def parameters(self, params) -> str:
        return ", ".join(self.parameter(p) for p in params)

    # --- expressions ---------------------------------------------------------------------------------
    def expr(self, node) -> str:
        kind = type(node)
        if kind is ir.Member or kind is ir.Local:  # most nodes: no call
            return node.name
        return self._spellers[kind](self, node)

    def _call(self, node) -> str:
        return f"{FUNCTIONS[node.function]}({self.list(node.args)})"

    def _element(self, node) -> str:
        index = self.list(node.index)
        return f"{self.expr(node.obj)}[{index}]" if node.subscript else f"{self.expr(node.obj)}({index})"

    def _binary(self, node) -> str:
        return f"{self._operand(node.left, node.op)} {node.op} {self._operand(node.right, node.op)}"

    # One function per kind of node (a table: spelling 10,000 frames' statements is a hot loop).
    _spellers = {
        ir.Member: lambda self, n: n.name,
        ir.Local: lambda self, n: n.name,
        ir.Input: lambda self, n: "inputs." + ".".join(n.path),
        ir.Number: lambda self, n: cpp.double(n.value),
        ir.Integer: lambda self, n: f"{n.value}{_SUFFIX[n.suffix]}",
        ir.Text: lambda self, n: cpp.string(n.value),
        ir.Word: lambda self, n: WORDS[(n.family, n.word)],
        ir.Zero: lambda self, n: f"{self.type(n.type)}::{'Identity' if n.type == ir.MAT3 else 'Zero'}()",
        ir.Transposed: lambda self, n: f"{self.expr(n.of)}.transpose()",
        ir.Call: _call,
        ir.Invoke: lambda self, n: f"{n.name}({self.list(n.args)})",
        ir.Method: lambda self, n: f"{self.expr(n.obj)}.{n.name}({self.list(n.args)})",
        ir.Field: lambda self, n: f"{self.expr(n.obj)}.{n.name}",
        ir.Element: _element,
        ir.Make: lambda self, n: f"{self.type(n.type)}({self.list(n.args)})",
        ir.Braced: lambda self, n: "{" + self.list(n.items) + "}",
        ir.Binary: _binary,
    }

    def _operand(self, node, op: str) -> str:
        """Parenthesized only when it binds less tightly than `op` (R * R2 * v stays as written)."""
        text = self.expr(node)
        if isinstance(node, ir.Binary) and _PRECEDENCE[node.op] < _PRECEDENCE[op]:
            return f"({text})"
        return text

    def list(self, nodes) -> str:
        return ", ".join([self.expr(n) for n in nodes])

    # --- statements ----------------------------------------------------------------------------------
    def statement(self, node) -> list[str]:
        """The lines of one statement, without indentation."""
        kind = type(node)
        if kind is ir.Loop:
            return [f"for (std::size_t i = 0; i < {self.expr(node.count)}; ++i) {{", *self._indented(node.body), "}"]
        if kind is ir.UnlessOk:
            return [f"if (!{self.expr(node.status)}.is_ok()) {{", *self._indented(node.body), "}"]
        if kind is ir.Comment:
            return [f"// {node.text}"]
        return [self._simple(node) + (f"  // {node.comment}" if getattr(node, "comment", "") else "")]

    def _simple(self, node) -> str:
        kind = type(node)
        if kind is ir.Store:
            call = node.call
            return f"{FUNCTIONS[call.function]}({self.list(call.args)}, {self.expr(node.target)});"
        if kind is ir.Assign:
            return f"{self.expr(node.target)} {node.op}= {self.expr(node.value)};"
        if kind is ir.Do:
            return f"{self.expr(node.value)};"
        if kind is ir.Return:
            return "return;" if node.value is None else f"return {self.expr(node.value)};"
        if kind is ir.Declare:
            spelled = self.type(node.type)
            const = "const " if node.const else ""
            if node.array:
                return f"{const}{spelled} {node.name}[] = {self.expr(node.value)};"
            if node.reference:
                return f"const {spelled}& {node.name} = {self.expr(node.value)};"
            if node.value is None:
                return f"{spelled} {node.name};"
            return f"{const}{spelled} {node.name} = {self.expr(node.value)};"
        raise TypeError(f"no spelling for {node!r}")

    def statements(self, nodes) -> list[str]:
        return [line for node in nodes for line in self.statement(node)]

    def _indented(self, nodes) -> list[str]:
        return ["    " + line for line in self.statements(nodes)]
