"""Part of stage 2, resolve: `query NAME = KIND of ...` declarations, from the syntax tree to `model.Query`.
What each kind takes, needs and refuses is its entry in the query registry (kinds/queries.py).

Called through the declaration registry (kinds/declarations.py) with a `resolve_context.Context`.
Reports E4xx query errors, E204 and E325 unknown frames and wind fields, E3xx point values.
"""

from __future__ import annotations

from . import model
from ..read import syntax
from ..diagnostics import Note, suggest
from ..kinds import queries, sensors
from .context import Context, article, text


def query(ctx: Context, entry, decl: syntax.Declaration, index: int) -> model.Query | None:
    """A query: its kind (kinds/queries.py), clauses, frames, point, wind fields and representation."""
    name = decl.name.text
    args = list(decl.definition or ())
    head = args[0]
    if not isinstance(head, syntax.Word) or head.text not in queries.KINDS:
        found = text(head)
        hint = suggest(found, list(queries.KINDS))
        notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("a query asks for " + ", ".join(queries.KINDS))]
        ctx.sink.error("E401", f"unknown query '{found}'", head.span, *notes)
        return None
    spec = queries.KINDS[head.text]
    kind = spec.name
    clauses: dict[str, tuple[syntax.Word, list]] = {}
    i = 1
    ok = True
    unknown = False
    while i < len(args):
        word = args[i]
        if not isinstance(word, syntax.Word) or word.text not in queries.CLAUSES:
            found = text(word)
            hint = suggest(found, list(queries.CLAUSES)) if isinstance(word, syntax.Word) else None
            notes = [Note(f"did you mean '{hint}'?")] if hint else [Note("clauses are " + ", ".join(queries.CLAUSES))]
            ctx.sink.error("E402", f"expected a clause of the query, found '{found}'", word.span, *notes)
            # Every unknown word of the line is reported: a misspelt clause (hint) is read as the clause
            # it resembles would be, so that its values are not taken for more unknown clauses. The
            # query is then dropped, with none of the errors (a missing clause) that the typos cause.
            unknown = True
            i += 1
            if hint in queries.LIST_CLAUSES:
                while i < len(args) and not (isinstance(args[i], syntax.Word) and args[i].text in queries.CLAUSES):
                    i += 1
            elif hint is not None and i < len(args) and not (isinstance(args[i], syntax.Word) and args[i].text in queries.CLAUSES):
                i += 1
            continue
        j = i + 1
        if word.text in queries.LIST_CLAUSES:
            while j < len(args) and not (isinstance(args[j], syntax.Word) and args[j].text in queries.CLAUSES):
                j += 1
        elif j < len(args) and not (isinstance(args[j], syntax.Word) and args[j].text in queries.CLAUSES):
            j += 1
        if word.text in clauses:
            ctx.sink.error("E405", f"'{word.text}' is given twice in query '{name}'", word.span, Note("first given here", clauses[word.text][0].span, where="at"))
            ok = False
        clauses[word.text] = (word, args[i + 1:j])
        i = j
    if not ok or unknown:
        return None
    for clause, (word, _) in clauses.items():
        if clause not in spec.allowed:
            why = spec.refusal(clause)
            ctx.sink.error("E403", f"{article(kind)} {kind} query takes no '{clause}' clause" + (f": {why}" if why else ""), word.span)
            ok = False
    for clause in spec.required:
        if clause not in clauses:
            what = "LENGTH" if clause in ("span", "length") else "FRAME"
            ctx.sink.error("E402", f"query '{name}' needs '{clause} {what}': " + spec.usage, decl.name.span)
            ok = False
    if not ok:
        return None
    refs = {}
    for clause in queries.FRAME_ROLES:
        if clause not in clauses:
            continue
        word, values = clauses[clause]
        if len(values) != 1 or not isinstance(values[0], syntax.Word):
            ctx.sink.error("E402", f"'{clause}' is followed by one frame name", values[1].span if len(values) > 1 else word.span)
            ok = False
            continue
        if clause == "of" and spec.subject != "frame":
            what = spec.subject
            table = ctx.aeros if what == "aero element" else ctx.surfaces
            if values[0].text not in table:
                hint = suggest(values[0].text, sorted(table))
                notes = [Note(f"did you mean '{hint}'?", table[hint].name.span)] if hint else [Note(f"{article(kind)} {kind} query is of {article(what)} {what}")]
                ctx.sink.error("E407", f"'{values[0].text}' is not {article(what)} {what} (subject of query '{name}')", values[0].span, *notes)
                ok = False
            refs[clause] = values[0]
            continue
        role = queries.FRAME_ROLES[clause]
        if not ctx.frame_ref(values[0], f"{role} of query '{name}'"):
            ok = False
        refs[clause] = values[0]
    at = None
    points = False
    if "at" in clauses:
        word, values = clauses["at"]
        if spec.points and len(values) == 1 and isinstance(values[0], syntax.Word) and values[0].text == "points":
            points = True
        else:
            at = ctx.coordinates(values, word, f"point of query '{name}'", allow_input=True)
            ok = ok and at is not None
    fields = None
    fields_span = None
    if "from" in clauses:
        word, values = clauses["from"]
        fields_span = word.span
        if not values:
            ctx.sink.error("E402", "'from' is followed by the names of wind fields", word.span)
            ok = False
        fields = []
        for value in values:
            if not isinstance(value, syntax.Word) or value.text not in ctx.winds:
                found = text(value)
                hint = suggest(found, sorted(ctx.winds))
                notes = [Note(f"did you mean '{hint}'?", ctx.winds[hint].name.span)] if hint else []
                ctx.sink.error("E325", f"unknown wind field '{found}' (in 'from' of query '{name}')", value.span, *notes)
                ok = False
            elif value.text in fields:
                ctx.sink.error("E405", f"'{value.text}' is named twice in 'from'", value.span)
                ok = False
            else:
                fields.append(value.text)
    sensor = None
    if "by" in clauses:
        sensor = _sensor(ctx, spec, name, *clauses["by"])
        ok = ok and sensor is not None
    span_length = None
    if "span" in clauses and "length" in clauses:
        measured = []
        for clause in ("span", "length"):
            word, values = clauses[clause]
            value = ctx.scalar(syntax.Property(word, tuple(values), word.span), "length", f"'{clause} 10 m'")
            if value is not None and not value > 0:
                ctx.sink.error("E310", f"the {clause} of query '{name}' must be positive", word.span)
                value = None
            ok = ok and value is not None
            measured.append(value)
        span_length = tuple(measured)
    delay, delay_input, delay_span = None, False, None
    if "delayed" in clauses:
        delay, delay_input, delay_span = _delay(ctx, name, *clauses["delayed"])
        ok = ok and delay is not None
        runtime_point = points or (at is not None and at.values is None)
        if delay is not None and runtime_point:
            ctx.sink.error("E409", f"query '{name}' is delayed, so it takes no point given at run time "
                           f"('{'at points' if points else 'at ' + at.kind + ' input'}')", delay_span,
                           Note("a history holds the values the query had, not those of points given later: give the point "
                                "as a constant, or ask the query undelayed"))
            ok = False
    representation = spec.representations[0] if spec.representations else ""
    representation_span = None
    if "as" in clauses:
        word, values = clauses["as"]
        options = spec.representations
        if len(values) != 1 or not isinstance(values[0], syntax.Word) or values[0].text not in options:
            bad = values[0] if values else word
            ctx.sink.error("E403", f"a {kind} query is given 'as' one of " + ", ".join(options), bad.span)
            ok = False
        else:
            representation = values[0].text
            representation_span = values[0].span
    if not ok:
        return None
    expressed = refs.get("in")
    reference = refs.get("relative_to") or refs.get("moved_to") or refs["of"]
    return model.Query(
        name=name,
        span=decl.name.span,
        kind=kind,
        of=refs["of"].text,
        of_span=refs["of"].span,
        at=at,
        relative_to=reference.text,
        relative_to_span=reference.span,
        in_frame=expressed.text if expressed else None,
        in_span=expressed.span if expressed else None,
        representation=representation,
        representation_span=representation_span,
        fields=tuple(fields) if fields is not None else None,
        fields_span=fields_span,
        points=points,
        span_length=span_length,
        delay=delay,
        delay_input=delay_input,
        delay_span=delay_span,
        sensor=sensor.text if sensor is not None else None,
        sensor_span=sensor.span if sensor is not None else None,
    )


def _either(words) -> str:
    """'vor, tacan or vortac'."""
    return " or ".join(words) if len(words) < 3 else ", ".join(words[:-1]) + " or " + words[-1]


def _sensor(ctx: Context, spec, name: str, word: syntax.Word, values: list) -> syntax.Word | None:
    """'by SENSOR': a sensor of the kind that the query reads (kinds/queries.py: QueryKind.sensor) and,
    for a station, of a model that measures it (E411); None after an error."""
    kind = sensors.SENSORS[spec.sensor]
    if len(values) != 1 or not isinstance(values[0], syntax.Word):
        ctx.sink.error("E402", f"'by' is followed by the name of one {kind.called}", values[1].span if len(values) > 1 else word.span)
        return None
    found = values[0]
    decl = ctx.sensors.get(found.text)
    if decl is None or decl.kind.text != spec.sensor:
        same = sorted(n for n, d in ctx.sensors.items() if d.kind.text == spec.sensor)
        hint = suggest(found.text, same)
        if hint:
            notes = [Note(f"did you mean '{hint}'?", ctx.sensors[hint].name.span)]
        elif decl is not None:
            notes = [Note(f"'{found.text}' is a {decl.kind.text}", decl.name.span)]
        else:
            notes = [Note(f"declare one: '{spec.sensor} NAME : FRAME' (dsl/SENSORS.md)")]
        ctx.sink.error("E411", f"'{found.text}' is not a {kind.called} ('by' of query '{name}': {article(spec.name)} {spec.name} "
                       f"query reads a {kind.called})", found.span, *notes)
        return None
    if spec.models:
        model_word = next((p.args[0] for p in decl.properties if p.name.text == "model" and p.args), None)
        model_name = model_word.text if isinstance(model_word, syntax.Word) else None
        if model_name in kind.models and model_name not in spec.models:
            ctx.sink.error("E411", f"{kind.called} '{found.text}' is a {model_name}, which gives no {spec.name}", found.span,
                           Note(f"{article(spec.name)} {spec.name} query reads a {kind.called} of model " + _either(spec.models),
                                decl.name.span))
            return None
    return found


_DELAY_USAGE = "'delayed 0.12 s', or 'delayed input up_to 0.2 s' for a delay given at each call"


def _delay(ctx: Context, name: str, word: syntax.Word, values: list) -> tuple[float | None, bool, object]:
    """'delayed D' or 'delayed input up_to D': (D in s, whether the delay is a run-time argument, the span),
    D None after an error."""
    run_time = bool(values) and isinstance(values[0], syntax.Word) and values[0].text == "input"
    if run_time:
        if len(values) < 2 or not (isinstance(values[1], syntax.Word) and values[1].text == "up_to"):
            ctx.sink.error("E402", "'delayed input' is followed by 'up_to' and the longest delay: " + _DELAY_USAGE,
                           values[1].span if len(values) > 1 else values[0].span)
            return None, True, word.span
        values = values[2:]
    value = ctx.scalar(syntax.Property(word, tuple(values), word.span), "time", _DELAY_USAGE)
    if value is None:
        return None, run_time, word.span
    if run_time and not value > 0:
        ctx.sink.error("E310", f"the longest delay of query '{name}' must be positive", word.span)
        return None, True, word.span
    if not value >= 0:
        ctx.sink.error("E310", f"the delay of query '{name}' must not be negative", word.span)
        return None, False, word.span
    return value, run_time, word.span


