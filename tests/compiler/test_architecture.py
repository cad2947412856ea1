"""The house rules of the compiler's architecture (docs/ARCHITECTURE.md), checked on the code itself:
the plan is data without C++ text, every plan node has one spelling, the generated lines fit in 100
columns."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from compiler import emit, pipeline
from compiler.emit import spell
from compiler.kinds import sensors
from compiler.plan import ir as plan_ir

ROOT = Path(__file__).resolve().parents[2]
COMPILER = ROOT / "compiler"

# What C++ text looks like, and the plan's words and prose do not: scopes, statements, blocks, calls
# and template arguments glued to a name, references and pointers.
CPP = re.compile(r"::|;|[{}]|->|\w\(|\w<\w|\w&|&\w|\w\*|\[\]")

SHAPE_WORLD = """world shaped
    earth E
frame E : RootFrame
    ellipsoid wgs84
frame Body : E
    position cartesian input
    orientation quaternion_wxyz input
    velocity input in Body
    angular_velocity input in Body
aero A : Body
    density input
surface S : A
    section    (0, -5, 0) m  chord 1.2 m
    section    (0,  5, 0) m  chord 1.2 m
    lift_slope 5.7 per_rad
    stations   8
    shape      input
wind W : E
    model steady
    velocity input
query d = delta_wrench of A in Body
query c = circulation of S
query g = wrench of Body at cartesian input moved_to E in E
query h = wind of Body at points in Body
"""


def _worlds(tmp_path: Path) -> list[Path]:
    shaped = tmp_path / "shaped.world"
    shaped.write_text(SHAPE_WORLD)
    return sorted((ROOT / "examples").glob("*.world")) + [shaped]


def _strings(node, path="plan"):
    """Every string inside a plan, with where it is."""
    stack = [(node, path)]
    while stack:
        item, where = stack.pop()
        if isinstance(item, str):
            yield item, where
        elif isinstance(item, (tuple, list)):
            stack.extend((v, f"{where}[{k}]") for k, v in enumerate(item))
        elif isinstance(item, dict):
            stack.extend((v, f"{where}[{k!r}]") for k, v in item.items())
        elif hasattr(item, "__dataclass_fields__"):
            stack.extend((getattr(item, f), f"{where}.{f}") for f in item.__dataclass_fields__)


def test_the_plan_holds_no_cpp_text(tmp_path):
    for world in _worlds(tmp_path):
        result, plan = pipeline.plan_world(str(world), sources=2)
        assert plan is not None, [d.message for d in result.sink.diagnostics]
        found = [(where, text) for text, where in _strings(plan) if CPP.search(text)]
        assert not found, f"{world.name}: C++ text in the plan: {found[:5]}"


def test_the_pattern_finds_cpp_text():
    # The check above can fail: each kind of C++ it looks for is found.
    for text in ("worldc::Vec3", "a = b;", "{1, 2}", "p->x", "f(x)", "Point<frame", "const T& at", "T* p", "x[] ="):
        assert CPP.search(text), text
    for text in ("position of O_A relative to O_B, in B axes (constant)", "[-1e9, 1e9] m", "q.position.x", "kg/m^3"):
        assert not CPP.search(text), text


def test_the_plan_modules_write_no_cpp(tmp_path):
    """No string literal of compiler/plan*.py (docstrings aside) is C++: spelling is the emitter's."""
    for source in sorted(COMPILER.glob("plan*.py")):
        tree = ast.parse(source.read_text())
        docstrings = {id(n.body[0].value) for n in ast.walk(tree)
                      if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef)) and n.body
                      and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings:
                assert "::" not in node.value and not node.value.rstrip().endswith(";"), f"{source.name}:{node.lineno}: {node.value!r}"


def test_every_plan_node_has_a_spelling(tmp_path):
    """Each function, type and word a plan uses is in spell's tables (a new one needs its entry)."""
    for world in _worlds(tmp_path):
        _, plan = pipeline.plan_world(str(world))
        for node in plan_ir.walk(plan):
            if isinstance(node, (plan_ir.Call, plan_ir.Store)):
                name = node.function if isinstance(node, plan_ir.Call) else node.call.function
                assert name in spell.FUNCTIONS, name
            elif isinstance(node, plan_ir.Type) and node.name == "sensor":  # a sensor's class: its registry entry
                assert node.args[1] in sensors.SENSORS[node.args[0]].models, node
            elif isinstance(node, plan_ir.Type) and node.name not in ("wind", "array", "user"):  # user: the header's type
                assert node.name in spell.TYPES, node.name
            elif isinstance(node, plan_ir.Word):
                assert (node.family, node.word) in spell.WORDS, node


@pytest.mark.parametrize("sources", [1, 3])
def test_no_generated_line_is_over_100_columns(tmp_path, sources):
    for world in _worlds(tmp_path):
        _, plan = pipeline.plan_world(str(world), sources)
        files = emit.emit_world(plan)
        files["main.cpp"] = emit.emit_driver(plan)
        for name, text in files.items():
            long = [(k, line) for k, line in enumerate(text.splitlines(), start=1) if len(line) > 100]
            assert not long, f"{world.name}: {name}:{long[0][0]}: {len(long[0][1])} columns: {long[0][1][:120]}"


def _imports() -> dict[str, set[str]]:
    """Each module of compiler/ (dotted) and the modules of compiler/ it imports (function-level imports
    included: a cycle through one is still a cycle of the design)."""
    modules = {}
    for path in sorted(COMPILER.rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = path
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                    target = ".".join(base + (node.module.split(".") if node.module else []))
                else:
                    target = node.module or ""
                for alias in node.names:
                    candidate = f"{target}.{alias.name}"
                    edges.add(candidate if candidate in modules else target)
            elif isinstance(node, ast.Import):
                edges.update(a.name for a in node.names)
        graph[name] = {e for e in edges if e in modules and e != name}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_import_graph_has_no_cycle():
    graph = _imports()
    # A package re-exports its stage function: an edge from a package to its own modules is not a cycle
    # of stages, but a module importing its own package's __init__ would make one, so both are kept.
    assert not _cycles(graph), _cycles(graph)


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}) == [["a", "b", "c"]]


def test_the_pipeline_lists_five_stages():
    assert [s.name for s in pipeline.STAGES] == ["read and parse", "resolve", "check", "plan", "emit"]


def test_every_computed_member_is_read(tmp_path):
    """Planning reads a part only to use it: every constant, composition, relative pose and twist that a
    world computes is read by a statement or a query (the moving edges are written from the inputs)."""
    for world in _worlds(tmp_path):
        _, plan = pipeline.plan_world(str(world))
        written = {m.name for m in plan.constants + plan.composites + plan.query_members + plan.twists}
        readers = (plan.constant_init, plan.composite_updates, plan.query_updates, plan.twist_updates,
                   [q.body for q in plan.queries], [a.per_step for a in plan.aeros], [w.per_step for w in plan.winds])
        read = set()
        for statements in readers:
            for statement in statements:
                targets = {getattr(statement, "target", None)}
                read |= {n.name for n in plan_ir.walk(statement) if isinstance(n, plan_ir.Member) and n not in targets}
        assert written <= read, f"{world.name}: computed and never read: {sorted(written - read)[:10]}"
