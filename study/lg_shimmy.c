/* lg_shimmy.c - `lgsim shimmy`: a straight taxi at each speed of a range,
 * the swivel kicked at t = 0 (initial.swivel_deg), and the swivel angle's
 * decay or growth measured: frequency, damping ratio, the amplitude left at
 * the end. Each speed is one `lgsim run` in a worker process (lg_jobs.c),
 * in DIR/case_NNNN/; DIR/shimmy.csv and DIR/shimmy.png are the map, with
 * the eigenvalues of the swivel's linearisation about each case's steady
 * roll (lg_sim_swivel_modes) beside the time simulation's figures. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lgsim.h"
#include "render/lg_render.h"
#include "study/lg_study.h"
#include "study/lg_study_internal.h"
#include "util/lg_csv.h"
#include "util/lg_fs.h"
#include "util/lg_str.h"

#define MAX_SPEEDS 1000
#define SERIES_INTERVAL "0.002"

/* ---- the fit ---- */

int lg_shimmy_fit(const double *t, const double *x, int n, double from_s, double floor_deg, double cap_deg,
                  lgShimmyFit *out)
{
    memset(out, 0, sizeof *out);
    out->frequency_hz = out->damping_ratio = out->growth_per_s = NAN;
    out->end_amplitude_deg = 0.0;
    if (n < 3)
        return -1;
    /* the end amplitude: the largest |x| over the last tenth of the record */
    double t_end = t[n - 1], t_tail = t_end - 0.1 * (t_end - t[0]);
    double t_mid = 0.5 * (t[0] + t_end), t_mid_from = t_mid - 0.1 * (t_end - t[0]);
    for (int i = 0; i < n; i++) {
        if (t[i] >= t_tail)
            out->end_amplitude_deg = fmax(out->end_amplitude_deg, fabs(x[i]));
        if (t[i] >= t_mid_from && t[i] <= t_mid)
            out->mid_amplitude_deg = fmax(out->mid_amplitude_deg, fabs(x[i]));
    }
    double ratio = out->mid_amplitude_deg > 0.0 ? out->end_amplitude_deg / out->mid_amplitude_deg : 0.0;
    out->sustained = ratio >= 0.8 && ratio <= 1.25 && out->end_amplitude_deg >= floor_deg;
    /* the half-cycle peaks: the largest |x| between successive zero crossings after from_s */
    double pk_t[4096], pk_a[4096];
    int np = 0, start = -1;
    for (int i = 1; i < n && np < 4096; i++) {
        if (t[i] < from_s)
            continue;
        bool cross = (x[i - 1] > 0.0) != (x[i] > 0.0);
        if (!cross)
            continue;
        if (start >= 0) {
            int best = start;
            for (int k = start; k < i; k++)
                if (fabs(x[k]) > fabs(x[best]))
                    best = k;
            pk_t[np] = t[best], pk_a[np] = fabs(x[best]);
            np++;
        }
        start = i;
    }
    /* the peaks in the measurable range, from the first on: above the floor, below the cap */
    int used = 0;
    while (used < np && pk_a[used] >= floor_deg && pk_a[used] <= cap_deg)
        used++;
    out->peaks = used;
    if (used < 3)
        return -1;
    /* ln A = ln A0 + s t by least squares; half the period from the peaks' spacing */
    double st = 0, sa = 0, stt = 0, sta = 0;
    for (int k = 0; k < used; k++) {
        double la = log(pk_a[k]);
        st += pk_t[k], sa += la, stt += pk_t[k] * pk_t[k], sta += pk_t[k] * la;
    }
    double den = used * stt - st * st;
    if (!(den > 0.0))
        return -1;
    double s = (used * sta - st * sa) / den;
    double half_period = (pk_t[used - 1] - pk_t[0]) / (used - 1);
    if (!(half_period > 0.0))
        return -1;
    double wd = M_PI / half_period;
    out->growth_per_s = s;
    out->frequency_hz = wd / (2.0 * M_PI);
    out->damping_ratio = -s / sqrt(s * s + wd * wd);
    return 0;
}

void lg_shimmy_detrend(const double *t, double *x, int n, double window_s)
{
    if (n < 2 || !(window_s > 0.0))
        return;
    double *mean = calloc((size_t)n, sizeof *mean);
    if (!mean)
        abort(); /* out of memory */
    /* the centred running mean over [t - W/2, t + W/2] (a sliding sum over the samples) */
    int lo = 0, hi = 0;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        while (hi < n && t[hi] <= t[i] + 0.5 * window_s)
            sum += x[hi++];
        while (lo < hi && t[lo] < t[i] - 0.5 * window_s)
            sum -= x[lo++];
        mean[i] = sum / (hi - lo);
    }
    for (int i = 0; i < n; i++)
        x[i] -= mean[i];
    free(mean);
}

/* ---- arguments ---- */

typedef struct lgShimmyArgs {
    char scenario[LG_STUDY_PATH_MAX];
    char out_dir[LG_STUDY_PATH_MAX];
    const char *sets[LG_STUDY_MAX_SETS];
    int set_count;
    char **speeds;
    int n_speeds;
    double kick_deg, from_s, window_s;
    const char *gear;
    int jobs;
    const char *plot_format; /* shimmy.<png|svg|pdf> */
} lgShimmyArgs;

static void shimmy_usage(FILE *to)
{
    if (!to)
        return;
    fprintf(to,
            "usage: lgsim shimmy SCENARIO.cfg --speed LO:HI:N [--kick-deg D] [--release-s S] [--gear NAME] [--window-s W]\n"
            "                    [--set PATH=VALUE]... [--jobs N] [--out DIR]\n"
            "  --speed LO:HI:N   taxi speeds in m/s (initial.speed_mps), N evenly spaced, or v1,v2,...\n"
            "  --kick-deg D      the swivel kick: the fork is turned D deg (initial.swivel_deg; default 1)\n"
            "  --release-s S     the kicked fork is held until S seconds, while the airframe settles on its\n"
            "                    tyres, then released (initial.swivel_release_s; default 0.5); peaks after it are fitted\n"
            "  --gear NAME       the swivelling gear whose swivel angle is measured (default nose)\n"
            "  --window-s W      the swivel angle less its running mean over one period of its oscillation\n"
            "                    (or over W seconds when that is shorter or not found) is fitted, so that a slow\n"
            "                    drift (the airframe's yaw) is not taken for shimmy (default 0.2; 0 = none)\n"
            "  --set PATH=VALUE  applied to every case\n"
            "  --jobs N          worker processes (default: the number of online CPUs)\n"
            "  --plot-format F   png (default), svg or pdf: shimmy.<F>\n"
            "  --out DIR         study folder (default out/shimmy_<scenario>)\n"
            "writes DIR/case_NNNN/ (each speed's run), DIR/shimmy.csv (speed_mps, frequency_hz,\n"
            "damping_ratio, amplitude_deg, stable, ..., and the linearisation's lin_frequency_hz,\n"
            "lin_damping_ratio, ... about each case's steady roll) and DIR/shimmy.<png|svg|pdf> (damping ratio\n"
            "vs speed, the unstable band shaded). Exit status 0, 2 bad input, 3 a case left the valid range.\n");
}

static int parse_number(const char *opt, const char *val, double lo, double hi, double *out, lgError *err)
{
    char *end;
    errno = 0;
    double v = strtod(val, &end);
    if (*end || end == val || errno || !(v >= lo && v <= hi)) {
        lg_error_set(err, "lgsim shimmy: %s '%s': expected a number in [%g, %g]", opt, val, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_args(int argc, char **argv, lgShimmyArgs *a, const lgStudyIO *io, int *help, lgError *err)
{
    memset(a, 0, sizeof *a);
    a->jobs = lg_jobs_default_count();
    a->kick_deg = 1.0;
    a->from_s = 0.5;
    a->window_s = 0.2;
    a->gear = "nose";
    *help = 0;
    const char *scenario = NULL, *out = NULL;
    for (int i = 0; i < argc; i++) {
        const char *arg = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            shimmy_usage(io->out);
            *help = 1;
            return LG_OK;
        } else if (strcmp(arg, "--speed") == 0 && val) {
            i++;
            lgError why = {{0}};
            if (a->speeds)
                lg_sweep_free_values(a->speeds, a->n_speeds), a->speeds = NULL;
            if (lg_sweep_parse_values(val, &a->speeds, &a->n_speeds, &why) != 0) {
                lg_error_set(err, "lgsim shimmy: --speed %s", why.message);
                return LG_BAD_INPUT;
            }
            if (a->n_speeds > MAX_SPEEDS) {
                lg_error_set(err, "lgsim shimmy: --speed: at most %d speeds", MAX_SPEEDS);
                return LG_BAD_INPUT;
            }
            for (int k = 0; k < a->n_speeds; k++) {
                double v;
                if (parse_number("--speed", a->speeds[k], 0.0, 1000.0, &v, err) != 0)
                    return LG_BAD_INPUT;
            }
        } else if (strcmp(arg, "--kick-deg") == 0 && val) {
            i++;
            if (parse_number(arg, val, -29.0, 29.0, &a->kick_deg, err) != 0)
                return LG_BAD_INPUT;
            if (a->kick_deg == 0.0) {
                lg_error_set(err, "lgsim shimmy: --kick-deg 0: a swivel that is not kicked has nothing to decay");
                return LG_BAD_INPUT;
            }
        } else if (strcmp(arg, "--release-s") == 0 && val) {
            i++;
            if (parse_number(arg, val, 0.0, 1e6, &a->from_s, err) != 0)
                return LG_BAD_INPUT;
        } else if (strcmp(arg, "--window-s") == 0 && val) {
            i++;
            if (parse_number(arg, val, 0.0, 1e6, &a->window_s, err) != 0)
                return LG_BAD_INPUT;
        } else if (strcmp(arg, "--gear") == 0 && val) {
            a->gear = argv[++i];
        } else if (strcmp(arg, "--set") == 0 && val) {
            if (lg_study_add_set("lgsim shimmy", a->sets, &a->set_count, argv[++i], err) != 0)
                return LG_BAD_INPUT;
        } else if (strcmp(arg, "--jobs") == 0 && val) {
            double v;
            i++;
            if (parse_number(arg, val, 1, 1024, &v, err) != 0 || v != floor(v)) {
                lg_error_set(err, "lgsim shimmy: --jobs '%s': expected a whole number 1..1024", val);
                return LG_BAD_INPUT;
            }
            a->jobs = (int)v;
        } else if (strcmp(arg, "--out") == 0 && val) {
            out = argv[++i];
        } else if (strcmp(arg, "--plot-format") == 0 && val) {
            a->plot_format = argv[++i];
            if (!lg_study_plot_format_ok(a->plot_format)) {
                lg_error_set(err, "lgsim shimmy: --plot-format must be png, svg or pdf (got '%.40s')", a->plot_format);
                return LG_BAD_INPUT;
            }
        } else if (arg[0] == '-') {
            lg_error_set(err, "lgsim shimmy: unknown or incomplete option '%s' (lgsim shimmy --help lists the options)",
                         arg);
            return LG_BAD_INPUT;
        } else if (!scenario) {
            scenario = arg;
        } else {
            lg_error_set(err, "lgsim shimmy: more than one scenario given ('%s' and '%s')", scenario, arg);
            return LG_BAD_INPUT;
        }
    }
    if (!scenario) {
        lg_error_set(err, "lgsim shimmy: no scenario file given (lgsim shimmy --help shows the usage)");
        return LG_BAD_INPUT;
    }
    if (!a->speeds) {
        lg_error_set(err, "lgsim shimmy: no --speed LO:HI:N given");
        return LG_BAD_INPUT;
    }
    if (lg_fs_abspath(scenario, a->scenario, sizeof a->scenario, NULL) != 0 || !lg_fs_exists(a->scenario)) {
        lg_error_set(err, "%s: cannot open the scenario: %s", scenario, strerror(errno ? errno : ENOENT));
        return LG_BAD_INPUT;
    }
    char def[LG_STUDY_PATH_MAX], name[256];
    if (!out) {
        lg_study_scenario_name(a->scenario, name, sizeof name);
        snprintf(def, sizeof def, "out/shimmy_%s", name);
        out = def;
    }
    if (lg_fs_mkdirs(out, err) != 0 || lg_fs_abspath(out, a->out_dir, sizeof a->out_dir, err) != 0)
        return LG_BAD_INPUT;
    return LG_OK;
}

/* The --set lines of one case: the user's, then the speed, the kick and the
 * wheels' gyroscopic step explicit (ODE's implicit step damps a spinning
 * wheel's yawing, by an amount that grows with spin and step: it would make
 * the map read stabler than the gear is; docs/physics.md). */
static int case_sets(const lgShimmyArgs *a, int k, const char **sets, char own[3][96])
{
    int n = 0;
    for (int s = 0; s < a->set_count; s++)
        sets[n++] = a->sets[s];
    snprintf(own[0], sizeof own[0], "initial.speed_mps=%s", a->speeds[k]);
    snprintf(own[1], sizeof own[1], "initial.swivel_deg=%.10g", a->kick_deg);
    snprintf(own[2], sizeof own[2], "initial.swivel_release_s=%.10g", a->from_s);
    sets[n++] = own[0];
    sets[n++] = own[1];
    sets[n++] = own[2];
    sets[n++] = "solver.wheel_gyroscopic_implicit=false";
    return n;
}

/* ---- the map ---- */

typedef struct lgShimmyRow {
    double speed_mps;
    lgShimmyFit fit;
    int status;     /* the case's exit status */
    bool fitted;
    double normal_n, deflection_m; /* the tyre's mean load and deflection after the release */
    double stroke_m;               /* the oleo's mean stroke then */
    double pitch_deg;              /* the airframe's mean pitch relative to the surface then */
    lgSwivelModes lin;             /* the linearisation about that roll */
    bool lin_ok;
} lgShimmyRow;

static bool row_unstable(const lgShimmyRow *r) { return r->fitted && r->fit.damping_ratio <= 0.0; }

static int write_csv(const lgShimmyArgs *a, const lgShimmyRow *rows, lgError *err)
{
    lgStr b = {0};
    lg_str_addf(&b, "speed_mps,frequency_hz,damping_ratio,amplitude_deg,stable,growth_per_s,peaks,status,"
                    "lin_frequency_hz,lin_damping_ratio,lin_growth_per_s,lin_stable,tyre_normal_n,tyre_deflection_m,"
                    "sustained,lin_states,lin_bending_frequency_hz,lin_bending_damping_ratio,stroke_m,pitch_deg,lin_trail_m\n");
    for (int k = 0; k < a->n_speeds; k++) {
        const lgShimmyRow *r = &rows[k];
        lg_str_addf(&b, "%.10g,", r->speed_mps);
        if (r->fitted)
            lg_str_addf(&b, "%.6g,%.6g,", r->fit.frequency_hz, r->fit.damping_ratio);
        else
            lg_str_addf(&b, ",,");
        /* stable: the motion dies out (a sustained swing, a limit cycle, is not stable whatever its fit) */
        if (r->status == 0)
            lg_str_addf(&b, "%.6g,%s,", r->fit.end_amplitude_deg,
                        r->fit.sustained ? "false"
                        : r->fitted      ? (r->fit.damping_ratio > 0.0 ? "true" : "false")
                                         : (r->fit.end_amplitude_deg < fabs(a->kick_deg) ? "true" : "false"));
        else
            lg_str_addf(&b, ",,");
        if (r->fitted)
            lg_str_addf(&b, "%.6g,", r->fit.growth_per_s);
        else
            lg_str_addf(&b, ",");
        lg_str_addf(&b, "%d,%s,", r->fit.peaks,
                    r->status == 0 ? (r->fitted ? "ok" : "too_few_peaks")
                    : r->status == LG_OUT_OF_RANGE ? "out_of_range"
                                                   : "failed");
        /* the linearisation: its shimmy mode (the complex pair with the largest real part); stable means
         * every eigenvalue's real part is negative */
        if (r->lin_ok && r->lin.oscillatory)
            lg_str_addf(&b, "%.6g,%.6g,%.6g,", r->lin.frequency_hz, r->lin.damping_ratio, r->lin.growth_per_s);
        else
            lg_str_addf(&b, ",,,");
        if (r->lin_ok)
            lg_str_addf(&b, "%s,%.6g,%.6g,", r->lin.re[0] < 0.0 ? "true" : "false", r->normal_n, r->deflection_m);
        else
            lg_str_addf(&b, ",,,");
        lg_str_addf(&b, "%s,", r->status == 0 ? (r->fit.sustained ? "true" : "false") : "");
        /* the linearisation's size (3: a rigid mount; 5: with the strut's lateral bending) and its bending mode */
        if (r->lin_ok)
            lg_str_addf(&b, "%d,", r->lin.n_states);
        else
            lg_str_addf(&b, ",");
        if (r->lin_ok && r->lin.bending && isfinite(r->lin.bending_frequency_hz))
            lg_str_addf(&b, "%.6g,%.6g,", r->lin.bending_frequency_hz, r->lin.bending_damping_ratio);
        else
            lg_str_addf(&b, ",,");
        if (r->status == 0)
            lg_str_addf(&b, "%.6g,%.6g,", r->stroke_m, r->pitch_deg);
        else
            lg_str_addf(&b, ",,");
        if (r->lin_ok)
            lg_str_addf(&b, "%.6g", r->lin.trail_m);
        lg_str_addf(&b, "\n");
    }
    char path[LG_STUDY_PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/shimmy.csv", a->out_dir);
    int rc = lg_fs_write_atomic(path, lg_str_text(&b), b.len, err);
    lg_str_free(&b);
    return rc;
}

/* Where the damping ratio crosses 0 between two fitted speeds (linear). */
static double zero_crossing(const lgShimmyRow *p, const lgShimmyRow *q)
{
    double zp = p->fit.damping_ratio, zq = q->fit.damping_ratio;
    if (!(isfinite(zp) && isfinite(zq)) || zp == zq)
        return 0.5 * (p->speed_mps + q->speed_mps);
    return p->speed_mps + (q->speed_mps - p->speed_mps) * zp / (zp - zq);
}

static int write_plot(const lgShimmyArgs *a, const lgShimmyRow *rows, lgError *err)
{
    int n = a->n_speeds;
    double *x = calloc((size_t)n, sizeof *x), *y = calloc((size_t)n, sizeof *y);
    double *lx = calloc((size_t)n, sizeof *lx), *ly = calloc((size_t)n, sizeof *ly);
    int *flag = calloc((size_t)n, sizeof *flag);
    double b0[LG_PLOT_MAX_BANDS], b1[LG_PLOT_MAX_BANDS];
    if (!x || !y || !flag || !lx || !ly)
        abort(); /* out of memory */
    int m = 0, nb = 0, nl = 0;
    bool bending = false;
    for (int k = 0; k < n; k++)
        if (rows[k].lin_ok && rows[k].lin.oscillatory)
            lx[nl] = rows[k].speed_mps, ly[nl++] = rows[k].lin.damping_ratio, bending = rows[k].lin.bending;
    const lgShimmyRow *prev = NULL;
    bool open = false;
    for (int k = 0; k < n; k++) {
        const lgShimmyRow *r = &rows[k];
        if (!r->fitted)
            continue;
        x[m] = r->speed_mps, y[m] = r->fit.damping_ratio, flag[m] = row_unstable(r);
        bool u = flag[m];
        m++;
        if (u && !open && nb < LG_PLOT_MAX_BANDS) {
            b0[nb] = prev ? zero_crossing(prev, r) : r->speed_mps;
            open = true;
        } else if (!u && open) {
            b1[nb++] = zero_crossing(prev, r);
            open = false;
        }
        prev = r;
    }
    if (open)
        b1[nb++] = prev->speed_mps;
    int rc = 0;
    if (m > 0) {
        char title[300], path[LG_STUDY_PATH_MAX + 32], name[200];
        lg_study_scenario_name(a->scenario, name, sizeof name);
        snprintf(title, sizeof title, "%s: %s swivel damping ratio vs taxi speed (kick %.3g deg)", name, a->gear,
                 a->kick_deg);
        lgPlotSeries s[2] = {
            {.label = "damping ratio of the swivel motion (time simulation)", .x = x, .y = y, .flag = flag, .n = m},
            {.label = bending ? "shimmy mode of the linearisation (with the strut's lateral bending)"
                              : "shimmy mode of the linearisation (rigid mount)",
             .x = lx, .y = ly, .flag = NULL, .n = nl}};
        lgPlotXY plot = {.title = title, .xlabel = "taxi speed (m/s)", .ylabel = "damping ratio (-)", .series = s,
                         .n_series = nl > 0 ? 2 : 1, .flag_label = "unstable (the kick grows)", .vline_x = NAN,
                         .zoom_x0 = NAN, .zoom_x1 = NAN, .hline_y = 0.0, .hline_label = "neutral stability",
                         .n_bands = nb, .band_x0 = b0, .band_x1 = b1, .band_label = "unstable"};
        snprintf(path, sizeof path, "%s/shimmy.%s", a->out_dir, a->plot_format ? a->plot_format : "png");
        rc = lg_plot_xy(path, &plot, err);
    }
    free(x), free(y), free(flag), free(lx), free(ly);
    return rc;
}

/* Each finished case's linearisation about its steady roll (lg_sim_swivel_modes), on the model as the
 * study's --set lines leave it; a gear without a free swivel has none (empty columns). */
static void linearise(const lgShimmyArgs *a, lgShimmyRow *rows)
{
    const char *sets[LG_STUDY_MAX_SETS + 4];
    char own[3][96];
    int ns = case_sets(a, 0, sets, own);
    lgError why = {{0}};
    lgSim *sim = lg_sim_create(a->scenario, sets, ns, &why);
    if (!sim)
        return;
    int gear = -1;
    for (int i = 0; i < lg_sim_gear_count(sim); i++) {
        lgGearState g;
        lg_sim_gear_state(sim, i, &g);
        if (strcmp(g.name, a->gear) == 0)
            gear = i;
    }
    for (int k = 0; k < a->n_speeds && gear >= 0; k++)
        if (rows[k].status == 0)
            rows[k].lin_ok = lg_sim_swivel_modes(sim, gear,
                                                 &(lgSteadyRoll){rows[k].speed_mps, rows[k].normal_n,
                                                                 rows[k].deflection_m, rows[k].stroke_m,
                                                                 rows[k].pitch_deg},
                                                 &rows[k].lin) == 0;
    lg_sim_destroy(sim);
}

/* shimmy.csv and shimmy.<png|svg|pdf> of an earlier study in the folder. */
static void remove_outputs(const lgShimmyArgs *a)
{
    static const char *const names[] = {"shimmy.csv", "shimmy.png", "shimmy.svg", "shimmy.pdf"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        char path[LG_STUDY_PATH_MAX + 32];
        snprintf(path, sizeof path, "%.4000s/%s", a->out_dir, names[k]);
        remove(path);
    }
}

/* The case's swivel angle history from its timeseries.csv; the fit. */
static int fit_case(const lgShimmyArgs *a, const char *dir, lgShimmyRow *row, lgError *err)
{
    char path[LG_STUDY_PATH_MAX + 32], col[160];
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    lgCsv *c = lg_csv_load(path, err);
    if (!c)
        return LG_BAD_INPUT;
    snprintf(col, sizeof col, "%.100s.steer_angle_deg", a->gear);
    int j = lg_csv_col(c, col);
    if (j < 0) {
        lg_error_set(err, "lgsim shimmy: --gear %s: the scenario has no swivelling gear of that name (no %s in %s)",
                     a->gear, col, path);
        lg_csv_free(c);
        return LG_BAD_INPUT;
    }
    double *t = calloc((size_t)c->nrows + 1, sizeof *t), *x = calloc((size_t)c->nrows + 1, sizeof *x);
    if (!t || !x)
        abort(); /* out of memory */
    for (int r = 0; r < c->nrows; r++)
        t[r] = lg_csv_at(c, r, 0), x[r] = lg_csv_at(c, r, j);
    double kick = fabs(a->kick_deg);
    /* the running mean over one period of the oscillation (a first fit of the raw angle gives it; a mean
     * over a whole period takes out no part of a steady oscillation), else over --window-s */
    double window = a->window_s;
    lgShimmyFit raw;
    if (window > 0.0 && lg_shimmy_fit(t, x, c->nrows, a->from_s, 1e-2 * kick, 4.0 * kick, &raw) == 0 &&
        raw.frequency_hz > 1.0 / window)
        window = 1.0 / raw.frequency_hz;
    /* the amplitude at the end: half the peak-to-peak swing of the angle over the last tenth of the run */
    double lo = INFINITY, hi = -INFINITY, t_tail = t[c->nrows - 1] - 0.1 * (t[c->nrows - 1] - t[0]);
    for (int r = 0; r < c->nrows; r++)
        if (t[r] >= t_tail)
            lo = fmin(lo, x[r]), hi = fmax(hi, x[r]);
    /* the steady roll the linearisation is taken about: the means after the release of the tyre's load and
     * deflection, the oleo's stroke and the airframe's pitch relative to the surface */
    const char *names[5] = {"tyre_normal_n", "tyre_deflection_m", "stroke_m", "airframe.pitch_deg", "deck.pitch_deg"};
    int cols[5];
    bool have = true;
    for (int k = 0; k < 5; k++) {
        if (k < 3)
            snprintf(col, sizeof col, "%.100s.%s", a->gear, names[k]);
        else
            snprintf(col, sizeof col, "%s", names[k]);
        cols[k] = lg_csv_col(c, col);
        have = have && cols[k] >= 0;
    }
    double mean[5] = {0.0};
    int nm = 0;
    for (int r = 0; r < c->nrows && have; r++)
        if (t[r] >= a->from_s) {
            for (int k = 0; k < 5; k++)
                mean[k] += lg_csv_at(c, r, cols[k]);
            nm++;
        }
    for (int k = 0; k < 5 && nm > 0; k++)
        mean[k] /= nm;
    row->normal_n = mean[0], row->deflection_m = mean[1], row->stroke_m = mean[2], row->pitch_deg = mean[3] - mean[4];
    lg_shimmy_detrend(t, x, c->nrows, window);
    row->fitted = lg_shimmy_fit(t, x, c->nrows, a->from_s, 1e-2 * kick, 4.0 * kick, &row->fit) == 0;
    row->fit.end_amplitude_deg = hi >= lo ? 0.5 * (hi - lo) : NAN;
    free(t), free(x);
    lg_csv_free(c);
    return LG_OK;
}

int lg_study_main_shimmy(int argc, char **argv, const lgStudyIO *io, lgError *err)
{
    lgShimmyArgs a;
    int help;
    int rc = parse_args(argc, argv, &a, io, &help, err);
    if (rc != LG_OK || help) {
        lg_sweep_free_values(a.speeds, a.n_speeds);
        return rc;
    }
    /* every case checked as lgsim run would, before anything runs */
    const char *sets[LG_STUDY_MAX_SETS + 4];
    char own[3][96];
    for (int k = 0; k < a.n_speeds && rc == LG_OK; k++) {
        int ns = case_sets(&a, k, sets, own);
        lgError why = {{0}};
        if (lg_scenario_check(a.scenario, sets, ns, &why) != LG_OK) {
            lg_error_set(err, "lgsim shimmy: --speed %s: %s", a.speeds[k], why.message);
            rc = LG_BAD_INPUT;
        }
    }
    int lock = -1;
    if (rc == LG_OK && lg_fs_lock_dir(a.out_dir, &lock, err) != 0)
        rc = LG_BAD_INPUT;
    if (rc != LG_OK) {
        lg_sweep_free_values(a.speeds, a.n_speeds);
        return rc;
    }
    /* the map of an earlier study in this folder goes first: a study that stops or has a failed case
     * leaves no table or plot that could be taken for its own */
    remove_outputs(&a);
    int n = a.n_speeds;
    lgJob *jobs = calloc((size_t)n, sizeof *jobs);
    lgShimmyRow *rows = calloc((size_t)n, sizeof *rows);
    if (!jobs || !rows)
        abort(); /* out of memory */
    for (int k = 0; k < n; k++) {
        char dir[LG_STUDY_PATH_MAX];
        snprintf(dir, sizeof dir, "%.4000s/case_%04d", a.out_dir, k);
        if (rc == LG_OK && lg_fs_mkdirs(dir, err) != 0)
            rc = LG_BAD_INPUT;
        int ns = case_sets(&a, k, sets, own);
        char **v = calloc((size_t)(2 * ns + 16), sizeof *v);
        if (!v)
            abort(); /* out of memory */
        int m = 0;
        v[m++] = lg_strdup(lg_study_lgsim_path());
        v[m++] = lg_strdup("run");
        v[m++] = lg_strdup(a.scenario);
        v[m++] = lg_strdup("--out");
        v[m++] = lg_strdup(dir);
        for (int s = 0; s < ns; s++) {
            v[m++] = lg_strdup("--set");
            v[m++] = lg_strdup(sets[s]);
        }
        static const char *const tail[] = {"--quiet", "--no-plots", "--outputs", "series", "--series-interval",
                                           SERIES_INTERVAL};
        for (size_t q = 0; q < sizeof tail / sizeof tail[0]; q++)
            v[m++] = lg_strdup(tail[q]);
        jobs[k].argv = v;
        snprintf(jobs[k].stderr_path, sizeof jobs[k].stderr_path, "%.4000s/stderr.txt", dir);
        rows[k].speed_mps = strtod(a.speeds[k], NULL);
    }
    if (rc == LG_OK)
        lg_jobs_run(jobs, n, a.jobs, "shimmy", io->log);
    int out_of_range = -1, failed = -1;
    for (int k = 0; k < n && rc == LG_OK; k++) {
        rows[k].status = jobs[k].status;
        rows[k].fit.frequency_hz = rows[k].fit.damping_ratio = rows[k].fit.growth_per_s = NAN;
        if (jobs[k].status == LG_OUT_OF_RANGE) {
            if (out_of_range < 0)
                out_of_range = k;
            continue;
        }
        if (jobs[k].status != 0) {
            if (failed < 0)
                failed = k;
            continue;
        }
        char dir[LG_STUDY_PATH_MAX];
        snprintf(dir, sizeof dir, "%.4000s/case_%04d", a.out_dir, k);
        rc = fit_case(&a, dir, &rows[k], err);
    }
    if (rc == LG_OK)
        linearise(&a, rows);
    /* the table always (each row's status says what happened); the plot only when every case ran, so that
     * no band is drawn across a speed whose case left the valid range */
    bool all_ran = failed < 0 && out_of_range < 0;
    if (rc == LG_OK && (write_csv(&a, rows, err) != 0 || (all_ran && write_plot(&a, rows, err) != 0)))
        rc = LG_BAD_INPUT;
    if (rc == LG_OK && io->out) {
        fprintf(io->out, "%10s %12s %14s %14s %8s %10s  %s\n", "speed_mps", "frequency_hz", "damping_ratio",
                "amplitude_deg", "lin_hz", "lin_zeta", "stable");
        for (int k = 0; k < n; k++) {
            const lgShimmyRow *r = &rows[k];
            fprintf(io->out, "%10.4g %12.4g %14.4g %14.4g %8.4g %10.4g  %s\n", r->speed_mps, r->fit.frequency_hz,
                    r->fit.damping_ratio, r->status == 0 ? r->fit.end_amplitude_deg : NAN,
                    r->lin_ok ? r->lin.frequency_hz : NAN, r->lin_ok ? r->lin.damping_ratio : NAN,
                    r->status != 0 ? "(case failed)" : row_unstable(r) ? "no" : r->fitted ? "yes" : "(too few peaks)");
        }
        fprintf(io->out, "table: %s/shimmy.csv\n", a.out_dir);
        if (all_ran)
            fprintf(io->out, "plot:  %s/shimmy.%s\n", a.out_dir, a.plot_format ? a.plot_format : "png");
        else
            fprintf(io->out, "plot:  none (a case did not run to its end: its row's status says why)\n");
    }
    if (rc == LG_OK && failed >= 0) {
        char path[LG_STUDY_PATH_MAX + 32];
        snprintf(path, sizeof path, "%.4000s/case_%04d/stderr.txt", a.out_dir, failed);
        char *text = lg_fs_read(path, 0, NULL, NULL);
        lg_error_set(err, "lgsim shimmy: the case at %s m/s failed (exit status %d): %.400s", a.speeds[failed],
                     jobs[failed].status, text ? text : "");
        free(text);
        rc = jobs[failed].status == LG_BAD_INPUT ? LG_BAD_INPUT : LG_OUT_OF_RANGE;
    } else if (rc == LG_OK && out_of_range >= 0) {
        char path[LG_STUDY_PATH_MAX + 32];
        snprintf(path, sizeof path, "%.4000s/case_%04d/stderr.txt", a.out_dir, out_of_range);
        char *text = lg_fs_read(path, 0, NULL, NULL);
        lg_error_set(err, "lgsim shimmy: the case at %s m/s left the valid range: %.400s", a.speeds[out_of_range],
                     text ? text : "");
        free(text);
        rc = LG_OUT_OF_RANGE;
    }
    lg_jobs_free(jobs, n);
    free(rows);
    lg_sweep_free_values(a.speeds, a.n_speeds);
    lg_fs_unlock_dir(lock);
    return rc;
}
