/* test_oleo.c - oleo-pneumatic force laws (src/laws/lg_oleo.c), no ODE.
 *
 * Every expected value is a closed form written out here (or a numerical
 * integral / finite difference of one), never the function under test. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "laws/lg_oleo.h"

#include "lg_test.h"

/* HL-20 paper values */
#define K_HL20 300000.0
#define C_HL20 100000.0
#define STROKE_HL20 0.3

/* polytropic test strut */
#define F0 20000.0
#define SM 0.5
#define STROKE_P 0.4
#define N_POLY 1.3
#define CK 1.05
#define D_COMP 5000.0
#define D_REB 20000.0

static lgOleoDef linear_oleo(void)
{
    lgOleoDef o;
    lg_default_oleo(&o);
    o.law = lg_oleo_linear;
    o.stroke_m = STROKE_HL20;
    o.stiffness_npm = K_HL20;
    o.damping_nspm = C_HL20;
    return o;
}

static lgOleoDef poly_oleo(void)
{
    lgOleoDef o;
    lg_default_oleo(&o);
    o.law = lg_oleo_polytropic;
    o.stroke_m = STROKE_P;
    o.preload_n = F0;
    o.gas_length_m = SM;
    o.polytropic_index = N_POLY;
    o.ck = CK;
    o.damping_compression_nspm2 = D_COMP;
    o.damping_rebound_nspm2 = D_REB;
    return o;
}

/* independent closed forms */
static double gas_force(double f0, double sm, double m, double s) { return f0 * pow(1.0 - s / sm, -m); }

static double gas_energy(double f0, double sm, double m, double s)
{
    return f0 * sm / (m - 1.0) * (pow(1.0 - s / sm, 1.0 - m) - 1.0);
}

/* composite Simpson of the closed-form gas force, n even */
static double simpson_gas(double f0, double sm, double m, double s, int n)
{
    double h = s / n, sum = gas_force(f0, sm, m, 0.0) + gas_force(f0, sm, m, s);
    for (int i = 1; i < n; i++)
        sum += (i % 2 ? 4.0 : 2.0) * gas_force(f0, sm, m, i * h);
    return sum * h / 3.0;
}

/* composite Simpson of the law's own spring force (checks the law's energy
 * against the law's force, whatever their common closed form) */
static double simpson_law(const lgOleoDef *o, double s, int n)
{
    double h = s / n, sum = lg_oleo_spring_force_n(o, 0.0) + lg_oleo_spring_force_n(o, s);
    for (int i = 1; i < n; i++)
        sum += (i % 2 ? 4.0 : 2.0) * lg_oleo_spring_force_n(o, i * h);
    return sum * h / 3.0;
}

/* ---- linear law (HL-20) ---- */

static void test_linear_force_points(void **state)
{
    (void)state;
    lgOleoDef o = linear_oleo();
    const double pts[][2] = {{0.0, 0.0}, {0.1, 0.5}, {0.2, -0.3}, {0.05, 2.0}, {0.3, 0.0}, {0.15, -1.0}};
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double s = pts[i][0], r = pts[i][1];
        lgOleoForce f = lg_oleo_force(&o, s, r);
        ASSERT_NEAR(f.spring_n, K_HL20 * s, 1e-9);
        ASSERT_NEAR(f.damping_n, C_HL20 * r, 1e-9);
        ASSERT_NEAR(f.friction_n, 0.0, 0.0);
        ASSERT_NEAR(f.stop_n, 0.0, 0.0);
        ASSERT_NEAR(f.total_n, K_HL20 * s + C_HL20 * r, 1e-9);
    }
    /* two hand-computed numbers */
    ASSERT_NEAR(lg_oleo_force(&o, 0.1, 0.5).total_n, 80000.0, 1e-9);
    ASSERT_NEAR(lg_oleo_force(&o, 0.2, -0.3).total_n, 30000.0, 1e-9);
    ASSERT_NEAR(lg_oleo_spring_energy_j(&o, 0.2), 0.5 * K_HL20 * 0.04, 1e-9);
    ASSERT_NEAR(lg_oleo_static_stroke_m(&o, 45000.0), 0.15, 1e-15);
    ASSERT_NEAR(lg_oleo_static_stroke_m(&o, 1e9), STROKE_HL20, 1e-15); /* clamped */
    ASSERT_NEAR(lg_oleo_stiffness_npm(&o, 0.1), K_HL20, 0.0);
    ASSERT_NEAR(lg_oleo_damping_nspm(&o, -0.7), C_HL20, 0.0);
}

static void test_linear_spring_clamped(void **state)
{
    (void)state;
    lgOleoDef o = linear_oleo();
    ASSERT_NEAR(lg_oleo_spring_force_n(&o, 0.4), K_HL20 * STROKE_HL20, 1e-9);
    ASSERT_NEAR(lg_oleo_spring_force_n(&o, 10.0), K_HL20 * STROKE_HL20, 1e-9);
    ASSERT_NEAR(lg_oleo_spring_force_n(&o, -0.05), 0.0, 0.0);
    ASSERT_NEAR(lg_oleo_force(&o, 0.35, 0.0).spring_n, K_HL20 * STROKE_HL20, 1e-9);
    ASSERT_NEAR(lg_oleo_force(&o, -0.02, 0.0).spring_n, 0.0, 0.0);
}

static void test_stops(void **state)
{
    (void)state;
    lgOleoDef o = linear_oleo();
    const double ks = o.stop_stiffness_npm, cs = o.stop_damping_nspm;
    assert_true(ks > 0.0 && cs > 0.0);

    /* bottom-out, compressing into the stop */
    double s = 0.31, r = 0.2;
    lgOleoForce f = lg_oleo_force(&o, s, r);
    double stop = ks * (s - STROKE_HL20) + cs * r;
    ASSERT_REL(f.stop_n, stop, 1e-12);
    ASSERT_REL(f.total_n, K_HL20 * STROKE_HL20 + C_HL20 * r + stop, 1e-12);

    /* bottom-out, rebounding fast: k_stop x + c_stop s' < 0 would pull -> 0 */
    s = STROKE_HL20 + 1e-4;
    r = -5.0;
    assert_true(ks * (s - STROKE_HL20) + cs * r < 0.0);
    f = lg_oleo_force(&o, s, r);
    ASSERT_NEAR(f.stop_n, 0.0, 0.0);

    /* top-out, extending into the stop: pushes back toward compression */
    s = -0.01;
    r = -0.1;
    f = lg_oleo_force(&o, s, r);
    ASSERT_REL(f.stop_n, ks * s + cs * r, 1e-12);
    assert_true(f.stop_n < 0.0);
    ASSERT_NEAR(f.spring_n, 0.0, 0.0);

    /* top-out, leaving the stop fast: would pull -> 0 */
    s = -0.001;
    r = 10.0;
    assert_true(ks * s + cs * r > 0.0);
    f = lg_oleo_force(&o, s, r);
    ASSERT_NEAR(f.stop_n, 0.0, 0.0);

    /* sign bounds over a grid */
    for (int i = 0; i <= 20; i++) {
        for (int j = -10; j <= 10; j++) {
            double rate = j * 0.7;
            double excess = i * 1e-3;
            lgOleoForce b = lg_oleo_force(&o, STROKE_HL20 + excess + 1e-12, rate);
            assert_true(b.stop_n >= 0.0);
            lgOleoForce t = lg_oleo_force(&o, -excess - 1e-12, rate);
            assert_true(t.stop_n <= 0.0);
        }
    }
    /* inside the stroke the stops are silent */
    for (int i = 0; i <= 30; i++) {
        lgOleoForce in = lg_oleo_force(&o, i * 0.01, (i % 2 ? 3.0 : -3.0));
        ASSERT_NEAR(in.stop_n, 0.0, 0.0);
    }
}

/* ---- polytropic law ---- */

static void test_poly_spring_values(void **state)
{
    (void)state;
    lgOleoDef o = poly_oleo();
    const double m = N_POLY * CK;
    ASSERT_NEAR(lg_oleo_spring_force_n(&o, 0.0), F0, 1e-9);
    const double strokes[] = {0.05, 0.1, 0.25, 0.35, 0.4};
    for (size_t i = 0; i < sizeof strokes / sizeof strokes[0]; i++)
        ASSERT_REL(lg_oleo_spring_force_n(&o, strokes[i]), gas_force(F0, SM, m, strokes[i]), 1e-12);
    /* hand number: s = sm/2 -> F0 2^(n ck) */
    ASSERT_REL(lg_oleo_spring_force_n(&o, 0.25), F0 * pow(2.0, 1.365), 1e-12);
    /* clamped */
    ASSERT_REL(lg_oleo_spring_force_n(&o, 0.45), gas_force(F0, SM, m, STROKE_P), 1e-12);
    ASSERT_NEAR(lg_oleo_spring_force_n(&o, -0.1), F0, 1e-9);
    /* no damping, friction or stop at rest inside the stroke */
    lgOleoForce f = lg_oleo_force(&o, 0.2, 0.0);
    ASSERT_REL(f.total_n, gas_force(F0, SM, m, 0.2), 1e-12);
}

static void test_poly_energy(void **state)
{
    (void)state;
    lgOleoDef o = poly_oleo();
    const double m = N_POLY * CK;
    const double strokes[] = {0.01, 0.1, 0.2, 0.3, 0.4};
    ASSERT_NEAR(lg_oleo_spring_energy_j(&o, 0.0), 0.0, 1e-12);
    for (size_t i = 0; i < sizeof strokes / sizeof strokes[0]; i++) {
        double s = strokes[i];
        double e = lg_oleo_spring_energy_j(&o, s);
        ASSERT_REL(e, gas_energy(F0, SM, m, s), 1e-12);
        ASSERT_REL(e, simpson_gas(F0, SM, m, s, 2000), 1e-4);
        ASSERT_REL(e, simpson_law(&o, s, 2000), 1e-4);
    }
    /* isothermal limit n ck = 1: E = -F0 sm ln(1 - s/sm) */
    o.polytropic_index = 1.0;
    o.ck = 1.0;
    for (size_t i = 0; i < sizeof strokes / sizeof strokes[0]; i++) {
        double s = strokes[i];
        double e = lg_oleo_spring_energy_j(&o, s);
        ASSERT_REL(e, -F0 * SM * log(1.0 - s / SM), 1e-12);
        ASSERT_REL(e, simpson_gas(F0, SM, 1.0, s, 2000), 1e-4);
    }
}

static void test_poly_static_stroke(void **state)
{
    (void)state;
    lgOleoDef o = poly_oleo();
    const double m = N_POLY * CK;
    const double loads[] = {1.5 * F0, 3.0 * F0, 5.0 * F0};
    for (size_t i = 0; i < sizeof loads / sizeof loads[0]; i++) {
        double w = loads[i];
        double s_expect = SM * (1.0 - pow(F0 / w, 1.0 / m));
        assert_true(s_expect > 0.0 && s_expect < STROKE_P);
        double s = lg_oleo_static_stroke_m(&o, w);
        ASSERT_REL(s, s_expect, 1e-12);
        ASSERT_REL(lg_oleo_spring_force_n(&o, s), w, 1e-9);
        ASSERT_REL(gas_force(F0, SM, m, s), w, 1e-9);
    }
    /* below the preload the strut stays extended */
    ASSERT_NEAR(lg_oleo_static_stroke_m(&o, 0.5 * F0), 0.0, 0.0);
    /* beyond the bottom-out load: clamped at the stroke */
    ASSERT_NEAR(lg_oleo_static_stroke_m(&o, 100.0 * gas_force(F0, SM, m, STROKE_P)), STROKE_P, 1e-15);
}

static void test_orifice_damping(void **state)
{
    (void)state;
    lgOleoDef o = poly_oleo();
    const double rates[] = {0.01, 0.1, 0.5, 1.0, 3.0};
    for (size_t i = 0; i < sizeof rates / sizeof rates[0]; i++) {
        double r = rates[i];
        double fc = lg_oleo_force(&o, 0.2, r).damping_n;
        double fr = lg_oleo_force(&o, 0.2, -r).damping_n;
        ASSERT_REL(fc, D_COMP * r * r, 1e-12);
        ASSERT_REL(fr, -D_REB * r * r, 1e-12);
        assert_true(fc > 0.0);
        assert_true(fr < 0.0);
        assert_true(fabs(fr) > fabs(fc));
    }
    ASSERT_NEAR(lg_oleo_force(&o, 0.2, 0.5).damping_n, 1250.0, 1e-9);
    ASSERT_NEAR(lg_oleo_force(&o, 0.2, -0.5).damping_n, -5000.0, 1e-9);
    ASSERT_NEAR(lg_oleo_force(&o, 0.2, 0.0).damping_n, 0.0, 0.0);
}

static void test_seal_friction(void **state)
{
    (void)state;
    const double fs = 1500.0;
    lgOleoDef laws[2] = {linear_oleo(), poly_oleo()};
    for (int l = 0; l < 2; l++) {
        lgOleoDef o = laws[l];
        o.seal_friction_n = fs;
        o.friction_velocity_mps = 0.01;
        ASSERT_NEAR(lg_oleo_force(&o, 0.1, 0.0).friction_n, 0.0, 1e-12);
        for (int i = 1; i <= 200; i++) {
            double r = 1e-4 * pow(1.08, i);
            double fp = lg_oleo_force(&o, 0.1, r).friction_n;
            double fm = lg_oleo_force(&o, 0.1, -r).friction_n;
            assert_true(fabs(fp) <= fs);
            assert_true(fabs(fm) <= fs);
            assert_true(fp > 0.0); /* opposes compression */
            ASSERT_NEAR(fp, -fm, 1e-9);
        }
        /* well above the smoothing speed it is the full Coulomb value */
        ASSERT_NEAR(lg_oleo_force(&o, 0.1, 1.0).friction_n, fs, 1e-6);
        ASSERT_NEAR(lg_oleo_force(&o, 0.1, -1.0).friction_n, -fs, 1e-6);
    }
}

static void test_stiffness_is_derivative(void **state)
{
    (void)state;
    lgOleoDef o = poly_oleo();
    const double m = N_POLY * CK;
    const double h = 1e-6;
    const double strokes[] = {0.02, 0.1, 0.2, 0.3, 0.38};
    for (size_t i = 0; i < sizeof strokes / sizeof strokes[0]; i++) {
        double s = strokes[i];
        double fd = (lg_oleo_spring_force_n(&o, s + h) - lg_oleo_spring_force_n(&o, s - h)) / (2.0 * h);
        double k = lg_oleo_stiffness_npm(&o, s);
        ASSERT_REL(k, fd, 1e-6);
        ASSERT_REL(k, F0 * m / SM * pow(1.0 - s / SM, -m - 1.0), 1e-12);
    }
    lgOleoDef l = linear_oleo();
    double fd = (lg_oleo_spring_force_n(&l, 0.1 + h) - lg_oleo_spring_force_n(&l, 0.1 - h)) / (2.0 * h);
    ASSERT_REL(lg_oleo_stiffness_npm(&l, 0.1), fd, 1e-6);
}

static void test_damping_is_derivative(void **state)
{
    (void)state;
    lgOleoDef laws[2] = {poly_oleo(), linear_oleo()};
    const double h = 1e-6;
    const double rates[] = {-2.0, -0.3, -0.01, 0.01, 0.3, 2.0};
    for (int l = 0; l < 2; l++) {
        for (size_t i = 0; i < sizeof rates / sizeof rates[0]; i++) {
            double r = rates[i];
            double fd = (lg_oleo_force(&laws[l], 0.1, r + h).damping_n -
                         lg_oleo_force(&laws[l], 0.1, r - h).damping_n) /
                        (2.0 * h);
            double c = lg_oleo_damping_nspm(&laws[l], r);
            ASSERT_REL(c, fd, 1e-6);
            assert_true(c > 0.0);
        }
    }
    lgOleoDef o = poly_oleo();
    ASSERT_REL(lg_oleo_damping_nspm(&o, 0.4), 2.0 * D_COMP * 0.4, 1e-12);
    ASSERT_REL(lg_oleo_damping_nspm(&o, -0.4), 2.0 * D_REB * 0.4, 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_force_points),
        cmocka_unit_test(test_linear_spring_clamped),
        cmocka_unit_test(test_stops),
        cmocka_unit_test(test_poly_spring_values),
        cmocka_unit_test(test_poly_energy),
        cmocka_unit_test(test_poly_static_stroke),
        cmocka_unit_test(test_orifice_damping),
        cmocka_unit_test(test_seal_friction),
        cmocka_unit_test(test_stiffness_is_derivative),
        cmocka_unit_test(test_damping_is_derivative),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
