/* bench_sim.c - cost of the physics: wall time per step of each HL-20
 * scenario and its ratio to real time, all measured in one run. Printed,
 * never asserted (the machines are shared). */
#include <stdio.h>
#include <time.h>

#include "lgsim.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void)
{
    const char *scenarios[] = {"scenarios/hl20_two_wheel.cfg", "scenarios/hl20_one_wheel_100kN.cfg",
                               "scenarios/drop_test.cfg"};
    const int repeats = 5;
    printf("%-38s %10s %12s %14s\n", "scenario", "steps", "us_per_step", "x_real_time");
    for (size_t i = 0; i < sizeof scenarios / sizeof scenarios[0]; i++) {
        double best = 1e30, sim_t = 0.0;
        long steps = 0;
        for (int r = 0; r < repeats; r++) {
            lgError err;
            lgSim *sim = lg_sim_create(scenarios[i], NULL, 0, &err);
            if (!sim) {
                fprintf(stderr, "%s\n", err.message);
                return 1;
            }
            double t0 = now_s();
            while (!lg_sim_finished(sim)) { /* host-style stepping, no file output */
                if (lg_sim_step(sim, 1.0 / 60.0, &err) != LG_OK) {
                    fprintf(stderr, "%s\n", err.message);
                    return 1;
                }
            }
            double wall = now_s() - t0;
            sim_t = lg_sim_time_s(sim);
            steps = lg_sim_step_count(sim);
            if (wall < best)
                best = wall;
            lg_sim_destroy(sim);
        }
        printf("%-38s %10ld %12.1f %14.1f\n", scenarios[i], steps, 1e6 * best / (double)steps, sim_t / best);
    }
    printf("(best of %d runs each at the scenarios' own step, 60 Hz host frames, no file output)\n", repeats);
    return 0;
}
