"""Plan, last step: which function definitions go into which of a world's source files.

One file (NAME.cpp) by default. `worldc build --sources N` spreads the definitions over NAME.cpp,
NAME_2.cpp, ..., NAME_N.cpp, so that a build with N jobs compiles a large world on N cores (one
translation unit uses one core). The definitions keep their order and are cut into N runs of about equal
estimated g++ -O2 time. The anonymous namespace's data (gridded winds, lifting-surface sections) is used
by the constructor, so the first file holds both.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..naming import source_names
from .ir import lines as statement_lines

# g++ -O2 time of a definition, in units of one line of View::step (about 0.36 ms), measured on the
# 10,000-frame synthetic world: a fixed cost per function, and a cost per line by kind (the constants'
# lines build Eigen values from literals; a query is one line but costs a function's worth of passes).
FUNCTION_COST = 3
LINE_COST = {"inputs": 3, "inputs_part": 3, "view": 4, "construct_part": 4, "query": 6}


@dataclass(frozen=True)
class Unit:
    """One definition to print: `kind` names the template's block, `item` its plan object (or None)."""

    kind: str  # inputs, inputs_part, view, construct_part, query, step, step_part, world, check_part
    item: object
    cost: int  # estimated compile time: the weight for balancing the files


@dataclass(frozen=True)
class SourceFile:
    name: str
    data: bool  # holds the anonymous namespace with the world's constant data
    units: tuple[Unit, ...]


def _all_units(plan) -> list[Unit]:
    """Every definition of the world's source, in the order printed."""
    def unit(kind, item, lines):
        return Unit(kind, item, FUNCTION_COST + LINE_COST.get(kind, 1) * lines)

    def size(statements) -> int:
        return sum(statement_lines(s) for s in statements)

    def body(kind, part_kind, b):
        return [unit(kind, None, size(b.statements))] + [unit(part_kind, p, size(p.statements)) for p in b.parts]

    return [*body("inputs", "inputs_part", plan.inputs_body), *body("view", "construct_part", plan.constructor_body),
            *(unit("query", q, size(q.body)) for q in plan.queries), *body("step", "step_part", plan.step_body),
            unit("world", None, size(plan.check_body.statements) + 10),
            *(unit("check_part", p, size(p.statements)) for p in plan.check_body.parts)]


# The units that use the anonymous namespace's data.
USES_DATA = ("view", "construct_part")


def sources(plan, stem: str, count: int) -> tuple[SourceFile, ...]:
    """`count` files. With one, every definition in order. With more, the first file starts with the
    units that use the data (when there is any), then each file takes the next units in order until the
    files so far hold their share of the total cost."""
    units = _all_units(plan)
    has_data = bool(plan.wind_data or plan.terrain_data or plan.aeros)
    def pinned_first(u: Unit) -> bool:
        return count > 1 and has_data and u.kind in USES_DATA

    pinned = [u for u in units if pinned_first(u)]
    rest = [u for u in units if not pinned_first(u)]
    total = sum(u.cost for u in units)
    files: list[list[Unit]] = [pinned]
    done = sum(u.cost for u in pinned)
    for unit in rest:
        if len(files) < count and files[-1] and done >= total * len(files) / count:
            files.append([])
        files[-1].append(unit)
        done += unit.cost
    files += [[] for _ in range(count - len(files))]
    return tuple(SourceFile(name, k == 0 and has_data, tuple(file_units))
                 for k, (name, file_units) in enumerate(zip(source_names(stem, count), files)))
