"""Stage 2, resolve: the syntax tree to the model. Checks the vocabulary (declaration kinds, properties,
coordinate kinds, query clauses), converts constants to SI, and resolves every frame name.

Input: `syntax.File`; output: `model.Model`, or None when an error was reported (E2xx names, E3xx values
and units, E4xx queries). All errors of a file are reported, not only the first.

This module checks each declaration's kind, shape and name and assembles the model; the declaration
registry (kinds/declarations.py) names the function that resolves each kind (resolve_frames,
resolve_wind, resolve_aero, resolve_query), which reads shared value forms through a
`resolve_context.Context`.
"""

from __future__ import annotations

import re

from . import model
from ..read import syntax
from .. import naming
from ..naming import GENERATED_NAMES, MAX_SOURCES, RESERVED_WORDS
from ..diagnostics import Note, Sink, Span, suggest
from ..kinds import declarations, queries, sensors
from .reserved_names import GLOBALS, MACROS
from .context import Context

# C++ compilers need support no more characters in an identifier (C++98 Annex B); it also keeps the
# string literals made of names (CSV columns, Status elements) below the 65,536 characters they must
# support (clang -pedantic refuses longer ones).
MAX_NAME = 1024
# A world's name is the name of its files (NAME.hpp to NAME_64.cpp), and file systems allow 255 bytes.
MAX_WORLD_NAME = 255 - len(f"_{MAX_SOURCES}.cpp")

IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
def resolve(file: syntax.File, sink: Sink) -> model.Model | None:
    """Build the model of one file; report every vocabulary, unit and name error found."""
    resolver = _Resolver(sink)
    result = resolver.run(file)
    return None if sink.errors else result


class _Resolver:
    def __init__(self, sink: Sink) -> None:
        self.sink = sink
        self.names: dict[str, syntax.Word] = {}

    # --- declarations -------------------------------------------------------------------------------
    def run(self, file: syntax.File) -> model.Model | None:
        world: syntax.Declaration | None = None
        # The declarations of each kind, in source order; an aero element is also a frame.
        found: dict[str, list[syntax.Declaration]] = {keyword: [] for keyword in declarations.KINDS}
        frames: list[syntax.Declaration] = []
        for index, decl in enumerate(file.declarations):
            kind = declarations.KINDS.get(decl.kind.text)
            if kind is None:
                hint = suggest(decl.kind.text, list(declarations.KINDS))
                notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("a declaration is " + declarations.forms())]
                self.sink.error("E201", f"unknown declaration '{decl.kind.text}'", decl.kind.span, *notes)
                continue
            if kind.keyword == "world":
                if world is not None:
                    self.sink.error("E205", "a file declares one world; this is a second 'world'", decl.kind.span,
                                    Note("the first one", world.kind.span, where="at"))
                    continue
                if index != 0:
                    self.sink.error("E205", "'world NAME' must be the first declaration of the file", decl.kind.span)
                world = decl
            found[kind.keyword].append(decl)
            if kind.is_frame:
                frames.append(decl)
            self._shape(decl, kind)
            if kind.shares_names:
                self._declare(decl.name, kind.called)
            else:
                self._name(decl.name, kind.called)
        aeros: dict[str, syntax.Declaration] = {}
        for d in found["aero"]:
            aeros.setdefault(d.name.text, d)
        self._generated_collisions(found["wind"], list(aeros.values()), found["surface"], found["query"], found["terrain"])
        if world is None:
            first = file.declarations[0].kind.span if file.declarations else Span(1, 1)
            self.sink.error("E205", "the file has no 'world NAME' declaration; it must come first", first)
        context = Context(self.sink, {d.name.text: d for d in frames}, {d.name.text: d for d in found["wind"]}, aeros,
                          {d.name.text: d for d in found["surface"]}, file.attachments)

        def resolved(keyword: str, decls) -> list:
            kind = declarations.KINDS[keyword]
            return [kind.resolver(context, kind, d, i) for i, d in enumerate(decls)]

        resolved_frames, resolved_aeros = [], []
        for i, d in enumerate(frames):
            kind = declarations.KINDS[d.kind.text]
            result = kind.resolver(context, kind, d, i)
            if d.kind.text == "aero":
                resolved_frames.append(result[0] if result else None)
                if result:
                    resolved_aeros.append(result[1])
            else:
                resolved_frames.append(result)
        resolved_surfaces = resolved("surface", found["surface"])
        resolved_models = [m for m in resolved("wind_model", found["wind_model"]) if m is not None]
        context.user_models = {m.name: m for m in resolved_models}
        resolved_winds = resolved("wind", found["wind"])
        # The sensors in source order, whatever their keyword (their members follow the file).
        sensor_decls = sorted((d for keyword in sensors.SENSORS for d in found[keyword]), key=lambda d: d.name.span.key())
        context.sensors = {d.name.text: d for d in sensor_decls}
        resolved_sensors = [declarations.KINDS[d.kind.text].resolver(context, declarations.KINDS[d.kind.text], d, i)
                            for i, d in enumerate(sensor_decls)]
        resolved_queries = resolved("query", [d for d in found["query"] if d.definition])
        if world is None:
            return None
        block = declarations.KINDS["world"].resolver(context, declarations.KINDS["world"], world, 0)
        earth = block.earth
        return model.Model(
            name=world.name.text,
            name_span=world.name.span,
            source_path=self.sink.source.path,
            frames=tuple(f for f in resolved_frames if f is not None),
            queries=tuple(q for q in resolved_queries if q is not None),
            by_name={f.name: f for f in resolved_frames if f is not None},
            winds=tuple(w for w in resolved_winds if w is not None),
            aeros=tuple(resolved_aeros),
            surfaces=tuple(s for s in resolved_surfaces if s is not None),
            wind_models=tuple(resolved_models),
            sensors=tuple(s for s in resolved_sensors if s is not None),
            earth=earth.text if earth else None,
            earth_span=earth.span if earth else None,
            max_step_rate=block.max_step_rate,
            max_step_rate_span=block.max_step_rate_span,
        )

    def _shape(self, decl: syntax.Declaration, kind: declarations.DeclarationKind) -> None:
        keyword = kind.keyword
        if kind.parent and decl.parent is None:
            self.sink.error("E209", f"a frame names its pose parent: 'frame {decl.name.text} : PARENT' (RootFrame for the root)", decl.name.span)
        if not kind.parent and decl.parent is not None:
            self.sink.error("E209", f"a {keyword} has no parent (':')", decl.parent.span)
        if kind.definition and decl.definition is None:
            self.sink.error("E209", f"a query is defined after '=': 'query {decl.name.text} = pose of A relative_to B in C'", decl.name.span)
        if not kind.definition and decl.definition is not None:
            self.sink.error("E209", f"a {keyword} takes no '=' definition", decl.definition[0].span)
        if not kind.body and decl.properties:
            self.sink.error("E209", f"a {keyword} has no indented properties", decl.properties[0].name.span)

    def _name(self, word: syntax.Word, what: str) -> bool:
        if not IDENTIFIER.match(word.text):
            self.sink.error("E206", f"'{word.text}' cannot name a {what}: a name is letters, digits and '_', starting with a letter", word.span)
            return False
        if len(word.text) > MAX_NAME:
            self.sink.error("E206", f"'{word.text}' cannot name a {what}: a name has at most {MAX_NAME} characters", word.span)
            return False
        if what == "world" and len(word.text) > MAX_WORLD_NAME:
            self.sink.error("E206", f"'{word.text}' cannot name a world: its files NAME.hpp to NAME_{MAX_SOURCES}.cpp "
                            f"need a name of at most {MAX_WORLD_NAME} characters (file systems allow 255)", word.span)
            return False
        if word.text in RESERVED_WORDS or "__" in word.text:
            self.sink.error("E206", f"'{word.text}' cannot name a {what}: it is reserved in the generated C++", word.span)
            return False
        if word.text.endswith("_"):
            self.sink.error("E206", f"'{word.text}' cannot name a {what}: names ending in '_' are the generated code's members", word.span)
            return False
        if what == "query" and word.text.endswith("_type"):
            self.sink.error("E206", f"'{word.text}' cannot name a query: 'NAME_type' is the generated type of query NAME", word.span)
            return False
        if what == "frame" and word.text in queries.CLAUSES:
            self.sink.error("E206", f"'{word.text}' cannot name a frame: queries read it as a clause ({', '.join(queries.CLAUSES)})", word.span)
            return False
        # A world named like a global name is told so (time, of <ctime>), before the generated names.
        if word.text in GENERATED_NAMES and not (what == "world" and word.text in GLOBALS):
            self.sink.error("E206", f"'{word.text}' cannot name a {what}: the generated code uses it ({', '.join(GENERATED_NAMES)})", word.span)
            return False
        for identifier in (word.text,) + naming.derived(what, word.text):
            if identifier in MACROS:
                where = MACROS[identifier]
                where = f"a macro {where}" if where.startswith("predefined") else f"a macro of {where}, which the generated code includes"
                subject = "it" if identifier == word.text else f"'{identifier}', which the generated code makes of it,"
                self.sink.error("E206", f"'{word.text}' cannot name a {what}: {subject} is {where}", word.span,
                                Note("the C++ preprocessor would replace it in the generated code: rename it"))
                return False
        if what == "world" and word.text in GLOBALS:
            where = GLOBALS[word.text]
            where = f"{where} declares it" if where.startswith("the generated") else f"{where}, which the generated code includes, declares it"
            self.sink.error("E206", f"'{word.text}' cannot name a world: {where} at global scope", word.span,
                            Note(f"the world's C++ namespace '{word.text}' is global and would collide with it: rename the world"))
            return False
        return True

    def _generated_collisions(self, winds, aeros, surfaces, queries, terrains) -> None:
        """The world's namespace holds identifiers made of names (`grid_W` of wind W's data, `make_aero_A` of
        aero A's factory, `sections_S` of surface S's, `q_type` of query q): a query must not be one that the
        View uses (its member function would hide it there), nor its type any of them."""
        made: dict[str, tuple[str, bool]] = {}  # identifier: (whose, used inside the View)
        for decls, what, prefix, inside in ((winds, "wind field", "grid_", True), (aeros, "aero element", "make_aero_", True),
                                            (surfaces, "surface", "sections_", False), (terrains, "terrain", "terrain_", True)):
            for d in decls:
                made.setdefault(prefix + d.name.text, (f"{what} '{d.name.text}'", inside))
        for d in queries:
            name = d.name.text
            for identifier, subject in ((name, ""), (f"{name}_type", f"'{name}_type', its type, is also ")):
                if identifier in made and (subject or made[identifier][1]) and self.names.get(name) is d.name:
                    self.sink.error("E206", f"'{name}' cannot name a query: {subject or 'it is '}what the generated code makes of {made[identifier][0]}",
                                    d.name.span, Note("the two would collide in the world's namespace: rename the query"))
                    break

    def _declare(self, word: syntax.Word, what: str) -> None:
        if word.text == model.ROOT:
            self.sink.error("E203", f"'{model.ROOT}' is the implicit root of every world and cannot be declared", word.span)
            return
        if not self._name(word, what):
            return
        first = self.names.get(word.text)
        if first is not None:
            self.sink.error("E202", f"'{word.text}' is declared twice", word.span, Note("first declared here", first.span, where="at"))
            return
        self.names[word.text] = word

