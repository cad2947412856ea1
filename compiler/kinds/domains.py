"""The domain of every value a world reads at run time: one record per input kind, read by `plan` (the
checks of World::synchronize and of run's query arguments), by `resolve` (wind parameters and a surface's
lift constants given as constants) and by the reference's tables (dsl/REFERENCE.md §6.3, a test compares them).

The bounds are chosen so that no accepted value can make an output non-finite: each output is a
short product of inputs, and the largest such product stays far below the largest double (1.8e308).
The worst cases: a lever arm times a rate, 1e9 m * 1e3 rad/s = 1e12 m/s; a wrench moved by 1e9 m,
1e12 N * 1e9 m = 1e21 N.m; a vortex circulation M g / (rho V b0) <= 1e9 * 9.81 / (1e-6 * 1 * 7.9e-4)
~ 1.3e19 m^2/s, whose peak velocity Gamma / (2 pi r_c) ~ 2e21 m/s, through the lifting line's
dynamic pressure rho V^2 ~ 1e45 Pa. Angles stay below 1e6 rad so that sin and cos keep their accuracy
(their argument reduction is exact there), and a height above -1e6 m keeps the distances N + h and
M + h of the transport rate positive (N, M >= 6.3e6 m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass



@dataclass(frozen=True)
class Domain:
    name: str
    low: float
    high: float
    unit: str
    meaning: str  # what takes it, for the reference
    why: str  # why these bounds

    @property
    def text(self) -> str:
        """'[-1e9, 1e9] m': as the reference and the run's messages print it."""
        low, high = _number(self.low), _number(self.high)
        return f"[{low}, {high}]" + (f" {self.unit}" if self.unit != "1" else "")

    def contains(self, value: float) -> bool:
        return self.low <= value <= self.high


_PI_FRACTIONS = {math.pi: "pi", math.pi / 2: "pi/2"}  # angle bounds, printed as the reference writes them


def _number(value: float) -> str:
    if value == 0:
        return "0"
    if abs(value) in _PI_FRACTIONS:
        return ("-" if value < 0 else "") + _PI_FRACTIONS[abs(value)]
    exponent = math.log10(abs(value))
    if exponent.is_integer() and abs(exponent) >= 3:
        return ("-" if value < 0 else "") + f"1e{int(exponent)}"
    if float(value).is_integer() and abs(value) < 1e16:  # a date in POSIX seconds, whole
        return f"{int(value)}"
    return f"{value:g}"


DOMAINS: dict[str, Domain] = {
    d.name: d
    for d in (
        Domain("length", -1e9, 1e9, "m", "Cartesian and cylindrical coordinates, spherical and spherical polar range, `at` points, section points, gust start",
               "beyond the Moon's orbit; times a rate of 1e3 rad/s, 1e12 m/s"),
        Domain("height", -1e6, 1e9, "m", "WGS-84 height",
               "N + h and M + h (transport rate) stay above 5e6 m"),
        Domain("latitude", -math.pi / 2, math.pi / 2, "rad", "WGS-84 latitude", "the poles included"),
        Domain("elevation", -math.pi / 2, math.pi / 2, "rad", "spherical elevation",
               "measured from the x-y plane: beyond +-pi/2 it is a polar angle or a wrong sign, not an elevation"),
        Domain("polar_angle", 0.0, math.pi, "rad", "spherical polar angle",
               "measured from +z: outside [0, pi] it is an elevation or a wrong sign, not a polar angle"),
        Domain("angle", -1e6, 1e6, "rad", "longitude, azimuth, Euler angles, section twist, wind azimuths",
               "sin and cos stay accurate"),
        Domain("velocity", -1e5, 1e5, "m/s", "velocity components, wind velocity components", "ten times the escape velocity"),
        Domain("angular_velocity", -1e3, 1e3, "rad/s", "angular velocity components", "10,000 rpm"),
        Domain("force", -1e12, 1e12, "N", "force of a wrench query's argument", "moved by 1e9 m: 1e21 N.m"),
        Domain("moment", -1e12, 1e12, "N.m", "moment of a wrench query's argument", "as the force"),
        Domain("speed", 0.0, 1e5, "m/s", "wind speed, w20, reference gust velocity, Dryden airspeed and intensities, bow-wave airspeed",
               "as velocity, not negative"),
        Domain("vortex_airspeed", 1.0, 1e5, "m/s", "airspeed of a vortex pair",
               "the circulation M g / (rho V b0) divides by it"),
        Domain("density", 1e-6, 100.0, "kg/m^3", "air density (vortex pair, gust, aero element)",
               "from 100 km altitude to far above sea level; the circulation divides by it"),
        Domain("eddy_dissipation", 0.0, 1.0, "m^2/s^3", "eddy dissipation rate of a vortex wake's decay",
               "1e-2 is strong turbulence, 1 far beyond the atmosphere's"),
        Domain("node_interval", 1e-3, 60.0, "s", "time between the stored nodes of a vortex wake",
               "a node per millisecond at most; beyond a minute the filament cuts across a turn"),
        Domain("wake_duration", 1e-2, 3600.0, "s", "how long a vortex wake is kept",
               "an hour of wake; its nodes are bounded apart (E310)"),
        Domain("mass", 0.0, 1e9, "kg", "aircraft mass of a vortex pair", "a thousand A380s"),
        Domain("circulation", -1e9, 1e9, "m^2/s", "circulation of a vortex pair", "the largest of M g / (rho V b0) for real aircraft is 1e4"),
        Domain("distance", 1e-3, 1e9, "m", "span, core radius, bow-wave radius, gust gradient, Dryden scale lengths",
               "lengths that are divided by: 1 mm at least"),
        Domain("roughness", 1e-6, 3.0, "m", "roughness length z0 of a log shear",
               "up to city centres (about 2 m), below the 20 ft (6.096 m) reference height where ln(h20 / z0) vanishes"),
        Domain("time_step", 0.0, 1e6, "s", "Dryden time step", "not negative"),
        Domain("exceedance", 1e-6, 0.2, "1", "probability of exceedance of a turbulence field's intensity above 2000 ft",
               "the curves of MIL-F-8785C's Figure 7: 2e-1 to 1e-6"),
        Domain("grid_points", 4.0, 4096.0, "1", "nodes along each axis of a turbulence field's grid",
               "at least 4 for a spectrum; their product, the memory, at most 2^24 nodes (400 MB)"),
        Domain("user_value", -1e15, 1e15, "SI", "parameters and inputs of a wind model written in C++ (`wind_model`), in their SI units",
               "finite: the model's own header states its domain and checks it"),
        Domain("alleviation", 0.0, 1.0, "1", "gust alleviation factor F_g", "a factor of CS-25.341"),
        Domain("unit_component", -1.0, 1.0, "1", "components of the gust direction", "those of a unit vector"),
        Domain("chord", 1e-3, 1e3, "m", "chord of a lifting-surface section", "a strip's area divides by it"),
        Domain("lift_slope", 1e-3, 1e3, "1/rad", "section lift slope of a lifting surface",
               "positive (thin-airfoil theory gives 2 pi): a section without slope has no lift; 1e3 is far beyond any section"),
        Domain("focal_length", 1e-3, 1e7, "px", "focal lengths of a camera", "the image coordinates divide by nothing, and stay below 1e15 px"),
        Domain("pixel", -1e7, 1e7, "px", "principal point of a camera", "ten times the largest image"),
        Domain("image_size", 1.0, 1e6, "px", "width and height of a camera's image", "a pixel at least; a million pixels across at most"),
        Domain("distortion", -1e3, 1e3, "1", "Brown-Conrady distortion coefficients of a camera",
               "real lenses are below 10; polynomials of r^6 stay finite"),
        Domain("wmm2025_date", 2025.0, 2030.0, "1", "decimal year of the World Magnetic Model 2025", "the model's validity"),
        Domain("utc", -631152000.0, 2524608000.0, "s", "UTC of the sun's model, POSIX seconds",
               "1950-01-01 to 2050-01-01: the validity of the Almanac's low-precision formulas"),
        Domain("variation", -math.pi, math.pi, "rad", "magnetic variation of a navigation aid", "an angle from north, either side"),
        Domain("glide_angle", 1e-3, math.pi / 2, "rad", "glide path angle of an ILS glide slope", "above the horizontal"),
        Domain("ray_tolerance", 1e-6, 1e3, "m", "tolerance of a terrain's lidar range", "a micrometre to a kilometre; the ray march halves it"),
        Domain("surface_angle", -math.pi / 2, math.pi / 2, "rad", "incidence and zero-lift angle of a lifting surface",
               "the section lift is linear, a model of small angles: beyond +-pi/2 a section would meet the flow from behind"),
    )
}
