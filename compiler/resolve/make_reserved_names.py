"""Writes compiler/resolve/reserved_names.py: the macros that the headers of the generated code define, which no
world, frame, wind, aero element, surface or query may be named after (the preprocessor would replace
the name in the generated C++), and the names that those headers and the generated driver declare at
global scope, which no world may be named after (its namespace is global: `namespace sin` collides
with the function `sin` of <math.h>).

Run it from the repository root when the runtime's includes, the templates' includes, Eigen or the
toolchain change (tests/compiler/test_reserved_names.py fails when the committed table misses a macro):

    /usr/bin/python3 compiler/resolve/make_reserved_names.py

The headers are every `#include <...>` of runtime/include and templates/, and the runtime's own
headers, all included by one translation unit. The macros are the union, over g++ and clang++,
-std=c++98 and -std=gnu++98, with and without -DNDEBUG (as release builds define), of those defined at
its end (`-dM -E`), each with the header that defines it first (`-dD -E` and its line markers) or the
compiler that predefines it. Names that `resolve` refuses by their shape (a leading '_', '__' inside)
are left out.

The global names are found by the compilers themselves, over g++ and clang++, -std=c++98 and
-std=gnu++98: every identifier of the preprocessed translation unit (the one above, followed by the
driver of a minimal generated world) is declared as `namespace NAME {}` after it, and each line that
g++ or clang++ refuses is a name a world cannot take, with the header of the declaration it collides
with (the diagnostic's note). An identifier that is already a namespace there (reopening it would put
the world inside it) is found by `namespace ALIAS = NAME;`, which compiles only then.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RUNTIME = ROOT / "runtime" / "include"
EIGEN = "/usr/include/eigen3"
COMPILERS = ("g++", "clang++")
STANDARDS = ("c++98", "gnu++98")
DEFINES = ((), ("-DNDEBUG",))
SHAPE = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
PROBE_WORLD = "worldc_probe"
DRIVER = "the generated driver (templates/driver.cpp.j2)"


def system_headers() -> list[str]:
    """The <...> headers that the runtime's headers and the templates include, the runtime's own aside:
    the C++ library's first, then Eigen's."""
    found = set()
    for path in sorted(RUNTIME.rglob("*.hpp")) + sorted((ROOT / "templates").glob("*.j2")):
        found.update(re.findall(r"^\s*#\s*include\s*<([^>]+)>", path.read_text(), re.M))
    return sorted((h for h in found if not h.startswith("worldc/")), key=lambda h: (h.startswith("Eigen/"), h))


def runtime_headers() -> list[str]:
    return [str(p.relative_to(RUNTIME)) for p in sorted(RUNTIME.rglob("*.hpp"))]


def unit() -> str:
    """A translation unit that includes every header of the generated code and of the runtime."""
    return "".join(f"#include <{h}>\n" for h in system_headers() + runtime_headers())


def command(compiler: str, standard: str, defines: tuple[str, ...], *mode: str) -> list[str]:
    return [compiler, f"-std={standard}", *defines, "-I", str(RUNTIME), "-isystem", EIGEN, *mode, "-x", "c++", "-"]


def configurations():
    """(compiler, standard, defines) of every build the names must survive."""
    return [(c, s, d) for c in COMPILERS for s in STANDARDS for d in DEFINES]


def macros(compiler: str, standard: str, defines: tuple[str, ...], source: str) -> set[str]:
    """The names of the macros defined at the end of `source`."""
    result = subprocess.run(command(compiler, standard, defines, "-dM", "-E"), input=source, capture_output=True, text=True, check=True)
    return {line.split()[1].split("(")[0] for line in result.stdout.splitlines() if line.startswith("#define ")}


def _search_path(compiler: str, standard: str) -> list[str]:
    """The compiler's include directories, longest first, to turn a file back into the name it is included by."""
    result = subprocess.run(command(compiler, standard, (), "-E", "-v"), input="", capture_output=True, text=True, check=True)
    lines = result.stderr.split("#include <...> search starts here:", 1)[1].split("End of search list.", 1)[0].split()
    return sorted({str(Path(d).resolve()) for d in lines}, key=len, reverse=True)


def origins(compiler: str, standard: str, defines: tuple[str, ...], source: str) -> dict[str, str]:
    """{macro: '<header>' where it is first defined, or 'predefined by COMPILER FLAGS'}."""
    result = subprocess.run(command(compiler, standard, defines, "-dD", "-E"), input=source, capture_output=True, text=True, check=True)
    search = _search_path(compiler, standard)
    found: dict[str, str] = {}
    where = ""
    for line in result.stdout.splitlines():
        marker = re.match(r'# \d+ "([^"]*)"', line)
        if marker:
            path = marker.group(1)
            if path.startswith("<"):  # <built-in>, <command-line>
                where = f"predefined by {compiler} " + " ".join((f"-std={standard}",) + defines)
            else:
                where = _header(path, search)
        elif line.startswith("#define "):
            found.setdefault(line.split()[1].split("(")[0], where)
    return found


def _header(path: str, search: list[str]) -> str:
    """'<name>' by which a header file is included."""
    resolved = str(Path(path).resolve())
    base = next((d for d in search if resolved.startswith(d + "/")), None)
    return f"<{resolved[len(base) + 1:]}>" if base else f"<{Path(path).name}>"


def table() -> dict[str, str]:
    """{macro: where it comes from}, e.g. {'EDOM': '<errno.h>', 'linux': 'predefined by g++ -std=gnu++98'}."""
    origin: dict[str, str] = {}
    source = unit()
    for configuration in configurations():
        names = macros(*configuration, source)
        for name, where in origins(*configuration, source).items():
            if name in names:
                origin.setdefault(name, where)
    return {name: where for name, where in sorted(origin.items()) if SHAPE.match(name) and "__" not in name}


def probe_configurations():
    """(compiler, standard) of the global names: -DNDEBUG changes macros only."""
    return [(c, s) for c in COMPILERS for s in STANDARDS]


def write_driver(folder: Path) -> Path:
    """The generated header and driver of a minimal world, in `folder`: the driver's helpers are global."""
    sys.path.insert(0, str(ROOT))
    from compiler import emit, pipeline
    world = folder / f"{PROBE_WORLD}.world"
    world.write_text(f"world {PROBE_WORLD}\n\nframe A : RootFrame\n    position cartesian input\n\n"
                     "query q = position of A at cartesian input relative_to RootFrame in RootFrame\n")
    _, plan = pipeline.plan_world(str(world))
    files = emit.emit_world(plan)
    # The driver's helpers are in an unnamed namespace: a world's namespace of the same name would make
    # their unqualified uses ambiguous. Made global here, they collide with a namespace line of the probe.
    driver = emit.emit_driver(plan)
    if driver.count("\nnamespace {\n") != 1 or driver.count("\n}  // namespace\n") != 1:
        raise RuntimeError("templates/driver.cpp.j2 no longer has one unnamed namespace: update write_driver")
    files["main.cpp"] = driver.replace("\nnamespace {\n", "\n").replace("\n}  // namespace\n", "\n")
    for name, text in files.items():
        (folder / name).write_text(text)
    return folder / "main.cpp"


def _candidates(source: str, excluded: set[str]) -> tuple[list[str], list[str]]:
    """(every identifier of `source` preprocessed under any configuration, those that follow 'namespace'),
    without the names `resolve` refuses otherwise."""
    words: set[str] = set()
    spaces: set[str] = set()
    for compiler, standard in probe_configurations():
        text = subprocess.run(command(compiler, standard, (), "-E", "-P"), input=source, capture_output=True, text=True, check=True).stdout
        words.update(re.findall(r"\b[A-Za-z][A-Za-z0-9_]*\b", text))
        spaces.update(re.findall(r"\bnamespace\s+([A-Za-z][A-Za-z0-9_]*)", text))
    usable = sorted(w for w in words if "__" not in w and not w.endswith("_") and w not in excluded)
    return usable, sorted(spaces.intersection(usable))


def probe(compiler: str, standard: str, source: str, words: list[str], spaces: list[str], driver: Path) -> dict[str, str]:
    """{name: where it is declared} of the `words` that cannot name a namespace at the end of `source`."""
    lines = [f"namespace worldc_probe_{k}_ = {name};" for k, name in enumerate(spaces)] + [f"namespace {name} {{}}" for name in words]
    names = spaces + words
    start = source.count("\n") + 1
    flags = ("-fmax-errors=0", "-fdiagnostics-plain-output") if compiler == "g++" else ("-ferror-limit=0", "-fno-caret-diagnostics")
    result = subprocess.run(command(compiler, standard, (), "-fsyntax-only", *flags), input=source + "\n".join(lines) + "\n",
                            capture_output=True, text=True, env=dict(os.environ, LC_ALL="C"))
    search = _search_path(compiler, standard)
    refused: dict[int, str] = {}
    line = None
    for text in result.stderr.splitlines():
        error = re.match(r"<stdin>:(\d+):\d+: error: ", text)
        note = re.match(r"(/[^:]+):\d+:\d+: note: ", text)
        if error:
            line = int(error.group(1)) - start
            if not 0 <= line < len(names):
                raise RuntimeError(f"{compiler} -std={standard} refuses the translation unit itself:\n{result.stderr[:4000]}")
            refused.setdefault(line, f"{compiler} -std={standard}")
        elif note and line is not None and refused[line].startswith(compiler):
            path = note.group(1)
            refused[line] = DRIVER if Path(path).resolve() == driver.resolve() else _header(path, search)
    found = {names[k]: where for k, where in refused.items() if k >= len(spaces)}
    found.update({name: "a namespace of the headers" for k, name in enumerate(spaces) if k not in refused})
    return found


def global_table(excluded: set[str], configurations=None) -> dict[str, str]:
    """{name: where it is declared at global scope}, e.g. {'sin': '<bits/mathcalls.h>', 'split': DRIVER}.
    configurations: (compiler, standard) pairs to probe, by default probe_configurations()."""
    found: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as folder:
        driver = write_driver(Path(folder))
        source = unit() + f'#include "{driver}"\n'
        words, spaces = _candidates(source, excluded | {PROBE_WORLD})
        for compiler, standard in configurations or probe_configurations():
            for name, where in probe(compiler, standard, source, words, spaces, driver).items():
                found.setdefault(name, where)
    return dict(sorted(found.items()))


def render(found: dict[str, str], globals_: dict[str, str]) -> str:
    lines = ['"""Generated by compiler/resolve/make_reserved_names.py: do not edit, run it again (see its docstring).',
             "",
             "The macros of the headers that the generated code includes, with the header (or the compiler) that",
             "defines each. Read by `resolve`: no name may be one of them.",
             '"""',
             "",
             "MACROS: dict[str, str] = {"]
    lines += [f"    {name!r}: {where!r}," for name, where in found.items()]
    lines += ["}",
              "",
              "# The names declared at global scope by those headers and by the generated driver, with the header",
              "# (or the compiler that refuses it as a namespace name), which no world may take: its namespace is global.",
              "GLOBALS: dict[str, str] = {"]
    lines += [f"    {name!r}: {where!r}," for name, where in globals_.items()]
    lines += ["}", ""]
    return "\n".join(lines)


def main() -> int:
    sys.path.insert(0, str(ROOT))
    from compiler.naming import RESERVED_WORDS
    found = table()
    globals_ = global_table(set(found) | RESERVED_WORDS)
    (ROOT / "compiler" / "resolve" / "reserved_names.py").write_text(render(found, globals_))
    print(f"compiler/resolve/reserved_names.py: {len(found)} macros, {len(globals_)} global names")
    return 0


if __name__ == "__main__":
    sys.exit(main())
