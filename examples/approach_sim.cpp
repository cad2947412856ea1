// The approach simulation of the sensor example (examples/approach.world): a point-mass aircraft
// flies a coupled ILS approach to runway 22 of the made-up airfield, from 12 km out with an offset,
// its autopilot steering on the localizer and glide-slope deviations that the world computes, while
// every other sensor of the world is read: the VORTAC's radial and DME, the radar altimeter and the
// laser range over the terrain grid, the magnetic field (the magnetic heading), the nose camera's
// image of the runway and the sun's glare in it.
//
// Usage: approach_sim [--output DIR] [--utc POSIX_SECONDS] [--decimal-year YEAR] [--duration S]
//                     [--progress 0|1] [--help]
// Writes DIR/history.csv (one row per step, 20 Hz) and DIR/summary.txt (key = value). Exit status 0
// after a run, 1 if the world refuses an input or a file cannot be written, 2 on a bad command line
// or a run-time parameter the world refuses. The models, the columns and the plots:
// examples/README-approach.md.
#include "approach.hpp"

#include "sim/output.hpp"
#include "worldc/geodesy.hpp"
#include "worldc/rotation.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using worldc::Mat3;
using worldc::Vec3;

const double deg = worldc::pi / 180.0;
const double nT = 1e-9;  // [T]

// ---- The airfield, as examples/approach.world declares it (the world's frames are the truth;
// these place the aircraft and convert its state, and the summary checks them against the world's
// queries).
const double airfield_latitude = 46.24 * deg;
const double airfield_longitude = 6.11 * deg;
const double airfield_height = 420.0;       // [m]
const double runway_heading = 225.0 * deg;  // true, of the Runway frame's x
const double runway_length = 3900.0;        // [m]
const double runway_half_width = 22.5;      // [m]
const double localizer_x = 4200.0;          // [m], on the centreline beyond the stop end
const double glide_slope_x = 300.0;         // [m], beside the touchdown zone
const double glide_slope_y = 120.0;         // [m]
const double glide_angle = 3.0 * deg;

// ---- The flight and the autopilot (examples/README-approach.md, "The autopilot").
const double dt = 0.05;                          // [s]: 20 Hz
const double speed = 70.0;                       // [m/s], true airspeed = ground speed (no wind)
const double start_distance = 12000.0;           // [m] before the threshold, along the centreline
const double start_lateral = 300.0;              // [m] right of the course
const double start_above_path = 60.0;            // [m] above the glide path
const double end_height = 15.0;                  // [m] above the runway: the run stops there
const double gravity = 9.80665;                  // [m/s^2]
const double angle_of_attack = 3.0 * deg;        // pitch = flight path + this
const double lateral_time_constant = 25.0;       // [s]: lateral offset to lateral velocity
const double max_intercept = 30.0 * deg;         // largest track angle from the course
const double track_gain = 0.3;                   // [1/s]: track error to turn rate
const double max_turn_rate = 3.0 * deg;          // [rad/s]: a standard-rate turn
const double max_turn_acceleration = 1.0 * deg;  // [rad/s^2]: the roll's rate limit, as turn rate
const double vertical_time_constant = 15.0;      // [s]: height error to vertical speed
const double min_flight_path = -6.0 * deg;
const double max_flight_path = 0.0;
const double flight_path_time_constant = 2.0;   // [s]
const double max_flight_path_rate = 1.0 * deg;  // [rad/s]

// clang-format off
// The runway's corners in Runway axes: the outline that runway_image projects.
const double corners[4][2] = {
    {0.0, -runway_half_width}, {0.0, runway_half_width},
    {runway_length, runway_half_width}, {runway_length, -runway_half_width}};

// ---- The columns of history.csv (units and meanings in examples/README-approach.md).
const char* const history_columns[] = {
    "time",
    // the truth
    "distance", "height", "lateral", "latitude_deg", "longitude_deg", "height_wgs84",
    "yaw_deg", "pitch_deg", "roll_deg", "track_deg", "flight_path_deg", "turn_rate_deg",
    // the autopilot's commands
    "track_cmd_deg", "flight_path_cmd_deg",
    // the readings
    "localizer_deg", "glide_slope_deg", "radial_deg", "dme", "radar_altitude", "laser_range",
    "magnetic_heading_deg", "declination_deg", "inclination_deg",
    "field_north", "field_east", "field_down", "field_body_x", "field_body_y", "field_body_z",
    "threshold_u", "threshold_v", "threshold_range", "threshold_in_front", "threshold_in_view",
    "end_u", "end_v", "end_range", "end_in_front", "end_in_view",
    "corner0_u", "corner0_v", "corner1_u", "corner1_v",
    "corner2_u", "corner2_v", "corner3_u", "corner3_v", "corners_in_view",
    "sun_elevation_deg", "sun_azimuth_deg", "glare_deg",
};
// clang-format on
const std::size_t history_column_count = sizeof(history_columns) / sizeof(history_columns[0]);

// One row of history.csv, filled in column order (no heap).
typedef sim::CsvRow<history_column_count> Row;

// ---- The command line.
struct Options {
    std::string output;
    double utc;           // POSIX seconds
    double decimal_year;  // 0: the utc's
    double duration;      // [s], 0: until the end of the approach
    int progress;
};

const char* const usage =
    "usage: approach_sim [--output DIR] [--utc SECONDS] [--decimal-year YEAR] [--duration S]\n"
    "                    [--progress 0|1] [--help]\n"
    "  --output DIR         results folder (default build/approach-sim): history.csv, summary.txt\n"
    "  --utc SECONDS        the time at the start, POSIX seconds (default 1797348600:\n"
    "                       2026-12-15 15:30 UTC, the sun low in the south-west, ahead)\n"
    "  --decimal-year YEAR  the magnetic model's date, Geomagnetism.decimal_year (default: the\n"
    "                       utc's, e.g. 2026.954)\n"
    "  --duration S         stop after S simulated seconds (default 0: at 15 m or the threshold)\n"
    "  --progress 0|1       a line every 10 simulated seconds on stdout (default 1)\n";

bool parse_number(const char* text, double& value)
{
    char* end = 0;
    errno = 0;
    value = std::strtod(text, &end);
    return end != text && *end == '\0' && errno == 0 && worldc::is_finite(value);
}

// 0: run; 1: --help printed; 2: error (message in error).
int parse_command_line(int argc, char** argv, Options& o, std::string& error)
{
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        if (key == "--help" || key == "-h") {
            std::fputs(usage, stdout);
            return 1;
        }
        if (key != "--output" && key != "--utc" && key != "--decimal-year" && key != "--duration" &&
            key != "--progress") {
            error = "unknown option '" + key + "' (--help lists them)";
            return 2;
        }
        if (i + 1 >= argc) {
            error = key + " needs a value";
            return 2;
        }
        const char* text = argv[++i];
        if (key == "--output") {
            o.output = text;
            if (o.output.empty()) {
                error = "--output needs a folder";
                return 2;
            }
            continue;
        }
        double v = 0.0;
        if (!parse_number(text, v)) {
            error = key + ": '" + text + "' is not a finite number";
            return 2;
        }
        if (key == "--utc") {
            if (std::fabs(v) > 1e11) {  // beyond 3000 years; the sun refuses outside 1950 to 2050
                error = std::string("--utc: '") + text + "' is beyond +-1e11 s";
                return 2;
            }
            o.utc = v;
        } else if (key == "--decimal-year") {
            o.decimal_year = v;
        } else if (key == "--duration") {
            if (v < 0.0) {
                error = "--duration: must be >= 0 s";
                return 2;
            }
            o.duration = v;
        } else if (v == 0.0 || v == 1.0) {
            o.progress = static_cast<int>(v);
        } else {
            error = std::string("--progress: '") + text + "' is not 0 or 1";
            return 2;
        }
    }
    return 0;
}

// Days from 1970-01-01 to the first of January of a year (proleptic Gregorian).
double days_to_new_year(long year)
{
    const long y = year - 1;
    const long days =
        365 * (year - 1970) + (y / 4 - y / 100 + y / 400) - (1969 / 4 - 1969 / 100 + 1969 / 400);
    return static_cast<double>(days);
}

// The decimal year of POSIX seconds (2026.5: half-way through 2026).
double decimal_year_of(double utc)
{
    long year = 1970 + static_cast<long>(std::floor(utc / (365.2425 * 86400.0)));
    while (days_to_new_year(year) * 86400.0 > utc) {
        --year;
    }
    while (days_to_new_year(year + 1) * 86400.0 <= utc) {
        ++year;
    }
    const double start = days_to_new_year(year) * 86400.0;
    const double end = days_to_new_year(year + 1) * 86400.0;
    return static_cast<double>(year) + (utc - start) / (end - start);
}

std::FILE* open_output(const std::string& dir, const char* name)
{
    const std::string path = dir + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == 0) {
        std::fprintf(stderr, "approach_sim: cannot write %s\n", path.c_str());
    }
    return f;
}

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

double wrap_pi(double a)  // into [-pi, pi)
{
    return a - 2.0 * worldc::pi * std::floor((a + worldc::pi) / (2.0 * worldc::pi));
}

double degrees_0_360(double a)
{
    return (a - 2.0 * worldc::pi * std::floor(a / (2.0 * worldc::pi))) / deg;
}

// ---- The aircraft: a point mass at constant speed, its state in Runway axes (the level frame at
// the threshold: x along the landing direction, y right, z down). Its track and flight path are
// relative to those axes; the attitude given to the world is in the local NED at the aircraft (its
// own north, which differs from the Runway frame's by the meridians' convergence, about 0.1 deg at
// 12 km).
struct Aircraft {
    Vec3 p;              // [m], of the reference point (O_Body), in Runway axes
    double track;        // [rad], from the Runway's x, clockwise seen from above
    double flight_path;  // [rad], up positive, from the Runway's x-y plane
    double turn_rate;    // [rad/s], d(track)/dt
};

Vec3 velocity(const Aircraft& a)
{
    const double c = std::cos(a.flight_path);
    return speed * Vec3(c * std::cos(a.track), c * std::sin(a.track), -std::sin(a.flight_path));
}

// The Runway frame in ECEF, from the airfield's geodetic position and the runway's heading.
struct RunwayFrame {
    Vec3 p_ECEF_Runway;
    Mat3 R_ECEF_Runway;
};

RunwayFrame runway_frame()
{
    RunwayFrame f;
    const worldc::Geodetic g =
        worldc::geodetic(airfield_latitude, airfield_longitude, airfield_height);
    f.p_ECEF_Runway = worldc::ecef_from_geodetic(g);
    f.R_ECEF_Runway = worldc::rotation_ecef_from_ned(g.latitude, g.longitude) *
                      worldc::rotation_from_euler321(worldc::euler321(runway_heading, 0.0, 0.0));
    return f;
}

// The world's inputs for the aircraft's state: its geodetic position, and its attitude in its local
// NED: yaw the true track, pitch the flight path plus the angle of attack, roll the bank of a
// coordinated turn at the turn rate.
void set_inputs(const RunwayFrame& f, const Aircraft& a, double utc, approach::Inputs& inputs,
                double& true_track, double& pitch, double& roll)
{
    const Vec3 p_ecef = f.p_ECEF_Runway + f.R_ECEF_Runway * a.p;
    const worldc::Geodetic g = worldc::geodetic_from_ecef(p_ecef);
    const Vec3 v_ned = worldc::rotation_ecef_from_ned(g.latitude, g.longitude).transpose() *
                       (f.R_ECEF_Runway * velocity(a));
    true_track = std::atan2(v_ned.y(), v_ned.x());
    const double path =
        std::atan2(-v_ned.z(), std::sqrt(v_ned.x() * v_ned.x() + v_ned.y() * v_ned.y()));
    pitch = path + angle_of_attack;
    roll = std::atan(speed * a.turn_rate / gravity);
    inputs.CarriedNED.position = g;
    inputs.Body.orientation = worldc::euler321(true_track, pitch, roll);
    inputs.Sun.utc = utc;
}

// ---- The summary's extremes.
struct Statistics {
    long steps;
    long nan_count;
    long nan_laser;
    double min_radar, min_radar_distance, min_radar_time;
    double min_radar_far, min_radar_far_distance;  // farther than 3 km out: over the ridge
    double min_glare, min_glare_distance, min_glare_time;
    double max_bank;
    double max_localizer_last_4km, max_glide_slope_last_4km;  // |deviation| [rad] within 4 km
    double first_threshold_in_view_distance;
    double max_position_error;  // |in_runway - state| [m]
    double max_attitude_error;  // |attitude - inputs| [rad]
    double min_declination, max_declination;
};

void reset(Statistics& s)
{
    s.steps = 0;
    s.nan_count = s.nan_laser = 0;
    s.min_radar = s.min_glare = s.min_radar_far = 1e300;
    s.min_radar_far_distance = 0.0;
    s.min_radar_distance = s.min_radar_time = s.min_glare_distance = s.min_glare_time = 0.0;
    s.max_bank = 0.0;
    s.max_localizer_last_4km = s.max_glide_slope_last_4km = 0.0;
    s.first_threshold_in_view_distance = -1.0;
    s.max_position_error = s.max_attitude_error = 0.0;
    s.min_declination = 1e300;
    s.max_declination = -1e300;
}

int fail_status(const char* what, double t, const worldc::Status& status)
{
    std::fprintf(stderr,
                 "approach_sim: error at t = %.2f s: the world refuses %s: %s field %s %s%s%s\n", t,
                 what, status.element(), status.field(), status.what(),
                 status.domain()[0] != '\0' ? " " : "", status.domain());
    return 1;
}

// The approach: writes history.csv's rows to history and summary.txt's lines to summary.
int fly(const Options& o, approach::World& world, std::FILE* history, std::FILE* summary)
{
    worldc::Status status;
    approach::Parameters parameters;
    parameters.Geomagnetism.decimal_year =
        o.decimal_year != 0.0 ? o.decimal_year : decimal_year_of(o.utc);
    world.reset(parameters, status);
    if (!status.is_ok()) {
        std::fprintf(stderr,
                     "approach_sim: error: the world refuses its parameter %s.%s = %.6g: %s%s%s\n",
                     status.element(), status.field(), parameters.Geomagnetism.decimal_year,
                     status.what(), status.domain()[0] != '\0' ? " " : "", status.domain());
        return 2;
    }
    const RunwayFrame frame = runway_frame();
    const Vec3 localizer_site(localizer_x, 0.0, 0.0);
    const Vec3 glide_slope_site(glide_slope_x, glide_slope_y, 0.0);

    // The start: on the extended centreline's right, above the glide path, on the course,
    // descending at the glide angle.
    Aircraft a;
    {
        const double horizontal =
            std::sqrt((glide_slope_x + start_distance) * (glide_slope_x + start_distance) +
                      (start_lateral - glide_slope_y) * (start_lateral - glide_slope_y));
        a.p = Vec3(-start_distance, start_lateral,
                   -(horizontal * std::tan(glide_angle) + start_above_path));
        a.track = 0.0;
        a.flight_path = -glide_angle;
        a.turn_rate = 0.0;
    }
    worldc::Point<approach::frame::Runway> outline[4];
    for (int k = 0; k < 4; ++k) {
        outline[k] = worldc::Point<approach::frame::Runway>(corners[k][0], corners[k][1], 0.0);
    }
    worldc::sensors::ImagePoint outline_image[4];

    if (history != 0) {
        for (std::size_t i = 0; i < history_column_count; ++i) {
            std::fprintf(history, i == 0 ? "%s" : ",%s", history_columns[i]);
        }
        std::fputc('\n', history);
    }
    Statistics stats;
    reset(stats);
    Row row("approach_sim", "%.17g");
    approach::Inputs inputs;
    const char* end_reason = "duration";
    double t = 0.0;
    double next_progress = 0.0;
    double track_cmd = 0.0, flight_path_cmd = 0.0;
    double localizer = 0.0, glide_slope = 0.0, radar = 0.0, declination = 0.0, field_total = 0.0;
    double inclination = 0.0, sun_elevation = 0.0, sun_azimuth = 0.0;
    for (long n = 0;; ++n) {
        t = n * dt;
        double true_track = 0.0, pitch = 0.0, roll = 0.0;
        set_inputs(frame, a, o.utc + t, inputs, true_track, pitch, roll);
        const approach::View& view = world.synchronize(inputs, status);
        if (!status.is_ok()) {
            return fail_status("an input", t, status);
        }
        // ---- Every query.
        localizer = view.localizer();
        glide_slope = view.glide_slope();
        const double radial = view.radial();
        const double dme = view.dme();
        radar = view.radar_altitude();
        const double laser = view.laser_range();
        const approach::field_type field = view.field();
        const approach::field_in_body_type field_body = view.field_in_body();
        const worldc::sensors::ImagePoint threshold = view.threshold_image();
        const worldc::sensors::ImagePoint runway_end = view.end_image();
        view.runway_image(outline, 4, outline_image, status);
        if (!status.is_ok()) {
            return fail_status("the runway's outline", t, status);
        }
        const approach::sun_type sun = view.sun();
        const double glare = view.glare();
        const Vec3 in_runway = view.in_runway().xyz();
        const worldc::Euler321 attitude = view.attitude().euler321();
        declination = field.declination();
        inclination = field.inclination();
        field_total = field.total();
        sun_elevation = sun.elevation();
        sun_azimuth = sun.azimuth();
        const double magnetic_heading = true_track - declination;

        // ---- The autopilot: the deviations as displacements, at the antennas' horizontal
        // distances (an ILS/DME's), into a lateral and a vertical speed, then a track and a flight
        // path.
        const Vec3 to_localizer = a.p - localizer_site;
        const Vec3 to_glide_slope = a.p - glide_slope_site;
        const double localizer_distance =
            std::sqrt(to_localizer.x() * to_localizer.x() + to_localizer.y() * to_localizer.y());
        const double glide_slope_distance = std::sqrt(to_glide_slope.x() * to_glide_slope.x() +
                                                      to_glide_slope.y() * to_glide_slope.y());
        const double lateral_estimate = localizer_distance * std::tan(localizer);         // right +
        const double above_path_estimate = glide_slope_distance * std::tan(glide_slope);  // above +
        const double horizontal_speed = speed * std::cos(a.flight_path);
        const double lateral_speed_cmd = clamp(-lateral_estimate / lateral_time_constant,
                                               -horizontal_speed * std::sin(max_intercept),
                                               horizontal_speed * std::sin(max_intercept));
        track_cmd = std::asin(lateral_speed_cmd / horizontal_speed);
        const double descent_cmd =
            std::asin(clamp(above_path_estimate / (speed * vertical_time_constant), -1.0, 1.0));
        flight_path_cmd = clamp(-glide_angle - descent_cmd, min_flight_path, max_flight_path);

        // ---- The statistics and the row.
        const double distance = -a.p.x();
        const double height = -a.p.z();
        const worldc::Geodetic g = inputs.CarriedNED.position;
        ++stats.steps;
        if (radar < stats.min_radar) {
            stats.min_radar = radar;
            stats.min_radar_distance = distance;
            stats.min_radar_time = t;
        }
        if (distance > 3000.0 && radar < stats.min_radar_far) {
            stats.min_radar_far = radar;
            stats.min_radar_far_distance = distance;
        }
        if (glare < stats.min_glare) {
            stats.min_glare = glare;
            stats.min_glare_distance = distance;
            stats.min_glare_time = t;
        }
        stats.max_bank = std::max(stats.max_bank, std::fabs(roll));
        if (distance < 4000.0) {
            stats.max_localizer_last_4km =
                std::max(stats.max_localizer_last_4km, std::fabs(localizer));
            stats.max_glide_slope_last_4km =
                std::max(stats.max_glide_slope_last_4km, std::fabs(glide_slope));
        }
        if (threshold.in_view && stats.first_threshold_in_view_distance < 0.0) {
            stats.first_threshold_in_view_distance = distance;
        }
        stats.max_position_error = std::max(stats.max_position_error, (in_runway - a.p).norm());
        stats.max_attitude_error = std::max(
            stats.max_attitude_error,
            std::max(std::fabs(wrap_pi(attitude.yaw - true_track)),
                     std::max(std::fabs(attitude.pitch - pitch), std::fabs(attitude.roll - roll))));
        stats.min_declination = std::min(stats.min_declination, declination);
        stats.max_declination = std::max(stats.max_declination, declination);
        if (!worldc::is_finite(laser)) {
            ++stats.nan_laser;
        }
        int corners_in_view = 0;
        for (int k = 0; k < 4; ++k) {
            corners_in_view += outline_image[k].in_view ? 1 : 0;
        }

        row.clear();
        row.add(t);
        row.add(distance);
        row.add(height);
        row.add(a.p.y());
        row.add(g.latitude / deg);
        row.add(g.longitude / deg);
        row.add(g.height);
        row.add(degrees_0_360(true_track));
        row.add(pitch / deg);
        row.add(roll / deg);
        row.add(a.track / deg);
        row.add(a.flight_path / deg);
        row.add(a.turn_rate / deg);
        row.add(track_cmd / deg);
        row.add(flight_path_cmd / deg);
        row.add(localizer / deg);
        row.add(glide_slope / deg);
        row.add(radial / deg);
        row.add(dme);
        row.add(radar);
        row.add(laser);
        row.add(degrees_0_360(magnetic_heading));
        row.add(declination / deg);
        row.add(inclination / deg);
        row.add(field.north() / nT);
        row.add(field.east() / nT);
        row.add(field.down() / nT);
        row.add(field_body.x() / nT);
        row.add(field_body.y() / nT);
        row.add(field_body.z() / nT);
        row.add(threshold.u);
        row.add(threshold.v);
        row.add(threshold.range);
        row.add(threshold.in_front ? 1.0 : 0.0);
        row.add(threshold.in_view ? 1.0 : 0.0);
        row.add(runway_end.u);
        row.add(runway_end.v);
        row.add(runway_end.range);
        row.add(runway_end.in_front ? 1.0 : 0.0);
        row.add(runway_end.in_view ? 1.0 : 0.0);
        for (int k = 0; k < 4; ++k) {
            row.add(outline_image[k].u);
            row.add(outline_image[k].v);
        }
        row.add(corners_in_view);
        row.add(sun_elevation / deg);
        row.add(degrees_0_360(sun_azimuth));
        row.add(glare / deg);
        stats.nan_count += row.write(history);

        if (o.progress != 0 && t >= next_progress) {
            std::printf(
                "t = %5.1f s  distance %6.0f m  height %5.1f m  localizer %+6.3f deg  "
                "glide slope %+6.3f deg  radar %6.1f m  glare %5.1f deg\n",
                t, distance, height, localizer / deg, glide_slope / deg, radar, glare / deg);
            next_progress += 10.0;
        }

        // ---- The end: 15 m above the runway, past the threshold, or the duration.
        if (height <= end_height) {
            end_reason = "height";
            break;
        }
        if (distance <= 0.0) {
            end_reason = "threshold";
            break;
        }
        if (o.duration > 0.0 && t + 0.5 * dt >= o.duration) {
            break;
        }

        // ---- One step of the aircraft: the turn rate toward the track command (limited in rate
        // and in its change), the flight path toward its command (a first-order lag, rate-limited),
        // then the position along the velocity (the midpoint of the step's track and flight path).
        const Aircraft before = a;
        const double turn_rate_cmd =
            clamp(track_gain * wrap_pi(track_cmd - a.track), -max_turn_rate, max_turn_rate);
        a.turn_rate += clamp(turn_rate_cmd - a.turn_rate, -max_turn_acceleration * dt,
                             max_turn_acceleration * dt);
        a.track = wrap_pi(a.track + a.turn_rate * dt);
        a.flight_path += dt * clamp((flight_path_cmd - a.flight_path) / flight_path_time_constant,
                                    -max_flight_path_rate, max_flight_path_rate);
        Aircraft middle = a;
        middle.track = before.track + 0.5 * wrap_pi(a.track - before.track);
        middle.flight_path = 0.5 * (before.flight_path + a.flight_path);
        a.p += dt * velocity(middle);
    }
    if (o.progress != 0) {
        std::printf("end (%s) at t = %.2f s: distance %.1f m, height %.2f m, lateral %.2f m\n",
                    end_reason, t, -a.p.x(), -a.p.z(), a.p.y());
    }

    // ---- summary.txt.
    std::FILE* s = summary;
    std::fprintf(s, "# approach_sim: ILS approach to runway 22 of examples/approach.world\n");
    std::fprintf(s, "utc = %.17g\n", o.utc);
    std::fprintf(s, "decimal_year = %.17g\n", parameters.Geomagnetism.decimal_year);
    std::fprintf(s, "steps = %ld\n", stats.steps);
    std::fprintf(s, "final_time = %.17g\n", t);
    std::fprintf(s, "end_reason = %s\n", end_reason);
    std::fprintf(s, "final_distance = %.17g\n", -a.p.x());
    std::fprintf(s, "final_height = %.17g\n", -a.p.z());
    std::fprintf(s, "final_lateral = %.17g\n", a.p.y());
    std::fprintf(s, "final_localizer_deg = %.17g\n", localizer / deg);
    std::fprintf(s, "final_glide_slope_deg = %.17g\n", glide_slope / deg);
    std::fprintf(s, "max_abs_localizer_last_4km_deg = %.17g\n", stats.max_localizer_last_4km / deg);
    std::fprintf(s, "max_abs_glide_slope_last_4km_deg = %.17g\n",
                 stats.max_glide_slope_last_4km / deg);
    std::fprintf(s, "final_radar_altitude = %.17g\n", radar);
    std::fprintf(s, "min_radar_altitude = %.17g\n", stats.min_radar);
    std::fprintf(s, "min_radar_altitude_distance = %.17g\n", stats.min_radar_distance);
    std::fprintf(s, "min_radar_altitude_time = %.17g\n", stats.min_radar_time);
    std::fprintf(s, "min_radar_altitude_beyond_3km = %.17g\n", stats.min_radar_far);
    std::fprintf(s, "min_radar_altitude_beyond_3km_distance = %.17g\n",
                 stats.min_radar_far_distance);
    std::fprintf(s, "laser_no_return_steps = %ld\n", stats.nan_laser);
    std::fprintf(s, "declination_deg = %.17g\n", declination / deg);
    std::fprintf(s, "declination_min_deg = %.17g\n", stats.min_declination / deg);
    std::fprintf(s, "declination_max_deg = %.17g\n", stats.max_declination / deg);
    std::fprintf(s, "inclination_deg = %.17g\n", inclination / deg);
    std::fprintf(s, "field_total_nT = %.17g\n", field_total / nT);
    std::fprintf(s, "sun_elevation_deg = %.17g\n", sun_elevation / deg);
    std::fprintf(s, "sun_azimuth_deg = %.17g\n", degrees_0_360(sun_azimuth));
    std::fprintf(s, "glare_min_deg = %.17g\n", stats.min_glare / deg);
    std::fprintf(s, "glare_min_distance = %.17g\n", stats.min_glare_distance);
    std::fprintf(s, "glare_min_time = %.17g\n", stats.min_glare_time);
    std::fprintf(s, "threshold_in_view_distance = %.17g\n", stats.first_threshold_in_view_distance);
    std::fprintf(s, "max_bank_deg = %.17g\n", stats.max_bank / deg);
    std::fprintf(s, "max_position_error = %.17g\n", stats.max_position_error);
    std::fprintf(s, "max_attitude_error = %.17g\n", stats.max_attitude_error);
    std::fprintf(s, "nan_count = %ld\n", stats.nan_count);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    Options o;
    o.output = "build/approach-sim";
    o.utc = 1797348600.0;  // 2026-12-15T15:30:00Z
    o.decimal_year = 0.0;
    o.duration = 0.0;
    o.progress = 1;
    std::string error;
    const int parsed = parse_command_line(argc, argv, o, error);
    if (parsed == 1) {
        return 0;
    }
    if (parsed == 2) {
        std::fprintf(stderr, "approach_sim: error: %s\n", error.c_str());
        return 2;
    }
    if (!sim::make_directories(o.output)) {
        std::fprintf(stderr, "approach_sim: cannot create the output directory %s\n",
                     o.output.c_str());
        return 1;
    }
    approach::World world;
    std::FILE* history = open_output(o.output, "history.csv");
    std::FILE* summary = open_output(o.output, "summary.txt");
    int result = history != 0 && summary != 0 ? 0 : 1;
    if (result == 0) {
        static char
            history_buffer[1 << 16];  // static: it outlives the stream; no allocation per write
        std::setvbuf(history, history_buffer, _IOFBF, sizeof(history_buffer));
        result = fly(o, world, history, summary);
    }
    const char* const names[] = {"history.csv", "summary.txt"};
    std::FILE* const files[] = {history, summary};
    for (int i = 0; i < 2; ++i) {
        if (files[i] != 0 && std::fclose(files[i]) != 0 && result == 0) {
            std::fprintf(stderr, "approach_sim: cannot write %s/%s\n", o.output.c_str(), names[i]);
            result = 1;
        }
    }
    return result;
}
