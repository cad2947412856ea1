"""`value`: the frozen, slotted dataclass of the compiler's trees (the syntax tree, spans, the plan), with
a quicker __init__.

A frozen dataclass's __init__ sets each field through object.__setattr__, looked up at every call; a
build of the 10,000-frame world makes 1.5 million of these objects, and their __init__ took a tenth of
its time. The __init__ made here sets each field through its slot's descriptor, which bypasses the
frozen __setattr__ the same way, about a third quicker. Everything else is dataclass(frozen=True,
slots=True)'s: the fields, their defaults, equality, hash, repr, and FrozenInstanceError on assignment.
"""

from __future__ import annotations

import dataclasses


def value(cls: type) -> type:
    cls = dataclasses.dataclass(frozen=True, slots=True)(cls)
    fields = [f for f in dataclasses.fields(cls) if f.init]
    assert len(fields) == len(dataclasses.fields(cls)) and not hasattr(cls, "__post_init__"), cls
    namespace: dict[str, object] = {"MISSING": dataclasses.MISSING}
    parameters, lines = [], []
    for f in fields:
        namespace[f"set_{f.name}"] = cls.__dict__[f.name].__set__
        if f.default is not dataclasses.MISSING:
            namespace[f"default_{f.name}"] = f.default
            parameters.append(f"{f.name}=default_{f.name}")
        elif f.default_factory is not dataclasses.MISSING:
            namespace[f"factory_{f.name}"] = f.default_factory
            parameters.append(f"{f.name}=MISSING")
            lines.append(f"if {f.name} is MISSING: {f.name} = factory_{f.name}()")
        else:
            parameters.append(f.name)
        lines.append(f"set_{f.name}(self, {f.name})")
    source = f"def __init__(self, {', '.join(parameters)}):\n" + "".join(f"    {line}\n" for line in lines or ["pass"])
    exec(source, namespace)  # as dataclasses itself makes __init__
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    cls.__init__ = init
    return cls
