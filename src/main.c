/* main.c - the lgsim command line: a client of lgsim.h (and of the renderer's
 * header for frames and plots). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lgsim.h"
#include "lgstudy.h" /* sweep, size-actuator, collect */

#define MAX_SETS 256

static void usage(FILE *to)
{
    fprintf(to,
            "usage: lgsim run SCENARIO.cfg [--out DIR] [--set PATH=VALUE]... [--quiet]\n"
            "       lgsim --help | lgsim COMMAND --help\n"
            "\n"
            "commands:\n"
            "  run     simulate one landing; writes DIR/timeseries.csv, DIR/summary.json,\n"
            "          DIR/states.csv and DIR/scene.json (DIR defaults to out/<scenario name>/)\n"
            /* studies (src/study/) */
            "  sweep          many runs of a scenario: --vary PATH=START:STOP:COUNT|v1,v2,... (full factorial)\n"
            "                 or --samples N --seed S --disperse PATH=DIST (Monte Carlo); DIR/sweep.csv\n"
            "  size-actuator  smallest actuator force of --gear NAME that holds in every scenario given\n"
            "  collect        rebuild DIR/sweep.csv from case folders run elsewhere (GNU Parallel, Slurm)\n"
            "\n"
            "exit status: 0 success, 2 bad input (FILE:LINE: message), 3 the simulation left its valid range\n");
}

static void run_usage(FILE *to)
{
    fprintf(to,
            "usage: lgsim run SCENARIO.cfg [--out DIR] [--set PATH=VALUE]... [--quiet]\n"
            "  --out DIR          output directory (default out/<scenario name>/)\n"
            "  --set PATH=VALUE   override any scenario value by its dotted path; the model is under\n"
            "                     'model.', e.g. --set model.gears.left_main.actuator.force_n=1e5\n"
            "  --quiet            do not print the summary\n");
}

typedef struct lgRunArgs {
    const char *scenario;
    const char *out_dir;
    const char *sets[MAX_SETS];
    int set_count;
    int quiet;
} lgRunArgs;

static int parse_run_args(int argc, char **argv, lgRunArgs *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            run_usage(stdout);
            exit(0);
        } else if (strcmp(arg, "--out") == 0 && i + 1 < argc) {
            a->out_dir = argv[++i];
        } else if (strcmp(arg, "--set") == 0 && i + 1 < argc) {
            if (a->set_count == MAX_SETS) {
                fprintf(stderr, "lgsim: more than %d --set options\n", MAX_SETS);
                return LG_BAD_INPUT;
            }
            a->sets[a->set_count++] = argv[++i];
        } else if (strcmp(arg, "--quiet") == 0) {
            a->quiet = 1;
        } else if (arg[0] == '-') {
            fprintf(stderr, "lgsim run: unknown or incomplete option '%s'\n", arg);
            run_usage(stderr);
            return LG_BAD_INPUT;
        } else if (!a->scenario) {
            a->scenario = arg;
        } else {
            fprintf(stderr, "lgsim run: more than one scenario given ('%s' and '%s')\n", a->scenario, arg);
            return LG_BAD_INPUT;
        }
    }
    if (!a->scenario) {
        fprintf(stderr, "lgsim run: no scenario file given\n");
        run_usage(stderr);
        return LG_BAD_INPUT;
    }
    return LG_OK;
}

static int cmd_run(int argc, char **argv)
{
    lgRunArgs a;
    int rc = parse_run_args(argc, argv, &a);
    if (rc != LG_OK)
        return rc;
    lgError err = {{0}};
    lgSim *sim = lg_sim_create(a.scenario, a.sets, a.set_count, &err);
    if (!sim) {
        fprintf(stderr, "%s\n", err.message);
        return LG_BAD_INPUT;
    }
    rc = lg_sim_run(sim, a.out_dir, &err);
    if (rc != LG_OK) {
        fprintf(stderr, "%s\n", err.message);
    } else if (!a.quiet) {
        lg_sim_print_summary(sim, stdout);
        printf("results in %s/ (timeseries.csv, summary.json)\n", lg_sim_output_dir(sim));
    }
    lg_sim_destroy(sim);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? LG_BAD_INPUT : LG_OK;
    }
    if (strcmp(argv[1], "run") == 0)
        return cmd_run(argc - 2, argv + 2);
    /* studies: src/study/, lgstudy.h */
    if (strcmp(argv[1], "sweep") == 0)
        return lg_study_main_sweep(argc - 2, argv + 2);
    if (strcmp(argv[1], "size-actuator") == 0)
        return lg_study_main_size_actuator(argc - 2, argv + 2);
    if (strcmp(argv[1], "collect") == 0)
        return lg_study_main_collect(argc - 2, argv + 2);
    fprintf(stderr, "lgsim: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return LG_BAD_INPUT;
}
