/* test_arrest.c - arresting-gear force law (src/laws/lg_arrest.c), no ODE. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "laws/lg_arrest.h"

#include "lg_test.h"

/* Mk 7-like: 1 MN plateau reached after 10 m, 5 kN s/m damping, 100 m runout */
static lgArrestingDef test_gear(void)
{
    lgArrestingDef a;
    memset(&a, 0, sizeof a);
    a.present = true;
    a.pendant_x_m = 80.0;
    a.pendant_height_m = 0.05;
    a.plateau_n = 1.0e6;
    a.rise_m = 10.0;
    a.damping_nspm = 5000.0;
    a.max_runout_m = 100.0;
    return a;
}

static void test_values(void **state)
{
    (void)state;
    lgArrestingDef a = test_gear();
    ASSERT_NEAR(lg_arrest_force_n(&a, 2.5, 1.0), 0.25e6 + 5000.0, 1e-6);  /* on the ramp */
    ASSERT_NEAR(lg_arrest_force_n(&a, 5.0, 60.0), 0.5e6 + 5000.0 * 60.0, 1e-6);
    ASSERT_NEAR(lg_arrest_force_n(&a, 10.0, 2.0), 1.0e6 + 1.0e4, 1e-6);  /* end of the rise */
    ASSERT_NEAR(lg_arrest_force_n(&a, 60.0, 20.0), 1.0e6 + 1.0e5, 1e-6); /* plateau + damping */
    ASSERT_NEAR(lg_arrest_force_n(&a, 150.0, 1.0), 1.0e6 + 5000.0, 1e-6); /* past max runout: law not capped */
    /* the engine absorbs pay-out only: fading below 1 m/s, nothing at rest or rolling back */
    ASSERT_NEAR(lg_arrest_force_n(&a, 60.0, 0.5), 0.5e6 + 2500.0, 1e-6);
    ASSERT_NEAR(lg_arrest_force_n(&a, 60.0, 0.0), 0.0, 0.0);
    ASSERT_NEAR(lg_arrest_force_n(&a, 60.0, -3.0), 0.0, 0.0);
    /* rise 0: the plateau at once */
    a.rise_m = 0.0;
    ASSERT_NEAR(lg_arrest_force_n(&a, 1e-3, 1.0), 1.0e6 + 5000.0, 1e-6);
}

static void test_zero_before_engagement(void **state)
{
    (void)state;
    lgArrestingDef a = test_gear();
    ASSERT_NEAR(lg_arrest_force_n(&a, 0.0, 70.0), 0.0, 0.0);
    ASSERT_NEAR(lg_arrest_force_n(&a, -5.0, 70.0), 0.0, 0.0);
    ASSERT_NEAR(lg_arrest_force_n(&a, NAN, 70.0), 0.0, 0.0);
}

static void test_monotone(void **state)
{
    (void)state;
    lgArrestingDef a = test_gear();
    double prev = -1.0;
    for (double x = -2.0; x <= 120.0; x += 0.25) {
        double f = lg_arrest_force_n(&a, x, 30.0);
        assert_true(f >= prev);
        assert_true(f >= 0.0);
        prev = f;
    }
    /* and in the rate */
    prev = -1.0;
    for (double r = -10.0; r <= 80.0; r += 0.5) {
        double f = lg_arrest_force_n(&a, 4.0, r);
        assert_true(f >= prev);
        prev = f;
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_zero_before_engagement),
        cmocka_unit_test(test_monotone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
