/* lg_elements.c - the force elements: ODE plumbing around the pure laws in
 * src/laws/. Each reads the gear's sensors (updated just before), evaluates
 * its law and adds equal and opposite forces to the bodies it joins. */
#include <math.h>
#include <string.h>

#include "laws/lg_aero.h"
#include "laws/lg_arrest.h"
#include "laws/lg_brake.h"
#include "laws/lg_oleo.h"
#include "laws/lg_schedule.h"
#include "laws/lg_tyre.h"
#include "laws/lg_tyre_limits.h"
#include "sim/lg_sim_internal.h"

static void add_force_at(dBodyID body, lgVec3 f, lgVec3 p)
{
    dBodyAddForceAtPos(body, f.x, f.y, f.z, p.x, p.y, p.z);
}

/* Oleo: along the strut between the strut and its sprung extension. */
static void oleo_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    lgOleoDef oleo = gear->def->oleo;
    if (sim->def.static_loads.enabled)
        oleo.seal_friction_n = 0.0; /* a static case: the gas spring's solution (friction would hold it anywhere
                                     * in its band, and its smoothing creeps there over seconds) */
    lgOleoForce f = lg_oleo_force(&oleo, gear->now.stroke_m, gear->now.stroke_rate_mps);
    if (sim->def.static_loads.enabled) {
        /* a static case asks for the settled state, which no damping changes: a critical linear damper on
         * the unsprung mass settles it in a fraction of a second (a polytropic oleo's orifice damps too
         * little near rest) */
        double k = lg_oleo_stiffness_npm(&oleo, gear->now.stroke_m);
        f.total_n += 2.0 * sqrt(fmax(k, 0.0) * gear->unsprung_mass_kg) * gear->now.stroke_rate_mps;
    }
    lgVec3 dir = lg_body_to_world_dir(gear->strut, gear->strut_dir_b);
    gear->now.oleo_force_n = f.total_n;
    if (gear->stroke_held) /* held at a stroke (a static case): the oleo carries the law's force and the hold's */
        gear->now.oleo_force_n += lg_v3_dot(lg_v3_ode(gear->slider_feedback.f1), dir);
    lgVec3 axle = lg_v3_ode(dBodyGetPosition(gear->wheel));
    lgVec3 push = lg_v3_scale(dir, f.total_n); /* + pushes the extension out of the strut */
    add_force_at(gear->extension, push, axle);
    add_force_at(gear->strut, lg_v3_scale(push, -1.0), axle);
}

/* The strut's bending out of its fold plane: a rotational spring-damper
 * about the strut joint's second axis, applied explicitly. It is soft (the
 * gear swings on it at a few tens of hertz), so the explicit law is stable
 * at the scenarios' steps (the step limit includes it), and it keeps the
 * spring-back oscillation's damping its own: an implicit spring would add
 * backward Euler's numerical damping of about omega h / 2 to it. */
static void bending_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    const lgGearDef *g = gear->def;
    double angle = dJointGetUniversalAngle2(gear->strut_hinge), rate = dJointGetUniversalAngle2Rate(gear->strut_hinge);
    double moment = -(g->strut_bending_stiffness_nmprad * angle + g->strut_bending_damping_nmsprad * rate);
    dJointAddUniversalTorques(gear->strut_hinge, 0.0, moment);
}

/* The wheel's gyroscopic torque -w x (I w), explicit, when ODE's own
 * gyroscopic step is off for the wheels (solver.wheel_gyroscopic_implicit
 * = false). Off, ODE drops the term altogether: a wheel turned about a
 * diameter while it spins then reacts only I_d Omega of the precession's
 * I_p Omega (its axle's constraint turns the spin; the term's I_p - I_d
 * part is missing), half of it for a disc (tests/test_gyroscopic.c). The
 * term is skew (it does no work), but taken at the step's start it lags
 * the motion by half a step, which on a yawing wheel asks (I_p - I_d)
 * Omega^2 p h / 2 of a swivel turning at p, a damping of its yaw
 * (tests/test_gyroscopic.c); so w is taken at the step's middle,
 * extrapolated from the step before (w_n + (w_n - w_n-1) / 2), and the lag
 * is second order. */
void lg_gyroscopic_add(lgGyroscopicElement *ge, dBodyID body)
{
    lgVec3 w = lg_v3_ode(dBodyGetAngularVel(body));
    lgVec3 mid = ge->has_last ? lg_v3_add(w, lg_v3_scale(lg_v3_sub(w, ge->last_w_radps), 0.5)) : w;
    ge->last_w_radps = w, ge->has_last = true;
    lgVec3 torque = lg_gyroscopic_torque(body, mid);
    dBodyAddTorque(body, torque.x, torque.y, torque.z);
}

static void gyroscopic_apply(lgElement *e, lgSim *sim)
{
    lg_gyroscopic_add((lgGyroscopicElement *)e, sim->gears[e->gear_index].wheel);
}

lgVec3 lg_gyroscopic_torque(dBodyID body, lgVec3 w)
{
    dMass m;
    dBodyGetMass(body, &m);
    lgVec3 wb = lg_world_to_body_dir(body, w); /* I w in the body's axes, back to the world's */
    double wa[3] = {wb.x, wb.y, wb.z}, hb[3];
    for (int i = 0; i < 3; i++)
        hb[i] = m.I[4 * i] * wa[0] + m.I[4 * i + 1] * wa[1] + m.I[4 * i + 2] * wa[2];
    lgVec3 h = lg_body_to_world_dir(body, lg_v3(hb[0], hb[1], hb[2]));
    return lg_v3_scale(lg_v3_cross(w, h), -1.0);
}

/* A single-bar gear's deployed stop at the strut hinge: a one-sided
 * rotational spring-damper, applied explicitly (stable at the scenarios'
 * steps: the step limit includes it), pushing the strut back toward its
 * fold when it swings past deployed; it never pulls. */
static void deployed_stop_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    const lgGearDef *g = gear->def;
    double fold, rate;
    if (gear->strut_universal) { /* angle 1 is the airframe's about the fold axis relative to the strut */
        fold = -dJointGetUniversalAngle1(gear->strut_hinge);
        rate = -dJointGetUniversalAngle1Rate(gear->strut_hinge);
    } else {
        fold = dJointGetHingeAngle(gear->strut_hinge);
        rate = dJointGetHingeAngleRate(gear->strut_hinge);
    }
    if (fold >= 0.0)
        return;
    /* the damper semi-implicit: linearised backward Euler on the gear's
     * rotation about the hinge (I its inertia there as point masses, a lower
     * bound) gives c / (1 + c h / I), stable at any step and c itself when
     * c h << I; explicit, a stop with c h / I > 2 (the fighter's 3e5 N m s/rad
     * on a nose whose oleo has closed) chatters at the step rate */
    double c = g->deployed_stop_damping_nmsprad;
    if (c > 0.0)
        c /= 1.0 + c * sim->def.dt_s / lg_gear_inertia_about_hinge_kgm2(gear, 0.0);
    double moment = fmax(0.0, -g->deployed_stop_stiffness_nmprad * fold - c * rate);
    if (gear->strut_universal)
        dJointAddUniversalTorques(gear->strut_hinge, -moment, 0.0); /* -moment on the airframe, +moment on the strut */
    else
        dJointAddHingeTorque(gear->strut_hinge, moment); /* + fold on the strut (body 1) */
}

/* Surface friction at a deck-axes position: the runway patch there, if any. */
static double surface_friction_at(const lgSim *sim, double x_deck_m)
{
    for (int i = 0; i < sim->def.patch_count; i++) {
        const lgPatchDef *p = &sim->def.patches[i];
        if (x_deck_m >= p->start_x_m && x_deck_m < p->end_x_m)
            return p->friction;
    }
    return sim->def.environment.surface_friction;
}

/* The tyre's contact with the surface: the deck plane (through the deck
 * body's origin, normal its -z axis). Returns the radial deflection and
 * fills the contact point and upward normal. */
static double plane_contact(lgVec3 origin, lgVec3 plane_up, lgVec3 centre, lgVec3 axle, double radius_m, lgVec3 *contact,
                            lgVec3 *up)
{
    *up = plane_up;
    lgVec3 down = lg_v3_scale(*up, -1.0);
    lgVec3 radial = lg_v3_sub(down, lg_v3_scale(axle, lg_v3_dot(down, axle)));
    double cos_camber = lg_v3_len(radial);
    radial = lg_v3_unit(radial);
    double centre_height = lg_v3_dot(lg_v3_sub(centre, origin), *up);
    double radial_distance = cos_camber > 1e-6 ? centre_height / cos_camber : INFINITY;
    *contact = lg_v3_add(centre, lg_v3_scale(radial, radial_distance));
    return radius_m - radial_distance;
}

/* Runway obstacles (libccd MPR on convex shapes, in deck axes): where one
 * penetrates the tyre deeper than the plane does, it is the contact, and
 * its normal the direction of the tyre's normal force. */
static void obstacle_contact(const lgSim *sim, lgVec3 centre, lgVec3 axle, const lgTyreDef *tyre, double *deflection,
                             lgVec3 *contact, lgVec3 *up)
{
    if (sim->obstacle_count == 0)
        return;
    lgVec3 c_deck = lg_world_to_deck_point(sim, centre);
    lgVec3 a_deck = lg_world_to_body_dir(sim->deck, axle);
    lgWheelShape wheel = {{c_deck.x, c_deck.y, c_deck.z}, {a_deck.x, a_deck.y, a_deck.z}, tyre->radius_m, tyre->width_m};
    for (int i = 0; i < sim->obstacle_count; i++) {
        lgObstacleContact hit;
        if (!lg_obstacle_contact(&sim->obstacles[i], &wheel, &hit) || hit.depth_m <= *deflection)
            continue;
        *deflection = hit.depth_m;
        *contact = lg_body_point_world(sim->deck, lg_v3_from(hit.point_m));
        *up = lg_body_to_world_dir(sim->deck, lg_v3_from(hit.normal));
    }
}


/* Tyre: forces from the contact-point kinematics relative to the surface. */
static void tyre_apply(lgElement *e, lgSim *sim)
{
    lgTyreElement *te = (lgTyreElement *)e;
    lgGear *gear = &sim->gears[e->gear_index];
    const lgTyreDef *tyre = &gear->def->tyre;
    lgGearSensors *now = &gear->now;
    lgVec3 centre = lg_v3_ode(dBodyGetPosition(gear->wheel));
    dVector3 axis_raw;
    dJointGetHingeAxis(gear->axle, axis_raw);
    lgVec3 axle = lg_v3_unit(lg_v3_ode(axis_raw));
    lgVec3 contact, up;
    /* the surface: the scenario's deck plane, or the host's surface under this wheel */
    lgVec3 surface_point = lg_v3_ode(dBodyGetPosition(sim->deck)), surface_up = sim->surface_up_w;
    lgVec3 host_surface_velocity = lg_v3(0, 0, 0);
    double host_friction = 0.0;
    bool host_surface = sim->surface_fn != NULL;
    double deflection = -1.0;
    if (!host_surface || lg_host_surface_at(sim, e->gear_index, centre, &surface_point, &surface_up, &host_friction,
                                            &host_surface_velocity))
        deflection = plane_contact(surface_point, surface_up, centre, axle, tyre->radius_m, &contact, &up);
    else
        contact = centre, up = surface_up; /* no surface under the wheel */
    obstacle_contact(sim, centre, axle, tyre, &deflection, &contact, &up);
    now->tyre_deflection_m = deflection;
    now->tyre_normal_n = now->tyre_longitudinal_n = now->tyre_lateral_n = 0.0;
    now->slip_ratio = now->slip_angle_deg = 0.0;
    now->tyre_force_world_n[0] = now->tyre_force_world_n[1] = now->tyre_force_world_n[2] = 0.0;
    te->kinematic_slip = 0.0;
    if (deflection <= 0.0) {
        te->lateral_force_n = te->longitudinal_deflection_m = 0.0;
        return;
    }

    lgVec3 heading = lg_v3_unit(lg_v3_cross(up, axle));
    lgVec3 right = lg_v3_cross(heading, up);
    /* velocity of the contact point relative to the surface there: the
     * point as a point of the non-spinning axle carrier (so the rotation of
     * the gear and airframe, e.g. roll rate x the height of the axle above
     * the roll axis, enters the lateral slip), less the deck's velocity at
     * that point; the wheel's own spin enters the slip ratio */
    lgVec3 v = lg_v3_sub(lg_point_velocity(gear->axle_carrier, contact),
                         host_surface ? host_surface_velocity : lg_point_velocity(sim->deck, contact));
    lgVec3 contact_deck = lg_world_to_body_dir(sim->deck, lg_v3_sub(contact, lg_v3_ode(dBodyGetPosition(sim->deck))));
    lgTyreInput in = {
        .deflection_m = deflection,
        .deflection_rate_mps = -lg_v3_dot(v, up),
        .forward_speed_mps = lg_v3_dot(v, heading),
        .lateral_speed_mps = lg_v3_dot(v, right),
        .spin_radps = now->wheel_speed_radps,
        .friction = host_surface ? host_friction : surface_friction_at(sim, contact_deck.x),
    };
    lgTyreOutput out = lg_tyre_forces(tyre, &in); /* normal force, slip, rolling resistance */
    /* bottoming: beyond its bottoming deflection the rim bears through the tyre */
    lgTyreLimitsDef limits = lg_tyre_limits_from(tyre);
    lgTyreBottoming rim = lg_tyre_bottoming(&limits, out.normal_n, deflection, in.deflection_rate_mps);
    out.normal_n = rim.normal_n;
    if (rim.bottomed)
        gear->results.bottomed = true;
    if (out.normal_n <= 0.0) {
        te->lateral_force_n = te->longitudinal_deflection_m = 0.0;
        return;
    }
    /* longitudinal: transient slip; semi-implicit in the wheel's spin
     * (linearised backward Euler on I w' = -R Fx), stable at any step */
    double dfx_dspin;
    double fx = lg_tyre_longitudinal_step(tyre, &te->longitudinal_deflection_m, out.normal_n, in.friction,
                                          in.forward_speed_mps, in.spin_radps, sim->def.dt_s, &dfx_dspin);
    double arm = tyre->radius_m - deflection;
    double k = dfx_dspin > 0.0 ? dfx_dspin : 0.0;
    fx /= 1.0 + k * arm * sim->def.dt_s / gear->def->wheel.spin_inertia_kgm2;
    double relax_m = lg_tyre_relaxation_length_m(&limits, tyre, deflection);
    /* the state is the force: the patch's stiffness k = cornering N / L changes
     * with the load, and a deflection held while k changes would pump the
     * force (a parked aircraft would creep); the deflection is -F / k now */
    double k_lat = tyre->cornering_per_rad * out.normal_n / relax_m;
    double y = -te->lateral_force_n / k_lat;
    double fy = lg_tyre_lateral_step(tyre, &y, out.normal_n, relax_m, in.forward_speed_mps,
                                     in.lateral_speed_mps, lg_tyre_lateral_limit_n(in.friction, out.normal_n, fx),
                                     sim->def.dt_s);
    te->lateral_force_n = fy;
    /* the aligning moment: F_y acts the pneumatic trail behind the contact centre */
    double aligning_nm = lg_tyre_aligning_moment_nm(tyre, deflection, fy);
    if (aligning_nm != 0.0) {
        lgVec3 mz = lg_v3_scale(up, aligning_nm);
        dBodyAddTorque(gear->wheel, mz.x, mz.y, mz.z);
    }
    lgVec3 force = lg_v3_add(lg_v3_scale(up, out.normal_n),
                             lg_v3_add(lg_v3_scale(heading, fx), lg_v3_scale(right, fy)));
    add_force_at(gear->wheel, force, contact);
    /* rolling resistance: a moment on the wheel about its axle, reacted by the axle */
    lgVec3 moment = lg_v3_scale(axle, -out.rolling_moment_nm); /* + spin is about -axle */
    dBodyAddTorque(gear->wheel, moment.x, moment.y, moment.z);
    dBodyAddTorque(gear->axle_carrier, -moment.x, -moment.y, -moment.z);

    now->tyre_normal_n = out.normal_n;
    now->tyre_longitudinal_n = fx;
    now->tyre_lateral_n = fy;
    now->slip_ratio = out.slip_ratio;
    te->kinematic_slip = out.slip_ratio;
    now->slip_angle_deg = out.slip_angle_rad * 180.0 / M_PI;
    now->contact_world_m[0] = contact.x, now->contact_world_m[1] = contact.y, now->contact_world_m[2] = contact.z;
    now->tyre_force_world_n[0] = force.x, now->tyre_force_world_n[1] = force.y, now->tyre_force_world_n[2] = force.z;
}

/* The actuator's ends in world axes, its length and its rate of lengthening. */
static double actuator_line(const lgSim *sim, const lgGear *gear, lgVec3 *a, lgVec3 *b, double *rate_mps)
{
    *a = lg_airframe_point_world(sim, gear->actuator_airframe_b);
    *b = lg_body_point_world(gear->actuator_body, gear->actuator_local);
    lgVec3 ab = lg_v3_sub(*b, *a);
    double len = lg_v3_len(ab);
    if (rate_mps)
        *rate_mps = lg_v3_dot(lg_v3_sub(lg_point_velocity(gear->actuator_body, *b), lg_point_velocity(sim->airframe, *a)),
                              lg_v3_scale(ab, 1.0 / len));
    return len;
}

/* Smallest step damping handed to the implicit row (its CFM is 1 / c). */
static const double k_min_step_damping_nspm = 1.0;

/* Actuator: a force along the line between its two ends, > 0 pushing them
 * apart. Constant law: force_n. Hydraulic law: the jack at extension
 * x = length - retracted length under the gear's valve command; the law's
 * end-of-step force for the rate held over the step, F1(v0), linearised as
 * F1(v0) - c (v1 - v0) (c = its step damping), is applied as the explicit
 * force F1(v0) + c v0 and an implicit damper c on the rate v1 (the DBall
 * row jack_damper, CFM = 1 / c): backward Euler for the column spring and
 * the orifices, stable at any step. Backward Euler damps a mode of
 * frequency w by about w dt / 2 of critical (3 % for the 10 Hz ringing of
 * a held HL-20 jack at 1 ms); a trapped column has next to no damping of
 * its own, so its ringing dies out faster at larger steps. */
static void actuator_apply(lgElement *e, lgSim *sim)
{
    lgActuatorElement *ae = (lgActuatorElement *)e;
    lgGear *gear = &sim->gears[e->gear_index];
    const lgGearDef *def = gear->def;
    lgVec3 a, b;
    double rate;
    double len = actuator_line(sim, gear, &a, &b, &rate);
    double force = gear->command.actuator_force_n, applied = force; /* force_n, or as commanded */
    if (def->actuator_law == lg_actuator_hydraulic) {
        double x = len - gear->jack_retracted_length_m;
        lgJackState trial = ae->jack;
        lgJackOutput out = lg_jack_step(&gear->jack, &trial, gear->command.valve, x, rate, sim->def.dt_s);
        double c = fmax(out.step_damping_nspm, k_min_step_damping_nspm);
        force = out.force_n;
        applied = out.force_n + c * rate;
        dJointSetDBallParam(gear->jack_damper, dParamCFM, 1.0 / c);
        ae->step_length_m = len;
        ae->step_extension_m = x;
        ae->step_valve = gear->command.valve;
        gear->now.jack_extension_m = x;
        gear->now.jack_rate_mps = rate;
        gear->now.jack_head_pressure_pa = ae->jack.head_pressure_pa;
        gear->now.jack_annulus_pressure_pa = ae->jack.annulus_pressure_pa;
    }
    lgVec3 f = lg_v3_scale(lg_v3_sub(b, a), applied / len); /* > 0 pushes the ends apart */
    add_force_at(gear->actuator_body, f, b);
    add_force_at(sim->airframe, lg_v3_scale(f, -1.0), a);
    gear->now.actuator_force_n = force;
    gear->now.actuator_length_m = len;
    gear->now.actuator_a_world_m[0] = a.x, gear->now.actuator_a_world_m[1] = a.y, gear->now.actuator_a_world_m[2] = a.z;
    gear->now.actuator_b_world_m[0] = b.x, gear->now.actuator_b_world_m[1] = b.y, gear->now.actuator_b_world_m[2] = b.z;
}

/* The lift law of environment.lift without aero data: fraction x weight
 * (FAR 25.473), optionally fading as (V/Vref)^2 and linear in the angle of
 * attack below the reference (derotation after touchdown unloads the wing),
 * never above fraction x weight. v_body: the velocity it acts on, body axes. */
static double fraction_lift_n(const lgSim *sim, lgVec3 v_body)
{
    const lgEnvironmentDef *env = &sim->def.environment;
    double lift = env->lift_fraction * sim->total_mass_kg * env->gravity_mps2;
    if (env->lift_constant)
        return lift;
    if (env->lift_reference_speed_mps > 0.0) {
        double ratio = lg_v3_len(v_body) / env->lift_reference_speed_mps;
        lift *= fmin(ratio * ratio, 1.0);
    }
    double alpha_span = env->lift_reference_alpha_deg - env->lift_zero_alpha_deg;
    if (fabs(alpha_span) > 1e-9) {
        double alpha_deg = atan2(v_body.z, fmax(v_body.x, 1e-3)) * 180.0 / M_PI;
        lift *= fmin(fmax((alpha_deg - env->lift_zero_alpha_deg) / alpha_span, 0.0), 1.0);
    }
    return lift;
}

/* Drop test: the carriage carries the wing lift of FAR 25.723 / 23.725 as a
 * force along the surface normal, on its ground velocity; no aerodynamics
 * on a carriage. */
static lgVec3 carriage_lift(lgSim *sim, lgVec3 v)
{
    double lift = fraction_lift_n(sim, lg_world_to_body_dir(sim->airframe, v));
    sim->airframe_loads.lift_n = lift;
    return lg_v3_scale(sim->surface_up_w, lift);
}

/* A model without aerodynamic data: the lift law above and the drag
 * 1/2 rho V^2 CdS, on the air-relative velocity, in wind axes (lg_aero.h):
 * drag along -x_w, lift along -z_w = (sin a, 0, -cos a) in body axes,
 * perpendicular to the relative wind in the plane of symmetry, so it turns
 * with the airframe's roll and pitch. Returns the body-axis force. */
static lgVec3 fraction_aero(lgSim *sim, lgVec3 air_b, double airspeed, double alpha)
{
    lgAirframeLoads *loads = &sim->airframe_loads;
    double lift = fraction_lift_n(sim, air_b);
    /* without an airspeed the wind axes are undefined: the lift along body -z */
    lgVec3 f = lg_v3(lift * sin(alpha), 0.0, -lift * cos(alpha));
    double cds = sim->def.model.airframe.drag_area_m2;
    double drag = 0.0;
    if (airspeed > LG_AERO_MIN_SPEED_MPS) {
        drag = 0.5 * sim->def.environment.air_density_kgpm3 * airspeed * airspeed * cds;
        f = lg_v3_sub(f, lg_v3_scale(air_b, drag / airspeed));
    }
    loads->lift_n = lift;
    loads->drag_n = drag;
    loads->side_n = 0.0;
    return f;
}

/* Airframe: aerodynamics on the velocity relative to the air (the CG's
 * ground velocity less the wind, in body axes): the model's aero data
 * (lg_aero.h: wind-axis lift, drag, side force and the moment derivatives,
 * the lift scaled at build to fraction x weight at the reference state), or
 * the fraction law above; then the roll-gust moment pulse and a host's
 * wrench. */

/* After the step: the chamber pressures advanced over it with the step's
 * own rate (length change over dt, so the chambers' volumes follow the
 * rod), at the extension and valve the step started with. */
static void actuator_commit(lgElement *e, lgSim *sim)
{
    lgActuatorElement *ae = (lgActuatorElement *)e;
    lgGear *gear = &sim->gears[e->gear_index];
    const lgGearDef *def = gear->def;
    if (def->actuator_law != lg_actuator_hydraulic)
        return;
    lgVec3 a, b;
    double dt = sim->def.dt_s;
    double len = actuator_line(sim, gear, &a, &b, NULL);
    lgJackOutput out =
        lg_jack_step(&gear->jack, &ae->jack, ae->step_valve, ae->step_extension_m, (len - ae->step_length_m) / dt, dt);
    ae->relieved = out.head_relieved || out.annulus_relieved;
}

/* The down-lock, after each step: the load it saw over the step is the
 * knee hinge's constraint moment about the knee axis (joint feedback on
 * the upper link, body 1: the couple t1 - (anchor - cg1) x f1), taken + in
 * the straightening sense: the moment with which the knee resists being
 * folded (a load folding the knee breaks the lock; one pressing it straight
 * only loads the stop), over the lock arm. The phase the law returns holds
 * the knee both ways (locked) or one way (the deployed stop) for the next
 * step. */
static void lock_commit(lgElement *e, lgSim *sim)
{
    lgLockElement *le = (lgLockElement *)e;
    lgGear *gear = &sim->gears[e->gear_index];
    const lgGearDef *def = gear->def;
    const dJointFeedback *fb = &gear->knee_feedback;
    dVector3 anchor_raw, axis_raw;
    dJointGetHingeAnchor(gear->knee_hinge, anchor_raw);
    dJointGetHingeAxis(gear->knee_hinge, axis_raw);
    lgVec3 arm = lg_v3_sub(lg_v3_ode(anchor_raw), lg_v3_ode(dBodyGetPosition(gear->stay_upper)));
    lgVec3 couple = lg_v3_sub(lg_v3_ode(fb->t1), lg_v3_cross(arm, lg_v3_ode(fb->f1)));
    double resisting_fold_nm = gear->knee_straighten_sign * lg_v3_dot(couple, lg_v3_unit(lg_v3_ode(axis_raw)));
    double straightness_rad = gear->knee_straighten_sign * dJointGetHingeAngle(gear->knee_hinge);
    lgLockInput in = {
        .load_n = resisting_fold_nm / def->lock_arm_m,
        .unlock_command = gear->command.unlock,
        .in_locked_position = straightness_rad >= -LG_LOCK_ENGAGE_DEG * M_PI / 180.0,
    };
    /* the step just taken started at t - dt */
    double t_state = sim->t_s - sim->def.dt_s;
    lgLockOutput out = lg_lock_step(&def->lock, &le->state, &in, sim->def.dt_s);
    if (out.unlocked_now && gear->results.lock_unlocked_s < 0.0)
        gear->results.lock_unlocked_s = t_state;
    if (out.rigid_stop != le->rigid) {
        le->rigid = out.rigid_stop;
        lg_knee_set_stop(sim, gear, le->rigid);
    }
    if (out.peak_load_n > gear->now.lock_peak_load_n) {
        gear->now.lock_peak_load_n = out.peak_load_n;
        le->peak_s = t_state;
    }
    gear->now.lock_load_n = out.load_n;
    gear->now.lock_phase = (int)out.phase;
}

/* The gear command schedule: every command due at this step (at or before
 * t, to half a step) sets its gears' valve and lock commands. */
static bool gear_takes(const lgGear *g, lgGearCommandKind k)
{
    return k == lg_command_unlock ? g->def->lock_present : g->def->actuator_law == lg_actuator_hydraulic;
}

static void commands_apply(lgElement *e, lgSim *sim)
{
    lgCommandsElement *ce = (lgCommandsElement *)e;
    const lgScenarioDef *sc = &sim->def;
    while (ce->next < sc->gear_command_count && sc->gear_commands[ce->next].t_s <= sim->t_s + 0.5 * sc->dt_s) {
        const lgGearCommandDef *cmd = &sc->gear_commands[ce->next++];
        for (int i = 0; i < sim->gear_count; i++) {
            lgGear *g = &sim->gears[i];
            /* a gear the commands list or the host has commanded is no longer on this schedule */
            if ((!cmd->gear[0] || strcmp(cmd->gear, g->def->name) == 0) && gear_takes(g, cmd->command) &&
                g->command.gear_src == lg_src_schedule)
                lg_command_gear(sim, g, cmd->command);
        }
    }
    lg_commands_take(sim); /* the commands list's and the host's, after the schedule: they override it */
}

/* Airframe: lift (FAR 25.473 lift = fraction x weight, optionally fading as
 * (V/Vref)^2), drag, the roll-gust moment pulse and a host's wrench. */
static void airframe_loads_apply(lgElement *e, lgSim *sim)
{
    lgAirframeLoads *loads = (lgAirframeLoads *)e;
    const lgEnvironmentDef *env = &sim->def.environment;
    dBodyID body = sim->airframe;
    loads->applied_force_w = loads->applied_torque_w = lg_v3(0, 0, 0);
    if (sim->host.on)
        return; /* the host owns the airframe and its air loads */
    /* what this element adds, so the gear's own loads on the airframe can be told apart (lg_host.c) */
    lgVec3 force_before = lg_v3_ode(dBodyGetForce(body)), torque_before = lg_v3_ode(dBodyGetTorque(body));
    lgVec3 v = lg_airframe_origin_velocity(sim);
    lgVec3 origin = lg_airframe_origin_world(sim); /* the vehicle CG: where the airframe loads act */
    if (sim->def.drop_test.enabled) {
        lgVec3 f = carriage_lift(sim, v);
        add_force_at(body, f, origin);
    } else {
        lgVec3 air_b = lg_world_to_body_dir(body, lg_v3_sub(v, loads->wind_w));
        double airspeed = lg_v3_len(air_b);
        double alpha = airspeed > LG_AERO_MIN_SPEED_MPS ? atan2(air_b.z, air_b.x) : 0.0;
        double beta = airspeed > LG_AERO_MIN_SPEED_MPS ? asin(fmax(-1.0, fmin(1.0, air_b.y / airspeed))) : 0.0;
        loads->airspeed_mps = airspeed;
        loads->alpha_deg = alpha * LG_DEG_PER_RAD;
        loads->beta_deg = beta * LG_DEG_PER_RAD;
        if (sim->def.model.airframe.aero_present) {
            lgVec3 w = lg_world_to_body_dir(body, lg_v3_ode(dBodyGetAngularVel(body)));
            lgAeroInput in = {{air_b.x, air_b.y, air_b.z}, {w.x, w.y, w.z}, env->air_density_kgpm3};
            lgAeroOutput out = lg_aero_forces(&sim->def.model.airframe.aero, &in);
            if (env->lift_constant) { /* the design lift in place of the data's, along the wind axes' -z */
                double lift = env->lift_fraction * sim->total_mass_kg * env->gravity_mps2;
                lgVec3 up_w = lg_v3(sin(alpha), 0.0, -cos(alpha));
                lgVec3 f = lg_v3_add(lg_v3_from(out.force_n), lg_v3_scale(up_w, lift - out.lift_n));
                out.force_n[0] = f.x, out.force_n[1] = f.y, out.force_n[2] = f.z;
                out.lift_n = lift;
            }
            add_force_at(body, lg_body_to_world_dir(body, lg_v3_from(out.force_n)), origin);
            dBodyAddRelTorque(body, out.moment_nm[0], out.moment_nm[1], out.moment_nm[2]);
            loads->lift_n = out.lift_n;
            loads->drag_n = out.drag_n;
            loads->side_n = out.side_n;
        } else {
            lgVec3 f = fraction_aero(sim, air_b, airspeed, alpha);
            add_force_at(body, lg_body_to_world_dir(body, f), origin);
        }
    }
    double t = sim->t_s;
    if (env->gust_duration_s > 0.0 && t >= env->gust_start_s && t < env->gust_start_s + env->gust_duration_s)
        dBodyAddRelTorque(body, env->gust_roll_moment_nm, 0.0, 0.0);
    add_force_at(body, lg_body_to_world_dir(body, lg_v3(0.0, env->side_force_n, 0.0)), origin);
    /* the host's wrench: added as the step integrates (lg_step.c) */
    loads->applied_force_w = lg_v3_sub(lg_v3_ode(dBodyGetForce(body)), force_before);
    loads->applied_torque_w = lg_v3_sub(lg_v3_ode(dBodyGetTorque(body)), torque_before);
}

/* Brakes and anti-skid: pedal -> (anti-skid) -> pressure through the
 * hydraulic lag -> torque, applied as the axle hinge's friction torque (an
 * ODE motor with target rate 0 and torque limit M): it holds a wheel at
 * rest without chatter and slips when the tyre drives it harder. */
static void brakes_apply(lgElement *e, lgSim *sim)
{
    lgBrakeSystem *b = (lgBrakeSystem *)e;
    const lgBrakingDef *cfg = &sim->def.braking;
    double dt = sim->def.dt_s;
    /* each side's pedal: its last command, else the schedule */
    const lgCommandChannels *cmd = &sim->cmd;
    double scheduled = lg_schedule_value(&cfg->pedal, sim->t_s);
    double side[2];
    for (int s = 0; s < 2; s++)
        side[s] = cmd->pedal_src[s] == lg_src_schedule ? scheduled : cmd->pedal[s];
    /* the controller's reference: sensed wheel speeds only */
    double speeds[LG_MAX_GEARS];
    for (int i = 0; i < sim->gear_count; i++)
        speeds[i] = sim->gears[i].now.wheel_speed_radps * sim->gears[i].def->tyre.radius_m;
    double reference = lg_speed_reference_update(&b->reference, speeds, sim->gear_count, dt);
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *g = &sim->gears[i];
        const lgBrakeDef *brake = &g->def->brake;
        if (!brake->present)
            continue;
        lgWheelBrake *w = &b->wheel[i];
        double pedal = g->brake_side < 0 ? side[0] : g->brake_side > 0 ? side[1] : 0.5 * (side[0] + side[1]);
        /* the parking brake: full pressure past the anti-skid (its state held for when it is released) */
        double fraction = cmd->parking ? 1.0 : lg_antiskid_command(&w->antiskid, cfg, pedal, speeds[i], reference, dt);
        w->pressure_pa = lg_brake_pressure_step(w->pressure_pa, fraction * brake->max_pressure_pa, brake->lag_s, dt);
        dJointSetHingeParam(g->axle, dParamVel, 0.0);
        dJointSetHingeParam(g->axle, dParamFMax, lg_brake_torque_nm(brake, w->pressure_pa));
    }
}

/* Nose-wheel steering: the swivel's motor drives toward the commanded angle
 * at no more than the rate and torque limits (the swivel's stops hold the
 * angle limit). */
static const double k_steering_gain_per_s = 10.0;

static void steering_apply(lgElement *e, lgSim *sim)
{
    lgSteeringElement *se = (lgSteeringElement *)e;
    lgGear *g = &sim->gears[e->gear_index];
    const lgSteeringDef *st = &g->def->steering;
    if (g->command.steer_mode != se->mode) { /* a mode command: set the swivel's motor up anew */
        se->mode = g->command.steer_mode;
        if (se->mode == lg_steer_castoring) {
            /* as built for castoring: the shimmy damper as a motor at rate 0 with CFM = 1/c */
            dJointSetHingeParam(g->swivel, dParamVel, 0.0);
            dJointSetHingeParam(g->swivel, dParamFMax, lg_swivel_damper_fmax_nm(st));
            dJointSetHingeParam(g->swivel, dParamCFM, st->damping_nmsprad > 0.0 ? 1.0 / st->damping_nmsprad : 1e9);
        } else {
            dJointSetHingeParam(g->swivel, dParamCFM, dWorldGetCFM(sim->world)); /* a joint's own default */
        }
    }
    if (se->mode == lg_steer_castoring)
        return;
    double cmd = lg_steering_command_deg(sim, g);
    double rate = k_steering_gain_per_s * (cmd - g->steer_angle_deg);
    rate = fmax(-st->rate_dps, fmin(st->rate_dps, rate));
    dJointSetHingeParam(g->swivel, dParamVel, rate * M_PI / 180.0);
    dJointSetHingeParam(g->swivel, dParamFMax, st->torque_nm);
}

/* Tailhook and arresting gear: engagement when the hook point crosses the
 * pendant line moving forward at or below the pendant's height (lg_arrest.h);
 * then the engine's force along deck -x on the hook point. */
static void hook_apply(lgElement *e, lgSim *sim)
{
    lgHookElement *h = (lgHookElement *)e;
    const lgArrestingDef *a = &sim->def.arresting;
    lgVec3 hook_w = lg_airframe_point_world(sim, lg_v3_from(sim->def.model.hook.point_m));
    lgVec3 hook_d = lg_world_to_deck_point(sim, hook_w);
    if (!h->engaged && sim->cmd.hook_down && sim->steps > 0 && h->prev_x_deck_m < a->pendant_x_m &&
        hook_d.x >= a->pendant_x_m && -hook_d.z <= a->pendant_height_m) {
        h->engaged = true;
        h->engage_s = sim->t_s;
        h->catch_y_deck_m = hook_d.y;
    }
    lgVec3 v_rel = lg_v3_sub(lg_point_velocity(sim->airframe, hook_w), lg_point_velocity(sim->deck, hook_w));
    h->runout_rate_mps = lg_world_to_body_dir(sim->deck, v_rel).x;
    h->prev_x_deck_m = hook_d.x;
    h->force_n = 0.0;
    h->applied_force_w = h->applied_at_w = lg_v3(0, 0, 0);
    if (!h->engaged)
        return;
    h->runout_m = hook_d.x - a->pendant_x_m;
    /* a slack wire pays out freely */
    h->force_n = sim->cmd.wire_armed ? lg_arrest_force_n(a, h->runout_m, h->runout_rate_mps) : 0.0;
    if (!sim->cmd.hook_down && h->force_n <= 0.0) {
        /* hook up: it comes off a wire that no longer pulls (its actuator cannot lift it against the tension) */
        h->engaged = false;
        h->released = true;
        return;
    }
    /* the arm trails along the cable: tension at the pivot, toward the catch point on the deck */
    lgVec3 pivot_w = lg_airframe_point_world(sim, lg_v3_from(sim->def.model.hook.pivot_m));
    lgVec3 pivot_d = lg_world_to_deck_point(sim, pivot_w);
    lgVec3 toward = lg_v3_unit(lg_v3_sub(lg_v3(a->pendant_x_m, h->catch_y_deck_m, 0.0), pivot_d));
    lgVec3 f = lg_body_to_world_dir(sim->deck, lg_v3_scale(toward, h->force_n));
    add_force_at(sim->airframe, f, pivot_w);
    h->applied_force_w = f;
    h->applied_at_w = pivot_w;
    h->peak_force_n = fmax(h->peak_force_n, h->force_n);
    h->max_runout_m = fmax(h->max_runout_m, h->runout_m);
}

/* The classes: kind, apply (before the step), commit (after it), and
 * whether the element acts while the mechanism settles before t = 0. */
static const lgElementClass k_oleo_class = {.kind = "oleo", .apply = oleo_apply, .settles = true};
static const lgElementClass k_bending_class = {.kind = "strut_bending", .apply = bending_apply, .settles = true};
static const lgElementClass k_gyroscopic_class = {.kind = "wheel_gyroscopic", .apply = gyroscopic_apply};
static const lgElementClass k_deployed_stop_class = {
    .kind = "deployed_stop", .apply = deployed_stop_apply, .settles = true};
static const lgElementClass k_tyre_class = {.kind = "tyre", .apply = tyre_apply};
static const lgElementClass k_actuator_class = {
    .kind = "actuator", .apply = actuator_apply, .commit = actuator_commit, .settles = true};
static const lgElementClass k_lock_class = {.kind = "lock", .commit = lock_commit, .settles = true};
static const lgElementClass k_commands_class = {.kind = "gear_commands", .apply = commands_apply};
static const lgElementClass k_airframe_loads_class = {.kind = "airframe_loads", .apply = airframe_loads_apply};
static const lgElementClass k_brakes_class = {.kind = "brakes", .apply = brakes_apply};
static const lgElementClass k_steering_class = {.kind = "steering", .apply = steering_apply};
static const lgElementClass k_hook_class = {.kind = "hook", .apply = hook_apply};

void lg_elements_commit(lgSim *sim)
{
    for (int i = 0; i < sim->element_count; i++)
        if (sim->elements[i]->cls->commit)
            sim->elements[i]->cls->commit(sim->elements[i], sim);
}

void lg_elements_register(lgSim *sim)
{
    sim->element_count = 0;
    lg_commands_init(sim);
    /* the commands first: the elements after them act on this step's commands */
    sim->commands.base = (lgElement){&k_commands_class, -1};
    sim->commands.next = 0;
    sim->elements[sim->element_count++] = &sim->commands.base;
    if (!sim->def.static_loads.enabled) { /* a static case: the fixture holds the airframe */
        sim->airframe_loads.base = (lgElement){&k_airframe_loads_class, -1};
        sim->elements[sim->element_count++] = &sim->airframe_loads.base;
    }
    for (int i = 0; i < sim->gear_count; i++) {
        const lgGearDef *def = sim->gears[i].def;
        sim->oleo_elements[i].base = (lgElement){&k_oleo_class, i};
        sim->tyre_elements[i].base = (lgElement){&k_tyre_class, i};
        sim->actuator_elements[i].base = (lgElement){&k_actuator_class, i};
        /* a jack starts at rest in the stall state of its initial valve */
        lg_jack_state_at_ports(&def->jack, sim->gears[i].command.valve, &sim->actuator_elements[i].jack);
        sim->elements[sim->element_count++] = &sim->oleo_elements[i].base;
        if (!lg_static_register(sim, i)) /* a static case's tyres take prescribed reactions */
            sim->elements[sim->element_count++] = &sim->tyre_elements[i].base;
        sim->elements[sim->element_count++] = &sim->actuator_elements[i].base;
        if (sim->gears[i].strut_universal) {
            sim->bending_elements[i].base = (lgElement){&k_bending_class, i};
            sim->elements[sim->element_count++] = &sim->bending_elements[i].base;
        }
        if (!sim->def.solver_wheel_gyro_implicit) {
            sim->gyroscopic_elements[i] = (lgGyroscopicElement){.base = {&k_gyroscopic_class, i}};
            sim->elements[sim->element_count++] = &sim->gyroscopic_elements[i].base;
        }
        if (def->type == lg_gear_single_bar) {
            sim->stop_elements[i].base = (lgElement){&k_deployed_stop_class, i};
            sim->elements[sim->element_count++] = &sim->stop_elements[i].base;
        }
        if (def->lock_present) {
            lgLockElement *le = &sim->lock_elements[i];
            le->base = (lgElement){&k_lock_class, i};
            lg_lock_init(&le->state);
            le->rigid = true; /* built locked */
            sim->elements[sim->element_count++] = &le->base;
        }
        lg_antiskid_init(&sim->brakes.wheel[i].antiskid);
        /* a swivel: steered, or castoring until commanded; a compliant one (torque link, free play) is
         * lg_swivel_sim.c's */
        if (sim->gears[i].def->steering.mode != lg_steer_fixed && !lg_swivel_compliant(&def->steering)) {
            sim->steering_elements[i].base = (lgElement){&k_steering_class, i};
            sim->steering_elements[i].mode = sim->gears[i].def->steering.mode; /* as built */
            sim->elements[sim->element_count++] = &sim->steering_elements[i].base;
        }
        lg_swivel_register(sim, i); /* the swivel's torque link and free play (lg_swivel_sim.c) */
    }
    /* brakes run after the tyres have updated the wheel speeds they sense */
    bool braked = false;
    for (int i = 0; i < sim->gear_count; i++)
        braked |= sim->gears[i].def->brake.present;
    if (braked && !sim->def.static_loads.enabled) { /* a static case holds its wheels (lg_static.c) */
        sim->brakes.base = (lgElement){&k_brakes_class, -1};
        sim->brakes.reference.max_decel_mps2 = 0.8 * sim->def.environment.gravity_mps2;
        sim->elements[sim->element_count++] = &sim->brakes.base;
    }
    if (sim->def.arresting.present && sim->def.model.hook.present) {
        sim->hook.base = (lgElement){&k_hook_class, -1};
        sim->elements[sim->element_count++] = &sim->hook.base;
    }
}
