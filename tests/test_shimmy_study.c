/* test_shimmy_study.c - `lgsim shimmy` (study/lg_shimmy.c): the fit of a
 * kicked oscillation against the closed form of a damped (and a growing)
 * sinusoid, the detrend against a slow drift, and the command end to end on
 * scenarios/hl20_shimmy.cfg: unstable at 20 m/s (the castoring wheel's
 * trail is shorter than the tyre's relaxation length and its 60 N m s/rad
 * damper is light: tests/test_shimmy.c), stable at 75 m/s; the time
 * simulation against the rigid-mount linear model's eigenvalues; bad input
 * exits 2 naming the option or the file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "laws/lg_shimmy_linear.h"
#include "lgsim.h"
#include "study/lg_study.h"

#include "lg_test.h"
#include "lg_test_sim.h"

#define N 1501 /* 3 s at 2 ms */

static double t_buf[N], x_buf[N];

/* x = A e^(-zeta wn t) cos(wd t) + drift */
static void damped(double zeta, double f_hz, double drift_deg, double drift_hz)
{
    double wd = 2.0 * M_PI * f_hz, wn = wd / sqrt(1.0 - zeta * zeta);
    for (int i = 0; i < N; i++) {
        t_buf[i] = 0.002 * i;
        x_buf[i] = 1.0 * exp(-zeta * wn * t_buf[i]) * cos(wd * t_buf[i]) + drift_deg * sin(2.0 * M_PI * drift_hz * t_buf[i]);
    }
}

static void test_fit_closed_form(void **state)
{
    (void)state;
    lgShimmyFit fit;
    damped(0.05, 8.0, 0.0, 0.0);
    assert_int_equal(lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit), 0);
    ASSERT_REL(fit.damping_ratio, 0.05, 0.02);
    ASSERT_REL(fit.frequency_hz, 8.0, 0.005);
    assert_true(fit.peaks >= 10);
    /* growing: negative damping, the peaks taken until the cap */
    damped(-0.03, 10.0, 0.0, 0.0);
    assert_int_equal(lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit), 0);
    ASSERT_REL(fit.damping_ratio, -0.03, 0.03);
    ASSERT_REL(fit.frequency_hz, 10.0, 0.005);
    assert_true(fit.end_amplitude_deg > 4.0);
    /* no oscillation: too few peaks */
    for (int i = 0; i < N; i++)
        x_buf[i] = exp(-3.0 * t_buf[i]);
    assert_int_equal(lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit), -1);
    assert_true(isnan(fit.damping_ratio));
    /* sustained (a limit cycle) only when the swing holds between the middle and the end of the record: a
     * decay of 5 % damping and a growth of 3 % are not, a steady swing is */
    damped(0.05, 8.0, 0.0, 0.0);
    lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit);
    assert_false(fit.sustained);
    damped(-0.03, 10.0, 0.0, 0.0);
    lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit);
    assert_false(fit.sustained);
    damped(0.0, 8.0, 0.0, 0.0);
    lg_shimmy_fit(t_buf, x_buf, N, 0.0, 1e-3, 4.0, &fit);
    assert_true(fit.sustained);
    ASSERT_REL(fit.end_amplitude_deg, fit.mid_amplitude_deg, 0.01);
}

/* A slow 1 Hz drift of a tenth of the kick would shift the zero crossings;
 * the running mean over 0.2 s takes it out (it passes 8 Hz almost whole). */
static void test_detrend(void **state)
{
    (void)state;
    lgShimmyFit fit;
    damped(0.05, 8.0, 0.3, 0.7);
    lg_shimmy_detrend(t_buf, x_buf, N, 0.25); /* two periods of 8 Hz: the oscillation's mean is 0 */
    assert_int_equal(lg_shimmy_fit(t_buf, x_buf, N, 0.1, 1e-2, 4.0, &fit), 0);
    ASSERT_REL(fit.damping_ratio, 0.05, 0.1);
    ASSERT_REL(fit.frequency_hz, 8.0, 0.01);
}

static int run(const char *args)
{
    const char *bin = getenv("LGSIM_BIN") ? getenv("LGSIM_BIN") : "./build/lgsim";
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s shimmy %s", bin, args);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    static char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = 0;
    fclose(f);
    return buf;
}

/* `lgsim shimmy scenarios/hl20_shimmy.cfg --speed SPEEDS` into dir (a mkdtemp template)/map: exit 0, its shimmy.csv. */
static char *shimmy_map_with(char *dir, const char *speeds, const char *extra)
{
    char args[1024], path[1100];
    assert_non_null(mkdtemp(dir));
    snprintf(args, sizeof args, "scenarios/hl20_shimmy.cfg --speed %s --jobs 2 --out %s/map %s >/dev/null", speeds, dir,
             extra);
    assert_int_equal(run(args), 0);
    snprintf(path, sizeof path, "%s/map/shimmy.csv", dir);
    return read_all(path);
}

static char *shimmy_map(char *dir, const char *speeds)
{
    return shimmy_map_with(dir, speeds, "");
}

static void test_command(void **state)
{
    (void)state;
    char dir[] = "/tmp/lgsim_shimmy_XXXXXX", args[1024], path[1100];
    char *csv = shimmy_map(dir, "20,75");
    assert_non_null(csv);
    assert_non_null(strstr(csv, "speed_mps,frequency_hz,damping_ratio,amplitude_deg,stable"));
    double v1, f1, z1, a1, v2, f2, z2, a2;
    char s1[8], s2[8];
    const char *row = strchr(csv, '\n') + 1;
    assert_int_equal(sscanf(row, "%lf,%lf,%lf,%lf,%7[a-z]", &v1, &f1, &z1, &a1, s1), 5);
    row = strchr(row, '\n') + 1;
    assert_int_equal(sscanf(row, "%lf,%lf,%lf,%lf,%7[a-z]", &v2, &f2, &z2, &a2, s2), 5);
    print_message("20 m/s: %.3g Hz, zeta %.3g, %.3g deg; 75 m/s: %.3g Hz, zeta %.3g, %.3g deg\n", f1, z1, a1, f2, z2,
                  a2);
    ASSERT_NEAR(v1, 20.0, 0.0);
    assert_true(z1 < 0.0 && strcmp(s1, "false") == 0 && a1 > 1.0);  /* the kick grew */
    assert_true(z2 > 0.0 && strcmp(s2, "true") == 0 && a2 < 0.1);   /* it died out */
    assert_true(f1 > 5.0 && f1 < 15.0 && f2 > 5.0 && f2 < 15.0);     /* the swivel mode, not the airframe's yaw */
    snprintf(path, sizeof path, "%s/map/shimmy.png", dir);
    assert_int_equal(access(path, R_OK), 0);
    /* bad input: exit 2, the option or file named */
    snprintf(args, sizeof args, "scenarios/hl20_shimmy.cfg --speed abc --out %s/bad 2>%s/err.txt", dir, dir);
    assert_int_equal(run(args), 2);
    snprintf(path, sizeof path, "%s/err.txt", dir);
    assert_non_null(strstr(read_all(path), "--speed"));
    snprintf(args, sizeof args, "scenarios/no_such.cfg --speed 1:2:2 --out %s/bad 2>%s/err.txt", dir, dir);
    assert_int_equal(run(args), 2);
    assert_non_null(strstr(read_all(path), "no_such.cfg"));
    snprintf(args, sizeof args,
             "scenarios/hl20_shimmy.cfg --speed 10 --set model.gears.nose.steering.free_play_deg=-1 --out %s/bad "
             "2>%s/err.txt",
             dir, dir);
    assert_int_equal(run(args), 2);
    assert_non_null(strstr(read_all(path), "free_play_deg"));
    snprintf(args, sizeof args, "rm -rf %s", dir);
    assert_int_equal(system(args), 0);
}

/* A case that leaves the valid range: the HL-20's nose tyre at 20 kPa
 * (with its rim 0.37 m in, so the tyre alone bears) deflects past 90% of
 * its radius as the airframe settles. `lgsim shimmy` exits 3 and its
 * message names the speed, the time and the element; the table's rows are
 * `out_of_range` with no figures; the map of an earlier study in the same
 * folder (a good one, run first) is gone, so nothing left there reads as
 * this study's result. */
static void test_out_of_range(void **state)
{
    (void)state;
    char dir[] = "/tmp/lgsim_shimmy3_XXXXXX", args[1024], path[1100];
    assert_non_null(mkdtemp(dir));
    snprintf(args, sizeof args, "scenarios/hl20_shimmy.cfg --speed 20 --jobs 1 --set duration_s=1.5 --out %s/map >/dev/null",
             dir);
    assert_int_equal(run(args), 0);
    snprintf(path, sizeof path, "%s/map/shimmy.png", dir);
    assert_int_equal(access(path, R_OK), 0); /* the earlier study's map is there */
    snprintf(args, sizeof args,
             "scenarios/hl20_shimmy.cfg --speed 20,30 --jobs 2 --set duration_s=1.5 "
             "--set model.gears.nose.tyre.pressure_pa=2e4 --set model.gears.nose.tyre.bottoming_deflection_m=0.37 "
             "--out %s/map >%s/out.txt 2>%s/err.txt",
             dir, dir, dir);
    assert_int_equal(run(args), 3);
    snprintf(path, sizeof path, "%s/err.txt", dir);
    const char *msg = read_all(path);
    assert_non_null(msg);
    print_message("%s", msg);
    assert_non_null(strstr(msg, "the case at 20 m/s left the valid range"));
    assert_non_null(strstr(msg, "gears.nose.tyre: deflection beyond 90% of the tyre radius"));
    double t_fail = -1.0;
    const char *at = strstr(msg, "t=");
    assert_non_null(at);
    assert_int_equal(sscanf(at, "t=%lf s:", &t_fail), 1);
    assert_true(t_fail > 0.0 && t_fail < 0.5); /* while the airframe settles, before the release */
    snprintf(path, sizeof path, "%s/map/shimmy.png", dir);
    assert_int_equal(access(path, F_OK), -1); /* no map: neither a new one nor the earlier study's */
    snprintf(path, sizeof path, "%s/out.txt", dir);
    assert_null(strstr(read_all(path), "shimmy.png"));
    snprintf(path, sizeof path, "%s/map/shimmy.csv", dir);
    const char *csv = read_all(path);
    assert_non_null(csv);
    assert_non_null(strstr(csv, "\n20,,,,,,0,out_of_range,,,,,,,,,,,,,\n30,,,,,,0,out_of_range,,,,,,,,,,,,,\n"));
    /* each case's run left only its partial series, no timeseries.csv or summary.json */
    snprintf(path, sizeof path, "%s/map/case_0000/timeseries.csv", dir);
    assert_int_equal(access(path, F_OK), -1);
    snprintf(path, sizeof path, "%s/map/case_0000/summary.json", dir);
    assert_int_equal(access(path, F_OK), -1);
    snprintf(args, sizeof args, "rm -rf %s", dir);
    assert_int_equal(system(args), 0);
}

/* Field `name` of data row `row` (0 = the first after the header) of a CSV text; NAN when empty or absent. */
static double csv_field(const char *csv, int row, const char *name)
{
    int col = -1, i = 0;
    const char *p = csv;
    size_t len = strlen(name);
    for (const char *q = p; *q && *q != '\n'; i++) { /* the header */
        const char *end = q + strcspn(q, ",\n");
        if ((size_t)(end - q) == len && strncmp(q, name, len) == 0)
            col = i;
        q = *end == ',' ? end + 1 : end;
    }
    if (col < 0)
        return NAN;
    for (int r = 0; r <= row; r++) {
        p = strchr(p, '\n');
        if (!p)
            return NAN;
        p++;
    }
    for (int c = 0; c < col; c++) {
        p += strcspn(p, ",\n");
        if (*p != ',')
            return NAN;
        p++;
    }
    char *end;
    double v = strtod(p, &end);
    return end == p ? NAN : v;
}

/* shimmy.csv's upward crossings of 0 by the time simulation's and the linearisation's damping ratios,
 * linearly between the speeds, over its first n rows; the frequencies within tol_f at every speed. */
static void shimmy_edges(const char *csv, int n, double tol_f, double *v_sim, double *v_lin)
{
    double prev_v = NAN, prev_zs = NAN, prev_zl = NAN;
    *v_sim = *v_lin = NAN;
    for (int r = 0; r < n; r++) {
        double v = csv_field(csv, r, "speed_mps"), zs = csv_field(csv, r, "damping_ratio");
        double zl = csv_field(csv, r, "lin_damping_ratio"), fs = csv_field(csv, r, "frequency_hz");
        double fl = csv_field(csv, r, "lin_frequency_hz"), load = csv_field(csv, r, "tyre_normal_n");
        double fb = csv_field(csv, r, "lin_bending_frequency_hz");
        print_message("%4.0f m/s: time simulation %.4g Hz zeta %+.4f; linearisation %.4g Hz zeta %+.4f, the strut's "
                      "mode %.4g Hz (N %.0f, pitch %.2f deg, trail %.4f m)\n",
                      v, fs, zs, fl, zl, fb, load, csv_field(csv, r, "pitch_deg"), csv_field(csv, r, "lin_trail_m"));
        assert_true(load > 1e4 && load < 2e4); /* the nose's share of the HL-20's weight */
        ASSERT_NEAR(csv_field(csv, r, "lin_states"), 5.0, 0.0); /* the strut bends laterally */
        assert_true(fb > 2.0 * fl); /* the strut's own mode, well above the swivel's */
        ASSERT_REL(fl, fs, tol_f);
        /* the lin_stable column says what the damping ratio's sign says */
        assert_true((zl > 0.0) == (csv_field(csv, r, "lin_growth_per_s") < 0.0));
        if (r > 0 && prev_zs < 0.0 && zs >= 0.0)
            *v_sim = prev_v + (v - prev_v) * prev_zs / (prev_zs - zs);
        if (r > 0 && prev_zl < 0.0 && zl >= 0.0)
            *v_lin = prev_v + (v - prev_v) * prev_zl / (prev_zl - zl);
        prev_v = v, prev_zs = zs, prev_zl = zl;
    }
    print_message("boundary: time simulation %.2f m/s, linearisation %.2f m/s\n", *v_sim, *v_lin);
    assert_true(isfinite(*v_sim) && isfinite(*v_lin));
}

/* The numerical linearisation (lg_sim_swivel_modes: central differences of
 * the laws the simulation steps, with the nose strut's lateral bending, the
 * wheel's spin and the trail the airframe's pitch gives, the airframe held)
 * that `lgsim shimmy` reports beside the time simulation, on
 * scenarios/hl20_shimmy.cfg, the time simulation at a step of 0.125 ms
 * (docs/validation.md section 12: its error at 0.5 ms is a few m/s of the
 * edge) with a 0.1 deg kick (linear).
 *
 * Where both apply, the airframe held as the linearisation holds it (the
 * rolling-road rig from the release at 1.5 s, the airframe settled): the
 * damping ratios within 0.002 from 55 m/s (at 50 m/s the swing reaches the
 * tyre's saturation), the edges within 0.5 m/s, the frequencies within 2.5%.
 * With the airframe free, its roll and yaw under the nose's side force move
 * the time simulation's edge: the two within 3 m/s, and the free airframe's
 * shimmy the more damped of the two (its motion takes energy out of the
 * swivel's). */
static void test_linearisation_against_time_simulation(void **state)
{
    (void)state;
    char rig_dir[] = "/tmp/lgsim_shimmyr_XXXXXX", dir[] = "/tmp/lgsim_shimmyj_XXXXXX", args[1024];
    const char *rig = shimmy_map_with(rig_dir, "50,55,60,65,70",
                                      "--kick-deg 0.1 --set dt_s=0.000125 --release-s 1.5 --set rolling_road.from_s=1.5 "
                                      "--set duration_s=4");
    assert_non_null(rig);
    double rig_sim, rig_lin;
    shimmy_edges(rig, 5, 0.025, &rig_sim, &rig_lin);
    ASSERT_NEAR(rig_lin, rig_sim, 0.5);
    double rig_zeta[5];
    for (int r = 0; r < 5; r++)
        rig_zeta[r] = csv_field(rig, r, "damping_ratio");
    for (int r = 1; r < 5; r++)
        ASSERT_NEAR(rig_zeta[r], csv_field(rig, r, "lin_damping_ratio"), 0.002);
    const char *csv = shimmy_map_with(dir, "50,55,60,65", "--kick-deg 0.1 --set dt_s=0.000125");
    assert_non_null(csv);
    double v_sim, v_lin;
    shimmy_edges(csv, 4, 0.05, &v_sim, &v_lin);
    ASSERT_NEAR(v_lin, v_sim, 3.0);
    for (int r = 1; r < 4; r++) /* 55-65 m/s: the same speeds in both */
        assert_true(csv_field(csv, r, "damping_ratio") > rig_zeta[r]); /* (read_all's buffer is reused) */
    snprintf(args, sizeof args, "rm -rf %s %s", dir, rig_dir);
    assert_int_equal(system(args), 0);
}

/* The two methods where both apply: the time simulation of the castoring
 * nose (scenarios/hl20_shimmy.cfg with the nose strut made laterally rigid
 * and the airframe held on the rolling-road rig once it has settled, so
 * that the mount is rigid as the linear model assumes; 0.125 ms) fitted
 * like `lgsim shimmy` fits it, against the eigenvalues of the rigid-mount
 * model (lg_shimmy_linear.h) with the same parameters: the swivel's 2.92
 * kg m^2, the 60 N m s/rad damper, the trail at the ground (the axle's
 * 0.08 m plus (R - delta) sin(pitch + the strut's seat angle on its deployed
 * stop): the airframe sits nose up on its
 * gear), and the tyre's cornering stiffness, relaxation length and
 * pneumatic trail at the load and deflection the run settles to. */
#define SIM_N 32000
static double st[SIM_N], sx[SIM_N];

static void test_linear_against_time_simulation(void **state)
{
    (void)state;
    const double speeds[] = {10.0, 20.0, 30.0, 45.0, 60.0};
    print_message("%8s %10s %10s %10s %10s\n", "V (m/s)", "f sim", "f linear", "zeta sim", "zeta lin");
    for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; k++) {
        char speed[64];
        snprintf(speed, sizeof speed, "initial.speed_mps=%g", speeds[k]);
        const char *sets[] = {speed, "initial.swivel_deg=0.05", "initial.swivel_release_s=1.5", "duration_s=3.5",
                              "model.gears.nose.strut_bending.stiffness_nmprad=1e9", "rolling_road.from_s=1.5",
                              "dt_s=0.000125"};
        lgError err = {{0}};
        lgSim *sim = lg_sim_create("scenarios/hl20_shimmy.cfg", sets, 7, &err);
        if (!sim)
            print_error("%s\n", err.message);
        assert_non_null(sim);
        int nose = 2, ch = lg_sim_channel_find(sim, LG_SERIES, "nose.tyre_deflection_m");
        assert_true(ch >= 0);
        double *values = calloc((size_t)lg_sim_channel_count(sim, LG_SERIES), sizeof *values);
        assert_non_null(values);
        double n_load = 0.0, defl = 0.0, pitch = 0.0, seat = 0.0;
        int n = 0, n_mean = 0;
        while (!lg_sim_finished(sim) && n < SIM_N) {
            assert_int_equal(lg_sim_substep(sim, &err), 0);
            lgGearState g;
            lg_sim_gear_state(sim, nose, &g);
            assert_string_equal(g.name, "nose");
            st[n] = lg_sim_time_s(sim), sx[n++] = g.steer_angle_deg;
            if (st[n - 1] >= 1.5) { /* the mean load, deflection and pitch after the release */
                lgAirframeState af;
                lg_sim_airframe_state(sim, &af);
                lg_sim_channel_values(sim, LG_SERIES, values);
                n_load += g.tyre_normal_n, defl += values[ch], pitch += af.pitch_deg, seat += g.strut_angle_deg;
                n_mean++;
            }
        }
        n_load /= n_mean, defl /= n_mean, pitch /= n_mean, seat /= n_mean;
        lg_sim_destroy(sim);
        free(values);
        lgShimmyFit fit;
        assert_int_equal(lg_shimmy_fit(st, sx, n, 1.5, 5e-4, 1.5, &fit), 0); /* no drift to take out: no detrend */
        /* the tyre's laws (docs/physics.md) at that load: c_alpha 8/rad (the default), L = 0.55 d (1 - 0.55 delta/d),
         * the pneumatic trail a third of a = sqrt(2 R delta - delta^2) */
        double d = 0.76, r = 0.38, a = sqrt(2.0 * r * defl - defl * defl);
        double trail = 0.08 + (r - defl) * sin((pitch + seat) * M_PI / 180.0); /* the nose folds forward */
        lgShimmyLinearDef lin = {.inertia_kgm2 = 1.0 + 20.0 * 0.04 * 0.04 + 60.0 * 0.08 * 0.08 + 0.5 * 3.0, .damping_nmsprad = 60.0,
                                 .trail_m = trail, .pneumatic_trail_m = 0.3333 * a, .cornering_npr = 8.0 * n_load,
                                 .relaxation_m = 0.55 * d * (1.0 - 0.55 * defl / d), .speed_mps = speeds[k]};
        lgShimmyMode m;
        assert_int_equal(lg_shimmy_linear_shimmy_mode(&lin, &m), 0);
        print_message("%8.3g %10.4g %10.4g %10.4g %10.4g   N %.4g delta %.4g pitch %.3g deg trail %.4g m\n", speeds[k],
                      fit.frequency_hz, m.frequency_hz, fit.damping_ratio, m.damping_ratio, n_load, defl, pitch, trail);
        assert_true(pitch > 1.0 && pitch < 3.0); /* the HL-20 sits nose up on its gear */
        /* the frequency within 2%, the damping ratio within 0.003 */
        ASSERT_REL(fit.frequency_hz, m.frequency_hz, 0.02);
        ASSERT_NEAR(fit.damping_ratio, m.damping_ratio, 0.003);
    }
}

/* The bending's parameters lg_sim_swivel_modes takes from the bodies, against the HL-20 nose's geometry
 * by hand (models/hl20.cfg, scenarios/hl20_shimmy.cfg): the axle 1.0 m of strut and 0.45 m of extension
 * below the root less the stroke, the contact the loaded radius below it; the spin momentum I_p V / (R -
 * delta); the product S of the 60 kg wheel at the trail and the 20 kg fork at half of it, both behind the
 * axis at the axle's depth, -(m_w e + m_f e / 2) L_axle (the wheel's and fork's own inertia have no
 * product between the two axes); the trail with the tilt of the pitch and of the strut's seat on its
 * deployed stop (the nose folds forward: a negative strut angle moves its bottom aft). */
static void test_bending_parameters_by_hand(void **state)
{
    (void)state;
    lgError err = {{0}};
    lgSim *sim = lg_sim_create("scenarios/hl20_shimmy.cfg", NULL, 0, &err);
    if (!sim)
        fail_msg("%s", err.message);
    int nose = lg_test_gear_index(sim, "nose");
    lgGearState gs;
    lg_sim_gear_state(sim, nose, &gs);
    const double tilt_deg = 2.0 + gs.strut_angle_deg;
    const double v = 60.0, defl = 0.0092, stroke = 0.0372, pitch = 2.0, r = 0.38, e = 0.08;
    lgSwivelModes m;
    assert_int_equal(lg_sim_swivel_modes(sim, nose, &(lgSteadyRoll){v, 14650.0, defl, stroke, pitch}, &m), 0);
    lg_sim_destroy(sim);
    double l_axle = 1.0 + 0.45 - stroke;
    print_message("strut %.3f deg on its stop; L_c %.5f m (hand %.5f), H %.4f N m s (hand %.4f), S %.5f kg m^2 (hand %.5f), J %.1f kg m^2, "
                  "trail %.5f m (hand %.5f)\n",
                  gs.strut_angle_deg, m.contact_lever_m, l_axle + r - defl, m.spin_momentum_nms, 3.0 * v / (r - defl), m.coupling_kgm2,
                  -(60.0 * e + 20.0 * e / 2.0) * l_axle, m.bending_inertia_kgm2, m.trail_m,
                  e + (r - defl) * sin(tilt_deg * M_PI / 180.0));
    assert_int_equal(m.n_states, 5);
    ASSERT_NEAR(m.contact_lever_m, l_axle + r - defl, 1e-6);
    ASSERT_REL(m.spin_momentum_nms, 3.0 * v / (r - defl), 1e-9);
    ASSERT_REL(m.coupling_kgm2, -(60.0 * e + 20.0 * e / 2.0) * l_axle, 1e-6);
    ASSERT_REL(m.trail_m, e + (r - defl) * sin(tilt_deg * M_PI / 180.0), 1e-9);
    /* J at least the bodies' masses at their depths: 150 kg at 0.5 m, 240 + 20 + 60 kg below 1 m */
    assert_true(m.bending_inertia_kgm2 > 150.0 * 0.25 + 320.0 * 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fit_closed_form),
        cmocka_unit_test(test_detrend),
        cmocka_unit_test(test_command),
        cmocka_unit_test(test_out_of_range),
        cmocka_unit_test(test_linearisation_against_time_simulation),
        cmocka_unit_test(test_linear_against_time_simulation),
        cmocka_unit_test(test_bending_parameters_by_hand),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
