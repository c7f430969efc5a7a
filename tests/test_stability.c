/* test_stability.c - the semi-implicit Euler step limit (src/laws/lg_stability.c).
 *
 * The closed form is checked against the stability boundary
 * k h^2 + 2 c h = 4 m, and directly by integrating m x'' + c x' + k x = 0
 * with the scheme ODE uses (v += h a; x += h v) just inside and just
 * outside the limit. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "laws/lg_stability.h"

#include "lg_test.h"

/* mass, stiffness, damping: light to heavy damping, gear-like numbers */
static const double cases[][3] = {
    {100.0, 1.0e6, 0.0},    /* undamped */
    {100.0, 1.0e6, 2.0e3},  /* zeta 0.1 */
    {50.0, 3.0e5, 1.0e5},   /* HL-20 strut on a wheel mass, overdamped */
    {5000.0, 2.0e6, 5.0e4}, /* airframe on a tyre */
    {20.0, 5.0e7, 2.0e4},   /* stop spring on a piston */
};
#define NCASES (sizeof cases / sizeof cases[0])

/* max |x| over the run and the final |x| and |v| */
typedef struct run_result {
    double max_abs_x;
    double final_x;
    double final_v;
} run_result;

static run_result simulate(double m, double k, double c, double h, double x0, double v0, int steps)
{
    double x = x0, v = v0;
    run_result r = {fabs(x0), 0.0, 0.0};
    for (int i = 0; i < steps; i++) {
        double a = (-k * x - c * v) / m;
        v += h * a;
        x += h * v;
        if (fabs(x) > r.max_abs_x)
            r.max_abs_x = fabs(x);
        if (!isfinite(x))
            break;
    }
    r.final_x = x;
    r.final_v = v;
    return r;
}

static void test_closed_form(void **state)
{
    (void)state;
    for (size_t i = 0; i < NCASES; i++) {
        double m = cases[i][0], k = cases[i][1], c = cases[i][2];
        double h = lg_stable_step_s(m, k, c);
        ASSERT_REL(h, (sqrt(c * c + 4.0 * k * m) - c) / k, 1e-12);
        /* on the boundary k h^2 + 2 c h = 4 m */
        ASSERT_REL(k * h * h + 2.0 * c * h, 4.0 * m, 1e-9);
    }
    /* hand numbers: undamped h = 2 sqrt(m/k) = 2/omega */
    ASSERT_REL(lg_stable_step_s(100.0, 1.0e6, 0.0), 0.02, 1e-12);
    ASSERT_REL(lg_stable_step_s(1.0, 4.0, 0.0), 1.0, 1e-12);
    /* damping shortens the step */
    assert_true(lg_stable_step_s(100.0, 1.0e6, 2.0e3) < lg_stable_step_s(100.0, 1.0e6, 0.0));
}

static void test_no_spring(void **state)
{
    (void)state;
    ASSERT_REL(lg_stable_step_s(100.0, 0.0, 2.0e3), 2.0 * 100.0 / 2.0e3, 1e-12);
    ASSERT_REL(lg_stable_step_s(3.0, 0.0, 7.0), 6.0 / 7.0, 1e-12);
    /* small k tends to the k = 0 value; compare with the cancellation-free
     * form 4 m / (sqrt(c^2 + 4 k m) + c). (Much smaller k, e.g. 1e-6, loses
     * digits to cancellation in (sqrt(c^2 + 4 k m) - c): 1.5e-6 relative.) */
    ASSERT_REL(lg_stable_step_s(100.0, 1e-2, 2.0e3), 0.1, 1e-6);
    ASSERT_REL(lg_stable_step_s(100.0, 1e-2, 2.0e3), 400.0 / (sqrt(4.0e6 + 4.0) + 2.0e3), 1e-9);
    /* neither spring nor damper: no limit */
    assert_true(isinf(lg_stable_step_s(100.0, 0.0, 0.0)));
    assert_true(lg_stable_step_s(100.0, 0.0, 0.0) > 0.0);
}

static void test_simulation_inside_limit(void **state)
{
    (void)state;
    for (size_t i = 0; i < NCASES; i++) {
        double m = cases[i][0], k = cases[i][1], c = cases[i][2];
        double h = 0.95 * lg_stable_step_s(m, k, c);
        run_result r = simulate(m, k, c, h, 1.0, 0.0, 2000);
        if (!(r.max_abs_x < 10.0 && isfinite(r.final_x)))
            print_error("case %zu: max |x| %g final x %g at 0.95 h_max\n", i, r.max_abs_x, r.final_x);
        assert_true(isfinite(r.final_x) && isfinite(r.final_v));
        assert_true(r.max_abs_x < 10.0);   /* bounded */
        if (c > 0.0)
            assert_true(fabs(r.final_x) < 1.0); /* and decaying when damped */
    }
    /* damper only: velocity decays */
    double h = 0.95 * lg_stable_step_s(100.0, 0.0, 2.0e3);
    run_result r = simulate(100.0, 0.0, 2.0e3, h, 0.0, 1.0, 2000);
    assert_true(fabs(r.final_v) < 1.0);
}

static void test_simulation_outside_limit(void **state)
{
    (void)state;
    for (size_t i = 0; i < NCASES; i++) {
        double m = cases[i][0], k = cases[i][1], c = cases[i][2];
        double h = 1.05 * lg_stable_step_s(m, k, c);
        run_result r = simulate(m, k, c, h, 1.0, 0.0, 2000);
        if (!(r.max_abs_x > 1e3))
            print_error("case %zu: max |x| only %g at 1.05 h_max\n", i, r.max_abs_x);
        assert_true(r.max_abs_x > 1e3);
    }
    /* damper only: velocity grows */
    double h = 1.05 * lg_stable_step_s(100.0, 0.0, 2.0e3);
    run_result r = simulate(100.0, 0.0, 2.0e3, h, 0.0, 1.0, 2000);
    assert_true(fabs(r.final_v) > 1e3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_form),
        cmocka_unit_test(test_no_spring),
        cmocka_unit_test(test_simulation_inside_limit),
        cmocka_unit_test(test_simulation_outside_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
