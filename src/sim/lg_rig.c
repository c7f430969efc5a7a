/* lg_rig.c - the rolling-road rig (rolling_road): from its time on, the
 * airframe is held at its pose and the surface runs backward under the
 * wheels at the airframe's ground velocity then.
 *
 * The airframe's motion is taken out of every body at once (the airframe
 * and each gear's bodies: the airframe's angular velocity and the velocity
 * its motion gives the body's centre), so the joints' rates are what they
 * were, and the road runs backward along the airframe's heading at its
 * ground speed: a
 * rig's road runs along the gear it tests, so whatever the airframe's
 * sideslip then (a swivel held turned, as a shimmy run holds its kick,
 * steers it into a turn), the wheels roll straight on it. The hold is an
 * ODE fixed joint to the world. */
#include "sim/lg_sim_internal.h"

/* Take out of the body the motion it has with the airframe: the airframe's angular velocity w_a and the
 * velocity v_a + w_a x (r - r_a) of the airframe's point at its centre. */
static void take_out_airframe_motion(dBodyID b, lgVec3 v_a, lgVec3 w_a, lgVec3 r_a)
{
    lgVec3 r = lg_v3_ode(dBodyGetPosition(b));
    lgVec3 v = lg_v3_sub(lg_v3_ode(dBodyGetLinearVel(b)), lg_v3_add(v_a, lg_v3_cross(w_a, lg_v3_sub(r, r_a))));
    lgVec3 w = lg_v3_sub(lg_v3_ode(dBodyGetAngularVel(b)), w_a);
    dBodySetLinearVel(b, v.x, v.y, v.z);
    dBodySetAngularVel(b, w.x, w.y, w.z);
}

void lg_rig_update(lgSim *sim)
{
    if (!sim->def.rolling_road.enabled || sim->rig.on || sim->t_s < sim->def.rolling_road.from_s)
        return;
    /* the ground velocity along the surface: the deck is at rest on a rig (lg_config.c) */
    lgVec3 v = lg_v3_ode(dBodyGetLinearVel(sim->airframe));
    lgVec3 up = sim->surface_up_w;
    lgVec3 along = lg_v3_sub(v, lg_v3_scale(up, lg_v3_dot(v, up)));
    lgVec3 nose = lg_body_to_world_dir(sim->airframe, lg_v3(1, 0, 0));
    lgVec3 heading = lg_v3_unit(lg_v3_sub(nose, lg_v3_scale(up, lg_v3_dot(nose, up))));
    lgVec3 w_a = lg_v3_ode(dBodyGetAngularVel(sim->airframe)), r_a = lg_v3_ode(dBodyGetPosition(sim->airframe));
    for (int i = 0; i < sim->gear_count; i++) {
        dBodyID bodies[LG_GEAR_BODY_MAX];
        int n = lg_gear_bodies(&sim->gears[i], bodies, NULL);
        for (int k = 0; k < n; k++)
            take_out_airframe_motion(bodies[k], v, w_a, r_a);
    }
    take_out_airframe_motion(sim->airframe, v, w_a, r_a);
    sim->rig.hold = dJointCreateFixed(sim->world, 0);
    dJointAttach(sim->rig.hold, sim->airframe, 0);
    dJointSetFixed(sim->rig.hold);
    sim->rig.road_velocity_mps = lg_v3_scale(heading, -lg_v3_len(along));
    sim->rig.from_s = sim->t_s;
    sim->rig.on = true;
}
