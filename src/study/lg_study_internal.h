/* lg_study_internal.h - shared pieces of the study commands: worker
 * processes, the summary.json reader, small file and text helpers. */
#ifndef LG_STUDY_INTERNAL_H
#define LG_STUDY_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#define LG_STUDY_PATH_MAX 4096

/* ---- worker processes (lg_jobs.c) ---- */

/* One `lgsim run` to do: argv (NULL-terminated, argv[0] is the binary), the
 * file that receives its stderr, and on return its exit status (0..255,
 * 128+N when killed by signal N, 127 when it could not be started). */
typedef struct lgJob {
    char **argv;
    char stderr_path[LG_STUDY_PATH_MAX];
    int status;
} lgJob;

/* Runs the jobs, at most max_jobs at once, in order of the array. A progress
 * line "label: done/total, elapsed, ETA" goes to stderr when it is a terminal. */
void lg_jobs_run(lgJob *jobs, int n, int max_jobs, const char *label);
/* Number of online CPUs (at least 1). */
int lg_jobs_default_count(void);
/* The lgsim binary for the workers (absolute). */
const char *lg_study_lgsim_path(void);

/* ---- a flat view of a JSON file (lg_json.c) ---- */

/* Every scalar of the document under its dotted path ("gears.nose.collapsed"),
 * values as their raw text (strings unquoted), in document order. Arrays are
 * kept as their raw text. */
typedef struct lgJsonFlat {
    int n, cap;
    char **keys, **vals;
} lgJsonFlat;
int lg_json_flat_load(const char *path, lgJsonFlat *j);
const char *lg_json_flat_get(const lgJsonFlat *j, const char *key);
void lg_json_flat_free(lgJsonFlat *j);
/* Gear names in the order of summary.json's "gears" object; returns the count. */
int lg_summary_gears(const lgJsonFlat *j, char names[][64], int max);

/* ---- helpers (lg_study_util.c) ---- */

int lg_study_mkdir_p(const char *path);
bool lg_study_exists(const char *path);
/* Whole file as a malloc'd string (NULL if unreadable). */
char *lg_study_read_text(const char *path);
/* Write text to path via path.tmp + rename. Returns 0 or -1. */
int lg_study_write_text(const char *path, const char *text);
/* Absolute form of an existing path, or of a directory made on the way. */
int lg_study_abspath(const char *path, char *out, size_t n);
/* Append s to a shell command line, single-quoted when needed. */
void lg_study_sh_quote(char *out, size_t n, const char *s);
/* Append s as one CSV field (quoted when it holds , " or newline). */
void lg_study_csv_field(FILE *f, const char *s);
double lg_study_now_s(void);
/* Remove a directory tree (for scratch trial folders). */
int lg_study_rm_rf(const char *path);

/* A growable string. */
typedef struct lgStr {
    char *s;
    size_t len, cap;
} lgStr;
void lg_str_addf(lgStr *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void lg_str_free(lgStr *b);

/* ---- XY plot (lg_plot_xy.c) ---- */

typedef struct lgXYSeries {
    const char *label;
    const double *x, *y;
    const int *flag; /* per point: nonzero draws a filled red marker, may be NULL */
    int n;
} lgXYSeries;
/* A PNG line plot of the series; vline_x draws a dashed marker when finite. */
int lg_plot_xy_png(const char *path, const char *title, const char *xlabel, const char *ylabel,
                   const lgXYSeries *series, int n_series, double vline_x, const char *vline_label);

#endif
