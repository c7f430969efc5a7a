/* lg_deck.c - the deck stage: the kinematic deck body at its pose at t (a
 * runway at rest, or a ship's deck in heave, pitch, roll and yaw). */
#include "laws/lg_deck_motion.h"
#include "sim/lg_sim_internal.h"

void lg_deck_update(lgSim *sim, double t_s)
{
    lgDeckPose *pose = &sim->deck_pose;
    lg_deck_pose(&sim->def.deck, sim->deck_history.count > 0 ? &sim->deck_history : NULL, t_s, pose);
    if (sim->rig.on) { /* the rolling road's run since the rig engaged */
        double run_s = t_s - sim->rig.from_s;
        const double dv[3] = {sim->rig.road_velocity_mps.x, sim->rig.road_velocity_mps.y, sim->rig.road_velocity_mps.z};
        for (int k = 0; k < 3; k++)
            pose->origin_m[k] += dv[k] * run_s, pose->velocity_mps[k] += dv[k];
    }
    dMatrix3 m;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            m[i * 4 + j] = pose->rotation[i * 3 + j];
        m[i * 4 + 3] = 0.0;
    }
    /* a kinematic body: its pose is set, its velocities are what contacts see */
    dBodySetPosition(sim->deck, pose->origin_m[0], pose->origin_m[1], pose->origin_m[2]);
    dBodySetRotation(sim->deck, m);
    dBodySetLinearVel(sim->deck, pose->velocity_mps[0], pose->velocity_mps[1], pose->velocity_mps[2]);
    dBodySetAngularVel(sim->deck, pose->omega_radps[0], pose->omega_radps[1], pose->omega_radps[2]);
    sim->surface_up_w = lg_body_to_world_dir(sim->deck, lg_v3(0, 0, -1));
}
