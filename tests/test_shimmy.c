/* test_shimmy.c - the swivel's torque link, free play and damper built into
 * ODE (src/sim/lg_swivel_sim.c), and shimmy of the HL-20's castoring nose
 * wheel (scenarios/hl20_shimmy.cfg):
 *  - in the air, the kicked fork swings on the torque link at
 *    f = sqrt(k / I) / (2 pi), I the fork and wheel about the swivel, and
 *    its link damping c_t decays it at zeta = c_t / (2 sqrt(k I));
 *  - kicked inside the free play, the fork stays where it was put (no
 *    torque, no drift), and kicked beyond it, it swings through it with
 *    the free-play oscillator's period;
 *  - an orifice damper takes (8/3) c_q w^2 A^3 a cycle: 1/A grows by
 *    (8/3) c_q / I per cycle;
 *  - a steered gear with a torque link follows its rate-limited actuator
 *    with the link's lag;
 *  - rolling at 20 m/s, the castoring wheel with a light damper shimmies
 *    (its swivel angle grows) and with a heavy one the kick dies out. The
 *    reason: its trail (0.08 m, 0.11 m with the pneumatic trail) is shorter
 *    than the tyre's relaxation length (0.41 m), so the side force lags the
 *    yaw enough to feed the oscillation; only the damper takes energy out.
 *    For a rigidly mounted wheel the Routh-Hurwitz test of its cubic
 *    (docs/physics.md) gives a2 a1 / (a3 a0) = 0.54 (unstable) at
 *    60 N m s/rad and 10.9 (stable) at 600 N m s/rad. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lgsim.h"

#include "lg_test.h"
#include "lg_test_sim.h"

#define SCENARIO "scenarios/hl20_shimmy.cfg"
#define MAX_SAMPLES 20000

/* The nose gear's swivel angle over a run of a scenario with extra --set lines. */
static int swivel_history_of(const char *scenario, const char *const *sets, int n_sets, double *t, double *angle)
{
    lgError err = {{0}};
    lgSim *sim = lg_sim_create(scenario, sets, n_sets, &err);
    if (!sim)
        print_error("%s\n", err.message);
    assert_non_null(sim);
    int nose = lg_test_gear_index(sim, "nose");
    int n = 0;
    while (!lg_sim_finished(sim) && n < MAX_SAMPLES) {
        assert_int_equal(lg_sim_substep(sim, &err), 0);
        lgGearState g;
        lg_sim_gear_state(sim, nose, &g);
        t[n] = lg_sim_time_s(sim);
        angle[n++] = g.steer_angle_deg;
    }
    lg_sim_destroy(sim);
    return n;
}

static int swivel_history(const char *const *sets, int n_sets, double *t, double *angle)
{
    return swivel_history_of(SCENARIO, sets, n_sets, t, angle);
}

/* Mean period from the downward zero crossings (interpolated). */
static double mean_period(const double *t, const double *x, int n, int *crossings)
{
    double first = -1.0, last = -1.0;
    int c = 0;
    for (int i = 1; i < n; i++)
        if (x[i - 1] > 0.0 && x[i] <= 0.0) {
            double tc = t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]);
            if (c == 0)
                first = tc;
            last = tc;
            c++;
        }
    *crossings = c;
    return c > 1 ? (last - first) / (c - 1) : NAN;
}

/* max |x| over [t0, t1] */
static double amplitude(const double *t, const double *x, int n, double t0, double t1)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        if (t[i] >= t0 && t[i] <= t1)
            m = fmax(m, fabs(x[i]));
    return m;
}

static double t_buf[MAX_SAMPLES], a_buf[MAX_SAMPLES];

/* The airborne sets: 2 m up, at rest, no tyre on the ground for the run's 0.4 s. */
#define AIRBORNE "initial.gear_height_m=2", "initial.speed_mps=0", "initial.wheels_spinning=false", "duration_s=0.4", \
                 "model.gears.nose.steering.damping_nmsprad=0"

static void test_torsion_frequency_in_air(void **state)
{
    (void)state;
    const double k = 2.0e4, inertia = 1.0 + 20.0 * 0.04 * 0.04 + 60.0 * 0.08 * 0.08 + 0.5 * 3.0; /* fork (at half the trail), wheel at the trail, wheel across */
    const char *sets[] = {AIRBORNE, "model.gears.nose.steering.torsion_stiffness_nmprad=2e4"};
    int n = swivel_history(sets, sizeof sets / sizeof sets[0], t_buf, a_buf);
    int crossings;
    double period = mean_period(t_buf, a_buf, n, &crossings);
    assert_true(crossings >= 4);
    ASSERT_REL(period, 2.0 * M_PI / sqrt(k / inertia), 0.01);
    /* no damping of its own: the kick's 2 deg stays but for the little the strut's bending damper
     * takes (the wheel's mass at the trail swings sideways on the strut) */
    ASSERT_REL(amplitude(t_buf, a_buf, n, 0.3, 0.4), 2.0, 0.03);

    /* the link's damping: zeta = c / (2 sqrt(k I)); the amplitude falls by exp(-zeta w t) */
    const double c = 24.0, zeta = c / (2.0 * sqrt(k * inertia)), w = sqrt(k / inertia);
    const char *damped[] = {AIRBORNE, "model.gears.nose.steering.torsion_stiffness_nmprad=2e4",
                            "model.gears.nose.steering.torsion_damping_nmsprad=24"};
    n = swivel_history(damped, sizeof damped / sizeof damped[0], t_buf, a_buf);
    double a1 = amplitude(t_buf, a_buf, n, 0.2, 0.25), a2 = amplitude(t_buf, a_buf, n, 0.35, 0.4);
    ASSERT_REL(log(a1 / a2), zeta * w * 0.15, 0.05); /* peaks 0.15 s apart: 2 periods of 0.075 s */
}

static void test_free_play_holds_inside(void **state)
{
    (void)state;
    const char *sets[] = {AIRBORNE, "initial.swivel_deg=0.3", "model.gears.nose.steering.torsion_stiffness_nmprad=2e4",
                          "model.gears.nose.steering.free_play_deg=1.0"};
    int n = swivel_history(sets, sizeof sets / sizeof sets[0], t_buf, a_buf);
    for (int i = 0; i < n; i++)
        ASSERT_NEAR(a_buf[i], 0.3, 0.003);
    /* kicked beyond it, it swings through the gap: both signs, never past the kick */
    const char *out[] = {AIRBORNE, "initial.swivel_deg=1.5", "model.gears.nose.steering.torsion_stiffness_nmprad=2e4",
                         "model.gears.nose.steering.free_play_deg=1.0"};
    n = swivel_history(out, sizeof out / sizeof out[0], t_buf, a_buf);
    int crossings;
    double period = mean_period(t_buf, a_buf, n, &crossings);
    assert_true(crossings >= 3);
    /* the free-play oscillator's period (tests/test_swivel.c): 2 pi / w + 4 b / (w (A - b)) */
    double inertia = 1.0 + 20.0 * 0.04 * 0.04 + 60.0 * 0.08 * 0.08 + 0.5 * 3.0, w = sqrt(2.0e4 / inertia), b = 0.5, amp = 1.5;
    ASSERT_REL(period, 2.0 * M_PI / w + 4.0 * b / (w * (amp - b)), 0.02);
    assert_true(amplitude(t_buf, a_buf, n, 0.0, 0.4) <= 1.5 * 1.001);
}

/* An orifice damper, M = -c_q theta' |theta'|, on the link's oscillator:
 * over a cycle of amplitude A it takes (8/3) c_q w^2 A^3 of the energy
 * k A^2 / 2, so (weakly damped) 1/A grows by (8/3) (c_q / I) per cycle. */
static void test_orifice_damper_in_air(void **state)
{
    (void)state;
    const double k = 2.0e4, cq = 6.0, inertia = 1.0 + 20.0 * 0.04 * 0.04 + 60.0 * 0.08 * 0.08 + 0.5 * 3.0;
    const char *sets[] = {AIRBORNE, "model.gears.nose.steering.torsion_stiffness_nmprad=2e4",
                          "model.gears.nose.steering.damper_law=\"orifice\"",
                          "model.gears.nose.steering.damper_orifice_nms2prad2=6"};
    int n = swivel_history(sets, sizeof sets / sizeof sets[0], t_buf, a_buf);
    double period = 2.0 * M_PI / sqrt(k / inertia);
    /* the peaks of the first and the fifth cycle after the start */
    double a0 = amplitude(t_buf, a_buf, n, 0.0, 0.25 * period) * M_PI / 180.0;
    double a5 = amplitude(t_buf, a_buf, n, 4.75 * period, 5.25 * period) * M_PI / 180.0;
    print_message("orifice: %.4g deg -> %.4g deg over 5 cycles\n", a0 * 180.0 / M_PI, a5 * 180.0 / M_PI);
    ASSERT_REL(1.0 / a5 - 1.0 / a0, 8.0 / 3.0 * cq / inertia * 5.0, 0.05);
}

/* A steered gear with a torque link: the actuator follows the command at
 * its rate limit and the fork follows the actuator through the link; in
 * the air (no load on the link) it ends at the commanded angle. */
static void test_steered_through_link(void **state)
{
    (void)state;
    /* the shimmy scenario with a steering command (a schedule is given in the file, not by --set) */
    char path[] = "/tmp/lgsim_steered_XXXXXX.cfg", cwd[1024];
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0 && getcwd(cwd, sizeof cwd) != NULL);
    FILE *in = fopen(SCENARIO, "r"), *out = fdopen(fd, "w");
    assert_non_null(in);
    assert_non_null(out);
    char line[512];
    while (fgets(line, sizeof line, in)) {
        if (strncmp(line, "model = ", 8) == 0)
            fprintf(out, "model = \"%s/models/hl20.cfg\";\n", cwd);
        else
            fputs(line, out);
    }
    fputs("steering = { angle_deg = ( [0.0, 0.0], [0.1, 10.0] ); };\n", out);
    fclose(in);
    fclose(out);
    const char *sets[] = {"initial.gear_height_m=2", "initial.speed_mps=0", "initial.wheels_spinning=false",
                          "initial.swivel_deg=0", "duration_s=1.0",
                          "model.gears.nose.steering.mode=\"steered\"",
                          "model.gears.nose.steering.torsion_stiffness_nmprad=2e4",
                          "model.gears.nose.steering.torsion_damping_nmsprad=200",
                          "model.gears.nose.steering.rate_dps=30"};
    int n = swivel_history_of(path, sets, sizeof sets / sizeof sets[0], t_buf, a_buf);
    remove(path);
    /* the actuator's law (docs/physics.md): rate clamp(10 s^-1 (command - angle), +-30 deg/s), integrated
     * here; the fork lags it on the link by about 2 zeta / w x the rate, zeta = c / (2 sqrt(k I)) */
    double act = 0.0, h = 0.0005, inertia = 1.0 + 20.0 * 0.04 * 0.04 + 60.0 * 0.08 * 0.08 + 0.5 * 3.0;
    for (double tt = 0.0; tt < 0.2 - 0.5 * h; tt += h) {
        double cmd = fmin(10.0, 100.0 * tt);
        act += h * fmax(-30.0, fmin(30.0, 10.0 * (cmd - act)));
    }
    double w = sqrt(2.0e4 / inertia), zeta = 200.0 / (2.0 * sqrt(2.0e4 * inertia));
    double at_02 = NAN;
    for (int i = 0; i < n; i++)
        if (fabs(t_buf[i] - 0.2) < 0.25 * h)
            at_02 = a_buf[i];
    print_message("steered: the fork at 0.2 s %.4g deg, the actuator %.4g deg\n", at_02, act);
    ASSERT_NEAR(at_02, act - 2.0 * zeta / w * 30.0, 0.15);
    ASSERT_NEAR(a_buf[n - 1], 10.0, 0.05);
}

static void test_rolling_stable_and_unstable(void **state)
{
    (void)state;
    const char *light[] = {"initial.speed_mps=20", "duration_s=1.5"};
    int n = swivel_history(light, 2, t_buf, a_buf);
    double late = amplitude(t_buf, a_buf, n, 1.2, 1.5);
    print_message("60 N m s/rad at 20 m/s: the 2 deg kick is %.3g deg after 1.2 s\n", late);
    assert_true(late > 4.0); /* it grows (to the tyre's saturation) */
    const char *heavy[] = {"initial.speed_mps=20", "duration_s=1.5", "model.gears.nose.steering.damping_nmsprad=600"};
    n = swivel_history(heavy, 3, t_buf, a_buf);
    late = amplitude(t_buf, a_buf, n, 1.2, 1.5);
    print_message("600 N m s/rad at 20 m/s: the 2 deg kick is %.3g deg after 1.2 s\n", late);
    assert_true(late < 0.2); /* it dies out (to a tenth of the kick) */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torsion_frequency_in_air),
        cmocka_unit_test(test_free_play_holds_inside),
        cmocka_unit_test(test_orifice_damper_in_air),
        cmocka_unit_test(test_steered_through_link),
        cmocka_unit_test(test_rolling_stable_and_unstable),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
