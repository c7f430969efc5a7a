/* lg_swivel_sim.c - the swivel's torque link, free play and shimmy damper
 * (laws/lg_swivel.h) between a gear's fork and its sprung extension, and
 * the initial swivel kick of a shimmy run.
 *
 * The link's spring is explicit (the step limit includes it: lg_sim.c);
 * its damping and an orifice damper are semi-implicit (linearised backward
 * Euler on the swivel's own inertia), so a stiff damper on the light fork
 * cannot chatter at the step rate. A linear shimmy damper (damping_nmsprad)
 * stays the swivel motor's implicit damper (lg_build.c), as in castoring. */
#include <math.h>
#include <string.h>

#include "laws/lg_shimmy_linear.h"
#include "laws/lg_swivel.h"
#include "laws/lg_swivel_roll.h"
#include "laws/lg_tyre_limits.h"
#include "sim/lg_sim_internal.h"

#define DEG (M_PI / 180.0)

/* The steering actuator's speed toward its command, as steering_apply's motor. */
static const double k_actuator_gain_per_s = 10.0;

bool lg_swivel_compliant(const lgSteeringDef *st)
{
    return st->mode != lg_steer_fixed &&
           (st->torsion_stiffness_nmprad > 0.0 || st->damper_law == lg_swivel_damper_orifice);
}

/* The linear shimmy damper is the swivel's motor (target rate 0, CFM 1/c).
 * Its torque limit must be finite: at a swivel stop ODE applies a powered
 * motor's whole limit directly to the bodies (the stop's row holding them),
 * and an infinite one makes the state NaN. c times a swivel rate no shimmy
 * reaches never binds; no damper, no motor. */
double lg_swivel_damper_fmax_nm(const lgSteeringDef *st)
{
    const double never_reached_radps = 1000.0;
    return st->damping_nmsprad > 0.0 ? st->damping_nmsprad * never_reached_radps : 0.0;
}

double lg_swivel_inertia_kgm2(const lgGearDef *g)
{
    const lgSteeringDef *st = &g->steering;
    /* the fork (its inertia about its own centre, half the trail behind the axis: lg_build.c), the wheel
     * as a mass at the trail, and the wheel's own inertia about a diameter */
    double half = 0.5 * st->trail_m;
    return st->fork_inertia_kgm2 + st->fork_mass_kg * half * half + g->wheel.mass_kg * st->trail_m * st->trail_m +
           0.5 * g->wheel.spin_inertia_kgm2;
}

static lgSwivelDef swivel_def(const lgSteeringDef *st)
{
    return (lgSwivelDef){
        .stiffness_nmprad = st->torsion_stiffness_nmprad,
        .damping_nmsprad = st->torsion_damping_nmsprad,
        .free_play_rad = st->free_play_deg * DEG,
        .smoothing_rad = st->free_play_smoothing_deg * DEG,
        .damper_law = (lgSwivelDamperLaw)st->damper_law,
        .damper_nmsprad = 0.0, /* the linear damper is the swivel motor's (implicit) */
        .damper_nms2prad2 = st->damper_orifice_nms2prad2,
    };
}

static void swivel_apply(lgElement *e, lgSim *sim)
{
    lgSwivelElement *se = (lgSwivelElement *)e;
    lgGear *g = &sim->gears[e->gear_index];
    if (se->holding) {
        if (sim->t_s < sim->def.initial.swivel_release_s) {
            /* the kick held: the swivel locked by its motor (rigid: target rate 0, no force limit, no CFM) */
            dJointSetHingeParam(g->swivel, dParamVel, 0.0);
            dJointSetHingeParam(g->swivel, dParamFMax, dInfinity);
            dJointSetHingeParam(g->swivel, dParamCFM, 0.0);
            return;
        }
        se->holding = false; /* released: the motor as built (or as the steering element sets it) */
        dJointSetHingeParam(g->swivel, dParamVel, se->motor_vel);
        dJointSetHingeParam(g->swivel, dParamFMax, se->motor_fmax);
        dJointSetHingeParam(g->swivel, dParamCFM, se->motor_cfm);
    }
    if (!se->compliant)
        return;
    const lgSteeringDef *st = &g->def->steering;
    double dt = sim->def.dt_s;
    double theta = dJointGetHingeAngle(g->swivel), rate = dJointGetHingeAngleRate(g->swivel);
    double zero = 0.0;
    /* the mode and the angle as commanded (lg_commands.c), as the rigid steering element reads them: a
     * castoring command frees the fork of the actuator (the link centres it), a steering one moves it */
    bool steered = g->command.steer_mode == lg_steer_steered;
    if (steered) {
        /* the actuator follows the command at no more than its rate; the link joins it to the fork */
        double cmd = lg_steering_command_deg(sim, g);
        double r = fmax(-st->rate_dps, fmin(st->rate_dps, k_actuator_gain_per_s * (cmd - se->actuator_deg)));
        se->actuator_deg += r * dt;
        zero = se->actuator_deg * DEG;
    }
    lgSwivelDef d = swivel_def(st);
    lgSwivelTorque t = lg_swivel_torque(&d, theta - zero, rate);
    double spring = -d.stiffness_nmprad * lg_swivel_link_deflection_rad(&d, theta - zero);
    /* the damping parts semi-implicit: scaled by 1 / (1 + c h / I) with c their tangent coefficient */
    double f = lg_swivel_semi_implicit_nm(1.0, t.tangent_damping_nmsprad, lg_swivel_inertia_kgm2(g->def), dt);
    double link = spring + f * (t.link_nm - spring);
    if (steered) /* the actuator cannot hold more than its torque limit through the link */
        link = fmax(-st->torque_nm, fmin(st->torque_nm, link));
    double torque = link + f * t.damper_nm;
    dJointAddHingeTorque(g->swivel, torque); /* + on the fork (body 1), - on the extension */
}

static const lgElementClass k_swivel_class = {.kind = "swivel", .apply = swivel_apply, .settles = true};

void lg_swivel_register(lgSim *sim, int gear_index)
{
    lgGear *g = &sim->gears[gear_index];
    bool compliant = lg_swivel_compliant(&g->def->steering);
    bool hold = sim->def.initial.swivel_deg != 0.0 && sim->def.initial.swivel_release_s > 0.0;
    if (!g->swivel || !(compliant || hold))
        return;
    lgSwivelElement *se = &sim->swivel_elements[gear_index];
    se->base = (lgElement){&k_swivel_class, gear_index};
    se->actuator_deg = 0.0;
    se->compliant = compliant;
    se->holding = hold;
    se->motor_vel = dJointGetHingeParam(g->swivel, dParamVel);
    se->motor_fmax = dJointGetHingeParam(g->swivel, dParamFMax);
    se->motor_cfm = dJointGetHingeParam(g->swivel, dParamCFM);
    sim->elements[sim->element_count++] = &se->base;
}

/* A world inertia tensor's quadratic form u^T R I R^T v (the body's mass about its centre). */
static double inertia_form(dBodyID b, const dMass *m, lgVec3 u, lgVec3 v)
{
    lgVec3 ub = lg_world_to_body_dir(b, u), vb = lg_world_to_body_dir(b, v);
    double ua[3] = {ub.x, ub.y, ub.z}, va[3] = {vb.x, vb.y, vb.z}, sum = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            sum += ua[i] * m->I[4 * i + j] * va[j];
    return sum;
}

/* p turned by angle a (rad) about the unit axis through c (Rodrigues). */
static lgVec3 turned_about(lgVec3 p, lgVec3 c, lgVec3 axis, double a)
{
    lgVec3 r = lg_v3_sub(p, c);
    lgVec3 t = lg_v3_add(lg_v3_add(lg_v3_scale(r, cos(a)), lg_v3_scale(lg_v3_cross(axis, r), sin(a))),
                         lg_v3_scale(axis, lg_v3_dot(axis, r) * (1.0 - cos(a))));
    return lg_v3_add(c, t);
}

/* The strut's lateral bending as the swivel sees it (lg_swivel_roll.h), from the bodies with the oleo at
 * stroke_m: the bodies below the oleo moved along the strut from where they are now, the fork and wheel
 * turned back to the straight roll's swivel angle 0 (a sim built for a kicked run has them turned). Only a single-bar
 * gear whose bending (strut_bending) is lateral: one folding fore-aft; otherwise b->on stays false. */
static void bending_seen_by_swivel(const lgSim *sim, const lgGear *g, double speed_mps, double deflection_m,
                                   double stroke_m, lgSwivelBendingDef *b)
{
    const lgGearDef *def = g->def;
    *b = (lgSwivelBendingDef){0};
    if (!g->strut_universal || g->stay_lower || !(def->strut_bending_stiffness_nmprad > 0.0))
        return;
    /* d the strut's own axis (down; it may sit on its deployed stop a little off the airframe's), the
     * bending axis u with u x d = the airframe's right, f forward */
    lgVec3 d = lg_body_to_world_dir(g->strut, g->strut_dir_b);
    lgVec3 right = lg_body_to_world_dir(sim->airframe, lg_v3(0, 1, 0));
    lgVec3 fwd = lg_body_to_world_dir(sim->airframe, lg_v3(1, 0, 0));
    lgVec3 u = lg_v3_unit(lg_v3_cross(d, right));
    if (fabs(lg_v3_dot(lg_body_to_world_dir(sim->airframe, g->bend_axis_b), u)) < 0.99)
        return; /* the strut bends fore-aft (a gear folding sideways): laterally it is rigid */
    dVector3 root_raw, swivel_raw;
    dJointGetUniversalAnchor(g->strut_hinge, root_raw);
    dJointGetHingeAnchor(g->swivel, swivel_raw);
    lgVec3 root = lg_v3_ode(root_raw);
    lgVec3 shift = lg_v3_scale(d, -(stroke_m - lg_gear_stroke_m(g))); /* of the bodies below the oleo */
    lgVec3 pivot = lg_v3_add(lg_v3_ode(swivel_raw), shift);
    const dBodyID bodies[4] = {g->strut, g->extension, g->fork, g->wheel};
    for (int k = 0; k < 4; k++) {
        if (!bodies[k])
            continue;
        dMass m;
        dBodyGetMass(bodies[k], &m);
        lgVec3 r = lg_v3_ode(dBodyGetPosition(bodies[k]));
        if (bodies[k] != g->strut)
            r = lg_v3_add(r, shift);
        if (bodies[k] == g->fork || bodies[k] == g->wheel) /* + swivel turns the heading right, about d */
            r = turned_about(r, pivot, d, -dJointGetHingeAngle(g->swivel));
        /* the body's speed per unit bending rate and per unit swivel rate (the fork and wheel only) */
        lgVec3 per_bend = lg_v3_cross(u, lg_v3_sub(r, root));
        b->inertia_kgm2 += m.mass * lg_v3_dot(per_bend, per_bend) + inertia_form(bodies[k], &m, u, u);
        if (bodies[k] == g->fork || bodies[k] == g->wheel) {
            lgVec3 per_swivel = lg_v3_cross(d, lg_v3_sub(r, pivot));
            b->coupling_kgm2 += m.mass * lg_v3_dot(per_swivel, per_bend) + inertia_form(bodies[k], &m, d, u);
        }
    }
    double rolling_radius = def->tyre.radius_m - deflection_m;
    lgVec3 axle = lg_v3_add(lg_v3_ode(dBodyGetPosition(g->wheel)), shift);
    b->contact_lever_m = lg_v3_dot(lg_v3_sub(axle, root), d) + rolling_radius;
    /* rolling forward the wheel spins about f x d at V / r */
    lgVec3 spin = lg_v3_scale(lg_v3_unit(lg_v3_cross(fwd, d)), def->wheel.spin_inertia_kgm2 * speed_mps / rolling_radius);
    b->spin_momentum_nms = lg_v3_dot(spin, lg_v3_cross(d, u));
    b->stiffness_nmprad = def->strut_bending_stiffness_nmprad;
    b->damping_nmsprad = def->strut_bending_damping_nmsprad;
    b->on = true;
}

/* The swivel axis's fore-aft tilt from the surface normal (rad, + bottom forward): the strut's own axis
 * in the airframe's axes (its build direction and where it sits on its deployed stop) plus the
 * airframe's pitch. */
static double swivel_tilt_rad(const lgSim *sim, const lgGear *g, double pitch_deg)
{
    lgVec3 d = lg_world_to_body_dir(sim->airframe, lg_body_to_world_dir(g->strut, g->strut_dir_b));
    return atan2(d.x, d.z) + pitch_deg * DEG;
}

int lg_sim_swivel_modes(const lgSim *sim, int gear_index, const lgSteadyRoll *roll, lgSwivelModes *out)
{
    double speed_mps = roll->speed_mps, normal_n = roll->normal_n, deflection_m = roll->deflection_m;
    memset(out, 0, sizeof *out);
    out->frequency_hz = out->damping_ratio = out->growth_per_s = NAN;
    out->bending_frequency_hz = out->bending_damping_ratio = NAN;
    if (gear_index < 0 || gear_index >= sim->gear_count || !(speed_mps > 0.0) || !(normal_n > 0.0))
        return -1;
    const lgGear *gear = &sim->gears[gear_index];
    const lgGearDef *g = gear->def;
    const lgSteeringDef *st = &g->steering;
    bool compliant = lg_swivel_compliant(st);
    if (!gear->swivel || !(st->mode == lg_steer_castoring || compliant))
        return -1;
    lgTyreLimitsDef limits = lg_tyre_limits_from(&g->tyre);
    lgSwivelRollDef r = {
        .swivel = swivel_def(st),
        .tyre = &g->tyre,
        .inertia_kgm2 = lg_swivel_inertia_kgm2(g),
        /* the side force's arm about the tilted axis and the contact point's speed across it per unit
         * swivel rate: the axle's trail plus the rolling radius times the tilt */
        .trail_m = st->trail_m + (g->tyre.radius_m - deflection_m) * sin(swivel_tilt_rad(sim, gear, roll->pitch_deg)),
        .normal_n = normal_n,
        .deflection_m = deflection_m,
        .relaxation_m = lg_tyre_relaxation_length_m(&limits, &g->tyre, deflection_m),
        .friction = sim->def.environment.surface_friction,
        .speed_mps = speed_mps,
    };
    /* the linear damper the swivel's motor applies implicitly (lg_build.c): the same law, -c theta' */
    if (st->damper_law == lg_swivel_damper_linear)
        r.swivel.damper_nmsprad = st->damping_nmsprad;
    bending_seen_by_swivel(sim, gear, speed_mps, deflection_m, roll->stroke_m, &r.bending);
    out->trail_m = r.trail_m;
    int n = lg_swivel_roll_states(&r);
    out->n_states = n;
    out->bending = r.bending.on;
    out->bending_inertia_kgm2 = r.bending.inertia_kgm2;
    out->coupling_kgm2 = r.bending.coupling_kgm2;
    out->contact_lever_m = r.bending.contact_lever_m;
    out->spin_momentum_nms = r.bending.spin_momentum_nms;
    lg_swivel_roll_jacobian(&r, out->a);
    lgShimmyMode m[LG_SWIVEL_ROLL_MAX_STATES], pair;
    if (lg_shimmy_matrix_modes(n, out->a, m) != 0)
        return -1;
    for (int k = 0; k < n; k++)
        out->re[k] = m[k].re, out->im[k] = m[k].im;
    /* the shimmy mode is the pair the swivel leads; with the bending, the pair the bending leads is the
     * strut's; when there is one pair only, it is the one whose motion has more kinetic energy in it */
    lgShimmyMode bend;
    bool shimmy = r.bending.on ? lg_shimmy_mode_led_by(n, m, 0, 3, &pair) == 0
                               : lg_shimmy_oscillatory_mode(n, m, &pair) == 0;
    bool bent = r.bending.on && lg_shimmy_mode_led_by(n, m, 3, 0, &bend) == 0;
    if (shimmy && bent && pair.re == bend.re && pair.im == bend.im) {
        bool swivel_leads = r.inertia_kgm2 * pair.shape[0] * pair.shape[0] >=
                            r.bending.inertia_kgm2 * pair.shape[3] * pair.shape[3];
        shimmy = swivel_leads, bent = !swivel_leads;
    }
    out->oscillatory = shimmy;
    if (shimmy)
        out->frequency_hz = pair.frequency_hz, out->damping_ratio = pair.damping_ratio, out->growth_per_s = pair.re;
    if (bent)
        out->bending_frequency_hz = bend.frequency_hz, out->bending_damping_ratio = bend.damping_ratio;
    return 0;
}

/* Turn a body about the axis (unit, world) through the point p by angle a. */
static void turn_body(dBodyID b, lgVec3 p, lgVec3 axis, double a)
{
    dMatrix3 r, out;
    dRFromAxisAndAngle(r, axis.x, axis.y, axis.z, a);
    const dReal *pos = dBodyGetPosition(b), *rot = dBodyGetRotation(b);
    dMultiply0_333(out, r, rot);
    dBodySetRotation(b, out);
    double d[3] = {pos[0] - p.x, pos[1] - p.y, pos[2] - p.z};
    double q[3];
    for (int i = 0; i < 3; i++)
        q[i] = r[4 * i] * d[0] + r[4 * i + 1] * d[1] + r[4 * i + 2] * d[2];
    dBodySetPosition(b, p.x + q[0], p.y + q[1], p.z + q[2]);
}

void lg_swivel_turn(lgGear *g, double angle_rad)
{
    dVector3 anchor, axis;
    dJointGetHingeAnchor(g->swivel, anchor);
    dJointGetHingeAxis(g->swivel, axis); /* along the strut, down: + turns the heading right */
    lgVec3 p = lg_v3_ode(anchor), ax = lg_v3_unit(lg_v3_ode(axis));
    turn_body(g->fork, p, ax, angle_rad);
    turn_body(g->wheel, p, ax, angle_rad);
}

void lg_swivel_kick(lgSim *sim)
{
    double a = sim->def.initial.swivel_deg * DEG;
    if (a == 0.0)
        return;
    for (int i = 0; i < sim->gear_count; i++)
        if (sim->gears[i].swivel)
            lg_swivel_turn(&sim->gears[i], a);
}
