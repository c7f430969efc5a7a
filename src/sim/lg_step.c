/* lg_step.c - one gear step of dt_s, as a pipeline of named stages:
 *
 *   record     when a sample is due, fill the sample record (the channels at t,
 *              with the forces of t) and hand it to the recorder
 *   integrate  the host's wrench, then dWorldStep from t to t + dt (an ODE
 *              failure is an exit-3 error)
 *   commit     elements with state of their own advance it by the step's motion
 *              (the jack's chamber pressures, the down-lock's phase)
 *   reactions  joint feedback (bearing loads) and accelerations over the step
 *   results    peaks, touchdown, collapse, energies, braking and rollout figures
 *   guards     valid range (exit 3), belly strike, stop and end conditions
 * and then, for the new time t + dt (the state a host reads between steps):
 *   deck       move the kinematic deck body to its pose
 *   measure    each gear's sensors from the bodies' state
 *   forces     every force element adds its forces (ODE clears them each step)
 *
 * The step keeps no files: a recorder (src/io/) is a client that receives
 * the sample records. */
#include <math.h>
#include <stdio.h>

#include "sim/lg_sim_internal.h"

static void stage_forces(lgSim *sim)
{
    for (int i = 0; i < sim->element_count; i++)
        if (sim->elements[i]->cls->apply)
            sim->elements[i]->cls->apply(sim->elements[i], sim);
}

void lg_step_prepare(lgSim *sim)
{
    lg_rig_update(sim);
    lg_deck_update(sim, sim->t_s);
    lg_sensors_update(sim);
    stage_forces(sim);
}

/* The body that ran away in a failed step (its angular rate the largest, or
 * not finite), named as the element it belongs to, with that rate. */
static void fastest_body(const lgSim *sim, char *out, size_t size)
{
    const dReal *w = dBodyGetAngularVel(sim->airframe);
    double best = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!isfinite(best))
        best = INFINITY;
    snprintf(out, size, "airframe (angular rate %.3g rad/s)", best);
    for (int i = 0; i < sim->gear_count; i++) {
        dBodyID bodies[LG_GEAR_BODY_MAX];
        const char *names[LG_GEAR_BODY_MAX];
        int n = lg_gear_bodies(&sim->gears[i], bodies, names);
        for (int k = 0; k < n; k++) {
            w = dBodyGetAngularVel(bodies[k]);
            double rate = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            if (!isfinite(rate))
                rate = INFINITY;
            if (rate > best) {
                best = rate;
                snprintf(out, size, "gears.%s.%s (angular rate %.3g rad/s)", sim->gears[i].def->name, names[k], rate);
            }
        }
    }
}

static void stage_record(lgSim *sim, bool force)
{
    if (!sim->sample_fn)
        return;
    for (int set = 0; set < LG_CHANNEL_SETS; set++) {
        long every = sim->sample_every_steps[set];
        if (every <= 0 || (!force && sim->steps % every != 0))
            continue;
        lg_channels_fill(sim, (lgChannelSet)set, sim->sample_values);
        sim->sample_fn(sim->sample_user, (lgChannelSet)set, sim->t_s, sim->sample_values, sim->channel_count[set]);
    }
}

static int stage_integrate(lgSim *sim, lgError *err)
{
    if (sim->host.surface_error[0]) {
        snprintf(err->message, sizeof err->message, "%s", sim->host.surface_error);
        sim->finished = true;
        return LG_OUT_OF_RANGE;
    }
    lg_host_before_step(sim); /* the host's kinematics; what the gear puts on the airframe */
    if (!sim->host.on) {
        /* the host's wrench as it stands now (it may have changed since the forces were prepared) */
        lgVec3 f = lg_body_to_world_dir(sim->airframe, lg_v3_from(sim->external_force_b));
        lgVec3 at = lg_airframe_origin_world(sim); /* the host's CG: the body-axes origin */
        dBodyAddForceAtPos(sim->airframe, f.x, f.y, f.z, at.x, at.y, at.z);
        dBodyAddRelTorque(sim->airframe, sim->external_moment_b[0], sim->external_moment_b[1],
                          sim->external_moment_b[2]);
    }
    char why[512], note[128];
    int failed = lg_ode_step(sim->world, sim->def.dt_s, why, sizeof why) != 0;
    int notes = lg_ode_take_messages(note, sizeof note);
    if (notes > 0) { /* ODE's warnings of this step, with its time */
        int k = sim->solver_message_count < LG_SOLVER_MESSAGES_MAX ? sim->solver_message_count : -1;
        if (k >= 0) {
            sim->solver_message_t_s[k] = sim->t_s;
            snprintf(sim->solver_message[k], sizeof sim->solver_message[k], "%s", note);
        }
        sim->solver_message_count += notes;
    }
    if (failed) {
        sim->world_failed = true;
        char where[160];
        fastest_body(sim, where, sizeof where);
        snprintf(err->message, sizeof err->message,
                 "t=%.4f s: %s: the integration failed (a stop struck or a motion the step does not resolve: a "
                 "smaller dt_s, or more damping, may hold it; ODE: %s)%s%.128s",
                 sim->t_s, where, why, notes ? "; ODE said before: " : "", notes ? note : "");
        sim->finished = true;
        return LG_OUT_OF_RANGE;
    }
    lg_host_after_step(sim);
    sim->t_s = (double)(++sim->steps) * sim->def.dt_s; /* no drift from summing dt */
    return LG_OK;
}

/* Airframe contact with the surface ends the run as a result; with
 * stop_on_collapse = false it is recorded and the run goes on (the airframe
 * then has no contact force, as in the paper's model). */
static void check_belly_strike(lgSim *sim)
{
    const lgAirframeDef *af = &sim->def.model.airframe;
    if (sim->belly_point[0])
        return; /* the first strike is the one reported */
    for (int i = 0; i < af->contact_point_count; i++) {
        lgVec3 p = lg_airframe_point_world(sim, lg_v3_from(af->contact_points[i].position_m));
        if (lg_world_to_deck_point(sim, p).z >= 0.0) { /* at or below the deck's plane */
            if (sim->def.stop_on_collapse) {
                sim->finished = true;
                sim->end_reason = "belly_strike";
            }
            sim->belly_strike_s = sim->t_s;
            snprintf(sim->belly_point, sizeof sim->belly_point, "%s", af->contact_points[i].name);
            return;
        }
    }
}

static int stage_guards(lgSim *sim, lgError *err)
{
    int rc = lg_check_valid_range(sim, err);
    if (rc != LG_OK)
        return rc;
    check_belly_strike(sim);
    if (sim->def.stop_when_stopped && sim->stop_s >= 0.0) {
        sim->finished = true;
        sim->end_reason = "stopped";
    }
    if (sim->def.static_loads.enabled) /* a folded gear is a mechanism: a static case has no solution after it */
        for (int i = 0; i < sim->gear_count; i++)
            if (sim->gears[i].results.collapsed) {
                sim->finished = true;
                sim->end_reason = "collapsed";
            }
    if (sim->t_s >= sim->def.duration_s - 0.5 * sim->def.dt_s)
        sim->finished = true;
    return LG_OK;
}

/* The state at t is prepared (deck, measure, forces) when the step before
 * ends (lg_sim_create prepares t = 0), so that between steps everything a
 * host reads (bodies, sensors, forces) is of one time. */
int lg_step_once(lgSim *sim, lgError *err)
{
    stage_record(sim, false);
    int rc = stage_integrate(sim, err);
    if (rc != LG_OK)
        return rc;
    lg_elements_commit(sim);
    lg_reactions_update(sim);
    lg_results_update(sim);
    rc = stage_guards(sim, err);
    if (rc != LG_OK)
        return rc;
    lg_step_prepare(sim); /* deck, measure, forces of the new time */
    if (sim->finished)
        stage_record(sim, true); /* the final state, as every other sample */
    return LG_OK;
}
