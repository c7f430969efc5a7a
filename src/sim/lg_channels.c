/* lg_channels.c - the one table of recorded quantities.
 *
 * Each row: name (units in the name), unit, one-line meaning, and a getter.
 * Rows are scoped: run-wide, airframe, deck, hook (with an arresting gear),
 * per gear (the name gets the gear's name as prefix) and per body (the
 * states set: poses for the renderer). lg_channels_init expands the table
 * for the model at hand; the CSV writer, the plot command, the docs and an
 * embedding host all read the expanded rows through lgsim.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/lg_sim_internal.h"

/* What every getter of one sample may use, computed once per sample. */
typedef struct lgSampleCtx {
    const lgSim *sim;
    lgVec3 x, v, v_body, euler_deg, rates_dps;
    double deck_up_speed_mps;
    dBodyID bodies[LG_GEAR_BODY_MAX * LG_MAX_GEARS + 2];
} lgSampleCtx;

typedef double (*lgGetter)(const lgSampleCtx *c, int index);
typedef bool (*lgPresent)(const lgSim *sim, int index);

typedef enum lgScope { scope_run, scope_airframe, scope_deck, scope_hook, scope_gear, scope_body } lgScope;

typedef struct lgChannelDef {
    lgScope scope;
    const char *name, *unit, *meaning;
    lgGetter get;
    lgPresent present; /* NULL: always */
} lgChannelDef;

typedef struct lgChannelRow {
    char name[LG_NAME_MAX + 48];
    const char *unit, *meaning;
    lgGetter get;
    int index; /* gear or body index */
} lgChannelRow;

static double lg_v3_ode_index(lgVec3 v, int k) { return k == 0 ? v.x : k == 1 ? v.y : v.z; }

#define GEAR(c, i) (&(c)->sim->gears[i])
#define NOW(c, i) (&(c)->sim->gears[i].now)

static double g_t(const lgSampleCtx *c, int i) { (void)i; return c->sim->t_s; }
/* airframe */
static double a_xe(const lgSampleCtx *c, int i) { (void)i; return c->x.x; }
static double a_ye(const lgSampleCtx *c, int i) { (void)i; return c->x.y; }
static double a_ze(const lgSampleCtx *c, int i) { (void)i; return c->x.z; }
static double a_height(const lgSampleCtx *c, int i) { (void)i; return -c->x.z; }
static double a_vxe(const lgSampleCtx *c, int i) { (void)i; return c->v.x; }
static double a_vye(const lgSampleCtx *c, int i) { (void)i; return c->v.y; }
static double a_vze(const lgSampleCtx *c, int i) { (void)i; return c->v.z; }
static double a_u(const lgSampleCtx *c, int i) { (void)i; return c->v_body.x; }
static double a_v(const lgSampleCtx *c, int i) { (void)i; return c->v_body.y; }
static double a_w(const lgSampleCtx *c, int i) { (void)i; return c->v_body.z; }
static double a_ax(const lgSampleCtx *c, int i) { (void)i; return c->sim->accel_b.x; }
static double a_ay(const lgSampleCtx *c, int i) { (void)i; return c->sim->accel_b.y; }
static double a_az(const lgSampleCtx *c, int i) { (void)i; return c->sim->accel_b.z; }
static double a_roll(const lgSampleCtx *c, int i) { (void)i; return c->euler_deg.x; }
static double a_pitch(const lgSampleCtx *c, int i) { (void)i; return c->euler_deg.y; }
static double a_yaw(const lgSampleCtx *c, int i) { (void)i; return c->euler_deg.z; }
static double a_p(const lgSampleCtx *c, int i) { (void)i; return c->rates_dps.x; }
static double a_q(const lgSampleCtx *c, int i) { (void)i; return c->rates_dps.y; }
static double a_r(const lgSampleCtx *c, int i) { (void)i; return c->rates_dps.z; }
static double a_pdot(const lgSampleCtx *c, int i) { (void)i; return c->sim->omega_dot_b.x * LG_DEG_PER_RAD; }
static double a_qdot(const lgSampleCtx *c, int i) { (void)i; return c->sim->omega_dot_b.y * LG_DEG_PER_RAD; }
static double a_rdot(const lgSampleCtx *c, int i) { (void)i; return c->sim->omega_dot_b.z * LG_DEG_PER_RAD; }
static double a_lift(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.lift_n; }
static double a_drag(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.drag_n; }
static double a_side(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.side_n; }
static double a_airspeed(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.airspeed_mps; }
static double a_alpha(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.alpha_deg; }
static double a_beta(const lgSampleCtx *c, int i) { (void)i; return c->sim->airframe_loads.beta_deg; }
/* deck */
static double d_heave(const lgSampleCtx *c, int i) { (void)i; return c->sim->deck_pose.heave_m; }
static double d_pitch(const lgSampleCtx *c, int i) { (void)i; return c->sim->deck_pose.pitch_deg; }
static double d_roll(const lgSampleCtx *c, int i) { (void)i; return c->sim->deck_pose.roll_deg; }
static double d_yaw(const lgSampleCtx *c, int i) { (void)i; return c->sim->deck_pose.yaw_deg; }
static double d_vs(const lgSampleCtx *c, int i) { (void)i; return c->deck_up_speed_mps; }
/* hook */
static double h_runout(const lgSampleCtx *c, int i) { (void)i; return c->sim->hook.engaged ? c->sim->hook.runout_m : 0.0; }
static double h_force(const lgSampleCtx *c, int i) { (void)i; return c->sim->hook.force_n; }
static double a_fix_x(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_force_b[0]; }
static double a_fix_y(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_force_b[1]; }
static double a_fix_z(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_force_b[2]; }
static double a_fix_l(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_moment_b[0]; }
static double a_fix_m(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_moment_b[1]; }
static double a_fix_n(const lgSampleCtx *c, int i) { (void)i; return c->sim->fixture_moment_b[2]; }
/* gear */
static double s_height(const lgSampleCtx *c, int i) { return NOW(c, i)->wheel_height_m; }
static double s_angle(const lgSampleCtx *c, int i) { return NOW(c, i)->strut_angle_deg; }
static double s_stroke(const lgSampleCtx *c, int i) { return NOW(c, i)->stroke_m; }
static double s_rate(const lgSampleCtx *c, int i) { return NOW(c, i)->stroke_rate_mps; }
static double s_oleo(const lgSampleCtx *c, int i) { return NOW(c, i)->oleo_force_n; }
static double s_bearing(const lgSampleCtx *c, int i) { return NOW(c, i)->bearing_force_n; }
static double s_bx(const lgSampleCtx *c, int i) { return NOW(c, i)->bearing_body_n[0]; }
static double s_by(const lgSampleCtx *c, int i) { return NOW(c, i)->bearing_body_n[1]; }
static double s_bz(const lgSampleCtx *c, int i) { return NOW(c, i)->bearing_body_n[2]; }
static double s_axle_drag(const lgSampleCtx *c, int i) { return NOW(c, i)->axle_drag_n; }
static double s_axle_side(const lgSampleCtx *c, int i) { return NOW(c, i)->axle_side_n; }
static double s_axle_fore(const lgSampleCtx *c, int i) { return NOW(c, i)->axle_fore_m; }
static double s_torque_link(const lgSampleCtx *c, int i) { return NOW(c, i)->torque_link_nm; }
static double s_stay(const lgSampleCtx *c, int i) { return NOW(c, i)->stay_force_n; }
static double s_fz(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_normal_n; }
static double s_fx(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_longitudinal_n; }
static double s_fy(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_lateral_n; }
static double s_defl(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_deflection_m > 0.0 ? NOW(c, i)->tyre_deflection_m : 0.0; }
static double s_slip(const lgSampleCtx *c, int i) { return NOW(c, i)->slip_ratio; }
static double s_slip_angle(const lgSampleCtx *c, int i) { return NOW(c, i)->slip_angle_deg; }
static double s_spin(const lgSampleCtx *c, int i) { return NOW(c, i)->wheel_speed_radps; }
static double s_act(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_force_n; }
static double s_act_len(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_length_m; }
static double s_brake(const lgSampleCtx *c, int i) { return c->sim->brakes.wheel[i].pressure_pa; }
static double s_jack_x(const lgSampleCtx *c, int i) { return NOW(c, i)->jack_extension_m; }
static double s_jack_ph(const lgSampleCtx *c, int i) { return NOW(c, i)->jack_head_pressure_pa; }
static double s_jack_pa(const lgSampleCtx *c, int i) { return NOW(c, i)->jack_annulus_pressure_pa; }
static double s_jack_valve(const lgSampleCtx *c, int i) { return (double)GEAR(c, i)->command.valve; }
static double s_lock_load(const lgSampleCtx *c, int i) { return NOW(c, i)->lock_load_n; }
static double s_lock_phase(const lgSampleCtx *c, int i) { return (double)NOW(c, i)->lock_phase; }
static double s_steer(const lgSampleCtx *c, int i) { return GEAR(c, i)->steer_angle_deg; }
static double s_aax(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_a_world_m[0]; }
static double s_aay(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_a_world_m[1]; }
static double s_aaz(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_a_world_m[2]; }
static double s_abx(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_b_world_m[0]; }
static double s_aby(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_b_world_m[1]; }
static double s_abz(const lgSampleCtx *c, int i) { return NOW(c, i)->actuator_b_world_m[2]; }
static double s_cx(const lgSampleCtx *c, int i) { return NOW(c, i)->contact_world_m[0]; }
static double s_cy(const lgSampleCtx *c, int i) { return NOW(c, i)->contact_world_m[1]; }
static double s_cz(const lgSampleCtx *c, int i) { return NOW(c, i)->contact_world_m[2]; }
static double s_twx(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_force_world_n[0]; }
static double s_twy(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_force_world_n[1]; }
static double s_twz(const lgSampleCtx *c, int i) { return NOW(c, i)->tyre_force_world_n[2]; }
/* body poses (states) */
/* the airframe's pose is that of its body axes: at the model's reference point */
static double b_pos(const lgSampleCtx *c, int i, int k)
{
    return i == 0 ? lg_v3_ode_index(c->x, k) : dBodyGetPosition(c->bodies[i])[k];
}
static double b_x(const lgSampleCtx *c, int i) { return b_pos(c, i, 0); }
static double b_y(const lgSampleCtx *c, int i) { return b_pos(c, i, 1); }
static double b_z(const lgSampleCtx *c, int i) { return b_pos(c, i, 2); }
static double b_qw(const lgSampleCtx *c, int i) { return dBodyGetQuaternion(c->bodies[i])[0]; }
static double b_qx(const lgSampleCtx *c, int i) { return dBodyGetQuaternion(c->bodies[i])[1]; }
static double b_qy(const lgSampleCtx *c, int i) { return dBodyGetQuaternion(c->bodies[i])[2]; }
static double b_qz(const lgSampleCtx *c, int i) { return dBodyGetQuaternion(c->bodies[i])[3]; }

static bool has_hook(const lgSim *sim, int i) { (void)i; return sim->def.arresting.present; }
static bool has_fixture(const lgSim *sim, int i) { (void)i; return sim->def.static_loads.enabled; }
static bool has_brake(const lgSim *sim, int i) { return sim->gears[i].def->brake.present; }
static bool has_swivel(const lgSim *sim, int i) { return sim->gears[i].swivel != 0; }
static bool has_stay(const lgSim *sim, int i) { return sim->gears[i].stay_airframe_joint != 0; }
static bool has_jack(const lgSim *sim, int i) { return sim->gears[i].def->actuator_law == lg_actuator_hydraulic; }
static bool has_lock(const lgSim *sim, int i) { return sim->gears[i].def->lock_present; }

static const lgChannelDef k_series[] = {
    {scope_run, "t_s", "s", "simulated time", g_t, NULL},
    {scope_airframe, "xe_m", "m", "CG position in earth axes, x along the runway", a_xe, NULL},
    {scope_airframe, "ye_m", "m", "CG position in earth axes, y right", a_ye, NULL},
    {scope_airframe, "ze_m", "m", "CG position in earth axes, z down", a_ze, NULL},
    {scope_airframe, "height_m", "m", "CG height above the earth plane z = 0 (+ up)", a_height, NULL},
    {scope_airframe, "vxe_mps", "m/s", "CG velocity in earth axes, x", a_vxe, NULL},
    {scope_airframe, "vye_mps", "m/s", "CG velocity in earth axes, y", a_vye, NULL},
    {scope_airframe, "vze_mps", "m/s", "CG velocity in earth axes, z (+ down)", a_vze, NULL},
    {scope_airframe, "u_mps", "m/s", "CG velocity in body axes, x forward", a_u, NULL},
    {scope_airframe, "v_mps", "m/s", "CG velocity in body axes, y right", a_v, NULL},
    {scope_airframe, "w_mps", "m/s", "CG velocity in body axes, z down", a_w, NULL},
    {scope_airframe, "ax_mps2", "m/s^2", "CG acceleration in body axes, x (over the last step)", a_ax, NULL},
    {scope_airframe, "ay_mps2", "m/s^2", "CG acceleration in body axes, y", a_ay, NULL},
    {scope_airframe, "az_mps2", "m/s^2", "CG acceleration in body axes, z", a_az, NULL},
    {scope_airframe, "roll_deg", "deg", "Euler 3-2-1 roll angle (+ right wing down)", a_roll, NULL},
    {scope_airframe, "pitch_deg", "deg", "Euler 3-2-1 pitch angle (+ nose up)", a_pitch, NULL},
    {scope_airframe, "yaw_deg", "deg", "Euler 3-2-1 yaw angle (+ nose right)", a_yaw, NULL},
    {scope_airframe, "p_dps", "deg/s", "body roll rate", a_p, NULL},
    {scope_airframe, "q_dps", "deg/s", "body pitch rate", a_q, NULL},
    {scope_airframe, "r_dps", "deg/s", "body yaw rate", a_r, NULL},
    {scope_airframe, "pdot_dps2", "deg/s^2", "roll acceleration (over the last step)", a_pdot, NULL},
    {scope_airframe, "qdot_dps2", "deg/s^2", "pitch acceleration", a_qdot, NULL},
    {scope_airframe, "rdot_dps2", "deg/s^2", "yaw acceleration", a_rdot, NULL},
    {scope_airframe, "airspeed_mps", "m/s", "CG speed relative to the air (ground velocity less the wind)", a_airspeed, NULL},
    {scope_airframe, "alpha_deg", "deg", "angle of attack of the relative wind, atan2(w, u) in air-relative body axes", a_alpha, NULL},
    {scope_airframe, "beta_deg", "deg", "sideslip angle, asin(v / airspeed) (+ wind from the right)", a_beta, NULL},
    {scope_airframe, "lift_n", "N", "lift: aerodynamic force perpendicular to the relative wind in the plane of symmetry (+ up in wind axes)", a_lift, NULL},
    {scope_airframe, "drag_n", "N", "drag: aerodynamic force against the relative wind", a_drag, NULL},
    {scope_airframe, "side_n", "N", "aerodynamic side force along the wind y axis (+ right)", a_side, NULL},
    {scope_airframe, "fixture_x_n", "N",
     "static case: the fixture's force on the airframe, body x (the load the ground reactions and load_factor_g leave "
     "unbalanced; 0 in equilibrium)", a_fix_x, has_fixture},
    {scope_airframe, "fixture_y_n", "N", "static case: the fixture's force on the airframe, body y", a_fix_y, has_fixture},
    {scope_airframe, "fixture_z_n", "N", "static case: the fixture's force on the airframe, body z", a_fix_z, has_fixture},
    {scope_airframe, "fixture_l_nm", "N m",
     "static case: the fixture's moment on the airframe about the CG, body x (what rotational inertia carries)",
     a_fix_l, has_fixture},
    {scope_airframe, "fixture_m_nm", "N m", "static case: the fixture's moment about the CG, body y", a_fix_m,
     has_fixture},
    {scope_airframe, "fixture_n_nm", "N m", "static case: the fixture's moment about the CG, body z", a_fix_n,
     has_fixture},
    {scope_deck, "heave_m", "m", "deck heave (+ up)", d_heave, NULL},
    {scope_deck, "pitch_deg", "deg", "deck pitch (+ bow up)", d_pitch, NULL},
    {scope_deck, "roll_deg", "deg", "deck roll (+ starboard down)", d_roll, NULL},
    {scope_deck, "yaw_deg", "deg", "deck yaw (+ bow to starboard)", d_yaw, NULL},
    {scope_deck, "vertical_speed_mps", "m/s", "vertical speed (+ up) of the deck point below the CG", d_vs, NULL},
    {scope_hook, "runout_m", "m", "arresting-wire pay-out since engagement", h_runout, has_hook},
    {scope_hook, "force_n", "N", "arresting force on the hook", h_force, has_hook},
    {scope_gear, "wheel_height_m", "m", "lowest point of the unloaded tyre above the surface", s_height, NULL},
    {scope_gear, "strut_angle_deg", "deg", "strut to airframe in the fold plane, 0 deployed, + folding", s_angle, NULL},
    {scope_gear, "stroke_m", "m", "oleo compression from full extension", s_stroke, NULL},
    {scope_gear, "stroke_rate_mps", "m/s", "oleo compression rate (+ compressing)", s_rate, NULL},
    {scope_gear, "oleo_force_n", "N", "oleo force (+ pushes the extension out)", s_oleo, NULL},
    {scope_gear, "bearing_force_n", "N", "strut-to-airframe hinge load magnitude (joint feedback of the last step)", s_bearing, NULL},
    {scope_gear, "bearing_x_n", "N", "that load on the airframe, body x", s_bx, NULL},
    {scope_gear, "bearing_y_n", "N", "that load on the airframe, body y", s_by, NULL},
    {scope_gear, "bearing_z_n", "N", "that load on the airframe, body z", s_bz, NULL},
    {scope_gear, "stay_force_n", "N", "side-stay load at its airframe ball joint (magnitude; joint feedback of the last step)",
     s_stay, has_stay},
    {scope_gear, "axle_drag_n", "N",
     "the wheel's load on its axle along its heading, parallel to the surface (- aft: spin-up drag, + spring-back); last step",
     s_axle_drag, NULL},
    {scope_gear, "axle_side_n", "N",
     "the wheel's load on its axle across its heading, parallel to the surface, + to the wheel's right; last step",
     s_axle_side, NULL},
    {scope_gear, "axle_fore_m", "m",
     "the axle's position along the airframe's x axis from its origin (+ forward): the leg's fore-aft bending moves "
     "it (gear walk)",
     s_axle_fore, NULL},
    {scope_gear, "torque_link_nm", "N m",
     "torsion about the strut axis that the torque link carries (the oleo's slider), on the sliding part, + about the "
     "slider axis; last step",
     s_torque_link, NULL},
    {scope_gear, "tyre_normal_n", "N", "tyre force normal to the surface", s_fz, NULL},
    {scope_gear, "tyre_longitudinal_n", "N", "tyre force along the wheel heading (+ forward)", s_fx, NULL},
    {scope_gear, "tyre_lateral_n", "N", "tyre force across the wheel (+ right)", s_fy, NULL},
    {scope_gear, "tyre_deflection_m", "m", "tyre radial deflection", s_defl, NULL},
    {scope_gear, "slip_ratio", "-", "longitudinal slip ratio (V - wR)/V (+ braking)", s_slip, NULL},
    {scope_gear, "slip_angle_deg", "deg", "tyre slip angle", s_slip_angle, NULL},
    {scope_gear, "wheel_speed_radps", "rad/s", "wheel spin relative to the axle (+ rolling forward)", s_spin, NULL},
    {scope_gear, "actuator_force_n", "N", "gear actuator force (+ pushes its ends apart)", s_act, NULL},
    {scope_gear, "actuator_length_m", "m", "distance between the actuator's ends", s_act_len, NULL},
    {scope_gear, "brake_pressure_pa", "Pa", "brake pressure after the hydraulic lag", s_brake, has_brake},
    {scope_gear, "steer_angle_deg", "deg", "swivel angle (+ wheel to the right)", s_steer, has_swivel},
    {scope_gear, "jack_extension_m", "m", "jack extension from fully retracted (0) to stroke_m", s_jack_x, has_jack},
    {scope_gear, "jack_head_pressure_pa", "Pa", "head-chamber (piston side) pressure, gauge", s_jack_ph, has_jack},
    {scope_gear, "jack_annulus_pressure_pa", "Pa", "annulus-chamber (rod side) pressure, gauge", s_jack_pa, has_jack},
    {scope_gear, "jack_valve", "-", "the jack's valve: 0 hold (closed), 1 extend (supply to the head), 2 retract (supply to the annulus)",
     s_jack_valve, has_jack},
    {scope_gear, "lock_load_n", "N", "load on the down-lock while locked: the knee's moment resisting a fold over the lock arm (> 0 tries to break it, < 0 presses the knee straight); 0 when not locked",
     s_lock_load, has_lock},
    {scope_gear, "lock_state", "-", "down-lock phase: 0 locked, 1 unlocking, 2 unlocked", s_lock_phase, has_lock},
};

static const lgChannelDef k_states[] = {
    {scope_run, "t_s", "s", "simulated time", g_t, NULL},
    {scope_body, "x_m", "m", "body origin (its CG; the airframe's: the model's reference point) in world axes, x", b_x, NULL},
    {scope_body, "y_m", "m", "body origin in world axes, y", b_y, NULL},
    {scope_body, "z_m", "m", "body origin in world axes, z (+ down)", b_z, NULL},
    {scope_body, "qw", "-", "body orientation quaternion (body -> world), w", b_qw, NULL},
    {scope_body, "qx", "-", "orientation quaternion, x", b_qx, NULL},
    {scope_body, "qy", "-", "orientation quaternion, y", b_qy, NULL},
    {scope_body, "qz", "-", "orientation quaternion, z", b_qz, NULL},
    {scope_gear, "actuator_a_x_m", "m", "actuator end on the airframe, world x", s_aax, NULL},
    {scope_gear, "actuator_a_y_m", "m", "actuator end on the airframe, world y", s_aay, NULL},
    {scope_gear, "actuator_a_z_m", "m", "actuator end on the airframe, world z", s_aaz, NULL},
    {scope_gear, "actuator_b_x_m", "m", "actuator end on the linkage, world x", s_abx, NULL},
    {scope_gear, "actuator_b_y_m", "m", "actuator end on the linkage, world y", s_aby, NULL},
    {scope_gear, "actuator_b_z_m", "m", "actuator end on the linkage, world z", s_abz, NULL},
    {scope_gear, "contact_x_m", "m", "tyre contact point, world x", s_cx, NULL},
    {scope_gear, "contact_y_m", "m", "tyre contact point, world y", s_cy, NULL},
    {scope_gear, "contact_z_m", "m", "tyre contact point, world z", s_cz, NULL},
    {scope_gear, "tyre_fx_n", "N", "tyre force on the wheel, world x", s_twx, NULL},
    {scope_gear, "tyre_fy_n", "N", "tyre force on the wheel, world y", s_twy, NULL},
    {scope_gear, "tyre_fz_n", "N", "tyre force on the wheel, world z", s_twz, NULL},
    {scope_gear, "stroke_m", "m", "oleo compression from full extension", s_stroke, NULL},
    {scope_gear, "strut_angle_deg", "deg", "strut to airframe, 0 deployed, + folding", s_angle, NULL},
    {scope_gear, "bearing_force_n", "N", "strut-to-airframe hinge load magnitude", s_bearing, NULL},
    {scope_gear, "lock_state", "-", "down-lock phase: 0 locked, 1 unlocking, 2 unlocked (frames colour the knee by it)",
     s_lock_phase, has_lock},
};

/* The bodies of the states set, in order: airframe, deck, each gear's parts. */
static int list_bodies(const lgSim *sim, dBodyID *bodies, char names[][LG_NAME_MAX + 16])
{
    int n = 0;
    bodies[n] = sim->airframe;
    if (names)
        snprintf(names[n], sizeof names[0], "airframe");
    n++;
    bodies[n] = sim->deck; /* the landing surface's pose: it moves on a ship */
    if (names)
        snprintf(names[n], sizeof names[0], "deck");
    n++;
    for (int i = 0; i < sim->gear_count; i++) {
        const char *parts[LG_GEAR_BODY_MAX];
        int count = lg_gear_bodies(&sim->gears[i], bodies + n, parts);
        for (int k = 0; k < count; k++, n++)
            if (names)
                snprintf(names[n], sizeof names[0], "%s.%s", sim->gears[i].def->name, parts[k]);
    }
    return n;
}

static const char *scope_prefix(const lgSim *sim, lgScope scope, int index, const char body_names[][LG_NAME_MAX + 16])
{
    switch (scope) {
    case scope_airframe: return "airframe";
    case scope_deck: return "deck";
    case scope_hook: return "hook";
    case scope_gear: return sim->gears[index].def->name;
    case scope_body: return body_names[index];
    case scope_run: break;
    }
    return NULL;
}

/* Expand one table into rows; with rows NULL only count. Gear channels of
 * the series go gear by gear; in the states set bodies first, then gears. */
static int expand(const lgSim *sim, const lgChannelDef *defs, int def_count, lgChannelRow *rows)
{
    char body_names[LG_GEAR_BODY_MAX * LG_MAX_GEARS + 2][LG_NAME_MAX + 16];
    dBodyID bodies[LG_GEAR_BODY_MAX * LG_MAX_GEARS + 2];
    int body_count = list_bodies(sim, bodies, body_names);
    int n = 0;
    const lgScope order[] = {scope_run, scope_airframe, scope_deck, scope_hook, scope_body, scope_gear};
    for (size_t o = 0; o < sizeof order / sizeof order[0]; o++) {
        lgScope scope = order[o];
        int instances = scope == scope_gear ? sim->gear_count : scope == scope_body ? body_count : 1;
        for (int index = 0; index < instances; index++) {
            for (int k = 0; k < def_count; k++) {
                const lgChannelDef *d = &defs[k];
                if (d->scope != scope || (d->present && !d->present(sim, index)))
                    continue;
                if (rows) {
                    lgChannelRow *r = &rows[n];
                    const char *prefix = scope_prefix(sim, scope, index, (const char(*)[LG_NAME_MAX + 16])body_names);
                    if (prefix)
                        snprintf(r->name, sizeof r->name, "%.79s.%.30s", prefix, d->name);
                    else
                        snprintf(r->name, sizeof r->name, "%s", d->name);
                    r->unit = d->unit;
                    r->meaning = d->meaning;
                    r->get = d->get;
                    r->index = index;
                }
                n++;
            }
        }
    }
    return n;
}

int lg_channels_init(lgSim *sim)
{
    const lgChannelDef *defs[LG_CHANNEL_SETS] = {k_series, k_states};
    const int counts[LG_CHANNEL_SETS] = {(int)(sizeof k_series / sizeof k_series[0]),
                                         (int)(sizeof k_states / sizeof k_states[0])};
    int most = 0;
    for (int s = 0; s < LG_CHANNEL_SETS; s++) {
        int n = expand(sim, defs[s], counts[s], NULL);
        sim->channels[s] = calloc((size_t)n, sizeof(lgChannelRow));
        if (!sim->channels[s])
            return -1;
        sim->channel_count[s] = expand(sim, defs[s], counts[s], sim->channels[s]);
        if (n > most)
            most = n;
    }
    sim->sample_values = calloc((size_t)most, sizeof(double));
    return sim->sample_values ? 0 : -1;
}

void lg_channels_free(lgSim *sim)
{
    for (int s = 0; s < LG_CHANNEL_SETS; s++) {
        free(sim->channels[s]);
        sim->channels[s] = NULL;
    }
    free(sim->sample_values);
    sim->sample_values = NULL;
}

void lg_channels_fill(const lgSim *sim, lgChannelSet set, double *values)
{
    lgSampleCtx c = {.sim = sim};
    dBodyID af = sim->airframe;
    c.x = lg_airframe_origin_world(sim);
    c.v = lg_airframe_origin_velocity(sim);
    c.v_body = lg_world_to_body_dir(af, c.v);
    c.rates_dps = lg_v3_scale(lg_world_to_body_dir(af, lg_v3_ode(dBodyGetAngularVel(af))), LG_DEG_PER_RAD);
    double roll, pitch, yaw;
    lg_body_euler(af, &roll, &pitch, &yaw);
    c.euler_deg = lg_v3_scale(lg_v3(roll, pitch, yaw), LG_DEG_PER_RAD);
    lgVec3 x_deck = lg_world_to_deck_point(sim, c.x);
    lgVec3 below = lg_body_point_world(sim->deck, lg_v3(x_deck.x, x_deck.y, 0.0));
    c.deck_up_speed_mps = -lg_point_velocity(sim->deck, below).z;
    if (set == LG_STATES)
        list_bodies(sim, c.bodies, NULL);
    const lgChannelRow *rows = sim->channels[set];
    for (int k = 0; k < sim->channel_count[set]; k++)
        values[k] = rows[k].get(&c, rows[k].index);
}

/* ---- public API ---- */

int lg_sim_channel_count(const lgSim *sim, lgChannelSet set) { return sim->channel_count[set]; }

void lg_sim_channel_info(const lgSim *sim, lgChannelSet set, int index, lgChannelInfo *out)
{
    const lgChannelRow *r = &sim->channels[set][index];
    *out = (lgChannelInfo){r->name, r->unit, r->meaning};
}

int lg_sim_channel_find(const lgSim *sim, lgChannelSet set, const char *name)
{
    for (int k = 0; k < sim->channel_count[set]; k++)
        if (strcmp(sim->channels[set][k].name, name) == 0)
            return k;
    return -1;
}

void lg_sim_channel_values(const lgSim *sim, lgChannelSet set, double *values) { lg_channels_fill(sim, set, values); }

const char *lg_channel_unit(const char *name)
{
    const char *dot = strrchr(name, '.');
    const char *leaf = dot ? dot + 1 : name;
    const struct { const lgChannelDef *defs; size_t n; } sets[] = {
        {k_series, sizeof k_series / sizeof k_series[0]}, {k_states, sizeof k_states / sizeof k_states[0]}};
    for (size_t s = 0; s < 2; s++)
        for (size_t k = 0; k < sets[s].n; k++)
            if (strcmp(sets[s].defs[k].name, leaf) == 0 && (sets[s].defs[k].scope == scope_run) == !dot)
                return sets[s].defs[k].unit;
    return NULL;
}

/* ---- the reference of the generic tables ---- */

static void reference_table(FILE *to, const lgChannelDef *defs, int count)
{
    fprintf(to, "| channel | unit | meaning |\n|---|---|---|\n");
    static const char *const prefix[] = {"", "airframe.", "deck.", "hook.", "<gear>.", "<body>."};
    for (int k = 0; k < count; k++) {
        const lgChannelDef *d = &defs[k];
        const char *when = d->present == has_hook     ? " (with an arresting gear)"
                           : d->present == has_brake  ? " (gears with a brake)"
                           : d->present == has_swivel ? " (gears with a swivel)"
                           : d->present == has_stay   ? " (four-bar gears)"
                           : d->present == has_jack   ? " (gears with actuator.law = hydraulic)"
                           : d->present == has_lock   ? " (gears with a side_stay.lock)"
                                                      : "";
        fprintf(to, "| `%s%s` | %s | %s%s |\n", prefix[d->scope], d->name, d->unit, d->meaning, when);
    }
}

void lg_channels_reference_markdown(FILE *to)
{
    fprintf(to, "## timeseries.csv\n\nOne row per output interval (`output_interval_s`, or `lgsim run "
                "--series-interval S`, rounded to whole steps) and one at the end; the columns in this order, the "
                "per-gear ones for each gear in the model's order.\n\n");
    reference_table(to, k_series, (int)(sizeof k_series / sizeof k_series[0]));
    fprintf(to, "\n## states.csv\n\nThe poses the renderer draws, one row per 1/60 s (or per frame at a higher "
                "`--fps`), rounded to a whole number of timeseries rows (every states row is also a timeseries "
                "row), and one at the end. Bodies: `airframe`, `deck`, then each gear's `strut`, `extension`, "
                "`fork` (steerable gears), `wheel`, `stay_lower` and `stay_upper` (four-bar gears) as "
                "`<gear>.<part>`.\n\n");
    reference_table(to, k_states, (int)(sizeof k_states / sizeof k_states[0]));
}
