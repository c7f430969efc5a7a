/* lg_sensors.c - the measuring stages of the step: what the gear's sensors
 * read (measure), the joint reactions and airframe accelerations after the
 * integration (reactions), the per-gear results: peaks, touchdown,
 * collapse, energies (results), and the valid-range guard (guards). */
#include <math.h>
#include <stdio.h>

#include "sim/lg_sim_internal.h"

/* The airframe counts as stopped below this ground speed relative to the deck. */
static const double k_at_rest_mps = 0.05;

void lg_sensors_update(lgSim *sim)
{
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *gear = &sim->gears[i];
        const lgGearDef *def = gear->def;
        lgGearSensors *now = &gear->now;
        /* strut angle to the airframe, in the fold plane */
        lgVec3 strut_w = lg_body_to_world_dir(gear->strut, gear->strut_dir_b);
        lgVec3 strut_b = lg_world_to_body_dir(sim->airframe, strut_w);
        now->strut_angle_deg =
            atan2(lg_v3_dot(strut_b, gear->fold_dir_b), lg_v3_dot(strut_b, gear->strut_dir_b)) * 180.0 / M_PI;
        now->stroke_m = lg_gear_stroke_m(gear);
        lgVec3 axle = lg_v3_ode(dBodyGetPosition(gear->wheel));
        now->axle_fore_m = lg_world_to_body_dir(sim->airframe, lg_v3_sub(axle, lg_airframe_origin_world(sim))).x;
        lgVec3 v_axle = lg_v3_ode(dBodyGetLinearVel(gear->wheel));
        lgVec3 v_end = lg_point_velocity(gear->strut, axle);
        now->stroke_rate_mps = -lg_v3_dot(lg_v3_sub(v_axle, v_end), strut_w);
        /* wheel: spin relative to the extension, + rolling forward (about -axle) */
        dVector3 axis_raw;
        dJointGetHingeAxis(gear->axle, axis_raw);
        lgVec3 axis = lg_v3_unit(lg_v3_ode(axis_raw));
        lgVec3 w_rel = lg_v3_sub(lg_v3_ode(dBodyGetAngularVel(gear->wheel)), lg_v3_ode(dBodyGetAngularVel(gear->axle_carrier)));
        now->wheel_speed_radps = -lg_v3_dot(w_rel, axis);
        /* lowest point of the unloaded tyre above the surface (z down) */
        double az = lg_v3_dot(axis, sim->surface_up_w);
        lgVec3 deck_origin = lg_v3_ode(dBodyGetPosition(sim->deck));
        now->wheel_height_m = lg_v3_dot(lg_v3_sub(axle, deck_origin), sim->surface_up_w) -
                              def->tyre.radius_m * sqrt(fmax(1.0 - az * az, 0.0));
        lgVec3 v_deck = lg_point_velocity(sim->deck, axle);
        now->sink_speed_mps = -lg_v3_dot(lg_v3_sub(v_axle, v_deck), sim->surface_up_w);
        gear->steer_angle_deg = gear->swivel ? dJointGetHingeAngle(gear->swivel) * 180.0 / M_PI : 0.0;
    }
}

/* A peak magnitude and when it was reached. */
static void update_max(double *peak, double *peak_s, double value, double t_s)
{
    if (fabs(value) > *peak) {
        *peak = fabs(value);
        *peak_s = t_s;
    }
}

/* The airframe's velocity relative to the surface under it (world). */
static lgVec3 ground_velocity(const lgSim *sim)
{
    return lg_v3_sub(lg_airframe_origin_velocity(sim), lg_point_velocity(sim->deck, lg_airframe_origin_world(sim)));
}

/* Ground distance, braking start and the first moment at rest. */
static void update_rollout(lgSim *sim)
{
    lgVec3 v_deck = lg_world_to_body_dir(sim->deck, ground_velocity(sim));
    double ground_speed = hypot(v_deck.x, v_deck.y);
    sim->distance_m += ground_speed * sim->def.dt_s;
    bool on_ground = false, braking = false;
    for (int i = 0; i < sim->gear_count; i++) {
        on_ground |= sim->gears[i].now.tyre_normal_n > 0.0;
        braking |= sim->brakes.wheel[i].pressure_pa > 0.0 && sim->gears[i].now.tyre_normal_n > 0.0;
    }
    if (braking && sim->brake_start_s < 0.0) {
        sim->brake_start_s = sim->t_s;
        sim->brake_start_distance_m = sim->distance_m;
    }
    if (on_ground && sim->stop_s < 0.0 && ground_speed < k_at_rest_mps && sim->t_s > 0.5)
        sim->stop_s = sim->t_s;
}

/* After the integration: bearing loads from the joint feedback of the step
 * just taken, and the airframe's accelerations over it. */
void lg_reactions_update(lgSim *sim)
{
    for (int i = 0; i < sim->gear_count; i++) {
        lgGearSensors *now = &sim->gears[i].now;
        /* the force on the airframe: the hinge's body 2, the universal's body 1 */
        const lgGear *g = &sim->gears[i];
        const dReal *f = g->strut_universal ? g->strut_hinge_feedback.f1 : g->strut_hinge_feedback.f2;
        lgVec3 fb = lg_world_to_body_dir(sim->airframe, lg_v3_ode(f));
        now->bearing_body_n[0] = fb.x, now->bearing_body_n[1] = fb.y, now->bearing_body_n[2] = fb.z;
        now->bearing_force_n = lg_v3_len(fb);
        /* the drag load: the wheel's load on its axle (force on the carrier) along
         * the wheel's heading in the surface plane, as the ground-load cases state it */
        dVector3 axis;
        dJointGetHingeAxis(sim->gears[i].axle, axis);
        lgVec3 heading = lg_v3_unit(lg_v3_cross(sim->surface_up_w, lg_v3_ode(axis)));
        now->axle_drag_n = lg_v3_dot(lg_v3_ode(sim->gears[i].axle_feedback.f2), heading);
        now->axle_side_n = lg_v3_dot(lg_v3_ode(sim->gears[i].axle_feedback.f2), lg_v3_cross(heading, sim->surface_up_w));
        /* the slider (the torque link's role) keeps the sliding part from turning about the strut: its
         * constraint torque about the slider's axis is the torsion the torque link carries */
        dVector3 slide;
        dJointGetSliderAxis(sim->gears[i].slider, slide);
        now->torque_link_nm = lg_v3_dot(lg_v3_ode(sim->gears[i].slider_feedback.t1), lg_v3_unit(lg_v3_ode(slide)));
        now->stay_force_n = g->stay_airframe_joint ? lg_v3_len(lg_v3_ode(g->stay_airframe_feedback.f1)) : 0.0;
    }
    lg_static_reactions_update(sim);
    double dt = sim->def.dt_s;
    lgVec3 v = lg_airframe_origin_velocity(sim);
    lgVec3 w = lg_world_to_body_dir(sim->airframe, lg_v3_ode(dBodyGetAngularVel(sim->airframe)));
    sim->accel_b = lg_world_to_body_dir(sim->airframe, lg_v3_scale(lg_v3_sub(v, sim->prev_vel_w), 1.0 / dt));
    sim->omega_dot_b = lg_v3_scale(lg_v3_sub(w, sim->prev_omega_b), 1.0 / dt);
    sim->prev_vel_w = v;
    sim->prev_omega_b = w;
}

/* After each step: peaks, touchdown, collapse, energies, braking, rollout. */
void lg_results_update(lgSim *sim)
{
    /* the preload: what each bearing carries before any tyre of the vehicle touches */
    bool any_touched = false;
    for (int i = 0; i < sim->gear_count; i++)
        any_touched |= sim->gears[i].results.touched || sim->gears[i].now.tyre_normal_n > 0.0;
    double dt = sim->def.dt_s;
    double airframe_sink_mps = -lg_v3_dot(lg_airframe_origin_velocity(sim), sim->surface_up_w);
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *gear = &sim->gears[i];
        lgGearSensors *now = &gear->now;
        lgGearResults *res = &gear->results;
        /* now holds the state at the start of the step just taken */
        double t_state = sim->t_s - dt;
        if (now->tyre_normal_n > 0.0 && !res->touched) {
            res->touched = true;
            res->touchdown_s = t_state;
            res->touchdown_sink_mps = now->sink_speed_mps;
        }
        if (now->stroke_m > res->max_stroke_m)
            res->max_stroke_m = now->stroke_m, res->max_stroke_s = t_state;
        if (now->strut_angle_deg > res->max_strut_angle_deg)
            res->max_strut_angle_deg = now->strut_angle_deg, res->max_strut_angle_s = t_state;
        /* the bearing load is the reaction of the step just taken: its time is the step's end */
        update_max(&res->peak_bearing_force_n, &res->peak_bearing_force_s, now->bearing_force_n, sim->t_s);
        update_max(&res->peak_tyre_normal_n, &res->peak_tyre_normal_s, now->tyre_normal_n, t_state);
        update_max(&res->peak_tyre_longitudinal_n, &res->peak_tyre_longitudinal_s, now->tyre_longitudinal_n, t_state);
        update_max(&res->peak_tyre_lateral_n, &res->peak_tyre_lateral_s, now->tyre_lateral_n, t_state);
        update_max(&res->peak_actuator_force_n, &res->peak_actuator_force_s, now->actuator_force_n, t_state);
        update_max(&res->peak_oleo_force_n, &res->peak_oleo_force_s, now->oleo_force_n, t_state);
        if (now->tyre_deflection_m > res->max_tyre_deflection_m)
            res->max_tyre_deflection_m = now->tyre_deflection_m, res->max_tyre_deflection_s = t_state;
        /* the drag load at the axle: - aft (spin-up drag), + forward (spring-back) */
        double fore_aft = now->axle_drag_n;
        if (-fore_aft > res->peak_drag_aft_n)
            res->peak_drag_aft_n = -fore_aft, res->peak_drag_aft_s = sim->t_s;
        if (fore_aft > res->peak_spring_back_n)
            res->peak_spring_back_n = fore_aft, res->peak_spring_back_s = sim->t_s;
        if (res->touched && !res->absorb_done) {
            if (airframe_sink_mps <= 0.0) {
                res->absorb_done = true;
            } else {
                res->oleo_energy_j += now->oleo_force_n * now->stroke_rate_mps * dt;
                res->tyre_energy_j += now->tyre_normal_n * now->sink_speed_mps * dt;
                res->absorb_travel_m += airframe_sink_mps * dt;
            }
        }
        if (res->touched && !res->first_stroke_done) {
            if (now->stroke_rate_mps < 0.0 && now->stroke_m > 0.01) {
                res->first_stroke_done = true;
            } else {
                res->stroke_energy_j += now->oleo_force_n * now->stroke_rate_mps * dt;
                if (now->stroke_m > res->first_stroke_max_m)
                    res->first_stroke_max_m = now->stroke_m, res->first_stroke_max_s = t_state;
                if (now->oleo_force_n > res->first_stroke_peak_force_n)
                    res->first_stroke_peak_force_n = now->oleo_force_n;
                if (now->bearing_force_n > res->first_stroke_peak_bearing_n)
                    res->first_stroke_peak_bearing_n = now->bearing_force_n, res->first_stroke_peak_bearing_s = sim->t_s;
            }
        }
        if (!any_touched)
            res->bearing_preload_n = now->bearing_force_n; /* the last load before the vehicle's first contact */
        /* a fold the crew commanded (a retraction) is no collapse */
        if (!res->collapsed && !gear->command.retract_commanded &&
            now->strut_angle_deg > sim->def.model.collapse_angle_deg) {
            res->collapsed = true;
            res->collapse_s = t_state;
        }
        if (gear->def->actuator_law == lg_actuator_hydraulic) {
            const lgJackState *jack = &sim->actuator_elements[i].jack; /* after the step */
            double before = fmax(res->peak_head_pressure_pa, res->peak_annulus_pressure_pa);
            if (jack->head_pressure_pa > res->peak_head_pressure_pa)
                res->peak_head_pressure_pa = jack->head_pressure_pa, res->peak_head_pressure_s = sim->t_s;
            if (jack->annulus_pressure_pa > res->peak_annulus_pressure_pa)
                res->peak_annulus_pressure_pa = jack->annulus_pressure_pa, res->peak_annulus_pressure_s = sim->t_s;
            if (fmax(res->peak_head_pressure_pa, res->peak_annulus_pressure_pa) > before)
                res->peak_jack_pressure_s = sim->t_s; /* the pressure after the step */
            res->relief_opened |= sim->actuator_elements[i].relieved;
            res->min_jack_extension_m = fmin(res->min_jack_extension_m, now->jack_extension_m);
            res->max_jack_extension_m = fmax(res->max_jack_extension_m, now->jack_extension_m);
        }
        /* retraction: the stowed angle reached after a retract command; extension: back at deployed after an
         * extend command that followed it */
        double stowed = gear->def->stowed_angle_deg;
        if (stowed > 0.0 && gear->command.retract_s >= 0.0 && res->stowed_s < 0.0 &&
            now->strut_angle_deg >= stowed - LG_STOWED_TOLERANCE_DEG)
            res->stowed_s = t_state;
        if (gear->command.extend_s >= 0.0 && res->deployed_s < 0.0 && t_state >= gear->command.extend_s &&
            now->strut_angle_deg <= LG_STOWED_TOLERANCE_DEG)
            res->deployed_s = t_state;
        /* braking: time braked on the ground, and of it with the slip in the band */
        if (gear->def->brake.present && sim->brakes.wheel[i].pressure_pa > 0.01 * gear->def->brake.max_pressure_pa &&
            now->tyre_normal_n > 0.0) {
            lgVec3 v = lg_v3_sub(lg_v3_ode(dBodyGetLinearVel(gear->wheel)), lg_point_velocity(sim->deck, lg_v3_ode(dBodyGetPosition(gear->wheel))));
            if (lg_v3_len(v) > LG_ANTISKID_MIN_SPEED_MPS) { /* the band means nothing near rest */
                if (gear->braked_time_s == 0.0) { /* gear walk: meters over the braked time (lg_oscillation.h) */
                    lg_osc_meter_init(&gear->walk_meter, LG_WALK_TAU_S, LG_WALK_HYSTERESIS_N, LG_WALK_SETTLE_S);
                    lg_osc_meter_init(&gear->antiskid_meter, LG_WALK_TAU_S,
                                      LG_WALK_PRESSURE_HYSTERESIS * gear->def->brake.max_pressure_pa, LG_WALK_SETTLE_S);
                    lg_osc_meter_init(&gear->leg_meter, LG_WALK_TAU_S, LG_WALK_LEG_HYSTERESIS_M, LG_WALK_SETTLE_S);
                }
                lg_osc_meter_update(&gear->walk_meter, now->axle_drag_n, dt);
                /* the leg's fore-aft motion: the axle's body-x position relative to the airframe (its running
                 * mean, the static deflection, taken out by the meter) */
                lg_osc_meter_update(&gear->leg_meter, now->axle_fore_m, dt);
                lg_osc_meter_update(&gear->antiskid_meter, sim->brakes.wheel[i].pressure_pa, dt);
                gear->braked_time_s += dt;
                double target = sim->def.braking.target_slip;
                if (fabs(sim->tyre_elements[i].kinematic_slip - target) <= LG_SLIP_BAND_HALF_WIDTH)
                    gear->in_band_time_s += dt;
            }
        }
    }
    update_rollout(sim);
}

static int out_of_range(lgSim *sim, lgError *err, const char *element, const char *what, double value)
{
    snprintf(err->message, sizeof err->message, "t=%.4f s: %s: %s (%.6g)", sim->t_s, element, what, value);
    return LG_OUT_OF_RANGE;
}

static bool body_finite(dBodyID b)
{
    return b == 0 || (lg_v3_finite(lg_v3_ode(dBodyGetPosition(b))) && lg_v3_finite(lg_v3_ode(dBodyGetLinearVel(b))) &&
                      lg_v3_finite(lg_v3_ode(dBodyGetAngularVel(b))));
}

/* Stops the run (exit 3) when a state is NaN or a physical limit is passed. */
int lg_check_valid_range(lgSim *sim, lgError *err)
{
    char name[LG_NAME_MAX + 32];
    if (!body_finite(sim->airframe))
        return out_of_range(sim, err, "airframe", "state is not finite", NAN);
    double speed = lg_v3_len(lg_airframe_origin_velocity(sim));
    if (speed > 400.0)
        return out_of_range(sim, err, "airframe", "speed above 400 m/s: the integration ran away", speed);
    if (sim->hook.engaged && sim->hook.runout_m > sim->def.arresting.max_runout_m)
        return out_of_range(sim, err, "arresting_gear", "runout beyond max_runout_m, m", sim->hook.runout_m);
    for (int i = 0; i < sim->gear_count; i++) {
        lgGear *g = &sim->gears[i];
        const lgGearDef *def = g->def;
        dBodyID bodies[LG_GEAR_BODY_MAX];
        int n = lg_gear_bodies(g, bodies, NULL);
        for (int k = 0; k < n; k++) {
            if (!body_finite(bodies[k])) {
                snprintf(name, sizeof name, "gears.%s", def->name);
                return out_of_range(sim, err, name, "body state is not finite", NAN);
            }
        }
        const lgGearSensors *now = &g->now;
        if (!isfinite(now->oleo_force_n) || !isfinite(now->tyre_normal_n)) {
            snprintf(name, sizeof name, "gears.%s.%s", def->name, isfinite(now->oleo_force_n) ? "tyre" : "oleo");
            return out_of_range(sim, err, name, "force is not finite", NAN);
        }
        if (now->stroke_m > def->oleo.stroke_m + 0.05 || now->stroke_m < -0.05) {
            snprintf(name, sizeof name, "gears.%s.oleo", def->name);
            return out_of_range(sim, err, name, "stroke more than 0.05 m outside its stops, m", now->stroke_m);
        }
        if (now->tyre_deflection_m > 0.9 * def->tyre.radius_m) {
            snprintf(name, sizeof name, "gears.%s.tyre", def->name);
            return out_of_range(sim, err, name, "deflection beyond 90% of the tyre radius, m", now->tyre_deflection_m);
        }
        /* the jack's own end stops are not modelled: the linkage's stops end
         * its travel; a jack driven well past either end is out of range */
        if (def->actuator_law == lg_actuator_hydraulic &&
            (now->jack_extension_m < -0.05 * def->jack.stroke_m || now->jack_extension_m > 1.05 * def->jack.stroke_m)) {
            snprintf(name, sizeof name, "gears.%s.actuator", def->name);
            return out_of_range(sim, err, name,
                                "jack extension more than 5% of its stroke beyond an end (its end stops are not "
                                "modelled), m",
                                now->jack_extension_m);
        }
        if (fabs(now->wheel_speed_radps) * def->tyre.radius_m > 2.0 * lg_v3_len(ground_velocity(sim)) + 50.0) {
            snprintf(name, sizeof name, "gears.%s.wheel", def->name);
            return out_of_range(sim, err, name, "wheel spin runaway, rad/s", now->wheel_speed_radps);
        }
    }
    return LG_OK;
}
