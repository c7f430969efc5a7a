/* test_brake.c - brake torque, pressure lag, anti-skid and reference speed
 * (src/laws/lg_brake.c) and schedules (src/laws/lg_schedule.c), no ODE.
 *
 * Expected values are closed forms written out here. The closed-loop test
 * brakes a single-wheel quarter-car model written in this file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "laws/lg_brake.h"
#include "laws/lg_schedule.h"

#include "lg_test.h"

/* test brake: 8 faces, 20 MPa at full pedal -> 40.3 kN m */
static lgBrakeDef test_brake(void)
{
    lgBrakeDef b;
    memset(&b, 0, sizeof b);
    b.present = true;
    b.piston_area_m2 = 0.0036;
    b.pad_friction = 0.35;
    b.mean_radius_m = 0.2;
    b.friction_faces = 8;
    b.max_pressure_pa = 20e6;
    b.lag_s = 0.05;
    return b;
}

static lgBrakingDef test_braking(bool anti_skid)
{
    lgBrakingDef c;
    memset(&c, 0, sizeof c);
    c.pedal.count = 3; /* off, then full pedal applied over 0.2 s from t = 0.1 s */
    c.pedal.t_s[0] = 0.0;
    c.pedal.value[0] = 0.0;
    c.pedal.t_s[1] = 0.1;
    c.pedal.value[1] = 0.0;
    c.pedal.t_s[2] = 0.3;
    c.pedal.value[2] = 1.0;
    c.anti_skid = anti_skid;
    c.target_slip = 0.12;
    c.gain_per_slip = 10.0; /* see the tuning note in lg_brake.h */
    c.release_slip = 0.3;
    return c;
}

/* ---- schedule ---- */

static void test_schedule(void **state)
{
    (void)state;
    lgScheduleDef s;
    memset(&s, 0, sizeof s);
    ASSERT_NEAR(lg_schedule_value(&s, 3.0), 0.0, 0.0); /* empty */
    s.count = 1;
    s.t_s[0] = 2.0;
    s.value[0] = 0.7;
    ASSERT_NEAR(lg_schedule_value(&s, -1.0), 0.7, 0.0);
    ASSERT_NEAR(lg_schedule_value(&s, 9.0), 0.7, 0.0);
    s.count = 4;
    s.t_s[1] = 4.0, s.value[1] = 1.7;
    s.t_s[2] = 4.0, s.value[2] = -1.0; /* a step at t = 4 */
    s.t_s[3] = 6.0, s.value[3] = 0.0;
    ASSERT_NEAR(lg_schedule_value(&s, 0.0), 0.7, 0.0);  /* held before */
    ASSERT_NEAR(lg_schedule_value(&s, 2.0), 0.7, 0.0);
    ASSERT_NEAR(lg_schedule_value(&s, 3.0), 1.2, 1e-15);
    ASSERT_NEAR(lg_schedule_value(&s, 3.5), 1.45, 1e-15);
    ASSERT_NEAR(lg_schedule_value(&s, 4.0), -1.0, 0.0); /* the later point of a step */
    ASSERT_NEAR(lg_schedule_value(&s, 5.5), -0.25, 1e-15);
    ASSERT_NEAR(lg_schedule_value(&s, 6.0), 0.0, 0.0);
    ASSERT_NEAR(lg_schedule_value(&s, 60.0), 0.0, 0.0); /* held after */
}

/* ---- torque and lag ---- */

static void test_torque(void **state)
{
    (void)state;
    lgBrakeDef b = test_brake();
    /* 10 MPa * 0.0036 m2 * 0.35 * 0.2 m * 8 faces */
    ASSERT_NEAR(lg_brake_torque_nm(&b, 10e6), 20160.0, 1e-9);
    ASSERT_NEAR(lg_brake_torque_nm(&b, 20e6), 40320.0, 1e-9);
    ASSERT_NEAR(lg_brake_torque_nm(&b, 0.0), 0.0, 0.0);
    ASSERT_NEAR(lg_brake_torque_nm(&b, -1e5), 0.0, 0.0);
}

static void test_pressure_lag(void **state)
{
    (void)state;
    const double lag = 0.05, target = 20e6;
    /* one lag from rest: 1 - 1/e = 63.2 % */
    ASSERT_NEAR(lg_brake_pressure_step(0.0, target, lag, lag), target * (1.0 - exp(-1.0)), 1e-6);
    ASSERT_NEAR(lg_brake_pressure_step(0.0, target, lag, lag) / target, 0.632, 5e-4);
    /* exact for any split: 2 x dt/2 == dt, 1000 x dt/1000 == dt */
    double one = lg_brake_pressure_step(3e6, target, lag, 0.03);
    double two = lg_brake_pressure_step(lg_brake_pressure_step(3e6, target, lag, 0.015), target, lag, 0.015);
    ASSERT_NEAR(two, one, 1e-12 * target);
    double many = 3e6;
    for (int i = 0; i < 1000; i++)
        many = lg_brake_pressure_step(many, target, lag, 0.03 / 1000.0);
    ASSERT_NEAR(many, one, 1e-9 * target);
    /* release decays the same way */
    ASSERT_NEAR(lg_brake_pressure_step(target, 0.0, lag, 2.0 * lag), target * exp(-2.0), 1e-6);
    /* no lag: follows at once */
    ASSERT_NEAR(lg_brake_pressure_step(1e6, target, 0.0, 1e-3), target, 0.0);
    ASSERT_NEAR(lg_brake_pressure_step(1e6, target, lag, 0.0), 1e6, 0.0);
}

/* ---- anti-skid ---- */

static void test_antiskid_off_passes_pedal(void **state)
{
    (void)state;
    lgBrakingDef c = test_braking(false);
    lgAntiSkidState st;
    lg_antiskid_init(&st);
    const double pedals[] = {0.0, 0.3, 1.0};
    for (size_t i = 0; i < 3; i++) {
        /* even a locked wheel at speed gets the full pedal */
        ASSERT_NEAR(lg_antiskid_command(&st, &c, pedals[i], 0.0, 60.0, 0.01), pedals[i], 0.0);
        ASSERT_NEAR(lg_antiskid_command(&st, &c, pedals[i], 60.0, 60.0, 0.01), pedals[i], 0.0);
    }
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 1.5, 0.0, 60.0, 0.01), 1.0, 0.0); /* pedal clamped */
}

static void test_antiskid_integrator(void **state)
{
    (void)state;
    lgBrakingDef c = test_braking(true);
    lgAntiSkidState st;
    lg_antiskid_init(&st);
    ASSERT_NEAR(st.pressure_fraction_limit, 1.0, 0.0);
    assert_false(st.skid);
    const double dt = 0.01, v = 50.0;
    /* slip 0.2 > target 0.12: limit falls by 10 * 0.08 * 0.01 = 0.008 a step */
    st.pressure_fraction_limit = 0.6;
    double cmd = lg_antiskid_command(&st, &c, 1.0, v * (1.0 - 0.2), v, dt);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.6 - 0.008, 1e-12);
    /* plus the proportional part: 3 x (0.12 - 0.2) = -0.24 */
    ASSERT_NEAR(cmd, 0.592 - LG_ANTISKID_PROPORTIONAL * 0.08, 1e-12);
    assert_false(st.skid);
    /* slip 0.02 < target: rises by 10 * 0.10 * 0.01 = 0.01 */
    cmd = lg_antiskid_command(&st, &c, 1.0, v * (1.0 - 0.02), v, dt);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.602, 1e-12);
    ASSERT_NEAR(cmd, 0.602 + LG_ANTISKID_PROPORTIONAL * 0.10, 1e-12);
    /* the command never exceeds the pedal */
    cmd = lg_antiskid_command(&st, &c, 0.25, v * (1.0 - 0.02), v, dt);
    ASSERT_NEAR(cmd, 0.25, 0.0);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.612, 1e-12);
    /* integrates at the gain over many steps: 100 steps of slip 0.17 -> -0.5 */
    st.pressure_fraction_limit = 0.9;
    for (int i = 0; i < 100; i++)
        lg_antiskid_command(&st, &c, 1.0, v * (1.0 - 0.17), v, dt);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.9 - 10.0 * 0.05 * 1.0, 1e-9);
    /* clamps: a free-rolling wheel cannot raise the limit past 1 ... */
    for (int i = 0; i < 1000; i++)
        lg_antiskid_command(&st, &c, 1.0, v, v, dt);
    ASSERT_NEAR(st.pressure_fraction_limit, 1.0, 0.0);
    /* ... nor a slipping one (just below the release slip) push it below 0 */
    for (int i = 0; i < 1000; i++)
        lg_antiskid_command(&st, &c, 1.0, v * (1.0 - 0.29), v, dt);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.0, 0.0);
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 1.0, v * (1.0 - 0.29), v, dt), 0.0, 0.0);
}

static void test_antiskid_skid_dump(void **state)
{
    (void)state;
    lgBrakingDef c = test_braking(true);
    lgAntiSkidState st;
    lg_antiskid_init(&st);
    const double dt = 0.001, v = 50.0;
    st.pressure_fraction_limit = 0.8;
    /* slip 0.5 > release 0.3: limit halved at once, pressure dumped */
    double cmd = lg_antiskid_command(&st, &c, 1.0, v * 0.5, v, dt);
    assert_true(st.skid);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.4, 1e-15);
    ASSERT_NEAR(cmd, 0.0, 0.0);
    /* still skidding: no second cut, the limit is held, still dumped */
    for (int i = 0; i < 100; i++) {
        cmd = lg_antiskid_command(&st, &c, 1.0, v * 0.5, v, dt);
        ASSERT_NEAR(cmd, 0.0, 0.0);
    }
    ASSERT_NEAR(st.pressure_fraction_limit, 0.4, 1e-15);
    assert_true(st.skid);
    /* wheel recovering, slip between target and release: skid still latched,
     * the integrator runs again (slip 0.2: -10 * 0.08 * 0.001) */
    cmd = lg_antiskid_command(&st, &c, 1.0, v * 0.8, v, dt);
    assert_true(st.skid);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.4 - 0.0008, 1e-12);
    ASSERT_NEAR(cmd, 0.4 - 0.0008 - LG_ANTISKID_PROPORTIONAL * 0.08, 1e-12);
    /* a second excursion past release in the same skid: dumped, not cut again */
    double before = st.pressure_fraction_limit;
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 1.0, v * 0.6, v, dt), 0.0, 0.0);
    ASSERT_NEAR(st.pressure_fraction_limit, before, 0.0);
    /* back below the target slip: rearmed (+10 * 0.07 * 0.001), the next skid cuts again */
    lg_antiskid_command(&st, &c, 1.0, v * 0.95, v, dt);
    assert_false(st.skid);
    ASSERT_NEAR(st.pressure_fraction_limit, before + 0.0007, 1e-12);
    before = st.pressure_fraction_limit;
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 1.0, 0.0, v, dt), 0.0, 0.0);
    assert_true(st.skid);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.5 * before, 1e-15);
}

static void test_antiskid_low_speed_passthrough(void **state)
{
    (void)state;
    lgBrakingDef c = test_braking(true);
    lgAntiSkidState st;
    lg_antiskid_init(&st);
    st.pressure_fraction_limit = 0.2;
    st.skid = true;
    /* below 3 m/s a locked wheel gets the pedal: the aircraft can stop and park */
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 0.9, 0.0, 2.5, 0.01), 0.9, 0.0);
    ASSERT_NEAR(lg_antiskid_command(&st, &c, 0.9, 0.0, 0.0, 0.01), 0.9, 0.0);
    assert_false(st.skid);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.2, 0.0);
    /* slip denominator floor: Vref 0.5 m/s is below the pass-through anyway;
     * at 3.5 m/s a wheel at 3.5 m/s has zero slip */
    lg_antiskid_command(&st, &c, 1.0, 3.5, 3.5, 0.01);
    ASSERT_NEAR(st.pressure_fraction_limit, 0.2 + 10.0 * 0.12 * 0.01, 1e-12);
}

/* ---- reference speed ---- */

static void test_reference_speed(void **state)
{
    (void)state;
    lgSpeedReference r = {0.0, 8.0, false};
    double w4[4] = {50.0, 49.5, 49.8, 49.9};
    /* first update takes the fastest wheel */
    ASSERT_NEAR(lg_speed_reference_update(&r, w4, 4, 0.01), 50.0, 0.0);
    assert_true(r.initialised);
    /* one wheel locked, the rest rolling with the aircraft: estimate = vehicle speed */
    double v = 50.0;
    for (int i = 0; i < 500; i++) {
        v -= 6.0 * 0.01;
        double w[4] = {0.0, v * 0.99, v * 0.995, v};
        lg_speed_reference_update(&r, w, 4, 0.01);
        ASSERT_NEAR(r.estimate_mps, v, 1e-9);
    }
    /* every wheel drops to zero at once: estimate falls at max_decel only */
    double e0 = r.estimate_mps;
    double zero[4] = {0.0, 0.0, 0.0, 0.0};
    for (int i = 1; i <= 50; i++) {
        lg_speed_reference_update(&r, zero, 4, 0.01);
        ASSERT_NEAR(r.estimate_mps, e0 - 8.0 * 0.01 * i, 1e-9);
    }
    /* a wheel spinning back up raises it at once */
    double up[2] = {0.0, 30.0};
    ASSERT_NEAR(lg_speed_reference_update(&r, up, 2, 0.01), 30.0, 0.0);
    /* never negative; n = 0 holds */
    for (int i = 0; i < 1000; i++)
        lg_speed_reference_update(&r, zero, 4, 0.01);
    ASSERT_NEAR(r.estimate_mps, 0.0, 0.0);
    r.estimate_mps = 12.0;
    ASSERT_NEAR(lg_speed_reference_update(&r, NULL, 0, 0.01), 12.0, 0.0);
}

/* single braked wheel locked: the estimate follows the aircraft as long as
 * the aircraft decelerates no faster than max_decel (8 m/s2 > 0.73 g here) */
static void test_reference_single_wheel_locked(void **state)
{
    (void)state;
    lgSpeedReference r = {0.0, 8.0, false};
    double v = 60.0, w = 60.0;
    lg_speed_reference_update(&r, &w, 1, 0.001);
    const double decel = 0.73 * 9.81; /* locked-wheel friction deceleration */
    for (int i = 0; i < 2000; i++) {  /* 2 s locked */
        v -= decel * 0.001;
        w = 0.0;
        lg_speed_reference_update(&r, &w, 1, 0.001);
    }
    /* estimate 60 - 8 * 2 = 44, vehicle 60 - 7.16 * 2 = 45.7: within 4 % */
    ASSERT_NEAR(r.estimate_mps, 60.0 - 16.0, 1e-9);
    ASSERT_NEAR(r.estimate_mps, v, 0.04 * v);
}

/* ---- closed loop: quarter-car ---- */

#define QC_MASS_KG 5000.0
#define QC_G 9.81
#define QC_RADIUS_M 0.5
#define QC_INERTIA_KGM2 20.0
#define QC_V0_MPS 60.0
#define QC_DT_S 1e-4

static double mu_of_slip(double s)
{
    double x = 10.0 * s;
    return 0.8 * sin(1.9 * atan(x - 0.97 * (x - atan(x))));
}

typedef struct qcResult {
    double distance_m, time_s;
    double in_band_fraction; /* of braked time above 5 m/s with 0.05 <= slip <= 0.25 */
    double mean_mu;          /* above 5 m/s */
} qcResult;

/* One braked main wheel carrying a quarter of the aircraft, plus an unbraked
 * nose wheel (rolling at the aircraft speed) for the reference estimator.
 * The anti-skid sees only wheel speeds. */
static qcResult quarter_car(bool anti_skid, double lag_s)
{
    lgBrakeDef b = test_brake();
    b.lag_s = lag_s;
    lgBrakingDef c = test_braking(anti_skid);
    lgAntiSkidState st;
    lg_antiskid_init(&st);
    lgSpeedReference ref = {0.0, 9.0, false};
    const double n_load = QC_MASS_KG * QC_G;
    double v = QC_V0_MPS, w = QC_V0_MPS / QC_RADIUS_M, p = 0.0, x = 0.0, t = 0.0;
    double braked = 0.0, in_band = 0.0, mu_sum = 0.0;
    while (v > 0.05 && t < 60.0) {
        double pedal = lg_schedule_value(&c.pedal, t);
        double speeds[2] = {v, w * QC_RADIUS_M};
        double vref = lg_speed_reference_update(&ref, speeds, 2, QC_DT_S);
        double cmd = lg_antiskid_command(&st, &c, pedal, w * QC_RADIUS_M, vref, QC_DT_S);
        p = lg_brake_pressure_step(p, cmd * b.max_pressure_pa, b.lag_s, QC_DT_S);
        double tb = lg_brake_torque_nm(&b, p);
        double slip = (v - w * QC_RADIUS_M) / fmax(v, 0.1);
        double mu = mu_of_slip(slip);
        double fx = mu * n_load; /* retarding the aircraft, spinning the wheel up */
        if (pedal > 0.0 && v > 5.0) {
            braked += QC_DT_S;
            mu_sum += mu * QC_DT_S;
            if (slip >= 0.05 && slip <= 0.25)
                in_band += QC_DT_S;
        }
        /* semi-implicit Euler; the brake is a friction torque: it can hold
         * the wheel at rest but never spin it backwards */
        w += (fx * QC_RADIUS_M - tb) / QC_INERTIA_KGM2 * QC_DT_S;
        if (w < 0.0)
            w = 0.0;
        v -= fx / QC_MASS_KG * QC_DT_S;
        x += v * QC_DT_S;
        t += QC_DT_S;
    }
    qcResult r = {x, t, braked > 0.0 ? in_band / braked : 0.0, braked > 0.0 ? mu_sum / braked : 0.0};
    return r;
}

static void test_closed_loop_quarter_car(void **state)
{
    (void)state;
    qcResult as = quarter_car(true, 0.05);
    qcResult locked = quarter_car(false, 0.05);
    print_message("anti-skid: stop %.1f m in %.2f s, slip in 0.05..0.25 for %.1f %% of braked time, mean mu %.3f\n",
                  as.distance_m, as.time_s, 100.0 * as.in_band_fraction, as.mean_mu);
    print_message("locked:    stop %.1f m in %.2f s, slip in band %.1f %%, mean mu %.3f\n", locked.distance_m,
                  locked.time_s, 100.0 * locked.in_band_fraction, locked.mean_mu);
    assert_true(as.in_band_fraction > 0.70);
    assert_true(as.distance_m < 0.97 * locked.distance_m);
    assert_true(as.mean_mu > 0.75); /* near the 0.80 peak; locked slides on 0.73 */
    /* the locked wheel slides on mu(1) = 0.73: about V0^2 / (2 mu g) after the pedal ramp */
    ASSERT_NEAR(locked.distance_m, QC_V0_MPS * QC_V0_MPS / (2.0 * mu_of_slip(1.0) * QC_G), 0.1 * locked.distance_m);
    assert_true(locked.in_band_fraction < 0.1);
    /* the same gains hold for a faster and a slower hydraulic lag */
    const double lags[] = {0.02, 0.1};
    for (int i = 0; i < 2; i++) {
        qcResult r = quarter_car(true, lags[i]);
        print_message("lag %.2f s: stop %.1f m, slip in band %.1f %%\n", lags[i], r.distance_m, 100.0 * r.in_band_fraction);
        assert_true(r.in_band_fraction > 0.70);
        assert_true(r.distance_m < locked.distance_m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_schedule),
        cmocka_unit_test(test_torque),
        cmocka_unit_test(test_pressure_lag),
        cmocka_unit_test(test_antiskid_off_passes_pedal),
        cmocka_unit_test(test_antiskid_integrator),
        cmocka_unit_test(test_antiskid_skid_dump),
        cmocka_unit_test(test_antiskid_low_speed_passthrough),
        cmocka_unit_test(test_reference_speed),
        cmocka_unit_test(test_reference_single_wheel_locked),
        cmocka_unit_test(test_closed_loop_quarter_car),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
