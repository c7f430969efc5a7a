/* test_loads.c - `lgsim loads`: the ground-load cases and their envelope.
 *
 * The whole case set of models/hl20.cfg and models/fighter.cfg runs once
 * (the group setup) through the lgsim binary, as a user runs it; the tests
 * then check the outputs against the rules and against mechanics:
 *  - the quasi-static cases' ground reactions keep the prescribed ratios
 *    (25.485 side 0.8 / 0.6 of vertical, 25.493 drag 0.8, 25.495 side 0.5,
 *    25.507 forward 0.55) and the airframe is in equilibrium (the fixture
 *    carries no force: the load factor balances the reactions);
 *  - spin-up: the drag impulse times its lever equals the wheel's spin
 *    angular momentum at the end of spin-up plus the rolling-resistance
 *    impulse (5%), and the wheel then rolls at V / R;
 *  - the 25.723 drops balance their energy (2%); the HL-20's reserve drop
 *    does not bottom its oleo, and its tyre bottoming is reported;
 *  - the envelope is the largest magnitude of loads.csv, with its case;
 *  - margins of safety from the model's allowables; bad input. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lg_test.h"
#include "lgsim.h"
#include "study/lg_study.h"
#include "study/lg_study_internal.h"
#include "util/lg_csv.h"
#include "util/lg_fs.h"
#include "util/lg_json.h"

static char tmp[64];
static char out[16384]; /* stdout and stderr of the last command */
static char hl20_dir[128], fighter_dir[128];

static const char *bin(void)
{
    const char *b = getenv("LGSIM_BIN");
    return b && *b ? b : "./build/lgsim";
}

static int lgsim(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int lgsim(const char *fmt, ...)
{
    char args[4096], cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    snprintf(cmd, sizeof cmd, "timeout 300 %s %s 2>&1", bin(), args);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = 0;
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int setup(void **state)
{
    (void)state;
    snprintf(tmp, sizeof tmp, "/tmp/lg_loads_XXXXXX");
    if (!mkdtemp(tmp))
        return -1;
    snprintf(hl20_dir, sizeof hl20_dir, "%s/hl20", tmp);
    snprintf(fighter_dir, sizeof fighter_dir, "%s/fighter", tmp);
    if (lgsim("loads models/hl20.cfg --jobs 2 --quiet --out %s", hl20_dir) != 0) {
        fprintf(stderr, "%s", out);
        return -1;
    }
    if (lgsim("loads models/fighter.cfg --jobs 2 --quiet --out %s", fighter_dir) != 0) {
        fprintf(stderr, "%s", out);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    return lg_fs_rm_rf(tmp, NULL);
}

static lgCsv *load_csv(const char *dir, const char *file)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    lgError err = {{0}};
    lgCsv *c = lg_csv_load(path, &err);
    if (!c)
        fail_msg("%s", err.message);
    return c;
}

/* loads.csv is numeric except its text columns, which read as NaN: rows are
 * found by the case and gear names from the raw text instead. */
typedef struct Row {
    char case_name[64], gear[32], kind[16];
    bool collapsed;
    int exit_status;
    double vertical, drag, side, bearing, stay, actuator, lock, oleo, stroke, deflection, torsion;
} Row;

static int read_rows(const char *dir, Row *rows, int max)
{
    char path[512];
    snprintf(path, sizeof path, "%s/loads.csv", dir);
    char *text = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(text);
    int n = 0;
    char *save = NULL;
    strtok_r(text, "\n", &save); /* header */
    for (char *line = strtok_r(NULL, "\n", &save); line && n < max; line = strtok_r(NULL, "\n", &save)) {
        char *f[32];
        int k = 0;
        for (char *p = line; k < 32;) {
            f[k++] = p;
            char *c = strchr(p, ',');
            if (!c)
                break;
            *c = 0, p = c + 1;
        }
        if (k < 16)
            continue;
        Row *r = &rows[n++];
        snprintf(r->case_name, sizeof r->case_name, "%s", f[0]);
        snprintf(r->gear, sizeof r->gear, "%s", f[1]);
        snprintf(r->kind, sizeof r->kind, "%s", f[2]);
        r->collapsed = k > 16 && strcmp(f[16], "true") == 0;
        r->exit_status = k > 20 ? atoi(f[20]) : 0;
        double *v[] = {&r->vertical, &r->drag, &r->side, &r->bearing, &r->stay, &r->actuator, &r->lock, &r->oleo,
                       &r->stroke, &r->deflection, &r->torsion};
        for (int j = 0; j < 11; j++)
            *v[j] = f[5 + j][0] ? strtod(f[5 + j], NULL) : NAN;
    }
    free(text);
    return n;
}

static const Row *row(const Row *rows, int n, const char *case_name, const char *gear)
{
    for (int i = 0; i < n; i++)
        if (strcmp(rows[i].case_name, case_name) == 0 && strcmp(rows[i].gear, gear) == 0)
            return &rows[i];
    fail_msg("no row %s / %s in loads.csv", case_name, gear);
    return NULL;
}

/* The gear info of gear `index` in a case's model, as the case's scenario builds it. */
static void case_gear_info(const char *dir, const char *case_name, int index, lgGearInfo *out)
{
    char scen[300];
    snprintf(scen, sizeof scen, "%s/cases/%s/scenario.cfg", dir, case_name);
    lgError err = {{0}};
    lgSim *sim = lg_sim_create(scen, NULL, 0, &err);
    if (!sim)
        fail_msg("%s", err.message);
    lg_sim_gear_info(sim, index, out);
    lg_sim_destroy(sim);
}

/* The fixture's moment about the CG at the end of a static case (body axis k). */
static double fixture_moment(const char *dir, const char *case_name, int k)
{
    char sub[256];
    snprintf(sub, sizeof sub, "cases/%s/timeseries.csv", case_name);
    lgCsv *c = load_csv(dir, sub);
    const char *cols[] = {"airframe.fixture_l_nm", "airframe.fixture_m_nm", "airframe.fixture_n_nm"};
    int col = lg_csv_col(c, cols[k]);
    assert_true(col >= 0);
    double m = lg_csv_at(c, c->nrows - 1, col);
    lg_csv_free(c);
    return m;
}

/* The fixture's force at the end of a static case, against the reactions it balances. */
static void assert_in_equilibrium(const char *dir, const char *case_name, double total_vertical_n)
{
    char sub[256];
    snprintf(sub, sizeof sub, "cases/%s/timeseries.csv", case_name);
    lgCsv *c = load_csv(dir, sub);
    int last = c->nrows - 1;
    double f = 0.0;
    const char *cols[] = {"airframe.fixture_x_n", "airframe.fixture_y_n", "airframe.fixture_z_n"};
    for (int k = 0; k < 3; k++) {
        int col = lg_csv_col(c, cols[k]);
        assert_true(col >= 0);
        f = hypot(f, lg_csv_at(c, last, col));
    }
    if (!(f <= 0.01 * total_vertical_n))
        print_error("%s: fixture force %g N against %g N of reactions\n", case_name, f, total_vertical_n);
    assert_true(f <= 0.01 * total_vertical_n);
    lg_csv_free(c);
}

/* DIR/envelope.json of a loads run, parsed (the test fails without it); cJSON_Delete it. */
static cJSON *load_envelope(const char *dir)
{
    char path[600];
    snprintf(path, sizeof path, "%s/envelope.json", dir);
    cJSON *env = lg_json_load(path, NULL);
    assert_non_null(env);
    return env;
}

/* 25.485 on the HL-20 with the paper's holding 100 kN actuators (with the
 * shipped 10 kN the gear loaded inward folds: the shipped run reports it). */
static void test_side_load_ratios_and_equilibrium(void **state)
{
    (void)state;
    static Row rows[400];
    char dir[128];
    snprintf(dir, sizeof dir, "%s/side", tmp);
    assert_int_equal(lgsim("loads models/hl20.cfg --cases 25.485 --quiet --jobs 2 --out %s "
                           "--set model.gears.left_main.actuator.force_n=1e5 "
                           "--set model.gears.right_main.actuator.force_n=1e5",
                           dir),
                     0);
    int n = read_rows(dir, rows, 400);
    const Row *l = row(rows, n, "25.485_left_inward", "left_main"), *r = row(rows, n, "25.485_left_inward", "right_main");
    ASSERT_REL(l->side / l->vertical, 0.8, 0.01); /* inward on the left main: + right */
    ASSERT_REL(r->side / r->vertical, 0.6, 0.01); /* outward on the right main: + right */
    ASSERT_NEAR(l->drag, 0.0, 1.0);
    /* half the largest level-landing vertical reaction of that main */
    double vmax = 0.0;
    for (int i = 0; i < n; i++)
        if (strncmp(rows[i].case_name, "25.479_", 7) == 0 && strstr(rows[i].case_name, "_landing") &&
            !strstr(rows[i].case_name, "drift") && strcmp(rows[i].gear, "left_main") == 0)
            vmax = fmax(vmax, rows[i].vertical);
    ASSERT_REL(l->vertical, 0.5 * vmax, 1e-6);
    l = row(rows, n, "25.485_right_inward", "left_main"), r = row(rows, n, "25.485_right_inward", "right_main");
    ASSERT_REL(r->side / r->vertical, -0.8, 0.01);
    ASSERT_REL(l->side / l->vertical, -0.6, 0.01);
    assert_in_equilibrium(dir, "25.485_left_inward", 2.0 * l->vertical);
    assert_in_equilibrium(dir, "25.485_right_inward", 2.0 * l->vertical);
    /* as shipped (10 kN), the inward-loaded main folds, and the report says so */
    char path[512];
    snprintf(path, sizeof path, "%s/report.md", hl20_dir);
    char *report = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(report);
    assert_non_null(strstr(report, "25.485_left_inward: left_main collapsed"));
    free(report);
}

/* 25.479(d)(1): each main's largest level-landing vertical reaction with an
 * aft drag of 25 % of it, in equilibrium with inertia (the shipped HL-20 set). */
static void test_max_vertical_with_drag(void **state)
{
    (void)state;
    static Row rows[400];
    int n = read_rows(hl20_dir, rows, 400);
    double vmax = 0.0;
    for (int i = 0; i < n; i++)
        if (strncmp(rows[i].case_name, "25.479_", 7) == 0 && strstr(rows[i].case_name, "_landing") &&
            !strstr(rows[i].case_name, "drift") && strcmp(rows[i].gear, "left_main") == 0)
            vmax = fmax(vmax, rows[i].vertical);
    const Row *l = row(rows, n, "25.479_max_vertical_drag", "left_main");
    ASSERT_REL(l->vertical, vmax, 1e-6);
    ASSERT_REL(l->drag, -0.25 * vmax, 0.005); /* aft: - on the axle's drag channel */
    assert_in_equilibrium(hl20_dir, "25.479_max_vertical_drag", 2.0 * l->vertical);
    /* the oleo and tyre at the deflections the landing had at that peak (the governing landing's stroke and
     * deflection at the vertical peak's time), not the gas spring's static solution, which would put the
     * load on the bottom stop (0.3 m); the oleo then carries the load's component along the strut: the
     * HL-20's mains stand vertical, so the oleo carries the vertical reaction less the unsprung parts'
     * inertia at the case's load factor n_z = 2 V / W (the two mains' reactions balanced by inertia) */
    const char *gov = NULL;
    for (int i = 0; i < n; i++)
        if (strncmp(rows[i].case_name, "25.479_", 7) == 0 && strstr(rows[i].case_name, "_landing") &&
            !strstr(rows[i].case_name, "drift") && strcmp(rows[i].gear, "left_main") == 0 && rows[i].vertical == vmax)
            gov = rows[i].case_name;
    assert_non_null(gov);
    char sub[256];
    snprintf(sub, sizeof sub, "cases/%.200s/timeseries.csv", gov);
    lgCsv *c = load_csv(hl20_dir, sub);
    int t = lg_csv_col(c, "t_s"), vz = lg_csv_col(c, "left_main.tyre_normal_n"), sc = lg_csv_col(c, "left_main.stroke_m");
    assert_true(t >= 0 && vz >= 0 && sc >= 0);
    double stroke = NAN;
    for (int r = 0; r < c->nrows; r++)
        if (lg_csv_at(c, r, vz) == vmax)
            stroke = lg_csv_at(c, r, sc);
    lg_csv_free(c);
    print_message("25.479(d)(1): held stroke %.4f m (the landing's %.4f m at its peak), oleo %.1f kN for %.1f kN\n",
                  l->stroke, stroke, l->oleo / 1000.0, l->vertical / 1000.0);
    ASSERT_NEAR(l->stroke, stroke, 1e-4);
    assert_true(l->stroke < 0.29);
    lgGearInfo gi;
    case_gear_info(hl20_dir, "25.479_max_vertical_drag", 0, &gi);
    double nz = 2.0 * l->vertical / (11739.0 * 9.80665);
    ASSERT_REL(l->oleo, l->vertical - nz * gi.unsprung_mass_kg * 9.80665, 0.01);
    /* 25.483 as the rule states it: that main alone with its 25.479(d)(1) reactions, the rolling moment left to
     * inertia; and the dynamic one-gear landing counts only while one gear is on the ground */
    const Row *one = row(rows, n, "25.483_static_left_main", "left_main");
    ASSERT_REL(one->vertical, l->vertical, 1e-6);
    ASSERT_REL(one->drag, l->drag, 0.005);
    ASSERT_NEAR(row(rows, n, "25.483_static_left_main", "right_main")->vertical, 0.0, 1e-6);
    assert_true(fabs(fixture_moment(hl20_dir, "25.483_static_left_main", 0)) > 0.5 * one->vertical * 1.4);
    ASSERT_NEAR(row(rows, n, "25.483_left_main", "right_main")->vertical, 0.0, 1e-6);
    ASSERT_NEAR(row(rows, n, "25.483_left_main", "nose")->vertical, 0.0, 1e-6);
    assert_true(row(rows, n, "25.483_left_main", "left_main")->vertical > 0.5 * l->vertical);
}

/* 25.503 pivoting: the patch's twist, 2/3 x 0.8 x V x a (a the half chord
 * of the tyre's circle at its static deflection, from the case's own
 * deflection and the tyre's radius), is what the pivoting gear's torque
 * link carries, to 1 %; the other gears carry none. */
static void test_pivoting_twist_in_the_torque_link(void **state)
{
    (void)state;
    static Row rows[400];
    int n = read_rows(fighter_dir, rows, 400);
    const Row *p = row(rows, n, "25.503_pivot_left", "left_main"), *o = row(rows, n, "25.503_pivot_left", "right_main");
    lgGearInfo gi;
    case_gear_info(fighter_dir, "25.503_pivot_left", 0, &gi);
    double R = gi.tyre_radius_m, d = p->deflection, a = sqrt(2.0 * R * d - d * d);
    double twist = (2.0 / 3.0) * 0.8 * p->vertical * a;
    print_message("25.503: twist %.0f N m, torque link %.0f N m\n", twist, p->torsion);
    ASSERT_REL(fabs(p->torsion), twist, 0.01);
    ASSERT_NEAR(o->torsion, 0.0, 1e-6 * twist);
    /* the torque link's allowable gives its margins (N m) */
    char dir[128];
    snprintf(dir, sizeof dir, "%s/torsion_margin", tmp);
    assert_int_equal(lgsim("loads models/fighter.cfg --cases 25.503_pivot_left --quiet --out %s "
                           "--set model.gears.left_main.allowables.torque_link_nm=5000",
                           dir),
                     0);
    cJSON *env = load_envelope(dir);
    const cJSON *t = lg_json_path(env, "gears.left_main.torque_link_nm");
    assert_non_null(t);
    double limit = fabs(lg_json_number(t, "limit", NAN));
    ASSERT_REL(lg_json_number(t, "allowable_nm", NAN), 5000.0, 1e-12);
    ASSERT_REL(lg_json_number(t, "margin_limit", NAN), 5000.0 / limit - 1.0, 1e-9);
    assert_int_equal(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(t, "negative_margin")), 5000.0 < 1.5 * limit);
    cJSON_Delete(env);
}

/* 25.509 towing: F_TOW by the rule's three ranges (continuous at 30 000 and
 * 100 000 lb), then the HL-20 (11 739 kg ramp, 25 880 lb: F_TOW = 0.3 W_T)
 * towed aft at the nose axle (1.0 F_TOW: the nose's drag load) and forward
 * at 30 deg outboard at the left main's (0.75 F_TOW: drag 0.75 F cos 30,
 * the side component reacted at the wheel's ground line, 0.75 F sin 30
 * inboard), each in equilibrium with inertia. */
static void test_towing_loads(void **state)
{
    (void)state;
    const double lb = 4.4482216152605;
    ASSERT_REL(lg_loads_tow_force_n(20000.0 * lb), 6000.0 * lb, 1e-12);
    ASSERT_REL(lg_loads_tow_force_n(30000.0 * lb), 9000.0 * lb, 1e-12);
    ASSERT_REL(lg_loads_tow_force_n(50000.0 * lb), (300000.0 + 450000.0) / 70.0 * lb, 1e-12);
    ASSERT_REL(lg_loads_tow_force_n(100000.0 * lb), 15000.0 * lb, 1e-12);
    ASSERT_REL(lg_loads_tow_force_n(150000.0 * lb), 22500.0 * lb, 1e-12);
    static Row rows[64];
    char dir[128];
    snprintf(dir, sizeof dir, "%s/tow", tmp);
    assert_int_equal(lgsim("loads models/hl20.cfg --cases 25.509_tow_nose_aft,25.509_tow_left_main_fwd30_out --quiet "
                           "--jobs 2 --out %s",
                           dir),
                     0);
    int n = read_rows(dir, rows, 64);
    double f_tow = 0.3 * 11739.0 * 9.80665;
    const Row *nose = row(rows, n, "25.509_tow_nose_aft", "nose");
    ASSERT_REL(nose->drag, -f_tow, 0.005); /* aft: - on the axle's drag channel */
    const Row *lm = row(rows, n, "25.509_tow_left_main_fwd30_out", "left_main");
    ASSERT_REL(lm->drag, 0.75 * f_tow * cos(M_PI / 6.0), 0.005);
    /* at the axle the tow's side part (outboard, -y) and the ground line's reaction (inboard) cancel; the
     * ground's is the run's tyre_lateral_n */
    ASSERT_NEAR(lm->side, 0.0, 1e-3 * f_tow);
    {
        lgCsv *c = load_csv(dir, "cases/25.509_tow_left_main_fwd30_out/timeseries.csv");
        int col = lg_csv_col(c, "left_main.tyre_lateral_n");
        assert_true(col >= 0);
        ASSERT_REL(lg_csv_at(c, c->nrows - 1, col), 0.75 * f_tow * sin(M_PI / 6.0), 0.005);
        lg_csv_free(c);
    }
    const Row *rm = row(rows, n, "25.509_tow_left_main_fwd30_out", "right_main");
    ASSERT_NEAR(rm->drag, 0.0, 1.0);
    assert_in_equilibrium(dir, "25.509_tow_nose_aft", nose->vertical + 2.0 * lm->vertical);
    /* the envelope as a PDF for a report */
    char pdf[200];
    snprintf(pdf, sizeof pdf, "%s/tow_pdf", tmp);
    assert_int_equal(lgsim("loads models/hl20.cfg --cases 25.509_tow_nose_aft --plot-format pdf --quiet --out %s", pdf),
                     0);
    char path[300];
    snprintf(path, sizeof path, "%s/envelope.pdf", pdf);
    char *text = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(text);
    assert_int_equal(strncmp(text, "%PDF", 4), 0);
    free(text);
    assert_in_equilibrium(dir, "25.509_tow_left_main_fwd30_out", nose->vertical + 2.0 * lm->vertical);
}

/* 25.499(b)-(c) on the fighter, braked on the left main: drag 0.8 V
 * there; the nose side load from yaw equilibrium written out, S_n = -y_b D
 * / (x_n - x_m) with x_m the mains' reaction-weighted station (or 0.8 V_n
 * if that is less), the mains' side loads balancing it, and the airframe
 * in equilibrium with no yawing moment left where the nose was not
 * limited. */
static void test_unsymmetrical_braking(void **state)
{
    (void)state;
    static Row rows[400];
    int n = read_rows(fighter_dir, rows, 400);
    const Row *l = row(rows, n, "25.499_braked_left", "left_main"), *r = row(rows, n, "25.499_braked_left", "right_main");
    const Row *nz = row(rows, n, "25.499_braked_left", "nose");
    lgGearInfo gl, gr, gn;
    case_gear_info(fighter_dir, "25.499_braked_left", 0, &gl);
    case_gear_info(fighter_dir, "25.499_braked_left", 1, &gr);
    case_gear_info(fighter_dir, "25.499_braked_left", 2, &gn);
    assert_true(gl.contact_point_m[1] < 0.0 && gn.contact_point_m[0] > 0.0); /* left main, then the nose */
    double drag = 0.8 * l->vertical;
    ASSERT_REL(-l->drag, drag, 0.01); /* the axle drag channel: - aft */
    ASSERT_NEAR(r->drag, 0.0, 1.0);
    double xm = (gl.contact_point_m[0] * l->vertical + gr.contact_point_m[0] * r->vertical) / (l->vertical + r->vertical);
    double sn = -gl.contact_point_m[1] * drag / (gn.contact_point_m[0] - xm);
    if (fabs(sn) > 0.8 * nz->vertical)
        sn = copysign(0.8 * nz->vertical, sn);
    print_message("25.499(b): nose side %.0f N (hand statics %.0f N), V_n %.0f N\n", nz->side, sn, nz->vertical);
    assert_true(sn > 0.0); /* braking on the left yaws the nose left: the nose tyre pushes right */
    ASSERT_REL(nz->side, sn, 0.01);
    ASSERT_REL(l->side + r->side, -nz->side, 0.01);
    assert_in_equilibrium(fighter_dir, "25.499_braked_left", l->vertical + r->vertical + nz->vertical);
    assert_true(fabs(sn) < 0.8 * nz->vertical); /* on the fighter as shipped: balanced in yaw */
    ASSERT_NEAR(fixture_moment(fighter_dir, "25.499_braked_left", 2), 0.0, 1e-3 * drag * fabs(gl.contact_point_m[1]));
    /* (c): with the mains 3.5 m out and 0.45 m further forward, equilibrium would need more than 0.8 V_nose at
     * the nose; it takes 0.8 V_nose, the mains still balance it sideways, and the rest of the yawing moment is
     * left to rotational inertia (the fixture's) */
    char dir[128];
    snprintf(dir, sizeof dir, "%s/capped", tmp);
    assert_int_equal(lgsim("loads models/fighter.cfg --cases 25.499_braked_left --set "
                           "'model.gears.left_main.hinge_m=[-0.3,-3.5,0.5]' --set "
                           "'model.gears.right_main.hinge_m=[-0.3,3.5,0.5]' --quiet --out %s",
                           dir),
                     0);
    static Row capped[8];
    int m = read_rows(dir, capped, 8);
    const Row *cl = row(capped, m, "25.499_braked_left", "left_main"), *cr = row(capped, m, "25.499_braked_left", "right_main");
    const Row *cn = row(capped, m, "25.499_braked_left", "nose");
    ASSERT_REL(cn->side, 0.8 * cn->vertical, 0.005);
    ASSERT_REL(cl->side + cr->side, -cn->side, 0.01);
    double left_yaw = fixture_moment(dir, "25.499_braked_left", 2);
    print_message("25.499(c): nose side %.0f N = 0.8 x %.0f N, yawing moment left to inertia %.0f N m\n", cn->side,
                  cn->vertical, left_yaw);
    assert_true(fabs(left_yaw) > 0.05 * fabs(cl->drag) * 3.5);
}

/* 25.499(e) and the swivelled 25.509 cases need a nose that swivels: the
 * fighter's with steering.mode = steered (60 deg limit, 5000 N m). The
 * steering torque reaches the strut's torque link whole, with 1.33 x the
 * nose's static reaction; swivelled aft, the swivel stops at its 60 deg
 * limit and the 1.0 F_TOW load lies in the wheel's plane (drag F cos 60);
 * 45 deg from forward, 0.5 F_TOW; the (c)(2)(i) twin takes up to the
 * nose's vertical reaction at its axle. */
static void test_steering_torque_and_swivelled_towing(void **state)
{
    (void)state;
    static Row rows[200];
    char dir[128];
    snprintf(dir, sizeof dir, "%s/steer", tmp);
    assert_int_equal(lgsim("loads models/fighter.cfg --cases 25.499_steering,25.509_tow_nose --set "
                           "model.gears.nose.steering.mode=steered --quiet --jobs 2 --out %s",
                           dir),
                     0);
    int n = read_rows(dir, rows, 200);
    const Row *st = row(rows, n, "25.499_steering_full_right", "nose");
    const Row *fwd = row(rows, n, "25.509_tow_nose_fwd", "nose"); /* 1.0 g at ramp weight: the static reaction */
    print_message("25.499(e): torque link %.1f N m, nose vertical %.0f N (1.33 x %.0f N)\n", st->torsion, st->vertical,
                  fwd->vertical);
    ASSERT_REL(fabs(st->torsion), 5000.0, 0.01);
    ASSERT_REL(st->vertical, 1.33 * fwd->vertical, 0.005);
    ASSERT_REL(fabs(row(rows, n, "25.499_steering_centred", "nose")->torsion), 5000.0, 0.01);
    double f_tow = lg_loads_tow_force_n(20000.0 * 9.80665);
    ASSERT_REL(fwd->drag, f_tow, 0.005);
    /* swivelled aft as far as it goes (60 deg), aft in the wheel's plane: drag F cos 60 aft, side F sin 60 to the
     * left (the wheel's heading at +60 deg, the load opposite) */
    const Row *sw = row(rows, n, "25.509_tow_nose_swivel180_aft", "nose");
    ASSERT_REL(sw->drag, -f_tow * cos(M_PI / 3.0), 0.005);
    ASSERT_REL(sw->side, -f_tow * sin(M_PI / 3.0), 0.005);
    ASSERT_REL(row(rows, n, "25.509_tow_nose_swivel45_fwd", "nose")->drag, 0.5 * f_tow * cos(M_PI / 4.0), 0.005);
    ASSERT_REL(row(rows, n, "25.509_tow_nose_fwd_axle", "nose")->drag, f_tow - fmin(f_tow, fwd->vertical), 0.005);
    /* the swivel held where the rule puts it */
    lgCsv *c = load_csv(dir, "cases/25.509_tow_nose_swivel180_aft/timeseries.csv");
    int col = lg_csv_col(c, "nose.steer_angle_deg");
    assert_true(col >= 0);
    ASSERT_NEAR(lg_csv_at(c, c->nrows - 1, col), 60.0, 0.01);
    lg_csv_free(c);
    assert_in_equilibrium(dir, "25.509_tow_nose_swivel180_aft", 20000.0 * 9.80665);
    /* without a steered nose, the case names say why they select nothing */
    assert_int_equal(lgsim("loads models/fighter.cfg --cases 25.499_steering --quiet --out %s/none", tmp), 2);
    assert_non_null(strstr(out, "steering.mode = steered"));
}

/* 25.493's sudden braking on the fighter (take-off weight 20 000 kg): the
 * rule's formula against its own statics (f = 1 is the steady braked
 * equilibrium about the mains, W (B + mu E) / (A + B + mu E)); then the run:
 * settled near the static nose reaction W B / (A + B) when the brakes come
 * on, the braked mains locked and sliding (drag / vertical at the tyre's
 * full-slip friction, under the runway's 0.8 peak), the nose's peak above
 * the steady braked value (a dynamic overshoot), and the limit values
 * counted from the application only. */
static void test_sudden_braking_nose_reaction(void **state)
{
    (void)state;
    ASSERT_REL(lg_loads_sudden_braking_nose_n(1000.0, 4.0, 1.0, 2.0, 0.8, 2.0), 200.0 * (1.0 + 12.8 / 6.6), 1e-12);
    ASSERT_REL(lg_loads_sudden_braking_nose_n(1000.0, 4.0, 1.0, 2.0, 0.8, 1.0), 1000.0 * 2.6 / 6.6, 1e-12);
    static Row rows[400];
    int n = read_rows(fighter_dir, rows, 400);
    const Row *nose = row(rows, n, "25.493_sudden_braking", "nose");
    const Row *lm = row(rows, n, "25.493_sudden_braking", "left_main");
    lgGearInfo gl, gn;
    case_gear_info(fighter_dir, "25.493_sudden_braking", 0, &gl);
    case_gear_info(fighter_dir, "25.493_sudden_braking", 2, &gn);
    double w = 20000.0 * 9.80665, a = gn.contact_point_m[0], b = -gl.contact_point_m[0], e = gl.contact_point_m[2];
    double v0 = w * b / (a + b), steady = lg_loads_sudden_braking_nose_n(w, a, b, e, 0.8, 1.0);
    lgCsv *c = load_csv(fighter_dir, "cases/25.493_sudden_braking/timeseries.csv");
    int t = lg_csv_col(c, "t_s"), nz = lg_csv_col(c, "nose.tyre_normal_n"), lz = lg_csv_col(c, "left_main.tyre_normal_n"),
        lx = lg_csv_col(c, "left_main.tyre_longitudinal_n");
    assert_true(t >= 0 && nz >= 0 && lz >= 0 && lx >= 0);
    double before = NAN, slide = 0.0;
    for (int r = 0; r < c->nrows; r++) {
        double ts = lg_csv_at(c, r, t);
        if (ts <= 8.0)
            before = lg_csv_at(c, r, nz);
        if (ts > 8.2 && ts < 8.4)
            slide = fmax(slide, -lg_csv_at(c, r, lx) / lg_csv_at(c, r, lz));
    }
    lg_csv_free(c);
    print_message("25.493 sudden braking: nose %.1f kN before (static %.1f kN), peak %.1f kN (steady braked %.1f kN), "
                  "mains' drag / vertical %.3f\n",
                  before / 1000.0, v0 / 1000.0, nose->vertical / 1000.0, steady / 1000.0, slide);
    ASSERT_REL(before, v0, 0.1);
    assert_true(slide > 0.6 && slide <= 0.81); /* locked, sliding: the tyre's friction at full slip, under the 0.8 peak */
    assert_true(nose->vertical > steady);
    assert_true(lm->drag < -0.7 * 0.8 * lm->vertical); /* the braked drag is in the limit values */
    /* a peak the nose's bottom stop set is marked so in envelope.json (and report.md) */
    cJSON *env = load_envelope(fighter_dir);
    const cJSON *vmax = lg_json_path(env, "gears.nose.vertical_n.max");
    assert_non_null(vmax);
    if (strcmp(lg_json_string(vmax, "case", ""), "25.493_sudden_braking") == 0)
        assert_int_equal(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(vmax, "oleo_on_bottom_stop")),
                         nose->stroke >= 0.45);
    cJSON_Delete(env);
}

static void test_braked_turning_and_reversed_braking_ratios(void **state)
{
    (void)state;
    static Row rows[400];
    int n = read_rows(fighter_dir, rows, 400);
    const char *gears[] = {"left_main", "right_main", "nose"};
    double w = 15000.0 * 9.80665, w_ramp = 20000.0 * 9.80665; /* 25.489: ground handling at the ramp weight */
    /* 25.493: drag 0.8 V on the braked mains (axle drag: - aft), 1.2 g in all */
    double sum = 0.0;
    for (int g = 0; g < 3; g++) {
        const Row *b = row(rows, n, "25.493_braked_3pt_landing", gears[g]);
        sum += b->vertical;
        if (g < 2)
            ASSERT_REL(b->drag / b->vertical, -0.8, 0.01);
        else
            ASSERT_NEAR(b->drag, 0.0, 1.0);
    }
    ASSERT_REL(sum, 1.2 * w, 0.01);
    assert_in_equilibrium(fighter_dir, "25.493_braked_3pt_landing", sum);
    /* the vertical reactions balance the drag's pitching moment as the loaded gear stands: the
     * fixture's moment is within 1% of the weight times the wheelbase (5.4 m) */
    ASSERT_NEAR(fixture_moment(fighter_dir, "25.493_braked_3pt_landing", 1), 0.0, 0.01 * sum * 5.4);
    ASSERT_NEAR(fixture_moment(fighter_dir, "25.493_braked_3pt_landing", 0), 0.0, 0.01 * sum * 3.1);
    /* 25.495: side 0.5 V at every wheel, 1.0 g vertical */
    sum = 0.0;
    for (int g = 0; g < 3; g++) {
        const Row *t = row(rows, n, "25.495_turn_right", gears[g]);
        ASSERT_REL(t->side / t->vertical, 0.5, 0.01);
        sum += t->vertical;
    }
    ASSERT_REL(sum, w_ramp, 0.01);
    assert_in_equilibrium(fighter_dir, "25.495_turn_right", sum);
    /* roll and pitch balanced (1% of the weight times the track, 3.1 m, and the wheelbase) */
    ASSERT_NEAR(fixture_moment(fighter_dir, "25.495_turn_right", 0), 0.0, 0.01 * sum * 3.1);
    ASSERT_NEAR(fixture_moment(fighter_dir, "25.495_turn_right", 1), 0.0, 0.01 * sum * 5.4);
    /* 25.479(d)(2): each main 75% of its largest level-landing vertical reaction, drag 40% and side 25% of it */
    double vmax = 0.0;
    for (int i = 0; i < n; i++)
        if (strncmp(rows[i].case_name, "25.479_", 7) == 0 && strstr(rows[i].case_name, "_landing") &&
            !strstr(rows[i].case_name, "drift") && strcmp(rows[i].gear, "left_main") == 0)
            vmax = fmax(vmax, rows[i].vertical);
    const Row *dc = row(rows, n, "25.479_drift_check_right", "left_main");
    ASSERT_REL(dc->vertical, 0.75 * vmax, 1e-6);
    ASSERT_REL(dc->drag / dc->vertical, -0.4, 0.01);
    ASSERT_REL(dc->side / dc->vertical, 0.25, 0.01);
    dc = row(rows, n, "25.479_drift_check_left", "right_main");
    ASSERT_REL(dc->side / dc->vertical, -0.25, 0.01);
    /* 25.503: pivoting about the left main twists the other way from pivoting about the right */
    double twist_l = fixture_moment(fighter_dir, "25.503_pivot_left", 2);
    double twist_r = fixture_moment(fighter_dir, "25.503_pivot_right", 2);
    assert_true(fabs(twist_l) > 1000.0);
    ASSERT_REL(twist_r, -twist_l, 0.01);
    /* 25.507: forward 0.55 V on the braked wheels */
    for (int g = 0; g < 2; g++) {
        const Row *rb = row(rows, n, "25.507_reversed_braking", gears[g]);
        ASSERT_REL(rb->drag / rb->vertical, 0.55, 0.01);
    }
}

/* Spin-up of the HL-20's left main in the three-point level landing at V_L1:
 * I dw/dt = -F_x (R - delta) - M_rr, so over the spin-up (from touchdown to
 * the first free rolling, slip <= 0) the drag impulse about the axle equals
 * the wheel's spin angular momentum plus the rolling-resistance impulse. */
static void test_spin_up_drag_impulse(void **state)
{
    (void)state;
    lgCsv *c = load_csv(hl20_dir, "cases/25.479_level_vl1_landing/timeseries.csv");
    int t = lg_csv_col(c, "t_s"), drag = lg_csv_col(c, "left_main.axle_drag_n");
    int spin = lg_csv_col(c, "left_main.wheel_speed_radps"), slip = lg_csv_col(c, "left_main.slip_ratio");
    int fz = lg_csv_col(c, "left_main.tyre_normal_n"), defl = lg_csv_col(c, "left_main.tyre_deflection_m");
    assert_true(t >= 0 && drag >= 0 && spin >= 0 && slip >= 0 && fz >= 0 && defl >= 0);
    const double I = 3.0, R = 0.38, c_rr = 0.02, V = 85.0; /* models/hl20.cfg; rolling_resistance default */
    int r0 = 0;
    while (r0 < c->nrows && lg_csv_at(c, r0, fz) <= 0.0)
        r0++;
    assert_true(r0 < c->nrows);
    double moment_impulse = 0.0, rolling_impulse = 0.0, drag_impulse = 0.0;
    int r = r0;
    for (; r + 1 < c->nrows && lg_csv_at(c, r, slip) > 0.0; r++) {
        double dt = lg_csv_at(c, r + 1, t) - lg_csv_at(c, r, t);
        double arm = R - lg_csv_at(c, r, defl);
        moment_impulse += -lg_csv_at(c, r, drag) * arm * dt;
        drag_impulse += -lg_csv_at(c, r, drag) * dt;
        rolling_impulse += c_rr * lg_csv_at(c, r, fz) * R * dt;
    }
    double w_end = lg_csv_at(c, r, spin);
    ASSERT_REL(moment_impulse, I * w_end + rolling_impulse, 0.05);
    /* spin-up is complete: the wheel rolls at about V / R; the drag impulse lies
     * between I V / R^2 (lever R) and I V / (R (R - delta_max)) (the loaded lever) */
    ASSERT_REL(w_end, V / R, 0.05);
    double dmax = 0.0;
    for (int k = r0; k <= r; k++)
        dmax = fmax(dmax, lg_csv_at(c, k, defl));
    assert_true(drag_impulse > I * V / (R * R) && drag_impulse < 1.05 * I * V / (R * (R - dmax)));
    lg_csv_free(c);
}

static void test_drops_balance_their_energy(void **state)
{
    (void)state;
    const char *drops[] = {"limit_drop_left_main", "reserve_drop_left_main", "limit_drop_nose", "reserve_drop_nose"};
    for (int m = 0; m < 2; m++)
        for (int i = 0; i < 4; i++) {
            char path[512];
            snprintf(path, sizeof path, "%s/cases/25.723_%s/summary.json", m ? fighter_dir : hl20_dir, drops[i]);
            cJSON *s = lg_json_load(path, NULL);
            assert_non_null(s);
            const cJSON *d = lg_json_path(s, "drop_test");
            assert_non_null(d);
            double in = lg_json_number(d, "input_energy_j", NAN), absorbed = lg_json_number(d, "energy_absorbed_j", NAN);
            ASSERT_REL(absorbed, in, 0.02);
            cJSON_Delete(s);
        }
    /* the HL-20's 12 ft/s reserve drop stays off the oleo's bottom stop; its tyre
     * bottoms on the rim, and the report says so */
    Row rows[400];
    int n = read_rows(hl20_dir, rows, 400);
    (void)row(rows, n, "25.723_reserve_drop_left_main", "left_main");
    char *csv = NULL;
    {
        char path[512];
        snprintf(path, sizeof path, "%s/loads.csv", hl20_dir);
        csv = lg_fs_read(path, 0, NULL, NULL);
    }
    const char *line = strstr(csv, "\n25.723_reserve_drop_left_main,left_main,");
    assert_non_null(line);
    assert_non_null(strstr(line, ",false,false,true,duration,0")); /* collapsed, oleo_bottomed, tyre_bottomed */
    free(csv);
    char path[512];
    snprintf(path, sizeof path, "%s/report.md", hl20_dir);
    char *report = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(strstr(report, "25.723_reserve_drop_left_main: left_main tyre bottomed on the rim"));
    free(report);
}

/* A row's case sets limit loads: no check (the reserve drops, the dynamic
 * crabbed touchdowns), no static case in which a gear folds, no failed run. */
static bool design_row(const Row *rows, int n, const Row *r)
{
    if (strstr(r->case_name, "reserve_drop") || strstr(r->case_name, "drift_landing") || r->exit_status != 0)
        return false;
    for (int i = 0; strcmp(r->kind, "static") == 0 && i < n; i++)
        if (strcmp(rows[i].case_name, r->case_name) == 0 && rows[i].collapsed)
            return false;
    return true;
}

/* The envelope is the largest magnitude over loads.csv's design cases, with its case. */
static void test_envelope_is_the_largest_of_the_cases(void **state)
{
    (void)state;
    static Row rows[400];
    const char *keys[] = {"vertical_n", "drag_n", "side_n", "bearing_n", "side_stay_n", "actuator_n", "lock_n", "oleo_n"};
    for (int m = 0; m < 2; m++) {
        const char *dir = m ? fighter_dir : hl20_dir;
        int n = read_rows(dir, rows, 400);
        cJSON *env = load_envelope(dir);
        const cJSON *gears = lg_json_path(env, "gears");
        const cJSON *g;
        int checked = 0;
        cJSON_ArrayForEach(g, gears) {
            for (int k = 0; k < 8; k++) {
                const cJSON *o = cJSON_GetObjectItemCaseSensitive(g, keys[k]);
                if (!o)
                    continue;
                double best = 0.0;
                const char *best_case = NULL;
                for (int i = 0; i < n; i++) {
                    if (strcmp(rows[i].gear, g->string) != 0 || !design_row(rows, n, &rows[i]))
                        continue;
                    double v = (&rows[i].vertical)[k];
                    if (isfinite(v) && fabs(v) > fabs(best))
                        best = v, best_case = rows[i].case_name;
                }
                ASSERT_REL(lg_json_number(o, "limit", NAN), best, 1e-6);
                assert_non_null(best_case);
                if (fabs(best) > 0.0)
                    assert_string_equal(lg_json_string(o, "case", ""), best_case);
                checked++;
            }
        }
        assert_true(checked >= 15);
        cJSON_Delete(env);
    }
    snprintf(out, sizeof out, "%s/envelope.png", hl20_dir);
    assert_true(lg_fs_exists(out));
}

/* The HL-20's one-gear landing: the left main swings 18 deg out on its
 * 10 kN actuator and slams back onto its knee stop at 0.81 s, a one-step
 * impact whose size follows the step (at half the step it is half again
 * as large or more). By then the other gears have touched down, so the
 * 25.483 case's loads (one gear on the ground) end before it: loads.csv
 * holds none of it. */
static void test_one_step_impacts_are_kept_apart(void **state)
{
    (void)state;
    lgCsv *c = load_csv(hl20_dir, "cases/25.483_left_main/timeseries.csv");
    int col = lg_csv_col(c, "left_main.bearing_force_n");
    assert_true(col >= 0);
    int peak = 0;
    for (int r = 1; r < c->nrows; r++)
        if (lg_csv_at(c, r, col) > lg_csv_at(c, peak, col))
            peak = r;
    double x = lg_csv_at(c, peak, col);
    assert_true(peak > 0 && peak + 1 < c->nrows);
    assert_true(lg_csv_at(c, peak - 1, col) < 0.5 * x && lg_csv_at(c, peak + 1, col) < 0.5 * x);
    static Row rows[400];
    int n = read_rows(hl20_dir, rows, 400);
    const Row *b = row(rows, n, "25.483_left_main", "left_main");
    assert_true(b->bearing < 0.5 * x);
    lg_csv_free(c);
    char dir[128];
    snprintf(dir, sizeof dir, "%s/half_step", tmp);
    assert_int_equal(lgsim("run %s/cases/25.483_left_main/scenario.cfg --set dt_s=0.00025 --quiet --no-plots "
                           "--outputs series --out %s",
                           hl20_dir, dir),
                     0);
    c = load_csv(dir, "timeseries.csv");
    col = lg_csv_col(c, "left_main.bearing_force_n");
    double x_half = 0.0;
    for (int r = 0; r < c->nrows; r++)
        x_half = fmax(x_half, lg_csv_at(c, r, col));
    assert_true(x_half > 1.5 * x);
    lg_csv_free(c);
    char path[512];
    snprintf(path, sizeof path, "%s/report.md", hl20_dir);
    char *report = lg_fs_read(path, 0, NULL, NULL);
    /* the slam comes after the other gears have touched down: outside the one-gear case's window */
    assert_null(strstr(report, "25.483_left_main: left_main bearing_n: a "));
    assert_non_null(strstr(report, "the loads count until another gear touches"));
    free(report);
}

static void test_margins_of_safety(void **state)
{
    (void)state;
    char dir[128];
    snprintf(dir, sizeof dir, "%s/margins", tmp);
    /* the rebound case alone: the nose bearing carries the unsprung 20 g */
    assert_int_equal(lgsim("loads models/hl20.cfg --cases 25.487 --quiet --jobs 1 --out %s "
                           "--set model.gears.nose.allowables.bearing_n=2e5 "
                           "--set model.gears.left_main.allowables.bearing_n=1e4",
                           dir),
                     0);
    char path[512];
    cJSON *env = load_envelope(dir);
    const cJSON *nose = lg_json_path(env, "gears.nose.bearing_n");
    double limit = lg_json_number(nose, "limit", NAN);
    assert_true(limit > 1e4);
    ASSERT_REL(lg_json_number(nose, "margin_limit", NAN), 2e5 / limit - 1.0, 1e-9);
    ASSERT_REL(lg_json_number(nose, "margin_ultimate", NAN), 2e5 / (1.5 * limit) - 1.0, 1e-9);
    assert_false(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(nose, "negative_margin")));
    const cJSON *left = lg_json_path(env, "gears.left_main.bearing_n");
    assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(left, "negative_margin")));
    cJSON_Delete(env);
    snprintf(path, sizeof path, "%s/report.md", dir);
    char *report = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(strstr(report, "**NEGATIVE**"));
    free(report);
}

/* size-actuator against a load case: the case's scenario is written and sized like any other. */
static void test_size_actuator_against_load_cases(void **state)
{
    (void)state;
    char dir[128];
    snprintf(dir, sizeof dir, "%s/size", tmp);
    assert_int_equal(lgsim("size-actuator --model models/hl20.cfg --cases 25.483_left_main --gear left_main "
                           "--range 1000:200000 --tol 5000 --jobs 2 --quiet --out %s",
                           dir),
                     0);
    char path[512];
    snprintf(path, sizeof path, "%s/load_cases/cases/25.483_left_main/scenario.cfg", dir);
    assert_true(lg_fs_exists(path));
    snprintf(path, sizeof path, "%s/sizing.json", dir);
    cJSON *s = lg_json_load(path, NULL);
    assert_non_null(s);
    assert_string_equal(lg_json_string(s, "governing_scenario", ""), "25.483_left_main");
    double f = lg_json_number(s, "force_n", NAN);
    assert_true(f > 10000.0 && f < 200000.0); /* the shipped 10 kN folds it (the loads run's finding) */
    cJSON_Delete(s);
    assert_int_equal(lgsim("size-actuator --cases 25.483 --gear left_main --out %s", dir), 2);
    assert_non_null(strstr(out, "--cases and --model go together"));
    /* a gear name typo is refused before any trial runs */
    snprintf(dir, sizeof dir, "%s/size_typo", tmp);
    assert_int_equal(lgsim("size-actuator scenarios/hl20_one_wheel_10kN.cfg --gear left_mian --range 1000:200000 "
                           "--quiet --out %s",
                           dir),
                     2);
    assert_non_null(strstr(out, "unknown gear 'left_mian'"));
    snprintf(path, sizeof path, "%s/trials", dir);
    assert_false(lg_fs_exists(path));
    /* a static case sized as lgsim loads runs it: the reactions solved again at the loaded contact points
     * (the turn's side loads at the ground line make its vertical reactions depend on the gear's height):
     * the scenario size-actuator runs is the loads run's */
    snprintf(dir, sizeof dir, "%s/size_static", tmp);
    char paths[4][LG_STUDY_PATH_MAX], names[4][128];
    int count = 0;
    lgError err = {{0}};
    lg_study_set_lgsim_path(bin()); /* the cases run in the lgsim binary, not in this test */
    if (lg_loads_case_scenarios("models/fighter.cfg", "25.495_turn_right", NULL, 0, 2, dir, paths, names, 4, &count,
                                &err) != 0)
        fail_msg("%s", err.message);
    assert_int_equal(count, 1);
    char *a = lg_fs_read(paths[0], 0, NULL, NULL);
    snprintf(path, sizeof path, "%s/cases/25.495_turn_right/scenario.cfg", fighter_dir);
    char *b = lg_fs_read(path, 0, NULL, NULL);
    assert_non_null(a);
    assert_non_null(b);
    const char *ra = strstr(a, "reactions"), *rb = strstr(b, "reactions");
    assert_non_null(ra);
    assert_non_null(rb);
    assert_string_equal(ra, rb);
    free(a);
    free(b);
}

static void test_bad_input_runs_no_case(void **state)
{
    (void)state;
    char dir[128];
    snprintf(dir, sizeof dir, "%s/bad", tmp);
    assert_int_equal(lgsim("loads models/hl20.cfg --cases 25.999 --out %s", dir), 2);
    assert_non_null(strstr(out, "--cases: '25.999' names no case"));
    snprintf(out, sizeof out, "%s/loads.csv", dir);
    assert_false(lg_fs_exists(out));
    {   /* the HL-20 without its loads group */
        char *text = lg_fs_read("models/hl20.cfg", 0, NULL, NULL);
        assert_non_null(text);
        char *at = strstr(text, "\nloads = {");
        assert_non_null(at);
        char *end = strchr(at + 1, '\n');
        memmove(at, end, strlen(end) + 1);
        char path[256];
        snprintf(path, sizeof path, "%s/noloads.cfg", tmp);
        FILE *f = fopen(path, "w");
        assert_non_null(f);
        fputs(text, f);
        fclose(f);
        free(text);
        char cp[600]; /* the airframe's mesh, which the model names beside it */
        snprintf(cp, sizeof cp, "cp models/hl20.obj models/hl20.mtl '%s'", tmp);
        assert_int_equal(system(cp), 0);
        assert_int_equal(lgsim("loads %s --out %s", path, dir), 2);
        assert_non_null(strstr(out, "noloads.cfg: no loads group"));
    }
    assert_int_equal(lgsim("loads models/hl20.cfg --weights heavy --out %s", dir), 2);
    assert_non_null(strstr(out, "--weights"));
    assert_int_equal(lgsim("loads models/hl20.cfg --set model.loads.vl2_mps=10 --out %s", dir), 2);
    assert_non_null(strstr(out, "vl2_mps must be >= vl1_mps"));
    assert_int_equal(lgsim("loads models/hl20.cfg --cases list"), 0);
    assert_non_null(strstr(out, "25.483_left_main"));
    assert_non_null(strstr(out, "25.723_reserve_drop_nose"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_side_load_ratios_and_equilibrium),
        cmocka_unit_test(test_towing_loads),
        cmocka_unit_test(test_max_vertical_with_drag),
        cmocka_unit_test(test_pivoting_twist_in_the_torque_link),
        cmocka_unit_test(test_braked_turning_and_reversed_braking_ratios),
        cmocka_unit_test(test_unsymmetrical_braking),
        cmocka_unit_test(test_sudden_braking_nose_reaction),
        cmocka_unit_test(test_steering_torque_and_swivelled_towing),
        cmocka_unit_test(test_spin_up_drag_impulse),
        cmocka_unit_test(test_drops_balance_their_energy),
        cmocka_unit_test(test_envelope_is_the_largest_of_the_cases),
        cmocka_unit_test(test_one_step_impacts_are_kept_apart),
        cmocka_unit_test(test_margins_of_safety),
        cmocka_unit_test(test_size_actuator_against_load_cases),
        cmocka_unit_test(test_bad_input_runs_no_case),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
