/* bench_sweep.c - wall time of a 16-case sweep of the HL-20 one-wheel landing
 * with --jobs 1 and --jobs 2, and the speed-up (target >= 1.8 on 2 cores).
 * usage: bench_sweep [cases]   (LGSIM_BIN, default ./build/lgsim; run from the repo root) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double sweep(const char *bin, const char *dir, int cases, int jobs)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "rm -rf %s && %s sweep scenarios/hl20_one_wheel_10kN.cfg "
             "--vary model.gears.left_main.actuator.force_n=10000:100000:%d --jobs %d --quiet --out %s",
             dir, bin, cases, jobs, dir);
    double t0 = now_s();
    if (system(cmd) != 0) {
        fprintf(stderr, "bench_sweep: failed: %s\n", cmd);
        exit(1);
    }
    return now_s() - t0;
}

int main(int argc, char **argv)
{
    int cases = argc > 1 ? atoi(argv[1]) : 16;
    const char *bin = getenv("LGSIM_BIN") ? getenv("LGSIM_BIN") : "./build/lgsim";
    char dir[] = "/tmp/lgsim_bench_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char d1[64], d2[64];
    snprintf(d1, sizeof d1, "%s/j1", dir);
    snprintf(d2, sizeof d2, "%s/j2", dir);
    double t1 = sweep(bin, d1, cases, 1);
    double t2 = sweep(bin, d2, cases, 2);
    printf("sweep of %d cases (hl20_one_wheel_10kN, 3 s each): --jobs 1 %.2f s, --jobs 2 %.2f s, speed-up %.2fx "
           "(%ld online CPUs)\n",
           cases, t1, t2, t1 / t2, sysconf(_SC_NPROCESSORS_ONLN));
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    return system(cmd) == 0 ? 0 : 1;
}
