/* lg_frames.c - frames on ODE bodies: body-axis <-> world conversions, deck
 * axes, Euler angles, and the list of a gear's bodies. Every other file of
 * src/sim/ uses these; they use nothing of the simulation but its structs. */
#include "sim/lg_sim_internal.h"

lgVec3 lg_v3_ode(const dReal *v) { return lg_v3(v[0], v[1], v[2]); }

lgVec3 lg_body_to_world_dir(dBodyID body, lgVec3 v)
{
    dVector3 r;
    dBodyVectorToWorld(body, v.x, v.y, v.z, r);
    return lg_v3_ode(r);
}

lgVec3 lg_world_to_body_dir(dBodyID body, lgVec3 v)
{
    dVector3 r;
    dBodyVectorFromWorld(body, v.x, v.y, v.z, r);
    return lg_v3_ode(r);
}

lgVec3 lg_body_point_world(dBodyID body, lgVec3 p)
{
    dVector3 r;
    dBodyGetRelPointPos(body, p.x, p.y, p.z, r);
    return lg_v3_ode(r);
}

lgVec3 lg_point_velocity(dBodyID body, lgVec3 p_world)
{
    dVector3 r;
    dBodyGetPointVel(body, p_world.x, p_world.y, p_world.z, r);
    return lg_v3_ode(r);
}

lgVec3 lg_world_to_deck_point(const lgSim *sim, lgVec3 p_world)
{
    dVector3 r;
    dBodyGetPosRelPoint(sim->deck, p_world.x, p_world.y, p_world.z, r);
    return lg_v3_ode(r);
}

/* Body-axes points of the airframe are about the model's reference point
 * (the vehicle's CG); the airframe body's own origin is its CG, which sits
 * apart from it by what the gear bodies take (airframe_cg_b). */
lgVec3 lg_airframe_point_world(const lgSim *sim, lgVec3 p_b)
{
    return lg_body_point_world(sim->airframe, lg_v3_sub(p_b, sim->airframe_cg_b));
}

lgVec3 lg_airframe_origin_world(const lgSim *sim) { return lg_airframe_point_world(sim, lg_v3(0, 0, 0)); }

lgVec3 lg_airframe_origin_velocity(const lgSim *sim)
{
    return lg_point_velocity(sim->airframe, lg_airframe_origin_world(sim));
}

void lg_body_euler(dBodyID body, double *roll, double *pitch, double *yaw)
{
    lg_euler_from_matrix(dBodyGetRotation(body), 4, roll, pitch, yaw); /* ODE: rows of 4 */
}

int lg_gear_bodies(const lgGear *g, dBodyID bodies[LG_GEAR_BODY_MAX], const char *names[LG_GEAR_BODY_MAX])
{
    const dBodyID all[LG_GEAR_BODY_MAX] = {g->strut, g->extension, g->fork, g->wheel, g->stay_lower, g->stay_upper};
    static const char *const all_names[LG_GEAR_BODY_MAX] = {"strut", "extension", "fork", "wheel", "stay_lower", "stay_upper"};
    int n = 0;
    for (int k = 0; k < LG_GEAR_BODY_MAX; k++) {
        if (!all[k])
            continue;
        bodies[n] = all[k];
        if (names)
            names[n] = all_names[k];
        n++;
    }
    return n;
}

double lg_gear_stroke_m(const lgGear *gear)
{
    lgVec3 strut_w = lg_body_to_world_dir(gear->strut, gear->strut_dir_b);
    lgVec3 strut_end = lg_body_point_world(gear->strut, lg_v3_scale(gear->strut_dir_b, 0.5 * gear->def->strut.length_m));
    lgVec3 axle = lg_v3_ode(dBodyGetPosition(gear->wheel));
    return gear->def->extension_length_m - lg_v3_dot(lg_v3_sub(axle, strut_end), strut_w);
}

double lg_gear_inertia_about_hinge_kgm2(const lgGear *g, double closer_m)
{
    dVector3 a;
    if (g->strut_universal)
        dJointGetUniversalAnchor(g->strut_hinge, a);
    else
        dJointGetHingeAnchor(g->strut_hinge, a);
    dBodyID bodies[LG_GEAR_BODY_MAX];
    int n = lg_gear_bodies(g, bodies, NULL);
    double inertia = 0.0;
    for (int k = 0; k < n; k++) {
        dMass bm;
        dBodyGetMass(bodies[k], &bm);
        double d = lg_v3_len(lg_v3_sub(lg_v3_ode(dBodyGetPosition(bodies[k])), lg_v3_ode(a)));
        bool sprung = bodies[k] == g->strut || bodies[k] == g->stay_lower || bodies[k] == g->stay_upper;
        if (!sprung)
            d = fmax(0.0, d - closer_m);
        inertia += bm.mass * d * d;
    }
    return inertia;
}
