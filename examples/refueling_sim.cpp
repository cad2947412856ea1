// The refueling simulation: the receiver flies its probe tip from a pre-contact position onto the
// tanker's drogue through the tanker's wake, the receiver's bow wave, turbulence and a 1-cosine
// vertical gust, using the generated refueling world in every step: its inputs are the two aircraft's
// states and the drogue's, its queries the probe's error and rate relative to the drogue, the winds
// at the probe and at the drogue, and the loads of the receiver's lifting line.
//
// Usage: refueling_sim [--scenario FILE] [--output DIR] [--KEY VALUE ...] [--summary-only]
// [--batch FILE] [--serve]; --help lists the keys (the world's run-time parameters among them, by their names
// in refueling.world: Turbulence.seed, TankerVortices.mass, ...).
// Writes DIR/history.csv (one row per step), DIR/circulation.csv (the wing's and the tail's spanwise
// circulation and angle of attack at the start, at the peak delta rolling moment and at contact or the closest
// approach), DIR/summary.txt (key = value), DIR/scenario.txt (the parameters used) and, with the wake
// along the tanker's path (wake = path), DIR/wake_grid.csv (its wind on grids around the tanker at the
// last step). The tanker flies straight, or in a level turn (tanker_bank_deg, with wake = path). Exit status
// 0 after a run (contact or not: see contact_reached), 1 if the world rejects an input or a file
// cannot be written, 2 on a bad command line, scenario or batch file. --summary-only writes summary.txt's
// lines to stdout and no file; --batch flies one approach per line of FILE in one world (reset for each),
// every summary on stdout; --serve reads such lines from stdin and answers each (a campaign's worker).
//
// Models and parameters: examples/README-simulation.md.
#include "refueling.hpp"

#include "sim/aero.hpp"
#include "sim/output.hpp"
#include "sim/models.hpp"
#include "sim/parameters.hpp"

#include "worldc/geodesy.hpp"
#include "worldc/numeric.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

using worldc::Vec3;

const double deg = worldc::pi / 180.0;

// ---- The columns of history.csv (units and axes in examples/README-simulation.md).
const char* const history_columns[] = {
    "time", "contact", "phase", "aim_x",
    "rel_x", "rel_y", "rel_z", "distance",
    "closure_x", "closure_y", "closure_z",
    "probe_wind_x", "probe_wind_y", "probe_wind_z",
    "probe_wake_x", "probe_wake_y", "probe_wake_z",
    "probe_bow_x", "probe_bow_y", "probe_bow_z",
    "probe_turbulence_x", "probe_turbulence_y", "probe_turbulence_z",
    "probe_gust_x", "probe_gust_y", "probe_gust_z",
    "drogue_wind_x", "drogue_wind_y", "drogue_wind_z",
    "drogue_wake_x", "drogue_wake_y", "drogue_wake_z",
    "drogue_turbulence_x", "drogue_turbulence_y", "drogue_turbulence_z",
    "drogue_x", "drogue_y", "drogue_z",
    "drogue_vx", "drogue_vy", "drogue_vz",
    "drogue_eq_x", "drogue_eq_y", "drogue_eq_z",
    "mean_wind_x", "mean_wind_y", "mean_wind_z",
    "delta_fx", "delta_fy", "delta_fz",
    "delta_mx", "delta_my", "delta_mz",
    "baseline_fx", "baseline_fy", "baseline_fz",
    "receiver_x", "receiver_y", "receiver_z",
    "receiver_roll_deg", "receiver_pitch_deg", "receiver_yaw_deg",
    "bank_deg", "bank_cmd_deg",
    "rate_cmd_x", "rate_cmd_y", "rate_cmd_z",
    "accel_cmd_x", "accel_cmd_y", "accel_cmd_z",
    "accel_x", "accel_y", "accel_z",
    "gust_p", "gust_q", "gust_r",
    "turbulence_delta_fz", "turbulence_delta_mx", "pg_moment",
    "tanker_track_x", "tanker_track_y", "tanker_track_z",
    "receiver_track_x", "receiver_track_y", "receiver_track_z",
};
const std::size_t history_column_count = sizeof(history_columns) / sizeof(history_columns[0]);

// One row of history.csv, filled in column order (no heap).
typedef sim::CsvRow<history_column_count> Row;

// The extremes the summary reports.
struct Statistics {
    long steps;
    long nan_count;
    bool contact_reached;
    double contact_time;
    Vec3 contact_rel;
    Vec3 contact_closure;
    double min_distance, min_distance_time;
    double max_delta_force, max_delta_force_time;
    double max_delta_moment, max_delta_moment_time;
    Vec3 max_abs_delta_force, max_abs_delta_moment;
    double max_abs_delta_rolling_moment_time;
    Vec3 drogue_min, drogue_max;
    double drogue_max_deviation;
    double max_probe_wind, max_drogue_wind;
    double max_drogue_wake;
    double drogue_peak_updraft, drogue_peak_updraft_time;
    double max_bank;
    double max_abs_accel_cmd;
    // The p_g comparison: sums over the steps of the turbulence-only delta rolling moment a, the
    // moment of the rigid roll rate -p_g, b = -L_p p_g, and p_g itself.
    double sum_a, sum_b, sum_aa, sum_bb, sum_ab, sum_p, sum_pp;
};

void reset(Statistics& s)
{
    s.steps = 0;
    s.nan_count = 0;
    s.contact_reached = false;
    s.contact_time = 0.0;
    s.contact_rel = Vec3::Zero();
    s.contact_closure = Vec3::Zero();
    s.min_distance = 1e300;
    s.min_distance_time = 0.0;
    s.max_delta_force = s.max_delta_force_time = 0.0;
    s.max_delta_moment = s.max_delta_moment_time = 0.0;
    s.max_abs_delta_force = s.max_abs_delta_moment = Vec3::Zero();
    s.max_abs_delta_rolling_moment_time = 0.0;
    s.drogue_min = Vec3::Constant(1e300);
    s.drogue_max = Vec3::Constant(-1e300);
    s.drogue_max_deviation = 0.0;
    s.max_probe_wind = s.max_drogue_wind = 0.0;
    s.max_drogue_wake = 0.0;
    s.drogue_peak_updraft = -1e300;
    s.drogue_peak_updraft_time = 0.0;
    s.max_bank = 0.0;
    s.max_abs_accel_cmd = 0.0;
    s.sum_a = s.sum_b = s.sum_aa = s.sum_bb = s.sum_ab = s.sum_p = s.sum_pp = 0.0;
}

// ---- The p_g comparison (examples/README-simulation.md, "Turbulence"). The field and the span of
// refueling.world's TurbulenceField and receiver_gust_rates, for the standard's sigma_p.
const double field_scale = 762.0;      // L_w [m]
const double field_spacing_x = 8.0;    // dx [m]: the grid resolves spatial frequencies up to pi / dx
const double gust_rate_span = 10.0;    // b [m]
const double roll_rate_step = 0.02;    // [rad/s]: the central difference of the roll damping

// MIL-F-8785C's (3.7.3.2) standard deviation of p_g for the spectrum
// Phi_p(Omega) = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2), Omega the
// spatial frequency [rad/m] (Phi_p(omega) = Phi_p(Omega) / V in time): its integral from 0 to
// Omega_max, (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) (pi / (4 b)) atan(4 b Omega_max / pi);
// Omega_max = infinity gives atan = pi / 2.
double standard_sigma_p(double sigma_w, double length, double span, double omega_max)
{
    const double a = 4.0 * span / worldc::pi;
    const double level = sigma_w * sigma_w / length * 0.8 * std::pow(worldc::pi * length / (4.0 * span), 1.0 / 3.0);
    const double band = omega_max > 0.0 ? std::atan(a * omega_max) : 0.5 * worldc::pi;
    return std::sqrt(level * band / a);
}

// The world of the comparison: the approach's parameters with the tanker's wakes and the gust off (and
// the bow wave, an input: its airspeed 0 in probe_inputs), so that its delta wrench is the turbulence's
// alone.
refueling::Parameters turbulence_only(const refueling::Parameters& world)
{
    refueling::Parameters p = world;
    p.TankerVortices.mass = 0.0;
    p.TankerPathWake.mass = 0.0;
    p.VerticalGust.design_velocity = 0.0;
    return p;
}

// ---- The path wake (wake = path, examples/README-simulation.md "A turn"): refueling.world's
// TankerPathWake keeps 15 s of the tanker's path, a node every 0.25 s.
const double path_wake_duration = 15.0;       // [s]
const double path_wake_node_interval = 0.25;  // [s]
const int path_wake_nodes = 60;               // the duration's node intervals, flown before t = 0
const double far_grid_spacing = 10.0;    // [m]
const double near_grid_spacing = 2.0;    // [m]

std::FILE* open_output(const std::string& dir, const char* name)
{
    const std::string path = dir + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == 0) {
        std::fprintf(stderr, "refueling_sim: cannot write %s\n", path.c_str());
    }
    return f;
}

void set_tanker_inputs(const sim::TankerState& tanker, refueling::Inputs& inputs)
{
    inputs.TankerCarriedNED.position = tanker.position;
    inputs.TankerBody.orientation = tanker.attitude;
    inputs.TankerBody.velocity = worldc::to_cartesian(tanker.velocity_body);
    inputs.TankerBody.angular_velocity = worldc::to_cartesian(tanker.omega_body);
}

void set_receiver_inputs(const sim::ReceiverKinematics& receiver, refueling::Inputs& inputs)
{
    inputs.ReceiverCarriedNED.position = receiver.position;
    inputs.ReceiverBody.orientation = receiver.attitude;
    inputs.ReceiverBody.velocity = worldc::to_cartesian(receiver.velocity_body);
    inputs.ReceiverBody.angular_velocity = worldc::to_cartesian(receiver.omega_body);
    inputs.ReceiverBowWave.airspeed = receiver.airspeed;
}

// The air velocity relative to the drogue, T axes: the wind minus the velocity of the drogue's point
// carried by the tanker, V_T + Omega_turn x r (r = lever: O_Drogue from O_T, T axes; straight, V_T:
// the drogue's own motion relative to the hose exit and the tanker's 2e-5 rad/s transport rate are
// left out of its drag). In a turn that point moves along its own circle: the hose trails along it.
Vec3 air_at_drogue(const Vec3& wind, const sim::TankerState& tanker, const Vec3& lever)
{
    if (!tanker.turning) {
        return wind - tanker.velocity_body;
    }
    return wind - (tanker.velocity_body + tanker.omega_turn_body.cross(lever));
}

// The gravity the drogue's weight pulls with, T axes: straight, gravity; in a turn, the apparent
// gravity of that carried point, g - a_T - Omega x (Omega x r) (n g along the tanker's lift, less the
// centripetal acceleration of its lever arm).
Vec3 gravity_at_drogue(const sim::TankerState& tanker, const Vec3& lever)
{
    if (!tanker.turning) {
        return tanker.gravity_body;
    }
    const Vec3& w = tanker.omega_turn_body;
    return tanker.apparent_gravity_body - w.cross(w.cross(lever));
}

void write_surface(std::FILE* out, const char* label, double time, const char* surface, const sim::SurfaceSnapshot& s)
{
    for (std::size_t i = 0; i < s.count; ++i) {
        std::fprintf(out, "%s,%.10g,%s,%lu,%.10g,%.10g,%.10g,%.10g,%.10g\n", label, time, surface,
                     static_cast<unsigned long>(i), s.x[i], s.y[i], s.z[i], s.circulation[i], s.alpha[i] / deg);
    }
}

void write_snapshot(std::FILE* out, const char* label, const sim::LiftingLineSnapshot& s)
{
    write_surface(out, label, s.time, "wing", s.wing);
    write_surface(out, label, s.time, "tail", s.tail);
}

void write_vector(std::FILE* out, const char* key, const Vec3& v)
{
    std::fprintf(out, "%s_x = %.10g\n%s_y = %.10g\n%s_z = %.10g\n", key, v.x(), key, v.y(), key, v.z());
}

int fail_status(std::FILE* errors, long step, const worldc::Status& status)
{
    std::fprintf(errors, "refueling_sim: step %ld: the world rejected an input: %s field %s %s\n", step,
                 status.element(), status.field(), status.what());
    return 1;
}

// The wind of TankerPathWake on two grids of points at the last step (wake_grid.csv), each a plane
// with axes (u, v, w): "far", the horizontal plane through O_TankerWakeStart, u forward along the
// tanker's horizontal heading and v to its right from O_TankerBody (w down), u from -(15 s + 1 s) V
// to 200 m and v 250 m either side of the path's arc (its sagitta over that length in a turn), every
// 10 m; "near", the tanker's wing plane, u and v its body axes x and y from O_TankerBody (w = body z;
// the wake starts at u = -30 m), u from -150 to 30 m, v from -50 to 50 m, every 2 m. Rows: grid, u, v,
// the point in GustAxes (x, y, z: the air mass's frame, x east, y south, z down), the wind in the
// plane's axes (wind_u, wind_v, wind_w). Returns 0, or 1 if the world refuses a point.
int write_wake_grid(std::FILE* out, const refueling::View& view, const sim::TankerState& tanker, double speed,
                    std::FILE* errors)
{
    const refueling::tanker_in_gust_axes_type pose = view.tanker_in_gust_axes();
    const Vec3 origin = pose.position().xyz();
    const worldc::Mat3& R_gust_body = pose.orientation().matrix();
    const Vec3 forward_axis = R_gust_body.col(0);
    const Vec3 forward = Vec3(forward_axis.x(), forward_axis.y(), 0.0).normalized();
    worldc::Mat3 R_gust_heading;  // the far plane's axes: forward, right (z down x forward), down
    R_gust_heading.col(0) = forward;
    R_gust_heading.col(1) = Vec3(-forward.y(), forward.x(), 0.0);
    R_gust_heading.col(2) = Vec3(0.0, 0.0, 1.0);
    const Vec3 far_origin(origin.x(), origin.y(), view.wake_start_in_gust_axes().xyz().z());
    const double length = (path_wake_duration + 1.0) * speed;
    double sagitta = 0.0;  // of the arc over length, toward the turn's centre (right for a right turn)
    if (tanker.turning) {
        const double radius = speed / std::fabs(tanker.turn_rate);
        sagitta = (length < worldc::pi * radius ? radius * (1.0 - std::cos(length / radius)) : 2.0 * radius) *
                  (tanker.turn_rate > 0.0 ? 1.0 : -1.0);
    }
    struct Grid {
        const char* name;
        double u0, u1, v0, v1, spacing;
        const worldc::Mat3* axes;  // R_gust_plane
        const Vec3* origin;
    };
    const Grid grids[] = {
        {"far", -length, 200.0, std::min(0.0, sagitta) - 250.0, std::max(0.0, sagitta) + 250.0, far_grid_spacing,
         &R_gust_heading, &far_origin},
        {"near", -150.0, 30.0, -50.0, 50.0, near_grid_spacing, &R_gust_body, &origin},
    };
    std::fprintf(out, "grid,u,v,x,y,z,wind_u,wind_v,wind_w\n");
    for (int g = 0; g < 2; ++g) {
        const Grid& grid = grids[g];
        const long nu = static_cast<long>(std::floor((grid.u1 - grid.u0) / grid.spacing)) + 1;
        const long nv = static_cast<long>(std::floor((grid.v1 - grid.v0) / grid.spacing)) + 1;
        std::vector<worldc::Point<refueling::frame::GustAxes> > points;
        points.reserve(static_cast<std::size_t>(nu * nv));
        for (long i = 0; i < nu; ++i) {
            for (long j = 0; j < nv; ++j) {
                const Vec3 in_plane(grid.u0 + i * grid.spacing, grid.v0 + j * grid.spacing, 0.0);
                points.push_back(worldc::Point<refueling::frame::GustAxes>(*grid.origin + *grid.axes * in_plane));
            }
        }
        std::vector<worldc::WindAt<worldc::PointOf<refueling::frame::GustAxes>, refueling::frame::GustAxes> > winds(
            points.size());
        worldc::Status status;
        view.path_wake_grid(&points[0], points.size(), &winds[0], status);
        if (!status.is_ok()) {
            std::fprintf(errors, "refueling_sim: the world refused the wake grid's points: %s field %s %s\n",
                         status.element(), status.field(), status.what());
            return 1;
        }
        for (std::size_t k = 0; k < points.size(); ++k) {
            const Vec3 p = points[k].xyz(), w = grid.axes->transpose() * winds[k].xyz();
            const long i = static_cast<long>(k) / nv, j = static_cast<long>(k) % nv;
            std::fprintf(out, "%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", grid.name, grid.u0 + i * grid.spacing,
                         grid.v0 + j * grid.spacing, p.x(), p.y(), p.z(), w.x(), w.y(), w.z());
        }
    }
    return 0;
}

// One approach with the parameters p, in world (reset to p.world first): writes history.csv's rows to
// history, circulation.csv to circulation and (wake = path) wake_grid.csv to wake_grid (none if 0),
// summary.txt's lines to summary, an error's line to errors. Returns 0 after a run, 1 if the world
// rejects an input, 2 if it refuses p.world.
//
// probe: a second world of the same grids (World's copy), reset for each approach to a copy of world
// with only the turbulence (turbulence_only) and synchronized with the same inputs after world, for
// the turbulence's own delta rolling moment and, at the start, the lifting line's roll damping. In
// spatial turbulence only: one-point turbulence is uniform, whose delta wrench is zero
// (tests/aero: Delta.UniformWindGivesZero), so without the spatial field the p_g comparison's
// columns and keys are 0 and the probe world is not flown (a campaign's approach at its cost before).
int fly(const sim::Parameters& p, refueling::World& world, refueling::World& probe, std::FILE* history,
        std::FILE* circulation, std::FILE* wake_grid, std::FILE* summary, std::FILE* errors)
{
    worldc::Status status;
    const refueling::Parameters world_parameters = sim::world_parameters(p);
    world.reset(world_parameters, status);
    if (!status.is_ok()) {
        std::fprintf(errors, "refueling_sim: error: the world refuses its parameter %s.%s: %s%s%s\n",
                     status.element(), status.field(), status.what(), status.domain()[0] != '\0' ? " " : "",
                     status.domain());
        return 2;
    }
    const bool spatial = p.turbulence == sim::turbulence_spatial;
    if (spatial) {
        probe = world;  // the turbulence field copied, not synthesized again (no heap: the same grids)
        probe.reset(turbulence_only(world_parameters), status);
    }
    if (!status.is_ok()) {
        return fail_status(errors, 0, status);
    }
    // The wing and the tail at the start, at the peak delta rolling moment, at contact or closest.
    sim::LiftingLineSnapshot start_wing, peak_roll_wing, closest_wing;

    // ---- The models.
    const double dt = p.dt;
    sim::TankerFlight flight(worldc::geodetic(p.tanker_latitude_deg * deg, p.tanker_longitude_deg * deg, p.tanker_height),
                             p.tanker_speed, p.tanker_heading_deg * deg, p.tanker_pitch_deg * deg,
                             p.tanker_bank_deg * deg);
    const bool path_wake = p.wake == sim::wake_path;
    const sim::DrogueModel drogue_model = {p.hose_length, p.drogue_drag_area, p.drogue_mass, p.drogue_time_constant,
                                           p.air_density};
    sim::Drogue drogue(drogue_model);
    const sim::ReceiverModel receiver_model = {
        p.receiver_mass, p.receiver_reference_area, p.receiver_lift_slope, p.receiver_side_force_slope,
        p.receiver_drag_coefficient, p.receiver_roll_inertia, p.receiver_trim_alpha_deg * deg,
        p.receiver_speed_time_constant, p.receiver_heave_time_constant, p.receiver_roll_frequency,
        p.receiver_roll_damping, p.receiver_max_bank_deg * deg, p.receiver_disturbance_time_constant, p.air_density};
    const sim::GuidanceLaw guidance = {p.closure_rate_limit, p.alignment_rate_limit, p.position_time_constant,
                                       p.velocity_time_constant, p.integral_time_constant, p.rate_filter_time_constant,
                                       p.acceleration_limit, p.precontact_distance, p.push_in, p.capture_radius,
                                       p.capture_rate, p.abort_radius, p.navigation_gain, p.minimum_time_to_go};
    sim::Receiver receiver(receiver_model, guidance);

    refueling::Inputs inputs;
    sim::ReceiverKinematics kinematics;
    inputs.TankerVortices.airspeed = p.tanker_speed;
    inputs.TankerPathWake.airspeed = p.tanker_speed;
    inputs.Turbulence.airspeed = p.tanker_speed;
    inputs.Turbulence.time_step = 0.0;

    // ---- The start: the drogue at its equilibrium, the receiver at rest relative to the tanker with
    // its probe tip at (start_x, start_y, start_z) from the drogue. The probe's lever arm and the hose
    // exit come from the world: place, query the probe's error, move by it (a translation moves the
    // probe by the same vector), repeat while the drogue settles in the receiver's bow wave.
    Vec3 still_air = drogue_model.equilibrium(-flight.state().velocity_body, flight.state().gravity_body);
    drogue.start(still_air);
    receiver.place(Vec3(-60.0, 8.0, 6.0));
    const Vec3 start_error(p.start_x, p.start_y, p.start_z);
    // The path wake's history: the tanker's last 15 s, flown back from the start and given to the world
    // forward at the wake's node interval (t = -15 s to -0.25 s), so that the approach starts in a
    // developed wake (each node where the tanker shed it, descended by its age). The receiver and the
    // drogue wait at their first guesses. (These steps draw the one-point turbulence's deviates too.)
    if (path_wake) {
        sim::TankerState past[path_wake_nodes];
        sim::TankerFlight back(flight);
        for (int k = 0; k < path_wake_nodes; ++k) {
            back.advance(-path_wake_node_interval);
            past[k] = back.state();  // at -(k + 1) node intervals
        }
        for (int k = path_wake_nodes - 1; k >= 0; --k) {
            inputs.time = -(k + 1) * path_wake_node_interval;
            set_tanker_inputs(past[k], inputs);
            inputs.Drogue.position = worldc::to_cartesian(drogue.position());
            inputs.Drogue.velocity = worldc::to_cartesian(drogue.velocity());
            receiver.kinematics(past[k], 0.0, kinematics);
            set_receiver_inputs(kinematics, inputs);
            world.synchronize(inputs, status);
            if (!status.is_ok()) {
                return fail_status(errors, 0, status);
            }
        }
        inputs.time = 0.0;
    }
    for (int k = 0; k < 5; ++k) {
        set_tanker_inputs(flight.state(), inputs);
        inputs.Drogue.position = worldc::to_cartesian(drogue.position());
        inputs.Drogue.velocity = worldc::to_cartesian(drogue.velocity());
        receiver.kinematics(flight.state(), 0.0, kinematics);
        set_receiver_inputs(kinematics, inputs);
        const refueling::View& view = world.synchronize(inputs, status);
        if (!status.is_ok()) {
            return fail_status(errors, 0, status);
        }
        const Vec3 lever = flight.state().turning ? view.drogue_in_tanker().xyz() : Vec3(Vec3::Zero());
        if (k == 0 && flight.state().turning) {
            // In the turn, still air's equilibrium of the drogue carried on its lever arm (hose exit + p).
            const Vec3 hose_exit = lever - drogue.position();
            for (int i = 0; i < 5; ++i) {
                still_air = drogue_model.equilibrium(air_at_drogue(Vec3::Zero(), flight.state(), hose_exit + still_air),
                                                     gravity_at_drogue(flight.state(), hose_exit + still_air));
            }
        }
        receiver.move(start_error - view.probe_in_drogue().position().xyz());
        drogue.start(drogue_model.equilibrium(air_at_drogue(view.wind_at_drogue().xyz(), flight.state(), lever),
                                              gravity_at_drogue(flight.state(), lever)));
        sim::AeroLoads start_loads;
        sim::read_aero_loads(view, start_loads);
        receiver.trim(kinematics, start_loads.mean_wind, start_loads.delta_force, start_loads.delta_moment,
                      view.closure_velocity().xyz());
    }
    const Vec3 drogue_start = drogue.position();

    // ---- The lifting line's roll damping L_p = dL/dp [N m s/rad] at the start: the full-flow rolling
    // moment of the probe world (the start's inputs) at roll rates +-roll_rate_step about its own, a
    // central difference (exact for the force's quadratic dependence on the strips' velocities).
    double roll_damping = 0.0;
    if (spatial) {
        refueling::Inputs rolled = inputs;
        rolled.ReceiverBowWave.airspeed = 0.0;
        double moment[2];
        for (int k = 0; k < 2; ++k) {
            Vec3 omega = kinematics.omega_body;
            omega.x() += k == 0 ? roll_rate_step : -roll_rate_step;
            rolled.ReceiverBody.angular_velocity = worldc::to_cartesian(omega);
            const refueling::View& rolled_view = probe.synchronize(rolled, status);
            if (!status.is_ok()) {
                return fail_status(errors, 0, status);
            }
            moment[k] = rolled_view.receiver_aero().moment().x();
        }
        roll_damping = (moment[0] - moment[1]) / (2.0 * roll_rate_step);
    }

    // ---- The run.
    for (std::size_t i = 0; history != 0 && i < history_column_count; ++i) {
        std::fprintf(history, i == 0 ? "%s" : ",%s", history_columns[i]);
    }
    if (history != 0) {
        std::fputc('\n', history);
    }
    if (p.progress != 0.0) {
        std::printf("refueling_sim: probe tip from (%.1f, %.1f, %.1f) m of the drogue, dt = %g s, output %s/\n",
                    p.start_x, p.start_y, p.start_z, dt, p.output.c_str());
        std::printf("%7s %10s %13s   %s\n", "t [s]", "range [m]", "closure [m/s]", "wind at probe x, y, z [m/s]");
    }
    Statistics stats;
    reset(stats);
    Row row("refueling_sim", "%.10g");
    sim::AeroLoads loads;
    const long last_step = static_cast<long>(std::floor(p.duration / dt + 0.5));
    long printed_second = -1;
    double final_distance = 0.0;
    const refueling::View* last_view = 0;  // of the last step, for the wake grid
    const std::clock_t clock_start = std::clock();
    for (long n = 0;; ++n) {
        const double t = n * dt;
        const sim::TankerState& tanker = flight.state();
        inputs.time = t;  // the step's time: the path wake's nodes and the delayed queries' histories
        set_tanker_inputs(tanker, inputs);
        inputs.Drogue.position = worldc::to_cartesian(drogue.position());
        inputs.Drogue.velocity = worldc::to_cartesian(drogue.velocity());
        receiver.kinematics(tanker, n == 0 ? 0.0 : dt, kinematics);
        set_receiver_inputs(kinematics, inputs);
        inputs.Turbulence.time_step = n == 0 ? 0.0 : dt;
        const refueling::View& view = world.synchronize(inputs, status);
        if (!status.is_ok()) {
            return fail_status(errors, n, status);
        }
        last_view = &view;
        double turbulence_fz = 0.0, turbulence_moment = 0.0;  // the turbulence's own delta wrench
        if (spatial) {
            refueling::Inputs probe_inputs = inputs;
            probe_inputs.ReceiverBowWave.airspeed = 0.0;
            const refueling::View& probe_view = probe.synchronize(probe_inputs, status);
            if (!status.is_ok()) {
                return fail_status(errors, n, status);
            }
            const refueling::receiver_delta_type turbulence_delta = probe_view.receiver_delta();
            turbulence_fz = turbulence_delta.force().z();
            turbulence_moment = turbulence_delta.moment().x();
        }

        // ---- What the world says.
        const Vec3 rel = view.probe_in_drogue().position().xyz();
        const Vec3 closure = view.closure_velocity().xyz();
        const Vec3 probe_wind = view.wind_at_probe().xyz();
        const Vec3 drogue_wind = view.wind_at_drogue().xyz();
        // The wake flown (the other's mass is 0): at the drogue and at the probe.
        const Vec3 drogue_wake = path_wake ? view.path_wake_at_drogue().xyz() : view.wake_at_drogue().xyz();
        const Vec3 probe_wake = path_wake ? view.probe_path_wake().xyz() : view.probe_wake().xyz();
        const Vec3 lever = tanker.turning ? view.drogue_in_tanker().xyz() : Vec3(Vec3::Zero());
        const refueling::receiver_in_tanker_type pose = view.receiver_in_tanker();
        const worldc::Euler321 attitude = pose.orientation().euler321();
        sim::read_aero_loads(view, loads);
        const double distance = rel.norm();
        const bool contact = distance < p.contact_tolerance;
        final_distance = distance;
        const Vec3 equilibrium = drogue_model.equilibrium(air_at_drogue(drogue_wind, tanker, lever),
                                                          gravity_at_drogue(tanker, lever));
        // The turbulence (of the field flown: the other's sigma is 0) at the probe and at the drogue.
        const Vec3 probe_turbulence = view.probe_turbulence().xyz() + view.probe_field_turbulence().xyz();
        const Vec3 drogue_turbulence = view.drogue_turbulence().xyz() + view.drogue_field_turbulence().xyz();
        // p_g of the spatial field (zero while it is off: not asked then, as its second world)
        const Vec3 gust_rates = spatial ? view.receiver_gust_rates().xyz() : Vec3(Vec3::Zero());
        const double pg_moment = -roll_damping * gust_rates.x();

        // ---- Statistics and snapshots.
        ++stats.steps;
        if (n == 0) {
            sim::read_lifting_line(view, t, start_wing);
            sim::read_lifting_line(view, t, peak_roll_wing);
        }
        if (distance < stats.min_distance) {
            stats.min_distance = distance;
            stats.min_distance_time = t;
            sim::read_lifting_line(view, t, closest_wing);
        }
        if (contact && !stats.contact_reached) {
            stats.contact_reached = true;
            stats.contact_time = t;
            stats.contact_rel = rel;
            stats.contact_closure = closure;
            receiver.guidance().set_contact();
        }
        if (loads.delta_force.norm() > stats.max_delta_force) {
            stats.max_delta_force = loads.delta_force.norm();
            stats.max_delta_force_time = t;
        }
        if (loads.delta_moment.norm() > stats.max_delta_moment) {
            stats.max_delta_moment = loads.delta_moment.norm();
            stats.max_delta_moment_time = t;
        }
        if (std::fabs(loads.delta_moment.x()) > stats.max_abs_delta_moment.x()) {
            stats.max_abs_delta_rolling_moment_time = t;
            sim::read_lifting_line(view, t, peak_roll_wing);
        }
        stats.max_abs_delta_force = stats.max_abs_delta_force.cwiseMax(loads.delta_force.cwiseAbs());
        stats.max_abs_delta_moment = stats.max_abs_delta_moment.cwiseMax(loads.delta_moment.cwiseAbs());
        stats.drogue_min = stats.drogue_min.cwiseMin(drogue.position());
        stats.drogue_max = stats.drogue_max.cwiseMax(drogue.position());
        const double deviation = (drogue.position() - drogue_start).norm();
        stats.drogue_max_deviation = deviation > stats.drogue_max_deviation ? deviation : stats.drogue_max_deviation;
        stats.max_probe_wind = probe_wind.norm() > stats.max_probe_wind ? probe_wind.norm() : stats.max_probe_wind;
        stats.max_drogue_wind = drogue_wind.norm() > stats.max_drogue_wind ? drogue_wind.norm() : stats.max_drogue_wind;
        stats.max_drogue_wake = std::max(stats.max_drogue_wake, drogue_wake.norm());
        const double updraft = drogue_wake.z() - drogue_wind.z();  // upward wind at the drogue, the wake left out
        if (updraft > stats.drogue_peak_updraft) {
            stats.drogue_peak_updraft = updraft;
            stats.drogue_peak_updraft_time = t;
        }
        const double bank = std::fabs(receiver.bank());
        stats.max_bank = bank > stats.max_bank ? bank : stats.max_bank;
        const double accel_cmd = receiver.command().cwiseAbs().maxCoeff();
        stats.max_abs_accel_cmd = accel_cmd > stats.max_abs_accel_cmd ? accel_cmd : stats.max_abs_accel_cmd;
        stats.sum_a += turbulence_moment;
        stats.sum_b += pg_moment;
        stats.sum_aa += turbulence_moment * turbulence_moment;
        stats.sum_bb += pg_moment * pg_moment;
        stats.sum_ab += turbulence_moment * pg_moment;
        stats.sum_p += gust_rates.x();
        stats.sum_pp += gust_rates.x() * gust_rates.x();

        // ---- Receiver: guidance and dynamics over [t, t + dt] (its command columns are this step's).
        const bool done = (stats.contact_reached && t >= stats.contact_time + p.hold_time - 0.5 * dt) || n >= last_step;
        if (!done) {
            receiver.step(kinematics, rel, closure, loads.mean_wind, loads.delta_force, loads.delta_moment, dt);
        }

        row.clear();
        row.add(t);
        row.add(contact ? 1.0 : 0.0);
        row.add(static_cast<double>(receiver.guidance().phase()));
        row.add(receiver.guidance().aim_x());
        row.add(rel);
        row.add(distance);
        row.add(closure);
        row.add(probe_wind);
        row.add(probe_wake);  // the wind at the probe, field by field
        row.add(view.probe_bow_wave().xyz());
        row.add(probe_turbulence);
        row.add(view.probe_gust().xyz());
        row.add(drogue_wind);
        row.add(drogue_wake);
        row.add(drogue_turbulence);
        row.add(drogue.position());
        row.add(drogue.velocity());
        row.add(equilibrium);
        row.add(loads.mean_wind);
        row.add(loads.delta_force);
        row.add(loads.delta_moment);
        row.add(receiver.baseline());
        row.add(pose.position().xyz());
        row.add(attitude.roll / deg);
        row.add(attitude.pitch / deg);
        row.add(attitude.yaw / deg);
        row.add(receiver.bank() / deg);
        row.add(receiver.bank_command() / deg);
        row.add(receiver.guidance().rate_command());
        row.add(receiver.command());
        row.add(receiver.acceleration());
        row.add(gust_rates);
        row.add(turbulence_fz);
        row.add(turbulence_moment);
        row.add(pg_moment);
        row.add(view.tanker_in_gust_axes().position().xyz());
        row.add(view.receiver_in_gust_axes().xyz());
        stats.nan_count += row.write(history);

        const long second = static_cast<long>(std::floor(t + 1e-9));
        if (p.progress != 0.0 && second > printed_second) {
            std::printf("%7.2f %10.3f %13.3f   (%6.2f, %6.2f, %6.2f)\n", t, distance, closure.x(), probe_wind.x(),
                        probe_wind.y(), probe_wind.z());
            printed_second = second;
        }
        if (p.progress != 0.0 && contact && stats.contact_time == t) {
            std::printf("%7.2f contact: |probe tip - drogue| = %.3f m < %.3f m, closure %.3f m/s\n", t, distance,
                        p.contact_tolerance, closure.x());
        }
        if (done) {
            break;
        }
        drogue.step(equilibrium, dt);
        flight.advance(dt);
    }
    const double cpu_time = static_cast<double>(std::clock() - clock_start) / CLOCKS_PER_SEC;
    const double final_time = (stats.steps - 1) * dt;
    if (wake_grid != 0 && last_view != 0 && write_wake_grid(wake_grid, *last_view, flight.state(), p.tanker_speed, errors) != 0) {
        return 1;
    }

    // ---- circulation.csv, summary.txt.
    if (circulation != 0) {
        std::fprintf(circulation, "snapshot,time,surface,strip,station_x,station_y,station_z,circulation,alpha_deg\n");
        write_snapshot(circulation, "start", start_wing);
        write_snapshot(circulation, "peak_rolling_moment", peak_roll_wing);
        write_snapshot(circulation, stats.contact_reached ? "contact" : "closest_approach", closest_wing);
    }
    std::FILE* out = summary;
    std::fprintf(out, "# refueling_sim: the default scenario unless scenario.txt says otherwise. SI units.\n");
    std::fprintf(out, "contact_reached = %d\n", stats.contact_reached ? 1 : 0);
    std::fprintf(out, "contact_time = %.10g\n", stats.contact_reached ? stats.contact_time : -1.0);
    std::fprintf(out, "contact_tolerance = %.10g\n", p.contact_tolerance);
    write_vector(out, "contact_rel", stats.contact_rel);
    write_vector(out, "contact_closure", stats.contact_closure);
    // The contact's acceptance (examples/README-simulation.md, "Contact acceptance"): closing along the
    // drogue's axis at no more than contact_max_closure, across it at no more than contact_max_lateral_rate.
    const double lateral_closure = worldc::hypot2(stats.contact_closure.y(), stats.contact_closure.z());
    const bool axial_ok = stats.contact_closure.x() > 0.0 && stats.contact_closure.x() <= p.contact_max_closure;
    const bool lateral_ok = lateral_closure <= p.contact_max_lateral_rate;
    std::fprintf(out, "contact_closure_axial = %.10g\ncontact_closure_lateral = %.10g\n", stats.contact_closure.x(),
                 lateral_closure);
    std::fprintf(out, "contact_max_closure = %.10g\ncontact_max_lateral_rate = %.10g\n", p.contact_max_closure,
                 p.contact_max_lateral_rate);
    std::fprintf(out, "contact_axial_ok = %d\ncontact_lateral_ok = %d\ncontact_accepted = %d\n", axial_ok ? 1 : 0,
                 lateral_ok ? 1 : 0, stats.contact_reached && axial_ok && lateral_ok ? 1 : 0);
    // The flight condition: equivalent airspeed and the receiver's trim lift coefficient W / (q S).
    const double dynamic_pressure = 0.5 * p.air_density * p.tanker_speed * p.tanker_speed;
    std::fprintf(out, "equivalent_airspeed = %.10g\ndynamic_pressure = %.10g\nreceiver_trim_lift_coefficient = %.10g\n",
                 p.tanker_speed * std::sqrt(p.air_density / 1.225), dynamic_pressure,
                 p.receiver_mass * sim::standard_gravity / (dynamic_pressure * p.receiver_reference_area));
    std::fprintf(out, "final_time = %.10g\n", final_time);
    std::fprintf(out, "final_distance = %.10g\n", final_distance);
    std::fprintf(out, "min_distance = %.10g\nmin_distance_time = %.10g\n", stats.min_distance, stats.min_distance_time);
    // The miss distance: at contact, the probe tip's distance from the drogue's axis; without, the
    // closest approach.
    std::fprintf(out, "miss_distance = %.10g\n", stats.contact_reached ?
                 worldc::hypot2(stats.contact_rel.y(), stats.contact_rel.z()) : stats.min_distance);
    std::fprintf(out, "steps = %ld\ndt = %.10g\nnan_count = %ld\n", stats.steps, dt, stats.nan_count);
    std::fprintf(out, "max_delta_force = %.10g\nmax_delta_force_time = %.10g\n", stats.max_delta_force, stats.max_delta_force_time);
    std::fprintf(out, "max_delta_moment = %.10g\nmax_delta_moment_time = %.10g\n", stats.max_delta_moment, stats.max_delta_moment_time);
    write_vector(out, "max_abs_delta_force", stats.max_abs_delta_force);
    write_vector(out, "max_abs_delta_moment", stats.max_abs_delta_moment);
    std::fprintf(out, "max_abs_delta_rolling_moment_time = %.10g\n", stats.max_abs_delta_rolling_moment_time);
    write_vector(out, "drogue_still_air", still_air);
    write_vector(out, "drogue_start", drogue_start);
    std::fprintf(out, "drogue_wake_offset = %.10g\n", (drogue_start - still_air).norm());
    write_vector(out, "drogue_excursion", stats.drogue_max - stats.drogue_min);
    std::fprintf(out, "drogue_max_deviation = %.10g\n", stats.drogue_max_deviation);
    std::fprintf(out, "drogue_peak_updraft = %.10g\ndrogue_peak_updraft_time = %.10g\n", stats.drogue_peak_updraft,
                 stats.drogue_peak_updraft_time);
    std::fprintf(out, "max_probe_wind = %.10g\nmax_drogue_wind = %.10g\n", stats.max_probe_wind, stats.max_drogue_wind);
    std::fprintf(out, "max_bank_deg = %.10g\nmax_abs_accel_cmd = %.10g\n", stats.max_bank / deg, stats.max_abs_accel_cmd);
    std::fprintf(out, "attempts = %d\n", receiver.guidance().attempts());
    std::fprintf(out, "wing_strips = %lu\ntail_strips = %lu\n", static_cast<unsigned long>(start_wing.wing.count),
                 static_cast<unsigned long>(start_wing.tail.count));
    // The turbulence flown, and the p_g comparison over the steps: the turbulence's own delta rolling
    // moment (probe world) against -L_p p_g (examples/README-simulation.md, "Turbulence").
    std::fprintf(out, "turbulence_spatial = %d\nturbulence_one_point = %d\n", p.turbulence == sim::turbulence_spatial ? 1 : 0,
                 p.turbulence == sim::turbulence_one_point ? 1 : 0);
    // The wake flown and the tanker's turn (straight: bank 0, n 1, rate 0, radius 0).
    {
        const sim::TankerState& tanker = flight.state();
        std::fprintf(out, "wake_path = %d\nmax_drogue_wake = %.10g\n", path_wake ? 1 : 0, stats.max_drogue_wake);
        std::fprintf(out, "tanker_bank_deg = %.10g\ntanker_load_factor = %.10g\ntanker_turn_rate_deg_s = %.10g\n"
                     "tanker_turn_radius = %.10g\n", tanker.bank / deg, tanker.load_factor, tanker.turn_rate / deg,
                     tanker.turning ? p.tanker_speed / std::fabs(tanker.turn_rate) : 0.0);
    }
    {
        const double count = static_cast<double>(stats.steps);
        const double mean_a = stats.sum_a / count, mean_b = stats.sum_b / count, mean_p = stats.sum_p / count;
        const double var_a = std::max(0.0, stats.sum_aa / count - mean_a * mean_a);
        const double var_b = std::max(0.0, stats.sum_bb / count - mean_b * mean_b);
        const double cov = stats.sum_ab / count - mean_a * mean_b;
        const double var_p = std::max(0.0, stats.sum_pp / count - mean_p * mean_p);
        const double sigma_w = world_parameters.TurbulenceField.sigma.z;
        std::fprintf(out, "roll_damping = %.10g\n", roll_damping);
        std::fprintf(out, "gust_p_std = %.10g\n", std::sqrt(var_p));
        std::fprintf(out, "standard_sigma_p = %.10g\nstandard_sigma_p_band = %.10g\n",
                     standard_sigma_p(sigma_w, field_scale, gust_rate_span, 0.0),
                     standard_sigma_p(sigma_w, field_scale, gust_rate_span, worldc::pi / field_spacing_x));
        std::fprintf(out, "turbulence_moment_std = %.10g\npg_moment_std = %.10g\n", std::sqrt(var_a), std::sqrt(var_b));
        std::fprintf(out, "pg_std_ratio = %.10g\n", var_b > 0.0 ? std::sqrt(var_a / var_b) : 0.0);
        std::fprintf(out, "pg_correlation = %.10g\n", var_a > 0.0 && var_b > 0.0 ? cov / std::sqrt(var_a * var_b) : 0.0);
        std::fprintf(out, "pg_slope = %.10g\n", var_b > 0.0 ? cov / var_b : 0.0);
    }
    std::fprintf(out, "cpu_time = %.4g\n", cpu_time);

    if (p.progress != 0.0) {
        if (stats.contact_reached) {
            std::printf("contact at t = %.2f s, closing at %.2f m/s along the drogue's axis and %.2f m/s across it: %s; "
                        "results in %s/\n", stats.contact_time, stats.contact_closure.x(), lateral_closure,
                        axial_ok && lateral_ok ? "accepted" : (axial_ok ? "NOT accepted (lateral rate)" :
                        "NOT accepted (closure)"), p.output.c_str());
        } else {
            std::printf("no contact in %.2f s (closest %.3f m at t = %.2f s); results in %s/\n", final_time,
                        stats.min_distance, stats.min_distance_time, p.output.c_str());
        }
    }
    return 0;
}

// --batch FILE: every line (KEY=VALUE words on top of base) is checked first, then flown in turn in
// one world, each summary on stdout after "# approach N: LINE". Returns the first failing status.
int fly_batch(const sim::Parameters& base, refueling::World& world, refueling::World& probe)
{
    std::ifstream in(base.batch.c_str());
    if (!in) {
        std::fprintf(stderr, "refueling_sim: error: %s: cannot be read\n", base.batch.c_str());
        return 2;
    }
    // Every line checked before the first flies: its parameters kept, and the line for the output.
    std::vector<std::pair<std::string, sim::Parameters> > approaches;
    std::string line, error;
    for (int number = 1; std::getline(in, line); ++number) {
        sim::Parameters p = base;
        if (!sim::apply_line(line, p, error)) {
            std::fprintf(stderr, "refueling_sim: error: %s:%d: %s\n", base.batch.c_str(), number, error.c_str());
            return 2;
        }
        if (line.substr(0, line.find('#')).find_first_not_of(" \t\r") != std::string::npos) {
            p.progress = 0.0;
            approaches.push_back(std::make_pair(line, p));
        }
    }
    for (std::size_t k = 0; k < approaches.size(); ++k) {
        std::printf("# approach %lu: %s\n", static_cast<unsigned long>(k + 1), approaches[k].first.c_str());
        const int result = fly(approaches[k].second, world, probe, 0, 0, 0, stdout, stderr);
        if (result != 0) {
            return result;
        }
    }
    return std::fflush(stdout) == 0 ? 0 : 1;
}

// --serve: reads approaches from stdin, one line each (KEY=VALUE words on top of base), until its
// end; after each writes its summary, or its error's line "refueling_sim: ...", then "# end" and
// flushes. A campaign's worker keeps one such process: an approach costs no start-up.
int serve(const sim::Parameters& base, refueling::World& world, refueling::World& probe)
{
    std::string line, error;
    while (std::getline(std::cin, line)) {
        sim::Parameters p = base;
        if (!sim::apply_line(line, p, error)) {
            std::printf("refueling_sim: error: %s\n", error.c_str());
        } else {
            p.progress = 0.0;
            fly(p, world, probe, 0, 0, 0, stdout, stdout);
        }
        std::printf("# end\n");
        if (std::fflush(stdout) != 0) {
            return 1;
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    sim::Parameters p;
    sim::set_defaults(p);
    std::string error;
    const int parsed = sim::parse_command_line(argc, argv, p, error);
    if (parsed == 1) {
        return 0;
    }
    if (parsed == 2) {
        std::fprintf(stderr, "refueling_sim: error: %s\n", error.c_str());
        return 2;
    }
    refueling::World world;
    refueling::World probe(world);  // a copy: its turbulence field copied, not synthesized again
    if (!p.batch.empty()) {
        return fly_batch(p, world, probe);
    }
    if (p.serve) {
        return serve(p, world, probe);
    }
    if (p.summary_only) {
        p.progress = 0.0;
        const int result = fly(p, world, probe, 0, 0, 0, stdout, stderr);
        return result != 0 ? result : (std::fflush(stdout) == 0 ? 0 : 1);
    }
    if (!sim::make_directories(p.output)) {
        std::fprintf(stderr, "refueling_sim: cannot create the output directory %s\n", p.output.c_str());
        return 1;
    }
    std::FILE* history = open_output(p.output, "history.csv");
    std::FILE* circulation = open_output(p.output, "circulation.csv");
    std::FILE* summary = open_output(p.output, "summary.txt");
    std::FILE* scenario = open_output(p.output, "scenario.txt");
    const bool path_wake = p.wake == sim::wake_path;
    std::FILE* wake_grid = path_wake ? open_output(p.output, "wake_grid.csv") : 0;
    int result = history != 0 && circulation != 0 && summary != 0 && scenario != 0 && (wake_grid != 0 || !path_wake) ? 0 : 1;
    if (result == 0) {
        static char history_buffer[1 << 16];  // static: it must outlive the stream; no allocation on the first write
        std::setvbuf(history, history_buffer, _IOFBF, sizeof(history_buffer));
        std::fprintf(scenario, "# The parameters of this run (refueling_sim --scenario accepts this file).\n");
        sim::write_scenario(scenario, p);
        result = fly(p, world, probe, history, circulation, wake_grid, summary, stderr);
    }
    const char* const names[] = {"history.csv", "circulation.csv", "summary.txt", "scenario.txt", "wake_grid.csv"};
    std::FILE* const files[] = {history, circulation, summary, scenario, wake_grid};
    for (int i = 0; i < 5; ++i) {
        if (files[i] != 0 && std::fclose(files[i]) != 0 && result == 0) {
            std::fprintf(stderr, "refueling_sim: cannot write %s/%s\n", p.output.c_str(), names[i]);
            result = 1;
        }
    }
    return result;
}
