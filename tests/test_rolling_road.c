/* test_rolling_road.c - the rolling-road rig (rolling_road, src/sim/lg_rig.c):
 * from its time the airframe stays where it was held, the road runs under
 * the wheels at the ground speed it had, and the gear rolls on as before:
 * its loads, stroke and wheel spin carry through the engagement. Bad input:
 * the rig with a drop test or a moving deck is refused. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "lgsim.h"

#include "lg_test.h"
#include "lg_test_sim.h"

static void test_road_runs_under_the_held_airframe(void **state)
{
    (void)state;
    const char *sets[] = {"initial.speed_mps=30", "initial.swivel_deg=0", "rolling_road.from_s=1.5",
                          "duration_s=2.5"};
    lgError err = {{0}};
    lgSim *sim = lg_sim_create("scenarios/hl20_shimmy.cfg", sets, 4, &err);
    if (!sim)
        fail_msg("%s", err.message);
    int nose = lg_test_gear_index(sim, "nose");
    lgGearState before = {0}, after = {0};
    lgAirframeState held = {0}, end = {0};
    double ground_speed = NAN;
    while (!lg_sim_finished(sim)) {
        double t = lg_sim_time_s(sim);
        if (t < 1.5) {
            lg_sim_gear_state(sim, nose, &before);
            lg_sim_airframe_state(sim, &held);
            ground_speed = hypot(held.velocity_mps[0], held.velocity_mps[1]);
        }
        assert_int_equal(lg_sim_substep(sim, &err), LG_OK);
    }
    lg_sim_gear_state(sim, nose, &after);
    lg_sim_airframe_state(sim, &end);
    lg_sim_destroy(sim);
    print_message("held at (%.4f, %.4f, %.4f) m, %.3f m/s over the ground; 1 s later at (%.4f, %.4f, %.4f) m, "
                  "speed %.2g m/s; nose load %.0f -> %.0f N, stroke %.4f -> %.4f m, wheel %.2f -> %.2f rad/s\n",
                  held.position_m[0], held.position_m[1], held.position_m[2], ground_speed, end.position_m[0],
                  end.position_m[1], end.position_m[2], hypot(end.velocity_mps[0], end.velocity_mps[1]),
                  before.tyre_normal_n, after.tyre_normal_n, before.stroke_m, after.stroke_m,
                  before.wheel_speed_radps, after.wheel_speed_radps);
    /* the airframe stays where it was held (the last sample before the hold is a step earlier: v dt = 15 mm);
     * moving at the ground speed it would be 30 m on */
    for (int k = 0; k < 3; k++)
        ASSERT_NEAR(end.position_m[k], held.position_m[k], 0.02);
    assert_true(hypot(end.velocity_mps[0], end.velocity_mps[1]) < 0.01);
    ASSERT_NEAR(end.pitch_deg, held.pitch_deg, 0.05);
    /* the gear rolls on: the wheel at the ground speed's spin, the load and stroke of the settled airframe */
    assert_true(ground_speed > 29.0 && ground_speed <= 30.0);
    ASSERT_REL(after.wheel_speed_radps, before.wheel_speed_radps, 0.01);
    ASSERT_REL(after.tyre_normal_n, before.tyre_normal_n, 0.05);
    ASSERT_NEAR(after.stroke_m, before.stroke_m, 0.003);
}

/* Engaged while the airframe rolls and yaws (the scenario's 2 deg kick, released at once, shimmies the
 * nose and rocks the airframe), the rig takes the airframe's rotation out of the gears too: no joint
 * changes its rate, so no gear takes an impulse. Over the 20 ms after the engagement each gear's bearing
 * force stays within 5% of its range over the 0.2 s before (taking out only the airframe's velocity
 * gave the left main's 53.6 kN against at most 10.6 kN before). */
static void test_engagement_is_smooth(void **state)
{
    (void)state;
    const char *sets[] = {"initial.speed_mps=30", "rolling_road.from_s=1.5", "duration_s=1.52"};
    lgError err = {{0}};
    lgSim *sim = lg_sim_create("scenarios/hl20_shimmy.cfg", sets, 3, &err);
    if (!sim)
        fail_msg("%s", err.message);
    int n = lg_sim_gear_count(sim);
    double lo[8], hi[8], after[8], roll_rate = 0.0;
    for (int i = 0; i < n; i++)
        lo[i] = INFINITY, hi[i] = -INFINITY, after[i] = 0.0;
    while (!lg_sim_finished(sim)) {
        double t = lg_sim_time_s(sim);
        if (t >= 1.49 && t < 1.5) {
            lgAirframeState af;
            lg_sim_airframe_state(sim, &af);
            roll_rate = fmax(roll_rate, fabs(af.rates_dps[0]));
        }
        assert_int_equal(lg_sim_substep(sim, &err), LG_OK);
        t = lg_sim_time_s(sim);
        for (int i = 0; i < n; i++) {
            lgGearState g;
            lg_sim_gear_state(sim, i, &g);
            if (t >= 1.3 && t < 1.5)
                lo[i] = fmin(lo[i], g.bearing_force_n), hi[i] = fmax(hi[i], g.bearing_force_n);
            else if (t >= 1.5)
                after[i] = fmax(after[i], g.bearing_force_n);
        }
    }
    for (int i = 0; i < n; i++) {
        lgGearState g;
        lg_sim_gear_state(sim, i, &g);
        print_message("%s: bearing force %.0f-%.0f N before the hold, at most %.0f N in the 20 ms after "
                      "(the airframe rolling at %.2f deg/s)\n",
                      g.name, lo[i], hi[i], after[i], roll_rate);
        assert_true(after[i] <= 1.05 * hi[i]);
    }
    lg_sim_destroy(sim);
    assert_true(roll_rate > 0.5); /* the airframe did rotate when the rig took hold */
}

static void expect_refused(const char *scenario, const char *const *sets, int n, const char *why)
{
    lgError err = {{0}};
    lgSim *sim = lg_sim_create(scenario, sets, n, &err);
    if (sim)
        lg_sim_destroy(sim);
    assert_null(sim);
    print_message("%s\n", err.message);
    assert_non_null(strstr(err.message, "rolling_road cannot be combined with"));
    assert_non_null(strstr(err.message, why));
}

static void test_refused_with_a_drop_test_or_a_moving_deck(void **state)
{
    (void)state;
    const char *drop[] = {"rolling_road.from_s=1", "drop_test.gear=nose", "drop_test.carriage_mass_kg=5000"};
    expect_refused("scenarios/hl20_shimmy.cfg", drop, 3, "drop_test");
    const char *deck[] = {"rolling_road.from_s=1"};
    expect_refused("scenarios/carrier_deck_ss5.cfg", deck, 1, "deck motion");
    /* a static case (its own file: the model by absolute path) */
    char cwd[1024], path[] = "/tmp/lgsim_rig_static_XXXXXX";
    assert_non_null(getcwd(cwd, sizeof cwd));
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    assert_non_null(f);
    fprintf(f,
            "name = \"static_case\";\nmodel = \"%s/models/hl20.cfg\";\nduration_s = 1.0;\ndt_s = 0.001;\n"
            "initial = { gear_height_m = 1.0; speed_mps = 0.0; sink_rate_mps = 0.0; };\n"
            "environment = { surface = { friction = 0.8; }; };\n"
            "static_loads = { load_factor_g = [0.0, 0.0, 0.0]; reactions = ( { gear = \"nose\"; vertical_n = 1e4; } ); };\n",
            cwd);
    fclose(f);
    const char *fixture[] = {"rolling_road.from_s=0.5"};
    expect_refused(path, fixture, 1, "static_loads");
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_road_runs_under_the_held_airframe),
        cmocka_unit_test(test_engagement_is_smooth),
        cmocka_unit_test(test_refused_with_a_drop_test_or_a_moving_deck),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
