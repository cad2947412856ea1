"""Part of the plan stage: the records of a typed plan (no C++ text: the vocabulary is compiler/plan/ir.py)
and the small helpers that build them: bodies split for g++, stored results, the checks of inputs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .. import naming
from ..kinds import domains
from ..values import value
from .ir import (MAT3, VEC3, Call, Do, FrameTag, Invoke, Local, Member, Number, Param, Store, Text, Type, Variable, Zero,
                 lines as statement_lines, reads_inputs)

if TYPE_CHECKING:  # annotations only: these modules build on the records
    from . import aero as plan_aero
    from . import sources as plan_sources
    from . import wind as plan_wind

_ZERO = Zero(VEC3)
_ONE = Zero(MAT3)  # the identity
# A function body longer than this many lines is split into private member functions of at most about
# as many, called in order: g++ -O2 takes time super-linear in the size of one function (points-to
# analysis, IPA), linear in the number of bounded ones. Small worlds' bodies stay whole.
BODY_LIMIT = 250
# g++ parses a class in time quadratic in its number of members (each declaration scans the earlier
# ones), and its devirtualization analysis walks every member of the class of `this` at every call
# with a pointer argument (g++ 12, contains_polymorphic_type_p), but skips base classes: a section of
# the View with more members than this keeps them in base classes of this many members each.
BLOCK_MEMBERS = 1000


@value
class FramePlan:
    name: str
    tag: FrameTag
    summary: str  # what the frame is, for the tag comment and the graph
    pose_parent: str
    twist_parent: str
    moving: bool
    level: int  # depth in the pose tree; RootFrame is 0
    wgs84: bool  # an Earth-centred, Earth-fixed frame of WGS-84 (worldc::IsWgs84Frame is defined for it)


@value
class InputGroup:
    frame: str
    fields: tuple[Variable, ...]


@value
class Column:
    """One scalar of run's CSV and describe's listing; `read` is where the driver reads or writes it."""

    name: str
    unit: str
    description: str
    read: object  # an expression: an Input, a driver variable's field, or an accessor of the result 'r'
    check: Call | None = None  # query arguments: the call that validates the value (inputs: Plan.checks)


@value
class Parameter:
    """One run-time parameter: describe's and run's name (column.read: where a driver writes it, on a
    Parameters named `parameters`), its default as describe, run and the FMU write it, and whether it
    is a whole number (a seed)."""

    column: Column
    default: str
    whole: bool


@value
class MemberBlock:
    """A base class of the View that holds BLOCK_MEMBERS members of a large section (the View's functions
    name them as its own)."""

    type: str
    members: tuple[Variable, ...]


@value
class Section:
    """A titled group of the View's members, declared in the View itself unless held by blocks."""

    title: str
    members: tuple[Variable, ...]
    blocked: bool = False


def _blocks(members: list[Variable], section: str) -> tuple[MemberBlock, ...]:
    """() when the section fits in the View itself, else all its members in blocks."""
    if len(members) <= BLOCK_MEMBERS:
        return ()
    return tuple(MemberBlock(naming.member_block(section, k // BLOCK_MEMBERS + 1), tuple(members[k:k + BLOCK_MEMBERS]))
                 for k in range(0, len(members), BLOCK_MEMBERS))


def _stored(member, function: str, *args) -> Store:
    """`function(args)` written into `member` through its last argument. The runtime has an out-of-line,
    in-place form of each function whose result generated code stores in a member: `R = f(x)` makes g++
    -O2 inline Eigen's assignment at each such line, about half of the time it takes to compile the
    constants of a large world."""
    return Store(member if not isinstance(member, str) else Member(member), Call(function, tuple(args)))


def _literal_position(kind: str, values) -> tuple[str, Call]:
    """The function and argument (for `_stored`) that give a constant position in `kind` coordinates."""
    return f"{kind}.to_cartesian", Call(f"{kind}.maker", tuple(Number(v) for v in values))


@value
class Check:
    call: Call
    setup: tuple = ()  # statements before the call (its local arrays)


@value
class EdgeUpdate:
    frame: str
    statements: tuple


@value
class BodyPart:
    """A private member function that holds one consecutive part of a long function body."""

    name: str
    statements: tuple
    reads_inputs: bool


@value
class Body:
    """The statements of one generated function (View::View, View::step, World::synchronize's checks),
    comments included: all of them, or, when split, the calls of its `parts`."""

    statements: tuple
    parts: tuple[BodyPart, ...] = ()


def _body(groups: list[list], name: str, args: tuple, limit: int = BODY_LIMIT, reads: list | None = None) -> Body:
    """`groups` (statements that stay together: a frame's update, a wind field's lines, a loop) as one
    body, or split into parts `NAME_1_`, `NAME_2_`, ... of at most `limit` lines (or one group).
    `reads[k]` says whether group k reads the step's inputs (None: look), so that a part that reads none
    marks its argument unused without a walk over every statement of a large world."""
    statements = [s for group in groups for s in group]
    sizes = [sum([statement_lines(s) for s in group]) for group in groups]
    if sum(sizes) <= limit:
        return Body(tuple(statements))
    chunks: list[list] = [[]]
    chunk_reads = [False]
    size = 0
    for k, group in enumerate(groups):
        group_size = sizes[k]
        if chunks[-1] and size + group_size > limit:
            chunks.append([])
            chunk_reads.append(False)
            size = 0
        chunks[-1].extend(group)
        known = None if reads is None else reads[k]
        chunk_reads[-1] = chunk_reads[-1] or (known if known is not None else reads_inputs(group))
        size += group_size
    parts = tuple(BodyPart(naming.body_part(name, k), tuple(chunk), read) for k, (chunk, read) in enumerate(zip(chunks, chunk_reads), start=1))
    return Body(tuple(Do(Invoke(part.name, args)) for part in parts), parts)


@value
class QueryPlan:
    name: str
    description: str  # the query in words, for the comment
    return_type: Type | None  # None: void (an array query writes its results)
    typedef: str  # NAME_type
    parameters: tuple[Param, ...]
    body: tuple
    argument_variables: tuple[Variable, ...]  # run: the structs the argument columns fill
    argument_columns: tuple[Column, ...]  # run: CSV columns that build the arguments
    arguments: tuple  # run: the arguments of the call
    output_columns: tuple[Column, ...]  # run: accessors of the result variable 'r'
    checked: bool = False  # the query validates its arguments into its last parameter, a worldc::Status&
    element_type: Type | None = None  # an array query ('at points'): the type of each of its results
    note: str = ""  # why the query reads a member named after other frames than its own
    private: bool = False  # a delayed query's undelayed copy, which View::record calls (plan/history.py)
    delayed: bool = False  # read from its history: outside it, the Status says so (run writes NaN)

    @property
    def argument_checks(self) -> tuple[Call, ...]:
        """run: the checks of the argument columns that only run has (the coordinates of a point not given
        as Cartesian), before the query is called; the query checks the arguments it receives itself."""
        return tuple(c.check for c in self.argument_columns if c.check)


@value
class Plan:
    world: str
    namespace: str
    source_path: str  # relative to the project root, for the banner
    regenerate: str  # the command that regenerates these files
    header: str
    source: str
    frames: tuple[FramePlan, ...]
    wgs84_frames: tuple[FramePlan, ...]
    input_groups: tuple[InputGroup, ...]
    input_columns: tuple[Column, ...]
    checks: tuple[Check, ...]
    constants: tuple[Variable, ...]  # all of them, also when member_blocks declares them (and so on)
    constant_init: tuple
    edges: tuple[Variable, ...]
    edge_updates: tuple[EdgeUpdate, ...]
    composites: tuple[Variable, ...]
    composite_updates: tuple
    query_members: tuple[Variable, ...]
    query_updates: tuple
    twists: tuple[Variable, ...]
    twist_updates: tuple
    winds: tuple[plan_wind.WindBinding, ...]
    aeros: tuple[plan_aero.AeroBinding, ...]
    surfaces: tuple[plan_aero.SurfacePlan, ...]
    wind_data: tuple[plan_wind.WindBinding, ...]  # the gridded ones, whose data the source defines
    sensors: tuple[plan_wind.WindBinding, ...]  # the sensors, bound as wind fields are
    terrain_data: tuple[plan_wind.WindBinding, ...]  # the terrains on grids, whose data the source defines
    includes: tuple[str, ...]
    queries: tuple[QueryPlan, ...]
    member_blocks: tuple[MemberBlock, ...]  # base classes of the View (large worlds only)
    sections: tuple[Section, ...]  # the View's members by section, in the order declared
    initializers: tuple[tuple[str, object], ...]  # (member, argument) of the View's initializer list
    inputs_body: Body  # Inputs::Inputs: the fields' defaults
    constructor_body: Body  # View::View
    step_body: Body  # View::step
    check_body: Body  # the checks of World::synchronize
    # Run-time parameters (World::reset): their groups, each parameter, the defaults of
    # Parameters::Parameters, the checks of World::reset (on the argument `parameters`) and the
    # statements of View::reset after it stores them.
    parameter_groups: tuple[InputGroup, ...] = ()
    parameters: tuple[Parameter, ...] = ()
    parameter_defaults: tuple = ()  # the statements of Parameters::Parameters
    parameter_checks: tuple = ()
    reset_statements: tuple = ()
    dependencies: tuple[str, ...] = ()  # the files the world reads (grids, sections), as named, for the depfile
    user_headers: tuple[str, ...] = ()  # the headers of its wind models written in C++, as named (relative
    # to the .world file, whose folder a compile of the world puts on the include path)
    sources: tuple[plan_sources.SourceFile, ...] = ()  # the source files and the definitions in each
    # The history (plan/history.py): whether Inputs has the step's time (a delayed query, or a field that
    # keeps the steps' past), the delayed queries' buffers, the statements of View::record(time), and
    # those that empty every history after View::reset's step of the default inputs.
    timed: bool = False
    histories: tuple = ()
    history_title: str = ""
    record_statements: tuple = ()
    clear_statements: tuple = ()

    @property
    def step_reads_inputs(self) -> bool:
        """Whether View::step reads its argument (if not, it is marked unused)."""
        return bool(self.step_body.parts) or reads_inputs(self.step_body.statements)


def check_call(domain: str, expr, element: str, field: str) -> Call:
    """The check of `expr` against `domain` (compiler/kinds/domains.py) that records (element, field) in `status`
    when it fails: NaN and infinities as not finite, a finite value outside as out of its domain."""
    d = domains.DOMAINS[domain]
    if domain == "latitude":  # its own code, latitude_out_of_range
        return Call("check_latitude", (expr, Text(element), Text(field), Local("status")))
    return Call("check_within", (expr, Number(d.low), Number(d.high), Text(element), Text(field), Text(d.text), Local("status")))
