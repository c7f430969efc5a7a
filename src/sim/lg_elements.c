/* lg_elements.c - the force elements: ODE plumbing around the pure laws in
 * src/laws/. Each reads the gear's sensors (updated just before), evaluates
 * its law and adds equal and opposite forces to the bodies it joins. */
#include <math.h>

#include "../laws/lg_oleo.h"
#include "../laws/lg_tyre.h"
#include "lg_sim_internal.h"

static void add_force_at(dBodyID body, lgVec3 f, lgVec3 p)
{
    dBodyAddForceAtPos(body, f.x, f.y, f.z, p.x, p.y, p.z);
}

/* Oleo: along the strut between the strut and its sprung extension. */
static void oleo_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    lgOleoForce f = lg_oleo_force(&gear->def->oleo, gear->now.stroke_m, gear->now.stroke_rate_mps);
    gear->now.oleo_force_n = f.total_n;
    lgVec3 dir = lg_body_to_world_dir(gear->strut, gear->strut_dir_b);
    lgVec3 axle = lg_v3_ode(dBodyGetPosition(gear->wheel));
    lgVec3 push = lg_v3_scale(dir, f.total_n); /* + pushes the extension out of the strut */
    add_force_at(gear->extension, push, axle);
    add_force_at(gear->strut, lg_v3_scale(push, -1.0), axle);
}

/* Tyre against the surface plane z = 0 (upward normal surface_up_w). */
static void tyre_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    const lgTyreDef *tyre = &gear->def->tyre;
    lgGearSensors *now = &gear->now;
    lgVec3 up = sim->surface_up_w;
    lgVec3 centre = lg_v3_ode(dBodyGetPosition(gear->wheel));
    dVector3 axis_raw;
    dJointGetHingeAxis(gear->axle, axis_raw);
    lgVec3 axle = lg_v3_unit(lg_v3_ode(axis_raw));

    /* the wheel plane's lowest direction and the radial distance to the surface */
    lgVec3 down = lg_v3_scale(up, -1.0);
    lgVec3 radial = lg_v3_sub(down, lg_v3_scale(axle, lg_v3_dot(down, axle)));
    double cos_camber = lg_v3_len(radial);
    radial = lg_v3_unit(radial);
    double centre_height = lg_v3_dot(centre, up); /* plane through the origin */
    double radial_distance = cos_camber > 1e-6 ? centre_height / cos_camber : INFINITY;
    now->tyre_deflection_m = tyre->radius_m - radial_distance;
    now->tyre_normal_n = now->tyre_longitudinal_n = now->tyre_lateral_n = 0.0;
    now->slip_ratio = now->slip_angle_deg = 0.0;
    now->tyre_force_world_n[0] = now->tyre_force_world_n[1] = now->tyre_force_world_n[2] = 0.0;
    if (now->tyre_deflection_m <= 0.0) {
        gear->tyre_lateral_deflection_m = 0.0;
        return;
    }

    lgVec3 contact = lg_v3_add(centre, lg_v3_scale(radial, radial_distance));
    lgVec3 heading = lg_v3_unit(lg_v3_cross(up, axle));
    lgVec3 right = lg_v3_cross(heading, up);
    lgVec3 v = lg_v3_ode(dBodyGetLinearVel(gear->wheel)); /* the surface is at rest */
    lgTyreInput in = {
        .deflection_m = now->tyre_deflection_m,
        .deflection_rate_mps = -lg_v3_dot(v, up),
        .forward_speed_mps = lg_v3_dot(v, heading),
        .lateral_speed_mps = lg_v3_dot(v, right),
        .spin_radps = now->wheel_speed_radps,
        .friction = sim->def.environment.surface_friction,
    };
    lgTyreOutput out = lg_tyre_forces(tyre, &in);
    /* Semi-implicit spin: the slip force evaluated at the end-of-step spin
     * (linearised), so spin-up is stable at any step; I w' = -R Fx. */
    double arm = radial_distance;
    double k = out.dlong_dspin_nspr > 0.0 ? out.dlong_dspin_nspr : 0.0;
    double fx = out.longitudinal_n / (1.0 + k * arm * sim->def.dt_s / gear->def->wheel.spin_inertia_kgm2);
    double fy = lg_tyre_lateral_step(tyre, &gear->tyre_lateral_deflection_m, out.normal_n, in.forward_speed_mps,
                                     in.lateral_speed_mps, lg_tyre_lateral_limit_n(in.friction, out.normal_n, fx),
                                     sim->def.dt_s);
    lgVec3 force = lg_v3_add(lg_v3_scale(up, out.normal_n),
                             lg_v3_add(lg_v3_scale(heading, fx), lg_v3_scale(right, fy)));
    add_force_at(gear->wheel, force, contact);
    /* rolling resistance: a moment on the wheel about its axle, reacted by the axle */
    lgVec3 moment = lg_v3_scale(axle, -out.rolling_moment_nm); /* + spin is about -axle */
    dBodyAddTorque(gear->wheel, moment.x, moment.y, moment.z);
    dBodyAddTorque(gear->extension, -moment.x, -moment.y, -moment.z);

    now->tyre_normal_n = out.normal_n;
    now->tyre_longitudinal_n = fx;
    now->tyre_lateral_n = fy;
    now->slip_ratio = out.slip_ratio;
    now->slip_angle_deg = out.slip_angle_rad * 180.0 / M_PI;
    now->contact_world_m[0] = contact.x, now->contact_world_m[1] = contact.y, now->contact_world_m[2] = contact.z;
    now->tyre_force_world_n[0] = force.x, now->tyre_force_world_n[1] = force.y, now->tyre_force_world_n[2] = force.z;
}

/* Actuator: constant force along the line between its two ends. */
static void actuator_apply(lgElement *e, lgSim *sim)
{
    lgGear *gear = &sim->gears[e->gear_index];
    lgVec3 a = lg_body_point_world(sim->airframe, gear->actuator_airframe_b);
    lgVec3 b = lg_body_point_world(gear->actuator_body, gear->actuator_local);
    lgVec3 ab = lg_v3_sub(b, a);
    double len = lg_v3_len(ab);
    double force = gear->def->actuator_force_n;
    lgVec3 f = lg_v3_scale(ab, force / len); /* > 0 pushes the ends apart */
    add_force_at(gear->actuator_body, f, b);
    add_force_at(sim->airframe, lg_v3_scale(f, -1.0), a);
    gear->now.actuator_force_n = force;
    gear->now.actuator_length_m = len;
    gear->now.actuator_a_world_m[0] = a.x, gear->now.actuator_a_world_m[1] = a.y, gear->now.actuator_a_world_m[2] = a.z;
    gear->now.actuator_b_world_m[0] = b.x, gear->now.actuator_b_world_m[1] = b.y, gear->now.actuator_b_world_m[2] = b.z;
}

/* Airframe: lift (FAR 25.473 lift = fraction x weight, optionally fading as
 * (V/Vref)^2), drag, the roll-gust moment pulse and a host's wrench. */
static void airframe_loads_apply(lgElement *e, lgSim *sim)
{
    (void)e;
    const lgEnvironmentDef *env = &sim->def.environment;
    dBodyID body = sim->airframe;
    lgVec3 v = lg_v3_ode(dBodyGetLinearVel(body));
    double speed = lg_v3_len(v);
    double weight = sim->total_mass_kg * env->gravity_mps2;
    double lift = env->lift_fraction * weight;
    if (env->lift_reference_speed_mps > 0.0) {
        double ratio = speed / env->lift_reference_speed_mps;
        lift *= fmin(ratio * ratio, 1.0);
    }
    /* lift linear in angle of attack below the reference: derotation after
     * touchdown unloads the wing */
    double alpha_span = env->lift_reference_alpha_deg - env->lift_zero_alpha_deg;
    if (fabs(alpha_span) > 1e-9) {
        lgVec3 vb = lg_world_to_body_dir(body, v);
        double alpha_deg = atan2(vb.z, fmax(vb.x, 1e-3)) * 180.0 / M_PI;
        lift *= fmin(fmax((alpha_deg - env->lift_zero_alpha_deg) / alpha_span, 0.0), 1.0); /* never above fraction x W */
    }
    sim->lift_n = lift;
    lgVec3 f = lg_v3_scale(sim->surface_up_w, lift);
    double cds = sim->def.model.airframe.drag_area_m2;
    if (cds > 0.0 && speed > 0.0 && !sim->def.drop_test.enabled)
        f = lg_v3_sub(f, lg_v3_scale(v, 0.5 * env->air_density_kgpm3 * speed * cds));
    dBodyAddForce(body, f.x, f.y, f.z);
    double t = sim->t_s;
    if (env->gust_duration_s > 0.0 && t >= env->gust_start_s && t < env->gust_start_s + env->gust_duration_s)
        dBodyAddRelTorque(body, env->gust_roll_moment_nm, 0.0, 0.0);
    dBodyAddRelForce(body, sim->external_force_b[0], sim->external_force_b[1], sim->external_force_b[2]);
    dBodyAddRelTorque(body, sim->external_moment_b[0], sim->external_moment_b[1], sim->external_moment_b[2]);
}

static const lgElementClass k_oleo_class = {"oleo", oleo_apply};
static const lgElementClass k_tyre_class = {"tyre", tyre_apply};
static const lgElementClass k_actuator_class = {"actuator", actuator_apply};
static const lgElementClass k_airframe_loads_class = {"airframe_loads", airframe_loads_apply};

void lg_elements_register(lgSim *sim)
{
    sim->element_count = 0;
    sim->airframe_loads.base = (lgElement){&k_airframe_loads_class, -1};
    sim->elements[sim->element_count++] = &sim->airframe_loads.base;
    for (int i = 0; i < sim->gear_count; i++) {
        sim->oleo_elements[i].base = (lgElement){&k_oleo_class, i};
        sim->tyre_elements[i].base = (lgElement){&k_tyre_class, i};
        sim->actuator_elements[i].base = (lgElement){&k_actuator_class, i};
        sim->elements[sim->element_count++] = &sim->oleo_elements[i].base;
        sim->elements[sim->element_count++] = &sim->tyre_elements[i].base;
        sim->elements[sim->element_count++] = &sim->actuator_elements[i].base;
    }
}
