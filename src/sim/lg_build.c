/* lg_build.c - turns a scenario definition into one ODE world: the airframe,
 * each gear's linkage, oleo slider and wheel, placed at the initial state.
 *
 * Geometry is defined in body axes (x fwd, y right, z down, origin at the
 * airframe CG). World axes are earth axes with z down; the surface is the
 * plane z = 0. All bodies start with the airframe's orientation, so a link's
 * direction in the airframe frame is also its direction in its own frame. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "laws/lg_aero.h"
#include "laws/lg_oleo.h"
#include "geom/lg_obstacle.h"
#include "laws/lg_tyre.h"
#include "sim/lg_sim_internal.h"

#define DEG (M_PI / 180.0)


static lgVec3 pose_dir(const lgPose *pose, lgVec3 v)
{
    const double *r = pose->r;
    return lg_v3(r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
                 r[6] * v.x + r[7] * v.y + r[8] * v.z);
}

static lgVec3 pose_point(const lgPose *pose, lgVec3 p) { return lg_v3_add(pose_dir(pose, p), pose->p); }

static void set_body_rotation(dBodyID body, const lgPose *pose)
{
    dMatrix3 m;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            m[i * 4 + j] = pose->r[i * 3 + j];
        m[i * 4 + 3] = 0.0;
    }
    dBodySetRotation(body, m);
}

/* Mass of a body whose long axis is `axis` (body axes): principal inertias
 * i_axial about the axis and i_perp across it, rotated into the frame. */
static void set_axisymmetric_mass(dBodyID body, double mass_kg, double i_axial, double i_perp, lgVec3 axis)
{
    lgVec3 u = lg_v3_unit(axis);
    double uu[3] = {u.x, u.y, u.z};
    double t[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[i * 3 + j] = i_perp * (i == j ? 1.0 : 0.0) + (i_axial - i_perp) * uu[i] * uu[j];
    dMass m;
    dMassSetParameters(&m, mass_kg, 0, 0, 0, t[0], t[4], t[8], t[1], t[2], t[5]);
    dBodySetMass(body, &m);
}

/* Box link of square section: mass = rho A L; I_perp = m (L^2 + a^2)/12,
 * I_axial = m a^2 / 6 with a = sqrt(A) (paper Table 1's bar element). */
static dBodyID make_link(dWorldID world, const lgPose *pose, const lgLinkDef *link, lgVec3 from_b, lgVec3 to_b)
{
    dBodyID body = dBodyCreate(world);
    double m = lg_link_mass_kg(link);
    double a2 = link->section_m2;
    double len = lg_v3_len(lg_v3_sub(to_b, from_b));
    set_axisymmetric_mass(body, m, m * a2 / 6.0, m * (len * len + a2) / 12.0, lg_v3_sub(to_b, from_b));
    lgVec3 c = pose_point(pose, lg_v3_scale(lg_v3_add(from_b, to_b), 0.5));
    dBodySetPosition(body, c.x, c.y, c.z);
    set_body_rotation(body, pose);
    return body;
}

/* A joint limit as an implicit spring-damper: stops lo..hi on the given
 * parameters, with ERP and CFM from the stiffness k and damping c at step h
 * (ODE manual). lo == hi makes it a two-sided spring about that angle. */
static void set_implicit_spring(dJointID j, int lo_param, int hi_param, int erp_param, int cfm_param, double lo,
                                double hi, double h, double k, double c)
{
    void (*set)(dJointID, int, dReal) =
        dJointGetType(j) == dJointTypeUniversal ? dJointSetUniversalParam : dJointSetHingeParam;
    set(j, lo_param, lo);
    set(j, hi_param, hi);
    set(j, erp_param, h * k / (h * k + c));
    set(j, cfm_param, 1.0 / (h * k + c));
}

/* A universal joint's two axes. ODE re-derives the joint's reference
 * rotation from both axes whenever one is set (starting from its defaults x
 * and y) and complains when they are parallel: go through an axis 1 that is
 * across both the default axis 2 and the new one. */
static void set_universal_axes(dJointID u, lgVec3 a1, lgVec3 a2)
{
    lgVec3 via = fabs(a2.z) < 0.7 ? lg_v3(0, 0, 1) : lg_v3(1, 0, 0);
    dJointSetUniversalAxis1(u, via.x, via.y, via.z);
    dJointSetUniversalAxis2(u, a2.x, a2.y, a2.z);
    dJointSetUniversalAxis1(u, a1.x, a1.y, a1.z);
}

static dJointID make_hinge(dWorldID world, dBodyID b1, dBodyID b2, lgVec3 anchor_w, lgVec3 axis_w)
{
    dJointID j = dJointCreateHinge(world, 0);
    dJointAttach(j, b1, b2);
    dJointSetHingeAnchor(j, anchor_w.x, anchor_w.y, anchor_w.z);
    dJointSetHingeAxis(j, axis_w.x, axis_w.y, axis_w.z);
    return j;
}

static int gear_error(lgError *err, const lgGearDef *g, const char *what)
{
    snprintf(err->message, sizeof err->message, "%s:%d: gears.%s: %s", g->source_file[0] ? g->source_file : "model",
             g->source_line, g->name, what);
    return LG_BAD_INPUT;
}

/* Side-stay knee: intersection of circles about C (lower link) and B (upper
 * link) in the fold plane; which of the two is a model choice. */
static int solve_knee(const lgGearDef *g, lgVec3 a, lgVec3 c, lgVec3 b, lgVec3 fold_axis, lgVec3 *knee,
                      double *offset_deg, lgError *err)
{
    char msg[512];
    if (fabs(lg_v3_dot(lg_v3_sub(b, a), fold_axis)) > 1e-6)
        return gear_error(err, g, "side_stay.airframe_hinge_m must lie in the gear's fold plane (the plane through hinge_m spanned by the strut and fold_direction)");
    double l_low = g->stay_lower.length_m, l_up = g->stay_upper.length_m;
    lgVec3 cb = lg_v3_sub(b, c);
    double dist = lg_v3_len(cb);
    if (dist >= l_low + l_up) {
        snprintf(msg, sizeof msg,
                 "side stay cannot close the loop: strut attachment to airframe hinge is %.4f m, the links reach %.4f m",
                 dist, l_low + l_up);
        return gear_error(err, g, msg);
    }
    if (dist <= fabs(l_low - l_up)) {
        snprintf(msg, sizeof msg, "side stay links (%.4f m, %.4f m) cannot span %.4f m", l_low, l_up, dist);
        return gear_error(err, g, msg);
    }
    double along = (l_low * l_low - l_up * l_up + dist * dist) / (2.0 * dist);
    double h = sqrt(l_low * l_low - along * along);
    lgVec3 u = lg_v3_scale(cb, 1.0 / dist);
    lgVec3 perp = lg_v3_unit(lg_v3_cross(fold_axis, u));
    lgVec3 mid = lg_v3_add(c, lg_v3_scale(u, along));
    lgVec3 k1 = lg_v3_add(mid, lg_v3_scale(perp, h)), k2 = lg_v3_sub(mid, lg_v3_scale(perp, h));
    bool k1_nearer = lg_v3_len(lg_v3_sub(k1, a)) < lg_v3_len(lg_v3_sub(k2, a));
    *knee = (k1_nearer == g->knee_toward_strut_hinge) ? k1 : k2;
    *offset_deg = asin(h / l_low) / DEG;
    return LG_OK;
}

/* Lowest point of a wheel of radius r on an axle along axle_w, centred at c_w. */
static double wheel_bottom_z(lgVec3 c_w, lgVec3 axle_w, double r)
{
    double az = axle_w.z;
    return c_w.z + r * sqrt(fmax(1.0 - az * az, 0.0));
}

/* Axle at zero stroke, body axes: below the strut's end, behind the swivel
 * axis by the castor trail. */
static lgVec3 gear_axle_b(const lgGearDef *g, lgVec3 strut_dir)
{
    lgVec3 swivel = lg_v3_add(lg_v3_from(g->hinge_m), lg_v3_scale(strut_dir, g->strut.length_m + g->extension_length_m));
    double trail = g->steering.mode != lg_steer_fixed ? g->steering.trail_m : 0.0;
    return lg_v3_sub(swivel, lg_v3(trail, 0, 0));
}

/* The actuator's length change per radian of fold at the deployed geometry
 * (body axes): the strut turns about its hinge a at unit rate about axis;
 * an end on the strut moves with it; the knee k moves so that the lower link
 * (c to k, c on the strut) keeps its length while the upper link turns about
 * the stay's airframe hinge b. 0 when the stay is on dead centre (locked). */
static double actuator_length_per_fold_m(lgVec3 a, lgVec3 axis, lgVec3 c, lgVec3 knee, lgVec3 b, bool at_knee,
                                         lgVec3 end, lgVec3 airframe_point)
{
    lgVec3 v_end;
    if (at_knee) {
        lgVec3 vc = lg_v3_cross(axis, lg_v3_sub(c, a));
        lgVec3 kc = lg_v3_sub(knee, c);
        lgVec3 t = lg_v3_cross(axis, lg_v3_sub(knee, b)); /* knee velocity per unit rate of the upper link */
        double den = lg_v3_dot(t, kc);
        if (fabs(den) < 1e-12)
            return 0.0;
        v_end = lg_v3_scale(t, lg_v3_dot(vc, kc) / den);
    } else {
        v_end = lg_v3_cross(axis, lg_v3_sub(end, a));
    }
    return lg_v3_dot(v_end, lg_v3_unit(lg_v3_sub(end, airframe_point)));
}

/* A hydraulic actuator: which valve position deploys the gear, the jack's
 * length at zero extension, and the implicit damper row along its line. */
static int build_jack(lgSim *sim, lgGear *gear, const lgPose *pose, lgVec3 end_b, lgError *err)
{
    const lgGearDef *g = gear->def;
    const lgJackDef *j = &g->jack;
    char msg[256];
    double l0 = lg_v3_len(lg_v3_sub(end_b, gear->actuator_airframe_b));
    double per_fold = gear->actuator_length_per_fold_m;
    if (fabs(per_fold) < 1e-6)
        return gear_error(err, g, "actuator: the jack's length does not change as the gear folds (its line passes "
                                  "through the fold's centre, or the stay is on dead centre): it cannot move the gear");
    /* folding shortens the jack: it extends to deploy and retracts to stow */
    bool shortens = per_fold < 0.0;
    gear->deploy_valve = shortens ? lg_jack_extend : lg_jack_retract;
    gear->stow_valve = shortens ? lg_jack_retract : lg_jack_extend;
    double retracted = g->actuator_retracted_length_m > 0.0 ? g->actuator_retracted_length_m
                                                           : (shortens ? l0 - j->stroke_m : l0);
    double x0 = l0 - retracted;
    if (retracted <= 0.0 || x0 < -1e-9 || x0 > j->stroke_m + 1e-9) {
        snprintf(msg, sizeof msg,
                 "actuator: the deployed distance between the jack's ends (%.4f m) puts its extension at %.4f m, "
                 "outside its stroke 0 .. %.4f m (check stroke_m and retracted_length_m)",
                 l0, x0, j->stroke_m);
        return gear_error(err, g, msg);
    }
    gear->jack_retracted_length_m = retracted;
    /* the damper row: a distance constraint with ERP 0 is a damper of
     * coefficient 1 / CFM on the rate of the distance (ODE manual's
     * ERP = h kp / (h kp + kd), CFM = 1 / (h kp + kd) with kp = 0); the
     * actuator element sets CFM every step, it starts inert */
    lgVec3 aw = pose_point(pose, gear->actuator_airframe_b), ew = pose_point(pose, end_b);
    gear->jack_damper = dJointCreateDBall(sim->world, 0);
    dJointAttach(gear->jack_damper, sim->airframe, gear->actuator_body);
    dJointSetDBallAnchor1(gear->jack_damper, aw.x, aw.y, aw.z);
    dJointSetDBallAnchor2(gear->jack_damper, ew.x, ew.y, ew.z);
    dJointSetDBallParam(gear->jack_damper, dParamERP, 0.0);
    dJointSetDBallParam(gear->jack_damper, dParamCFM, 1e9);
    return LG_OK;
}

static int build_gear(lgSim *sim, lgGear *gear, const lgPose *pose, lgError *err)
{
    const lgGearDef *g = gear->def;
    dWorldID w = sim->world;
    lgVec3 d = lg_v3(0, 0, 1); /* deployed struts hang straight down */
    lgVec3 f = lg_v3_unit(lg_v3_from(g->fold_direction));
    if (fabs(lg_v3_dot(f, d)) > 1e-6)
        return gear_error(err, g, "fold_direction must be perpendicular to the strut (no z component)");
    lgVec3 axis = lg_v3_cross(d, f); /* + rotation about it moves the strut's lower end along f */
    lgVec3 a = lg_v3_from(g->hinge_m);
    lgVec3 strut_end = lg_v3_add(a, lg_v3_scale(d, g->strut.length_m));
    lgVec3 axle = gear_axle_b(g, d);
    lgVec3 axle_dir = lg_v3_unit(lg_v3_cross(d, lg_v3(1, 0, 0)));
    gear->hinge_b = a;
    gear->strut_dir_b = d;
    gear->fold_dir_b = f;
    gear->fold_axis_b = axis;

    gear->strut = make_link(w, pose, &g->strut, a, strut_end);
    /* The strut-airframe joint: a hinge about the fold axis, or, with the
     * strut's bending out of its fold plane modelled, a universal joint
     * whose second axis (strut_dir x fold axis) is held by a rotational
     * spring-damper (the strut_bending element): the strut's bending
     * compliance lumped at its root. */
    double h = sim->def.dt_s;
    lgVec3 bend_axis = lg_v3_unit(lg_v3_cross(d, axis));
    gear->bend_axis_b = bend_axis;
    if (g->strut_bending_stiffness_nmprad > 0.0) {
        dJointID u = dJointCreateUniversal(w, 0);
        dJointAttach(u, sim->airframe, gear->strut);
        lgVec3 aw = pose_point(pose, a), ax1 = pose_dir(pose, axis), ax2 = pose_dir(pose, bend_axis);
        dJointSetUniversalAnchor(u, aw.x, aw.y, aw.z);
        set_universal_axes(u, ax1, ax2);
        gear->strut_universal = true;
        gear->strut_hinge = u;
    } else {
        gear->strut_hinge = make_hinge(w, gear->strut, sim->airframe, pose_point(pose, a), pose_dir(pose, axis));
    }
    /* The deployed stop. A single-bar gear's actuator holds its strut
     * against a stop at the strut hinge; a four-bar gear's deployed
     * position is set by a stop between the side stay's links at the knee
     * (as on real stays), so the strut hinge has none. A rigid stop would
     * turn every contact into a step-size-dependent impulse, so each stop
     * is a stiff spring-damper that ODE applies implicitly (manual:
     * ERP = h k / (h k + c), CFM = 1 / (h k + c)), stable at any step. The
     * fold is + about the fold axis of the strut relative to the airframe:
     * the hinge's body 1 is the strut (angle = fold), the universal's is
     * the airframe (angle 1 = -fold). */
    /* The up-stop (stowed_angle_deg) is a stop at the strut hinge on the
     * folding side, the same kind of implicit spring-damper. */
    double up = g->stowed_angle_deg > 0.0 ? g->stowed_angle_deg * DEG : 0.0;
    if (g->type == lg_gear_single_bar) {
        /* ODE's hinge angle wraps at 180 deg: a stop just short of it keeps a
         * complete fold from reading as -180 and kicking off the deployed stop */
        /* the deployed side is the deployed_stop element's (explicit: the
         * gear's fore-aft spring-back rides on it, and an implicit stop would
         * add backward Euler's damping omega h / 2); the joint's limit is
         * only the far one */
        double fold_limit = up > 0.0 ? up : 0.99 * M_PI;
        if (gear->strut_universal)
            set_implicit_spring(gear->strut_hinge, dParamLoStop, dParamHiStop, dParamStopERP, dParamStopCFM,
                                -fold_limit, dInfinity, h, g->deployed_stop_stiffness_nmprad,
                                g->deployed_stop_damping_nmsprad);
        else
            set_implicit_spring(gear->strut_hinge, dParamLoStop, dParamHiStop, dParamStopERP, dParamStopCFM,
                                -dInfinity, fold_limit, h, g->deployed_stop_stiffness_nmprad,
                                g->deployed_stop_damping_nmsprad);
    } else if (up > 0.0) {
        if (gear->strut_universal)
            set_implicit_spring(gear->strut_hinge, dParamLoStop, dParamHiStop, dParamStopERP, dParamStopCFM, -up,
                                dInfinity, h, g->deployed_stop_stiffness_nmprad, g->deployed_stop_damping_nmsprad);
        else
            set_implicit_spring(gear->strut_hinge, dParamLoStop, dParamHiStop, dParamStopERP, dParamStopCFM,
                                -dInfinity, up, h, g->deployed_stop_stiffness_nmprad, g->deployed_stop_damping_nmsprad);
    }
    dJointSetFeedback(gear->strut_hinge, &gear->strut_hinge_feedback);

    /* sprung extension: a rod from the strut's end to the axle */
    gear->extension = dBodyCreate(w);
    {
        double m = g->extension_mass_kg, len = g->extension_length_m, r = 0.5 * sqrt(g->strut.section_m2);
        set_axisymmetric_mass(gear->extension, m, 0.5 * m * r * r, m * (3.0 * r * r + len * len) / 12.0, d);
        lgVec3 c = pose_point(pose, lg_v3_add(strut_end, lg_v3_scale(d, 0.5 * len)));
        dBodySetPosition(gear->extension, c.x, c.y, c.z);
        set_body_rotation(gear->extension, pose);
    }
    gear->slider = dJointCreateSlider(w, 0);
    dJointAttach(gear->slider, gear->extension, gear->strut);
    lgVec3 dw = pose_dir(pose, d);
    dJointSetSliderAxis(gear->slider, dw.x, dw.y, dw.z);
    dJointSetFeedback(gear->slider, &gear->slider_feedback); /* the torque link's torsion (lg_sensors.c) */

    /* steerable or castoring gears: a fork on a swivel about the strut axis */
    gear->axle_carrier = gear->extension;
    lgVec3 swivel_b = lg_v3_add(strut_end, lg_v3_scale(d, g->extension_length_m));
    if (g->steering.mode != lg_steer_fixed) {
        const lgSteeringDef *st = &g->steering;
        gear->fork = dBodyCreate(w);
        set_axisymmetric_mass(gear->fork, st->fork_mass_kg, st->fork_inertia_kgm2, st->fork_inertia_kgm2, d);
        lgVec3 c = pose_point(pose, lg_v3_sub(swivel_b, lg_v3(0.5 * st->trail_m, 0, 0)));
        dBodySetPosition(gear->fork, c.x, c.y, c.z);
        set_body_rotation(gear->fork, pose);
        gear->swivel = make_hinge(w, gear->fork, gear->extension, pose_point(pose, swivel_b), dw);
        double limit = st->max_angle_deg * M_PI / 180.0;
        dJointSetHingeParam(gear->swivel, dParamLoStop, -limit);
        dJointSetHingeParam(gear->swivel, dParamHiStop, limit);
        bool compliant = lg_swivel_compliant(st); /* a torque link or an orifice damper (lg_swivel_sim.c) */
        if (st->mode == lg_steer_castoring || compliant) {
            /* shimmy damper as an implicit velocity constraint: a motor with
             * target rate 0 and CFM = 1/c acts as a damper of coefficient c;
             * a steered gear with a torque link is held through the link
             * (the swivel element), its motor only the linear damper */
            bool linear = st->damper_law == 0;
            dJointSetHingeParam(gear->swivel, dParamVel, 0.0);
            dJointSetHingeParam(gear->swivel, dParamFMax, linear ? lg_swivel_damper_fmax_nm(st) : 0.0);
            dJointSetHingeParam(gear->swivel, dParamCFM, st->damping_nmsprad > 0.0 ? 1.0 / st->damping_nmsprad : 1e9);
        }
        gear->axle_carrier = gear->fork;
    }

    /* wheel spinning on the axle */
    gear->wheel = dBodyCreate(w);
    if (!sim->def.solver_wheel_gyro_implicit) /* explicit (the wheel_gyroscopic element): no numerical damping of its yawing */
        dBodySetGyroscopicMode(gear->wheel, 0);
    set_axisymmetric_mass(gear->wheel, g->wheel.mass_kg, g->wheel.spin_inertia_kgm2, 0.5 * g->wheel.spin_inertia_kgm2,
                          axle_dir);
    lgVec3 axle_w = pose_point(pose, axle);
    dBodySetPosition(gear->wheel, axle_w.x, axle_w.y, axle_w.z);
    set_body_rotation(gear->wheel, pose);
    gear->axle = make_hinge(w, gear->wheel, gear->axle_carrier, axle_w, pose_dir(pose, axle_dir));
    dJointSetFeedback(gear->axle, &gear->axle_feedback);
    gear->unsprung_mass_kg = g->extension_mass_kg + g->wheel.mass_kg + (gear->fork ? g->steering.fork_mass_kg : 0.0);

    lgVec3 actuator_end_b;
    if (g->type == lg_gear_four_bar) {
        lgVec3 c = lg_v3_add(a, lg_v3_scale(d, g->stay_strut_attach_m));
        lgVec3 b = lg_v3_from(g->stay_airframe_hinge_m);
        lgVec3 knee;
        int rc = solve_knee(g, a, c, b, axis, &knee, &gear->knee_offset_deg, err);
        if (rc != LG_OK)
            return rc;
        gear->stay_lower = make_link(w, pose, &g->stay_lower, c, knee);
        gear->stay_upper = make_link(w, pose, &g->stay_upper, knee, b);
        gear->stay_lower_dir_b = lg_v3_unit(lg_v3_sub(knee, c));
        gear->stay_upper_dir_b = lg_v3_unit(lg_v3_sub(b, knee));
        lgVec3 axis_w = pose_dir(pose, axis);
        /* A determinate loop: four parallel hinges would over-constrain the
         * closed loop in 3-D (three redundant rows that ODE would share out
         * by its regularisation, not by the structure). Real side stays have
         * a spherical bearing at the airframe and a universal at the strut:
         * a ball at the airframe hinge B and, at the strut C, a universal
         * joint free about the fold axis and about the axis across the lower
         * link in the fold plane, locked only in twist about the link, so
         * the stay cannot spin about its own line. With the knee hinge and
         * the strut joint the count is exact: 3 bodies x 6 = 18 freedoms,
         * constraints 5 (strut hinge) + 4 + 5 + 3 = 17, one freedom left:
         * the fold, held by the knee stop (and by the strut bending spring
         * when that universal replaces the strut hinge: 4 + 4 + 5 + 3 = 16,
         * two freedoms, two springs). */
        lgVec3 cw = pose_point(pose, c), kw = pose_point(pose, knee), bw = pose_point(pose, b);
        dJointID u = dJointCreateUniversal(w, 0);
        dJointAttach(u, gear->strut, gear->stay_lower);
        lgVec3 across = lg_v3_unit(lg_v3_cross(gear->stay_lower_dir_b, axis));
        lgVec3 across_w = pose_dir(pose, across);
        dJointSetUniversalAnchor(u, cw.x, cw.y, cw.z);
        set_universal_axes(u, axis_w, across_w);
        gear->stay_strut_joint = u;
        gear->knee_hinge = make_hinge(w, gear->stay_upper, gear->stay_lower, kw, axis_w);
        gear->stay_airframe_joint = dJointCreateBall(w, 0);
        dJointAttach(gear->stay_airframe_joint, gear->stay_upper, sim->airframe);
        dJointSetBallAnchor(gear->stay_airframe_joint, bw.x, bw.y, bw.z);
        dJointSetFeedback(gear->stay_airframe_joint, &gear->stay_airframe_feedback);
        dJointSetFeedback(gear->stay_strut_joint, &gear->stay_strut_feedback);
        dJointSetFeedback(gear->knee_hinge, &gear->knee_feedback);
        /* The knee stop: the knee cannot straighten past its deployed angle
         * (the links' angle at K grows toward 180 deg as the knee straightens).
         * The knee hinge's angle is the upper link's rotation about the axis
         * relative to the lower one; +angle straightens the knee when it
         * swings K->B away from K->C. */
        lgVec3 kb = lg_v3_sub(b, knee), kc = lg_v3_sub(c, knee);
        gear->knee_straighten_sign = lg_v3_dot(lg_v3_cross(axis, kb), kc) < 0.0 ? 1.0 : -1.0;
        /* a down-lock starts locked: the knee held both ways */
        lg_knee_set_stop(sim, gear, g->lock_present);
        bool at_knee = g->actuator_attach == lg_attach_knee;
        if (at_knee) {
            gear->actuator_body = gear->stay_lower;
            actuator_end_b = knee;
        } else {
            gear->actuator_body = gear->strut;
            actuator_end_b = lg_v3_add(a, lg_v3_scale(d, g->actuator_strut_attach_m));
        }
        gear->actuator_length_per_fold_m = actuator_length_per_fold_m(
            a, axis, c, knee, b, at_knee, actuator_end_b, lg_v3_from(g->actuator_airframe_point_m));
    } else {
        gear->actuator_body = gear->strut;
        actuator_end_b = lg_v3_add(a, lg_v3_scale(d, g->actuator_strut_attach_m));
        gear->actuator_length_per_fold_m = actuator_length_per_fold_m(a, axis, a, a, a, false, actuator_end_b,
                                                                      lg_v3_from(g->actuator_airframe_point_m));
    }
    gear->actuator_airframe_b = lg_v3_from(g->actuator_airframe_point_m);
    if (lg_v3_len(lg_v3_sub(actuator_end_b, gear->actuator_airframe_b)) < 1e-3)
        return gear_error(err, g, "actuator.airframe_point_m coincides with the actuator's linkage end");
    lgVec3 end_w = pose_point(pose, actuator_end_b);
    dVector3 local;
    dBodyGetPosRelPoint(gear->actuator_body, end_w.x, end_w.y, end_w.z, local);
    gear->actuator_local = lg_v3_ode(local);
    /* commands: none yet; a jack's valve selected to deploy (the gear-down line pressurised) */
    gear->command = (lgGearCommandState){.valve = lg_jack_hold, .retract_s = -1.0, .extend_s = -1.0};
    gear->results.lock_unlocked_s = gear->results.stowed_s = gear->results.deployed_s = -1.0;
    gear->results.min_jack_extension_m = INFINITY;
    gear->results.max_jack_extension_m = -INFINITY;
    if (g->actuator_law == lg_actuator_hydraulic) {
        int rc = build_jack(sim, gear, pose, actuator_end_b, err);
        if (rc != LG_OK)
            return rc;
        gear->command.valve = gear->deploy_valve;
    }
    return LG_OK;
}

/* Place the airframe so that the lowest tyre bottom is gear_height_m above
 * the surface (z = 0, z down). */
static lgPose initial_pose(const lgScenarioDef *sc, int first_gear, int gear_end)
{
    lgPose pose;
    lg_euler_to_matrix(sc->initial.roll_deg * DEG, sc->initial.pitch_deg * DEG, sc->initial.yaw_deg * DEG, pose.r);
    pose.p = lg_v3(0, 0, 0);
    double lowest = -INFINITY;
    for (int i = first_gear; i < gear_end; i++) {
        const lgGearDef *g = &sc->model.gears[i];
        lgVec3 d = lg_v3(0, 0, 1);
        lgVec3 axle_dir = lg_v3_unit(lg_v3_cross(d, lg_v3(1, 0, 0)));
        double z = wheel_bottom_z(pose_point(&pose, gear_axle_b(g, d)), pose_dir(&pose, axle_dir), g->tyre.radius_m);
        if (z > lowest)
            lowest = z;
    }
    pose.p.z = -sc->initial.gear_height_m - lowest;
    return pose;
}

static void set_initial_velocities(lgSim *sim, const lgPose *pose)
{
    const lgInitialDef *in = &sim->def.initial;
    double track = (in->yaw_deg - in->crab_deg) * DEG; /* the ground speed is along the track */
    lgVec3 v_cg = lg_v3(in->speed_mps * cos(track), in->speed_mps * sin(track), in->sink_rate_mps);
    lgVec3 omega = pose_dir(pose, lg_v3(in->roll_rate_dps * DEG, in->pitch_rate_dps * DEG, in->yaw_rate_dps * DEG));
    dBodyID bodies[LG_GEAR_BODY_MAX * LG_MAX_GEARS + 1];
    int count = 0;
    bodies[count++] = sim->airframe;
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *g = &sim->gears[i];
        count += lg_gear_bodies(g, bodies + count, NULL);
    }
    for (int k = 0; k < count; k++) {
        lgVec3 r = lg_v3_sub(lg_v3_ode(dBodyGetPosition(bodies[k])), pose->p);
        lgVec3 v = lg_v3_add(v_cg, lg_v3_cross(omega, r));
        dBodySetLinearVel(bodies[k], v.x, v.y, v.z);
        dBodySetAngularVel(bodies[k], omega.x, omega.y, omega.z);
    }
    if (in->wheels_spinning) {
        for (int i = 0; i < sim->gear_count; i++) {
            lgGear *g = &sim->gears[i];
            dVector3 axis;
            dJointGetHingeAxis(g->axle, axis);
            /* rolling at the ground speed along the heading; + rolling forward = about -axle */
            double spin = in->speed_mps * cos(in->crab_deg * DEG) / g->def->tyre.radius_m;
            dBodySetAngularVel(g->wheel, omega.x - spin * axis[0], omega.y - spin * axis[1], omega.z - spin * axis[2]);
        }
    }
}

/* The steady wind (blowing from wind_from_deg: the air moves the other
 * way) and, for a model with aero data, the lift scale that makes the lift
 * fraction x weight at the reference state: the reference airspeed
 * (environment.lift.reference_speed_mps, or the initial ground speed) and
 * angle of attack, in still air (a headwind then adds lift). */
/* The scenario file, and that the lift group's reference state is its keys' defaults. */
static const char *lift_default_origin(const lgScenarioDef *sc, char *buf, size_t n)
{
    snprintf(buf, n, "%.*s (environment.lift not given: its defaults)", (int)(n - 48), sc->source_path);
    return buf;
}

static int set_aerodynamics(lgSim *sim, lgError *err)
{
    const lgScenarioDef *sc = &sim->def;
    const lgEnvironmentDef *env = &sc->environment;
    double from = env->wind_from_deg * DEG;
    sim->airframe_loads.wind_w = lg_v3(-env->wind_speed_mps * cos(from), -env->wind_speed_mps * sin(from), 0.0);
    lgAeroDef *aero = &sim->def.model.airframe.aero;
    if (!sc->model.airframe.aero_present || sc->drop_test.enabled || sc->static_loads.enabled || !env->lift_scaled ||
        env->lift_constant)
        return LG_OK; /* no scale: the data's own lift, or the constant design lift in its place */
    if (env->lift_fraction == 0.0) {
        aero->lift_scale = 0.0;
        return LG_OK;
    }
    /* the reference airspeed: given, or the initial one (the ground velocity
     * along the track, less the wind) */
    double track = (sc->initial.yaw_deg - sc->initial.crab_deg) * DEG;
    lgVec3 ground = lg_v3(sc->initial.speed_mps * cos(track), sc->initial.speed_mps * sin(track),
                          sc->initial.sink_rate_mps);
    double speed = env->lift_reference_speed_mps > 0.0
                       ? env->lift_reference_speed_mps
                       : lg_v3_len(lg_v3_sub(ground, sim->airframe_loads.wind_w));
    double alpha = env->lift_reference_alpha_deg * DEG;
    double weight = sim->total_mass_kg * env->gravity_mps2;
    double scale = lg_aero_lift_scale(aero, env->lift_fraction, weight, env->air_density_kgpm3, speed, alpha);
    if (!isfinite(scale)) {
        char where[LG_PATH_MAX + 64];
        snprintf(err->message, sizeof err->message,
                 "%s: environment.lift: no positive lift to scale to fraction x weight at the reference state "
                 "(reference_alpha_deg = %g, airspeed %g m/s): model %s's airframe.aero gives CL = %g there; set "
                 "environment.lift.reference_alpha_deg (and reference_speed_mps) where the data lift",
                 env->lift_origin[0] ? env->lift_origin : lift_default_origin(sc, where, sizeof where),
                 env->lift_reference_alpha_deg, speed,
                 sc->model.name,
                 aero->lift_0 + aero->lift_alpha_per_rad * alpha);
        return LG_BAD_INPUT;
    }
    aero->lift_scale = scale;
    return LG_OK;
}

/* The knee's stops: unlocked, the knee cannot straighten past deployed and
 * folds freely; locked, it is held at deployed both ways (lo = hi = 0). */
void lg_knee_set_stop(lgSim *sim, lgGear *gear, bool locked)
{
    const lgGearDef *g = gear->def;
    double lo = -dInfinity, hi = dInfinity;
    if (locked)
        lo = hi = 0.0;
    else if (gear->knee_straighten_sign > 0.0)
        hi = 0.0;
    else
        lo = 0.0;
    set_implicit_spring(gear->knee_hinge, dParamLoStop, dParamHiStop, dParamStopERP, dParamStopCFM, lo, hi,
                        sim->def.dt_s, g->deployed_stop_stiffness_nmprad, g->deployed_stop_damping_nmsprad);
}

/* The gear bodies' mass, first moment and inertia about the vehicle CG, in
 * body axes, as built (every body starts with the airframe's orientation). */
typedef struct lgGearMass {
    double mass_kg;
    lgVec3 moment_kgm;   /* sum m r */
    double inertia[9];   /* about the vehicle CG, row-major */
} lgGearMass;

static void add_parallel_axis(double *inertia, double m, lgVec3 r, double sign)
{
    double rr[3] = {r.x, r.y, r.z}, r2 = lg_v3_dot(r, r);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            inertia[i * 3 + j] += sign * m * ((i == j ? r2 : 0.0) - rr[i] * rr[j]);
}

static lgGearMass gear_mass_of(const lgSim *sim)
{
    const lgPose *pose = &sim->build_pose;
    lgGearMass gm = {0};
    for (int i = 0; i < sim->gear_count; i++) {
        dBodyID list[LG_GEAR_BODY_MAX];
        int n = lg_gear_bodies(&sim->gears[i], list, NULL);
        for (int k = 0; k < n; k++) {
            dMass bm;
            dBodyGetMass(list[k], &bm);
            lgVec3 d = lg_v3_sub(lg_v3_ode(dBodyGetPosition(list[k])), pose->p);
            const double *R = pose->r; /* world -> body: R^T d */
            lgVec3 r = lg_v3(R[0] * d.x + R[3] * d.y + R[6] * d.z, R[1] * d.x + R[4] * d.y + R[7] * d.z,
                             R[2] * d.x + R[5] * d.y + R[8] * d.z);
            gm.mass_kg += bm.mass;
            gm.moment_kgm = lg_v3_add(gm.moment_kgm, lg_v3_scale(r, bm.mass));
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    gm.inertia[a * 3 + b] += bm.I[a * 4 + b];
            add_parallel_axis(gm.inertia, bm.mass, r, 1.0);
        }
    }
    return gm;
}

static int build_world_once(lgSim *sim, const lgGearMass *gear_mass, lgError *err);

/* The model gives the whole vehicle's mass and inertia about its CG (the
 * body-axes origin); the airframe body gets what the gear bodies leave, and
 * its CG sits where the vehicle's CG comes out right. The gear's share is
 * measured on a first build; the second build places the airframe body. A
 * drop-test carriage is a rig: its mass is its own. */
static int build_world_twice(lgSim *sim, lgError *err);

struct build_call {
    lgSim *sim;
    lgError *err;
};

static int build_call(void *arg)
{
    struct build_call *b = arg;
    return build_world_twice(b->sim, b->err);
}

/* ODE rejecting a body the model's numbers produce (a derived inertia that
 * is not positive definite, say) is bad input, never ODE's abort. */
int lg_build_world(lgSim *sim, lgError *err)
{
    struct build_call b = {sim, err};
    char why[400];
    int rc;
    if (lg_ode_call(build_call, &b, &rc, why, sizeof why) != 0) {
        snprintf(err->message, sizeof err->message,
                 "%.400s:%d: the model's numbers give a body that ODE rejects (%s)", sim->def.model.source_path,
                 sim->def.model.airframe.source_line, why);
        lg_destroy_world(sim);
        return LG_BAD_INPUT;
    }
    return rc;
}

static int build_world_twice(lgSim *sim, lgError *err)
{
    lgGearMass gear_mass = {0};
    if (!sim->def.drop_test.enabled) {
        int rc = build_world_once(sim, NULL, err);
        if (rc == LG_OK)
            gear_mass = gear_mass_of(sim);
        lg_destroy_world(sim);
        if (rc != LG_OK)
            return rc;
    }
    return build_world_once(sim, sim->def.drop_test.enabled ? NULL : &gear_mass, err);
}

static int build_world_once(lgSim *sim, const lgGearMass *gear_mass, lgError *err)
{
    const lgScenarioDef *sc = &sim->def;
    const lgModelDef *model = &sc->model;
    sim->world = dWorldCreate();
    sim->world_threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(sim->world, dThreadingImplementationGetFunctions(sim->world_threading),
                                         sim->world_threading);
    sim->world_failed = false;
    dWorldSetGravity(sim->world, 0, 0, sc->environment.gravity_mps2);
    dWorldSetERP(sim->world, sc->solver_erp);
    dWorldSetCFM(sim->world, sc->solver_cfm);

    int first = 0, end = model->gear_count;
    if (sc->drop_test.enabled) {
        for (int i = 0; i < model->gear_count; i++)
            if (strcmp(model->gears[i].name, sc->drop_test.gear) == 0)
                first = i, end = i + 1;
    }
    /* the landing surface: a kinematic body moved by the deck motion */
    sim->deck = dBodyCreate(sim->world);
    dBodySetKinematic(sim->deck);
    lg_deck_update(sim, 0.0);
    lgPose pose = initial_pose(sc, first, end);
    if (sc->static_loads.enabled) { /* the inertia-relieved gravity of the case, fixed with the airframe */
        lgVec3 g = lg_static_gravity_w(sc, pose.r);
        dWorldSetGravity(sim->world, g.x, g.y, g.z);
    }
    /* gear_height_m is above the deck where the airframe is at t = 0 */
    {
        lgVec3 n_down = lg_v3_scale(sim->surface_up_w, -1.0);
        lgVec3 o = lg_v3_ode(dBodyGetPosition(sim->deck));
        /* world z of the deck plane at the airframe's x, y */
        double plane_z = o.z - (n_down.x * (pose.p.x - o.x) + n_down.y * (pose.p.y - o.y)) / n_down.z;
        pose.p.z += plane_z;
    }
    for (int i = 0; i < sc->obstacle_count; i++) {
        if (lg_obstacle_init(&sim->obstacles[i], &sc->obstacles[i]) != 0) {
            const char *why = lg_obstacle_check(&sc->obstacles[i]);
            snprintf(err->message, sizeof err->message, "%s:%d: obstacles[%d] (%s): %s", sc->source_path,
                     sc->obstacles[i].source_line, i,
                     sc->obstacles[i].name, why ? why : "not a valid convex shape");
            return LG_BAD_INPUT;
        }
    }
    sim->obstacle_count = sc->obstacle_count;

    sim->airframe = dBodyCreate(sim->world);
    dMass m;
    const lgAirframeDef *af = &model->airframe;
    sim->airframe_cg_b = lg_v3(0, 0, 0);
    if (gear_mass) {
        double m_af = af->mass_kg - gear_mass->mass_kg;
        if (!(m_af > 0.05 * af->mass_kg)) {
            snprintf(err->message, sizeof err->message,
                     "%s:%d: airframe.mass_kg = %g kg is the whole vehicle's mass, but the gear bodies alone weigh %.6g kg",
                     model->source_path, af->source_line, af->mass_kg, gear_mass->mass_kg);
            return LG_BAD_INPUT;
        }
        lgVec3 c = lg_v3_scale(gear_mass->moment_kgm, -1.0 / m_af);
        /* the vehicle's inertia about its CG, less the gear's, less the airframe body's own offset */
        double inertia[9] = {af->ixx_kgm2, 0.0, -af->ixz_kgm2, 0.0, af->iyy_kgm2, 0.0, -af->ixz_kgm2, 0.0, af->izz_kgm2};
        for (int k = 0; k < 9; k++)
            inertia[k] -= gear_mass->inertia[k];
        add_parallel_axis(inertia, m_af, c, -1.0);
        dMassSetParameters(&m, m_af, 0, 0, 0, inertia[0], inertia[4], inertia[8], inertia[1], inertia[2], inertia[5]);
        if (!dMassCheck(&m) || inertia[0] <= 0.0 || inertia[4] <= 0.0 || inertia[8] <= 0.0) {
            snprintf(err->message, sizeof err->message,
                     "%s:%d: airframe.inertia is the whole vehicle's about its CG, but the gear bodies alone take more "
                     "(what remains for the airframe is not positive definite)",
                     model->source_path, af->source_line);
            return LG_BAD_INPUT;
        }
        sim->airframe_cg_b = c;
    } else {
        double mass = sc->drop_test.enabled ? sc->drop_test.carriage_mass_kg : af->mass_kg;
        double scale = mass / af->mass_kg; /* a carriage keeps the airframe's radii of gyration */
        /* ODE's off-diagonal entry is the product of inertia with its sign: -Ixz */
        dMassSetParameters(&m, mass, 0, 0, 0, af->ixx_kgm2 * scale, af->iyy_kgm2 * scale, af->izz_kgm2 * scale, 0.0,
                           -af->ixz_kgm2 * scale, 0.0);
    }
    dBodySetMass(sim->airframe, &m);
    lgVec3 cg_w = pose_point(&pose, sim->airframe_cg_b);
    dBodySetPosition(sim->airframe, cg_w.x, cg_w.y, cg_w.z);
    set_body_rotation(sim->airframe, &pose);
    sim->build_pose = pose;
    if (sc->drop_test.enabled) {
        /* carriage on a vertical rail: no rotation, no horizontal motion */
        sim->drop_rail = dJointCreateSlider(sim->world, 0);
        dJointAttach(sim->drop_rail, sim->airframe, 0);
        dJointSetSliderAxis(sim->drop_rail, 0, 0, 1);
    }

    sim->gear_count = 0;
    for (int i = first; i < end; i++) {
        lgGear *gear = &sim->gears[sim->gear_count++];
        memset(gear, 0, sizeof *gear);
        gear->def = &model->gears[i];
        int rc = build_gear(sim, gear, &pose, err);
        if (rc != LG_OK)
            return rc;
    }
    sim->total_mass_kg = m.mass;
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *g = &sim->gears[i];
        dBodyID list[LG_GEAR_BODY_MAX];
        int n = lg_gear_bodies(g, list, NULL);
        for (int k = 0; k < n; k++) {
            dMass bm;
            dBodyGetMass(list[k], &bm);
            sim->total_mass_kg += bm.mass;
        }
    }
    set_initial_velocities(sim, &pose);
    return set_aerodynamics(sim, err);
}

void lg_destroy_world(lgSim *sim)
{
    if (sim->world) {
        dWorldSetStepThreadingImplementation(sim->world, NULL, NULL);
        dWorldDestroy(sim->world);
    }
    sim->world = 0;
    if (sim->world_threading) {
        /* a step abandoned by ODE's error handler leaves its jobs queued
         * and ODE asserts when such an implementation is freed: it is
         * kept (reachable) until the process ends instead */
        if (sim->world_failed)
            lg_ode_keep_abandoned(sim->world_threading);
        else
            dThreadingFreeImplementation(sim->world_threading);
    }
    sim->world_threading = 0;
    sim->world_failed = false;
}

void lg_set_initial_velocities(lgSim *sim) { set_initial_velocities(sim, &sim->build_pose); }
