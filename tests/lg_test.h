/* lg_test.h - assertions with tolerances shared by the cmocka tests.
 * Include after <cmocka.h> and <math.h>. */
#ifndef LG_TEST_H
#define LG_TEST_H

/* Prints both values on failure; NaN always fails. */
#define ASSERT_NEAR(a, b, tol)                                                                     \
    do {                                                                                           \
        double a_ = (a), b_ = (b), t_ = (tol);                                                     \
        if (!(fabs(a_ - b_) <= t_))                                                                \
            print_error("%s = %.17g, expected %.17g (tol %g)\n", #a, a_, b_, t_);                  \
        assert_true(fabs(a_ - b_) <= t_);                                                          \
    } while (0)
#define ASSERT_REL(a, b, rel) ASSERT_NEAR(a, b, (rel) * fabs((double)(b)))

#endif
