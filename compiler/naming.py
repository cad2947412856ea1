"""The names of the generated code, made here from the DSL names so that one module decides them: the
plan names what it declares with these functions, resolve refuses the DSL names that would collide with
them (E206), emit spells the literals. Unit-tested.
"""

from __future__ import annotations

import math

# C++ keywords (C++98 to C++20, so that generated code also builds under newer standards, and `typeof`
# of -std=gnu++98), alternative tokens, and the namespaces and function the generated code refers to. The
# macros and global names of the headers are in `reserved_names` (generated).
RESERVED_WORDS = frozenset("""
alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t char32_t class
compl concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype
default delete do double dynamic_cast else enum explicit export extern false float for friend goto if inline
int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public register
reinterpret_cast requires return short signed sizeof static static_assert static_cast struct switch template
this thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t
while xor xor_eq typeof std worldc Eigen main
""".split())


def double(value: float) -> str:
    """The shortest decimal that reads back as the same double, always with a '.' or an exponent."""
    if not math.isfinite(value):
        raise ValueError(f"not a finite double: {value!r}")
    text = repr(float(value))
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        return f"{mantissa}e{int(exponent)}"
    return text


def string(text: str) -> str:
    """A C++ string literal of ASCII text."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    return f'"{escaped}"'


def tag(frame: str) -> str:
    """The type that stands for a frame in the generated API: frame::NAME."""
    return f"frame::{frame}"


def header_guard(world: str) -> str:
    """The include guard of a world's header. The world's name keeps its case, so that worlds 'Abs' and
    'ABS', which are different namespaces, can be included in one program."""
    return f"WORLDC_GENERATED_{world}_HPP"


# The most source files a world's definitions are spread over (worldc build --sources): NAME_64.cpp.
MAX_SOURCES = 64

# Names the generated C++ uses for itself, in the world's namespace or on the View.
GENERATED_NAMES = ("World", "View", "Inputs", "frame", "inputs", "Parameters", "parameters", "Status", "time")


def source_names(stem: str, count: int) -> tuple[str, ...]:
    """A world's source files: NAME.cpp, NAME_2.cpp, ..., NAME_count.cpp."""
    return (f"{stem}.cpp",) + tuple(f"{stem}_{k}.cpp" for k in range(2, count + 1))


def member(base: str, number: int = 1) -> str:
    """A member of the View: its base (R_A_B, twist_A_B, wind_W), numbered from 2 only on a collision.
    Every member ends in '_', which no DSL name may (E206)."""
    return f"{base}_" if number == 1 else f"{base}_{number}_"


def pose_part(rotation: bool, reference: str, frame: str) -> str:
    """The base of a member holding R (rotation) or p of `frame` relative to `reference`."""
    return f"{'R' if rotation else 'p'}_{reference}_{frame}"


def twist(top: str, frame: str) -> str:
    """The base of the member holding the twist of `frame` relative to its twist ancestor `top`."""
    return f"twist_{top}_{frame}"


def ned_velocity(frame: str) -> str:
    """The base of the member holding a frame's velocity in its north, east, down axes (velocity wgs84_rates)."""
    return f"v_ned_{frame}"


def motion_constant(which: str, frame: str) -> str:
    """The base of the member holding a frame's constant velocity or angular velocity."""
    return f"{which}_{frame}"


def query_point(query: str) -> str:
    """The base of the member holding a query's constant `at` point."""
    return f"point_{query}"


def wind_field(wind: str) -> str:
    """The base of the member holding a wind field."""
    return f"wind_{wind}"


def lifting_line(aero: str) -> tuple[str, str]:
    """The bases of an aero element's lifting line and of the winds at its control points."""
    return f"aero_{aero}", f"aero_wind_{aero}"


def section_input(k: int) -> str:
    """The input field of section k (from 1) of a deforming surface."""
    return f"section_{k}"


def body_part(function: str, k: int) -> str:
    """Part k (from 1) of a long function body, a private member function."""
    return f"{function}_{k}_"


def member_block(section: str, k: int) -> str:
    """Base class k (from 1) of the View that holds members of a large section."""
    return f"View{section}_{k}_"


def typedef(query: str) -> str:
    return f"{query}_type"


def query_now(query: str) -> str:
    """The View's private function that gives a delayed query's value now, which its history records."""
    return f"{query}_now_"


def history(query: str) -> str:
    """The member holding a delayed query's history."""
    return f"history_{query}_"


# The World's clock (the time of its last step), and the View's function that records each step's
# values in the histories.
CLOCK = "clock_"
RECORD = "record_"


def sensor_member(sensor: str) -> str:
    """The base of the member holding a sensor."""
    return f"sensor_{sensor}"


def terrain_data(terrain: str) -> str:
    """The constant array of a terrain grid's elevations, in the source's anonymous namespace."""
    return f"terrain_{terrain}"


def grid_data(wind: str) -> str:
    """The constant array of a gridded wind field's values, in the source's anonymous namespace."""
    return f"grid_{wind}"


def dryden_locals(wind: str) -> tuple[str, str, str]:
    """The locals of a Dryden field's step: its intensities, scale lengths and their record."""
    return f"sigma_{wind}", f"scale_{wind}", f"intensity_{wind}"


def turbulence_local(wind: str) -> str:
    """The local record of a turbulence field's MIL-F-8785C intensities and scale lengths."""
    return f"turbulence_{wind}"


def user_wind_locals(wind: str) -> tuple[str, str]:
    """The locals that carry a user-written wind field's parameters and inputs to its set and step."""
    return f"parameters_{wind}", f"inputs_{wind}"


def sections_data(surface: str) -> str:
    return f"sections_{surface}"


def aero_factory(aero: str) -> str:
    return f"make_aero_{aero}"


def shape_array(surface: str, check: bool = False) -> str:
    """The local array of a deforming surface's sections (in the step, or in the checks)."""
    return f"shape_{surface}_" if check else f"shape_{surface}"


def argument(query: str, what: str) -> str:
    """A variable of run's driver that a query's argument columns fill (at, force, moment)."""
    return f"{what}_{query}"


def derived(what: str, name: str) -> tuple[str, ...]:
    """The identifiers, besides the name itself, that the generated code makes of a DSL name of kind
    `what` and that could be a macro (the members end in '_', which no macro of the headers does)."""
    if what == "world":
        return (header_guard(name),)
    if what == "query":
        return (typedef(name),)
    if what == "wind field":
        return (*dryden_locals(name), grid_data(name), turbulence_local(name), *user_wind_locals(name))
    return ()
