"""Emit: the plan as the text the templates print. Every line of C++ here is spelled by `spell`; the
templates only lay out these strings (no dispatch on kinds, no indexing, no C++ of their own to decide).
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import naming as cpp
from ..plan import ir
from .spell import Speller


@dataclass(frozen=True)
class Declared:
    """A declaration line and its comment ('' for none)."""

    text: str
    comment: str = ""


@dataclass(frozen=True)
class Group:
    """A titled list of declarations (a section of the View, a struct's fields)."""

    title: str
    items: tuple[Declared, ...]


@dataclass(frozen=True)
class Definition:
    """One function definition: its head, the initializer list ('' for none) and its body's lines."""

    head: str
    initializers: str
    lines: tuple[str, ...]


@dataclass(frozen=True)
class SourceText:
    name: str
    data: tuple[tuple[str, ...], ...]  # blocks of the anonymous namespace (empty: none)
    definitions: tuple[Definition, ...]


@dataclass(frozen=True)
class Column:
    name: str
    unit: str
    description: str
    expr: str
    check: str


@dataclass(frozen=True)
class Typed:
    cpp_type: str
    name: str


@dataclass(frozen=True)
class Query:
    """A query as the header declares it."""

    name: str
    description: str
    checked: bool
    delayed: bool
    declaration: str  # in the View
    typedef_line: str  # 'typedef T NAME_type;' ('' for an array query)
    typedef: str  # NAME_type ('' for an array query)


@dataclass(frozen=True)
class DriverQuery:
    """A query as run's driver calls it: its arguments from columns, its result to columns."""

    name: str
    checked: bool
    delayed: bool  # outside its history (before it covers the delay), its columns are NaN
    typedef: str
    argument_variables: tuple[Typed, ...]  # its argument structs
    argument_columns: tuple[Column, ...]
    argument_checks: tuple[str, ...]
    argument_expr: str
    output_columns: tuple[Column, ...]


@dataclass(frozen=True)
class World:
    """Everything the world's templates print."""

    world: str
    namespace: str
    source_path: str
    regenerate: str
    header: str
    guard: str
    includes: tuple[str, ...]
    frames: tuple  # plan.FramePlan (names and summaries only)
    surfaces: tuple  # plan_aero.SurfacePlan
    winds: tuple  # plan_wind.WindBinding (names only)
    wgs84_frames: tuple[str, ...]  # qualified frame types
    input_groups: tuple[Group, ...]  # title: the struct's name
    input_fields: tuple[Declared, ...]  # the fields of Inputs itself (the step's time)
    inputs_parts: tuple[str, ...]  # private functions of Inputs
    parameter_groups: tuple[Group, ...]  # the run-time parameters' structs (title: the wind's name)
    parameter_count: int  # the run-time parameters by index (parameter_name, set_parameter)
    queries: tuple[Query, ...]
    blocks: tuple[Group, ...]  # base classes of the View (title: the class name)
    private_functions: tuple[Declared, ...]  # the View's private member functions besides step
    sections: tuple[Group, ...]  # the View's members, declared in it
    check_parts: tuple[Declared, ...]  # World's private member functions
    world_members: tuple[Declared, ...]  # World's members besides the View (its clock)
    sources: tuple[SourceText, ...]


@dataclass(frozen=True)
class Driver:
    """What run's driver prints: the world's columns and the calls of its queries."""

    source_path: str
    regenerate: str
    header: str
    namespace: str
    input_columns: tuple[Column, ...]
    queries: tuple[DriverQuery, ...]
    parameters: tuple[tuple[Column, bool], ...] = ()  # run's --param NAME=VALUE: (column, a whole number)
    time_input: str = ""  # where the row's time goes (a world with a history), '' for none

    @property
    def inputs(self) -> tuple[Column, ...]:
        """Every input in the order the step reads them: the frames' and winds', then the queries' arguments."""
        return self.input_columns + tuple(c for q in self.queries for c in q.argument_columns)

    @property
    def outputs(self) -> tuple[Column, ...]:
        """Every output in the order the step writes them."""
        return tuple(c for q in self.queries for c in q.output_columns)

    @property
    def input_count(self) -> int:
        return len(self.inputs)

    @property
    def output_count(self) -> int:
        return len(self.outputs)


def _columns(spell: Speller, items) -> tuple[Column, ...]:
    return tuple(Column(c.name, c.unit, c.description, spell.expr(c.read), spell.expr(c.check) if c.check else "")
                 for c in items)


def driver(plan) -> Driver:
    """The driver's part of the plan, spelled (the world's functions are not: the driver only calls them)."""
    spell = Speller(plan.namespace)
    parameters = tuple(zip(_columns(spell, [p.column for p in plan.parameters]), (p.whole for p in plan.parameters)))
    return Driver(plan.source_path, plan.regenerate, plan.header, plan.namespace, _columns(spell, plan.input_columns),
                  tuple(_driver_query(spell, q) for q in plan.queries if not q.private), parameters,
                  spell.expr(ir.Input(("time",))) if plan.timed else "")


def world(plan) -> World:
    spell = Speller(plan.namespace)
    queries = tuple(_query(spell, q) for q in plan.queries if not q.private)
    groups = tuple(Group(g.frame, tuple(Declared(spell.declaration(f), f.comment) for f in g.fields)) for g in plan.input_groups)
    parameter_groups = tuple(Group(g.frame, tuple(Declared(spell.declaration(f), f.comment) for f in g.fields))
                             for g in plan.parameter_groups)
    blocks = tuple(Group(b.type, tuple(Declared(spell.declaration(m), m.comment) for m in b.members)) for b in plan.member_blocks)
    sections = tuple(Group(s.title, tuple(Declared(spell.declaration(m), m.comment) for m in s.members))
                     for s in plan.sections if s.members and not s.blocked)
    private = [Declared(f"void {p.name}();", f"part {k} of {len(plan.constructor_body.parts)} of the constructor")
               for k, p in enumerate(plan.constructor_body.parts, start=1)]
    private += [Declared(f"void {p.name}(const Inputs& inputs);", f"part {k} of {len(plan.step_body.parts)} of step")
                for k, p in enumerate(plan.step_body.parts, start=1)]
    if plan.histories:
        private.append(Declared(f"void {cpp.RECORD}(double time);", "after each step: the delayed queries' values, into their histories"))
    private += [Declared(f"{q.typedef} {q.name}() const;", q.description) for q in plan.queries if q.private]
    check_parts = tuple(Declared(f"void {p.name}(const Inputs& inputs, worldc::Status& status) const;",
                                 f"part {k} of {len(plan.check_body.parts)} of the checks")
                        for k, p in enumerate(plan.check_body.parts, start=1))
    sources = tuple(SourceText(s.name, _data(spell, plan) if s.data else (),
                               tuple(d for unit in s.units for d in _definitions(spell, plan, unit)))
                    for s in plan.sources)
    return World(
        world=plan.world, namespace=plan.namespace, source_path=plan.source_path, regenerate=plan.regenerate,
        header=plan.header, guard=cpp.header_guard(plan.world), includes=plan.includes, frames=plan.frames,
        surfaces=plan.surfaces, winds=plan.winds,
        wgs84_frames=tuple(spell.type(ir.FrameTag(f.name, qualified=True)) for f in plan.wgs84_frames),
        input_groups=groups,
        input_fields=(Declared("double time;", "of this step [s]: finite, never earlier than the last step's (the histories)"),)
        if plan.timed else (),
        world_members=(Declared(f"worldc::StepClock {cpp.CLOCK};", "the time of the last step"),) if plan.timed else (),
        inputs_parts=tuple(p.name for p in plan.inputs_body.parts), parameter_groups=parameter_groups,
        parameter_count=len(plan.parameters), queries=queries,
        blocks=blocks, private_functions=tuple(private), sections=sections,
        check_parts=check_parts, sources=sources)


def _query(spell: Speller, q) -> Query:
    return Query(
        name=q.name, description=q.description, checked=q.checked, delayed=q.delayed,
        declaration=f"{q.typedef or 'void'} {q.name}({spell.parameters(q.parameters)}) const;",
        typedef_line=f"typedef {spell.type(q.return_type)} {q.typedef};" if q.typedef else "", typedef=q.typedef)


def _driver_query(spell: Speller, q) -> DriverQuery:
    return DriverQuery(
        name=q.name, checked=q.checked, delayed=q.delayed, typedef=q.typedef,
        argument_variables=tuple(Typed(spell.type(v.type), v.name) for v in q.argument_variables),
        argument_columns=_columns(spell, q.argument_columns),
        argument_checks=tuple(spell.expr(c) for c in q.argument_checks),
        argument_expr=spell.list(q.arguments),
        output_columns=_columns(spell, q.output_columns))


def _data(spell: Speller, plan) -> tuple[tuple[str, ...], ...]:
    """The anonymous namespace's blocks: each gridded wind's values, then each aero element's sections
    and the factory that builds its lifting line from them."""
    blocks = []
    for w in plan.wind_data:
        rows = tuple("    " + ", ".join(cpp.double(v) for v in w.data[i:i + 3]) + "," for i in range(0, len(w.data), 3))
        blocks.append((f"// wind '{w.name}': u, v, w [m/s] per node, x index fastest, then y, then z",
                       f"const double {w.data_name}[] = {{", *rows, "};"))
    for t in plan.terrain_data:
        rows = tuple("    " + ", ".join(cpp.double(v) for v in t.data[i:i + 4]) + "," for i in range(0, len(t.data), 4))
        blocks.append((f"// terrain '{t.name}': elevations [m] per node, first index fastest",
                       f"const double {t.data_name}[] = {{", *rows, "};"))
    for a in plan.aeros:
        lines = []
        for s in a.surfaces:
            lines.append(f"// surface '{s.name}': quarter-chord point [m], chord [m], twist [rad], from tip to tip")
            lines.append(f"const {spell.type(ir.T('Section'))} {s.data_name}[] = {{")
            for section in s.sections:
                point = ", ".join(cpp.double(v) for v in section.point)
                lines.append(f"    {{{{{point}}}, {cpp.double(section.chord)}, {cpp.double(section.twist)}}},")
            lines.append("};")
        line = spell.type(ir.T("LiftingLine"))
        lines += [f"// aero '{a.name}': built once, when the View is; strips, spacing, lift slope [1/rad], zero-lift angle [rad], "
                  "incidence [rad]",
                  f"{line} {a.factory}()", "{", f"    const {spell.type(ir.T('SurfaceSpec'))} surfaces[] = {{"]
        for s in a.surfaces:
            values = spell.list((ir.Local(s.data_name), ir.Integer(len(s.sections)), ir.Integer(s.stations), ir.Word("aero", s.spacing),
                                 ir.Number(s.lift_slope), ir.Number(s.zero_lift_angle), ir.Number(s.incidence)))
            lines.append(f"        {{{values}}},  // surface '{s.name}'")
        lines += ["    };", f"    return {line}(surfaces, {len(a.surfaces)}, {spell.expr(ir.Word('aero', a.wake))});", "}"]
        blocks.append(tuple(lines))
    return tuple(blocks)


def _parameters_by_index(spell: Speller, plan) -> list[Definition]:
    """parameter_name, parameter_unit, set_parameter and get_parameter: the run-time parameters by
    index, in describe's order, for a host that chooses them from text (run's driver, the FMU, a campaign)."""
    columns = [(p, spell.expr(p.column.read)) for p in plan.parameters]

    def table(name: str, texts: list[str]) -> Definition:
        rows = tuple(f"    {cpp.string(t)}," for t in texts)
        return Definition(f"const char* {name}(int index)", "",
                          ("const char* const texts[] = {", *rows, "    0", "};",
                           "return index >= 0 && index < parameter_count ? texts[index] : 0;"))

    set_lines = ["switch (index) {"]
    get_lines = ["switch (index) {"]
    for k, (p, expr) in enumerate(columns):
        set_lines.append(f"case {k}:")
        get_lines.append(f"case {k}:")
        if p.whole:
            set_lines += ["    if (!(value >= 0.0 && value <= 4294967295.0)) {", "        return false;  // a whole number of 32 bits",
                          "    }", "    if (value != static_cast<double>(static_cast<unsigned long>(value))) {",
                          "        return false;", "    }",
                          f"    {expr} = static_cast<unsigned long>(value);"]
            get_lines.append(f"    return static_cast<double>({expr});")
        else:
            set_lines.append(f"    {expr} = value;")
            get_lines.append(f"    return {expr};")
        set_lines.append("    return true;")
    unused = () if columns else ("    (void)parameters;", "    (void)value;")
    set_lines += ["default:", *unused, "    return false;", "}"]
    get_lines += ["default:", *unused[:1], "    return 0.0;", "}"]
    return [table("parameter_name", [p.column.name for p, _ in columns]),
            table("parameter_unit", [p.column.unit for p, _ in columns]),
            Definition("bool set_parameter(Parameters& parameters, int index, double value)", "", tuple(set_lines)),
            Definition("double get_parameter(const Parameters& parameters, int index)", "", tuple(get_lines))]


def _definitions(spell: Speller, plan, unit) -> list[Definition]:
    """The definitions of one unit of plan_sources (a function, or the two of World)."""
    item = unit.item
    kind = unit.kind
    if kind == "inputs":
        return [Definition("Inputs::Inputs()", "", tuple(spell.statements(plan.inputs_body.statements))),
                Definition("Parameters::Parameters()", "", tuple(spell.statements(plan.parameter_defaults))),
                *_parameters_by_index(spell, plan)]
    if kind == "view":
        initializers = ", ".join(f"{member}({spell.list(value) if isinstance(value, tuple) else spell.expr(value)})"
                                 for member, value in plan.initializers)
        return [Definition("View::View()", initializers, tuple(spell.statements(plan.constructor_body.statements)))]
    if kind == "query":
        q = item
        return [Definition(f"{q.typedef or 'void'} View::{q.name}({spell.parameters(q.parameters)}) const", "",
                           tuple(spell.statements(q.body)))]
    if kind == "step":
        unused = () if plan.step_reads_inputs else ("(void)inputs;",)
        return [Definition("void View::step(const Inputs& inputs)", "", unused + tuple(spell.statements(plan.step_body.statements)))]
    if kind == "world":
        checks = tuple(spell.statements(plan.check_body.statements))
        parameter_checks = tuple(spell.statements(plan.parameter_checks))
        clock, time = cpp.CLOCK, spell.expr(ir.Input(("time",)))
        # A world with a history: the step's time is checked first, the values recorded after the step.
        timing = (f'{clock}.check({time}, "step", "time", status);',) if plan.timed else ()
        after = ((f"    view_.{cpp.RECORD}({time});",) if plan.histories else ()) + ((f"    {clock}.advance({time});",) if plan.timed else ())
        restart = (f"{clock}.clear();",) if plan.timed else ()
        reset = (("status.clear();", *parameter_checks, "if (status.is_ok()) {", "    view_.reset(parameters);",
                  *("    " + line for line in restart), "}")
                 if parameter_checks else ("status.clear();", "view_.reset(parameters);", *restart))
        definitions = [Definition("World::World()", "", ("view_.reset(Parameters());",)),
                       Definition("const View& World::synchronize(const Inputs& inputs, worldc::Status& status)", "",
                                  ("status.clear();", *timing, *checks, "if (status.is_ok()) {", "    view_.step(inputs);", *after, "}",
                                   "return view_;")),
                       Definition("void World::reset(const Parameters& parameters, worldc::Status& status)", "", reset),
                       Definition("const Parameters& World::parameters() const", "", ("return view_.parameters_;",)),
                       Definition("void View::reset(const Parameters& parameters)", "",
                                  ("parameters_ = parameters;", *spell.statements(plan.reset_statements), "step(Inputs());",
                                   *spell.statements(plan.clear_statements)))]
        if plan.histories:
            definitions.append(Definition(f"void View::{cpp.RECORD}(double time)", "", tuple(spell.statements(plan.record_statements))))
        return definitions
    owner, signature, qualifier = {"inputs_part": ("Inputs", "", ""), "construct_part": ("View", "", ""),
                                   "step_part": ("View", "const Inputs& inputs", ""),
                                   "check_part": ("World", "const Inputs& inputs, worldc::Status& status", " const")}[kind]
    unused = ("(void)inputs;",) if kind == "step_part" and not item.reads_inputs else ()
    return [Definition(f"void {owner}::{item.name}({signature}){qualifier}", "", unused + tuple(spell.statements(item.statements)))]
