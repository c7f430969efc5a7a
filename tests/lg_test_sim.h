/* lg_test_sim.h - helpers for the tests that run a simulation through the
 * public API. Include after <cmocka.h> and "lgsim.h". */
#ifndef LG_TEST_SIM_H
#define LG_TEST_SIM_H

#include <string.h>

/* The index of the sim's gear of that name; the test fails without one. */
static inline int lg_test_gear_index(const lgSim *sim, const char *name)
{
    int found = -1;
    for (int i = 0; i < lg_sim_gear_count(sim); i++) {
        lgGearState g;
        lg_sim_gear_state(sim, i, &g);
        if (strcmp(g.name, name) == 0)
            found = i;
    }
    assert_true(found >= 0);
    return found;
}

#endif
