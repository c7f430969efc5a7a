/* test_config.c - the config loader: good files, overrides, and every error class.
 *
 * Run from the repository root (fixtures are tests/data/...). Error cases
 * are made by copying a good fixture into a temporary folder with one
 * substring replaced, so each case is one line here and the expected line
 * number is found in the written file rather than hard-coded. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* mkdtemp, rmdir */
#endif

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "model/lg_config.h"

/* cmocka 1.1 has only a float version; newer ones define this */
#ifndef assert_double_equal
#include <math.h>
#define assert_double_equal(a, b, eps) assert_true(fabs((double)(a) - (double)(b)) <= (eps))
#endif

#define TOL 1e-12
#define GOOD_SCENARIO "tests/data/good_scenario.cfg"
#define GOOD_MODEL "tests/data/good_model.cfg"

static char tmpdir[64];
static char tmp_model[128];
static char tmp_scenario[128];

/* ---- helpers ---- */

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)n + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    return text;
}

/* Copies fixture src to dst, replacing the first occurrence of old (which must exist) by new. */
static void write_variant(const char *src, const char *dst, const char *old, const char *new)
{
    char *text = read_text(src);
    FILE *f = fopen(dst, "wb");
    assert_non_null(f);
    if (old) {
        char *at = strstr(text, old);
        assert_non_null(at);
        fwrite(text, 1, (size_t)(at - text), f);
        fputs(new, f);
        fputs(at + strlen(old), f);
    } else {
        fputs(text, f);
    }
    fclose(f);
    free(text);
}

/* Writes the temporary scenario and model, each optionally with one replacement. */
static void make_case(const char *model_old, const char *model_new, const char *scn_old, const char *scn_new)
{
    write_variant(GOOD_MODEL, tmp_model, model_old, model_new);
    write_variant(GOOD_SCENARIO, tmp_scenario, scn_old, scn_new);
}

/* 1-based line of the first occurrence of needle in file path. */
static int line_of(const char *path, const char *needle)
{
    char *text = read_text(path);
    char *at = strstr(text, needle);
    assert_non_null(at);
    int line = 1;
    for (char *p = text; p < at; p++)
        line += *p == '\n';
    free(text);
    return line;
}

/* rc is 2 and the message holds "file:line:" and every given piece. */
static void expect_error(int rc, const lgError *err, const char *file, int line, const char *piece1,
                         const char *piece2)
{
    char where[256];
    if (rc != 2 || (file && !strstr(err->message, file)))
        print_error("message: %s\n", err->message);
    assert_int_equal(rc, 2);
    assert_null(strchr(err->message, '\n'));
    if (file) {
        if (line > 0)
            snprintf(where, sizeof where, "%s:%d: ", file, line);
        else
            snprintf(where, sizeof where, "%s", file);
        if (!strstr(err->message, where))
            print_error("expected '%s' in: %s\n", where, err->message);
        assert_non_null(strstr(err->message, where));
    }
    const char *pieces[2] = {piece1, piece2};
    for (int i = 0; i < 2; i++)
        if (pieces[i] && !strstr(err->message, pieces[i])) {
            print_error("expected '%s' in: %s\n", pieces[i], err->message);
            fail();
        }
}

static int load_tmp(const char *const *sets, int n, lgScenarioDef *sd, lgError *err)
{
    return lg_config_load_scenario(tmp_scenario, sets, n, sd, err);
}

static const lgGearDef *find_gear(const lgModelDef *m, const char *name)
{
    for (int i = 0; i < m->gear_count; i++)
        if (strcmp(m->gears[i].name, name) == 0)
            return &m->gears[i];
    return NULL;
}

static int setup(void **state)
{
    (void)state;
    strcpy(tmpdir, "/tmp/lg_test_config_XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    snprintf(tmp_model, sizeof tmp_model, "%s/good_model.cfg", tmpdir);
    snprintf(tmp_scenario, sizeof tmp_scenario, "%s/scenario.cfg", tmpdir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    remove(tmp_model);
    remove(tmp_scenario);
    return rmdir(tmpdir);
}

/* ---- good files ---- */

static void test_good_scenario(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    int rc = lg_config_load_scenario(GOOD_SCENARIO, NULL, 0, &sd, &err);
    if (rc)
        print_error("%s\n", err.message);
    assert_int_equal(rc, 0);

    assert_string_equal(sd.name, "test_two_wheel");
    assert_string_equal(sd.source_path, GOOD_SCENARIO);
    assert_string_equal(sd.model.source_path, GOOD_MODEL);
    assert_double_equal(sd.duration_s, 3.0, TOL);
    assert_double_equal(sd.dt_s, 0.0005, TOL);
    assert_double_equal(sd.output_interval_s, 0.002, TOL);
    assert_false(sd.stop_on_collapse);
    assert_double_equal(sd.initial.gear_height_m, 0.1, TOL);
    assert_double_equal(sd.initial.speed_mps, 70.0, TOL);
    assert_double_equal(sd.initial.sink_rate_mps, 3.0, TOL);
    assert_double_equal(sd.initial.roll_deg, 5.0, TOL);
    assert_double_equal(sd.initial.pitch_deg, 0.0, TOL);
    assert_double_equal(sd.initial.pitch_rate_dps, -1.5, TOL);
    assert_true(sd.initial.wheels_spinning);
    assert_double_equal(sd.environment.gravity_mps2, 9.81, TOL);
    assert_double_equal(sd.environment.air_density_kgpm3, 1.225, TOL);
    assert_double_equal(sd.environment.surface_friction, 0.6, TOL);
    assert_double_equal(sd.environment.lift_fraction, 0.9, TOL);
    assert_double_equal(sd.environment.lift_reference_speed_mps, 70.0, TOL);
    assert_double_equal(sd.environment.gust_roll_moment_nm, 2.0e4, TOL);
    assert_double_equal(sd.environment.gust_start_s, 0.5, TOL);
    assert_double_equal(sd.environment.gust_duration_s, 0.2, TOL);
    assert_false(sd.drop_test.enabled);

    const lgModelDef *m = &sd.model;
    assert_string_equal(m->name, "test-model");
    assert_double_equal(m->collapse_angle_deg, 45.0, TOL);
    assert_double_equal(m->airframe.mass_kg, 11739.0, TOL);
    assert_double_equal(m->airframe.iyy_kgm2, 60000.0, TOL); /* written as an int */
    assert_double_equal(m->airframe.ixz_kgm2, 150.0, TOL);
    assert_double_equal(m->airframe.drag_area_m2, 1.5, TOL);
    assert_int_equal(m->airframe.contact_point_count, 2);
    assert_string_equal(m->airframe.contact_points[1].name, "belly_right");
    assert_double_equal(m->airframe.contact_points[1].position_m[1], 1.0, TOL); /* a list, mixed int/float */
    assert_double_equal(m->airframe.contact_points[1].position_m[2], 1.2, TOL);

    /* gears keep file order */
    assert_int_equal(m->gear_count, 2);
    const lgGearDef *lm = &m->gears[0], *nose = &m->gears[1];
    assert_string_equal(lm->name, "left_main");
    assert_string_equal(nose->name, "nose");
    assert_string_equal(lm->source_file, GOOD_MODEL);
    assert_int_equal(lm->source_line, line_of(GOOD_MODEL, "left_main = {"));
    assert_int_equal(nose->source_line, line_of(GOOD_MODEL, "nose = {"));

    assert_int_equal(lm->type, lg_gear_four_bar);
    assert_double_equal(lm->hinge_m[0], -0.5, TOL);
    assert_double_equal(lm->fold_direction[1], -1.0, TOL); /* normalised from -2 */
    assert_double_equal(lm->strut.length_m, 1.2, TOL);
    assert_double_equal(lg_link_mass_kg(&lm->strut), 7800.0 * 0.004 * 1.2, 1e-9);
    assert_double_equal(lm->extension_length_m, 0.4, TOL);
    assert_double_equal(lm->extension_mass_kg, 60.0, TOL);
    assert_double_equal(lm->stay_strut_attach_m, 0.8, TOL);
    assert_double_equal(lm->stay_airframe_hinge_m[1], -0.4, TOL);
    assert_double_equal(lm->stay_lower.length_m, 0.7, TOL);
    assert_true(lm->knee_toward_strut_hinge);
    assert_int_equal(lm->actuator_attach, lg_attach_knee);
    assert_double_equal(lm->actuator_force_n, 1.0e5, TOL); /* model_override */
    assert_int_equal(lm->oleo.law, lg_oleo_linear);
    assert_double_equal(lm->oleo.stroke_m, 0.3, TOL);
    assert_double_equal(lm->oleo.stiffness_npm, 180000.0, TOL);
    assert_double_equal(lm->oleo.damping_nspm, 15000.0, TOL); /* model_override */
    assert_double_equal(lm->oleo.seal_friction_n, 200.0, TOL);
    assert_double_equal(lm->oleo.stop_stiffness_npm, 5e7, TOL);
    assert_double_equal(lm->wheel.spin_inertia_kgm2, 1.2, TOL);
    assert_int_equal(lm->tyre.vertical, lg_tyre_linear);
    assert_double_equal(lm->tyre.stiffness_npm, 900000.0, TOL);

    assert_int_equal(nose->type, lg_gear_single_bar);
    assert_int_equal(nose->actuator_attach, lg_attach_strut);
    assert_double_equal(nose->actuator_strut_attach_m, 0.5, TOL);
    assert_double_equal(nose->actuator_force_n, 5000.0, TOL); /* int64 5000L */
    assert_int_equal(nose->oleo.law, lg_oleo_polytropic);
    assert_double_equal(nose->oleo.preload_n, 8000.0, TOL);
    assert_double_equal(nose->oleo.gas_length_m, 0.35, TOL);
    assert_double_equal(nose->oleo.polytropic_index, 1.3, TOL);
    assert_double_equal(nose->oleo.damping_rebound_nspm2, 150000.0, TOL);
    assert_int_equal(nose->tyre.vertical, lg_tyre_pressure);
    assert_double_equal(nose->tyre.pressure_pa, 8.0e5, TOL);
    assert_double_equal(nose->tyre.curve_e, 0.9, TOL);
    assert_double_equal(nose->tyre.curve_b, 10.0, TOL);
}

/* A file with only required keys gets exactly the lg_default_* values. */
static void test_defaults_match_initialisers(void **state)
{
    (void)state;
    static lgScenarioDef sd, ref;
    lgError err;
    int rc = lg_config_load_scenario("tests/data/minimal_scenario.cfg", NULL, 0, &sd, &err);
    if (rc)
        print_error("%s\n", err.message);
    assert_int_equal(rc, 0);
    lg_default_scenario(&ref);

    assert_double_equal(sd.output_interval_s, sd.dt_s, TOL); /* absent: every step */
    assert_true(sd.stop_on_collapse == ref.stop_on_collapse);
    assert_double_equal(sd.environment.gravity_mps2, ref.environment.gravity_mps2, TOL);
    assert_double_equal(sd.environment.air_density_kgpm3, ref.environment.air_density_kgpm3, TOL);
    assert_double_equal(sd.environment.lift_fraction, ref.environment.lift_fraction, TOL);
    assert_double_equal(sd.environment.lift_reference_speed_mps, 0.0, TOL);
    assert_double_equal(sd.environment.gust_duration_s, 0.0, TOL);
    assert_double_equal(sd.initial.roll_deg, 0.0, TOL);
    assert_false(sd.initial.wheels_spinning);
    assert_true(sd.drop_test.enabled);
    assert_string_equal(sd.drop_test.gear, "only");
    assert_double_equal(sd.drop_test.carriage_mass_kg, 500.0, TOL);

    const lgGearDef *g = &sd.model.gears[0];
    const lgGearDef *rg = &ref.model.gears[0];
    assert_int_equal(sd.model.airframe.contact_point_count, 0);
    assert_double_equal(sd.model.airframe.drag_area_m2, 0.0, TOL);
    assert_double_equal(sd.model.airframe.ixz_kgm2, 0.0, TOL);
    assert_true(g->knee_toward_strut_hinge == rg->knee_toward_strut_hinge);
    assert_double_equal(g->oleo.seal_friction_n, rg->oleo.seal_friction_n, TOL);
    assert_double_equal(g->oleo.friction_velocity_mps, rg->oleo.friction_velocity_mps, TOL);
    assert_double_equal(g->oleo.stop_stiffness_npm, rg->oleo.stop_stiffness_npm, TOL);
    assert_double_equal(g->oleo.stop_damping_nspm, rg->oleo.stop_damping_nspm, TOL);
    assert_double_equal(g->tyre.curve_b, rg->tyre.curve_b, TOL);
    assert_double_equal(g->tyre.curve_c, rg->tyre.curve_c, TOL);
    assert_double_equal(g->tyre.curve_e, rg->tyre.curve_e, TOL);
    assert_double_equal(g->tyre.cornering_per_rad, rg->tyre.cornering_per_rad, TOL);
    assert_double_equal(g->tyre.rolling_resistance, rg->tyre.rolling_resistance, TOL);
    assert_double_equal(g->tyre.low_speed_mps, rg->tyre.low_speed_mps, TOL);
    assert_double_equal(g->fold_direction[2], -1.0, TOL);
}

static void test_load_model_alone(void **state)
{
    (void)state;
    static lgModelDef m;
    lgError err;
    assert_int_equal(lg_config_load_model(GOOD_MODEL, &m, &err), 0);
    assert_int_equal(m.gear_count, 2);
    assert_string_equal(m.source_path, GOOD_MODEL);
    assert_double_equal(m.gears[0].actuator_force_n, 10000.0, TOL); /* no override here */

    expect_error(lg_config_load_model("tests/data/nope.cfg", &m, &err), &err, "cannot read tests/data/nope.cfg",
                 0, "No such file", NULL);
}

/* ---- overrides ---- */

static void test_set_overrides(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    const char *sets[] = {
        "model.gears.left_main.oleo.seal_friction_n=500",
        "duration_s=5",
        "model.gears.nose.hinge_m=[3.5, 0, 0.8]",
        "model.gears.nose.fold_direction=0,0,2",
        "initial.wheels_spinning=false",
        "model.gears.left_main.oleo.seal_friction_n=600", /* later wins */
        "model.gears.left_main.actuator.force_n=2e5",     /* beats model_override */
        "model.gears.nose.oleo.law=polytropic",
        "drop_test.gear=nose", /* creates the optional group */
        "drop_test.carriage_mass_kg=100",
        "name=\"renamed\"",
    };
    int rc = lg_config_load_scenario(GOOD_SCENARIO, sets, (int)(sizeof sets / sizeof sets[0]), &sd, &err);
    if (rc)
        print_error("%s\n", err.message);
    assert_int_equal(rc, 0);
    const lgGearDef *lm = find_gear(&sd.model, "left_main"), *nose = find_gear(&sd.model, "nose");
    assert_non_null(lm);
    assert_non_null(nose);
    assert_double_equal(lm->oleo.seal_friction_n, 600.0, TOL);
    assert_double_equal(lm->actuator_force_n, 2e5, TOL);
    assert_double_equal(lm->oleo.damping_nspm, 15000.0, TOL); /* override still applied */
    assert_double_equal(sd.duration_s, 5.0, TOL);
    assert_double_equal(nose->hinge_m[0], 3.5, TOL);
    assert_double_equal(nose->fold_direction[2], 1.0, TOL);
    assert_false(sd.initial.wheels_spinning);
    assert_true(sd.drop_test.enabled);
    assert_string_equal(sd.drop_test.gear, "nose");
    assert_double_equal(sd.drop_test.carriage_mass_kg, 100.0, TOL);
    assert_string_equal(sd.name, "renamed");
}

static void test_set_errors(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    const char *typo[] = {"model.gears.left_main.oleo.strok_m=0.2"};
    assert_int_equal(lg_config_load_scenario(GOOD_SCENARIO, typo, 1, &sd, &err), 2);
    assert_string_equal(err.message, "--set model.gears.left_main.oleo.strok_m=0.2: unknown key 'strok_m' in "
                                     "model.gears.left_main.oleo (did you mean 'stroke_m'?)");

    const char *nan[] = {"model.gears.left_main.oleo.stroke_m=nan"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, nan, 1, &sd, &err), &err,
                 "--set model.gears.left_main.oleo.stroke_m=nan: ", 0, "not a finite number", NULL);
    const char *inf[] = {"duration_s=inf"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, inf, 1, &sd, &err), &err, "--set duration_s=inf: ", 0,
                 "not a finite number", NULL);
    const char *word[] = {"dt_s=fast"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, word, 1, &sd, &err), &err, "--set dt_s=fast: ", 0,
                 "dt_s must be a number", NULL);
    const char *gear[] = {"model.gears.lft_main.oleo.stroke_m=1"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, gear, 1, &sd, &err), &err, "--set ", 0,
                 "unknown gear 'lft_main'", "did you mean 'left_main'?");
    const char *top[] = {"duraton_s=3"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, top, 1, &sd, &err), &err, "--set duraton_s=3: ", 0,
                 "unknown key 'duraton_s' (did you mean 'duration_s'?)", NULL);
    const char *range[] = {"duration_s=-1"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, range, 1, &sd, &err), &err, "--set duration_s=-1: ", 0,
                 "duration_s must be > 0 (got -1)", NULL);
    const char *noeq[] = {"duration_s"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, noeq, 1, &sd, &err), &err, "--set duration_s: ", 0,
                 "PATH=VALUE", NULL);
    const char *grp[] = {"model.gears.left_main.oleo=1"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, grp, 1, &sd, &err), &err, "--set ", 0, "is a group", NULL);
    const char *vec[] = {"model.gears.nose.hinge_m=1,2"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, vec, 1, &sd, &err), &err, "--set ", 0, "3 finite numbers",
                 NULL);
    const char *en[] = {"model.gears.nose.oleo.law=poly"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, en, 1, &sd, &err), &err,
                 "--set model.gears.nose.oleo.law=poly: ", 0,
                 "gears.nose.oleo.law must be one of linear, polytropic (got \"poly\")", NULL);
    /* a group created by --set still needs its required keys */
    const char *partial[] = {"drop_test.gear=nose"};
    expect_error(lg_config_load_scenario(GOOD_SCENARIO, partial, 1, &sd, &err), &err, "--set drop_test.gear=nose: ",
                 0, "missing required key 'carriage_mass_kg' (kg)", NULL);
}

static void test_model_override_errors(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case(NULL, NULL, "force_n = 1.0e5;", "forse_n = 1.0e5;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "forse_n"),
                 "unknown key 'forse_n' in gears.left_main.actuator", "did you mean 'force_n'?");
    make_case(NULL, NULL, "force_n = 1.0e5;", "force_n = -1.0;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "force_n"),
                 "gears.left_main.actuator.force_n must be >= 0 (got -1)", NULL);
    make_case(NULL, NULL, "    left_main = {", "    left_mian = {");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "left_mian"),
                 "unknown gear 'left_mian'", "did you mean 'left_main'?");
}

/* ---- file errors ---- */

static void test_syntax_error(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    expect_error(lg_config_load_scenario("tests/data/syntax_error.cfg", NULL, 0, &sd, &err), &err,
                 "tests/data/syntax_error.cfg:4: ", 0, "syntax error", NULL);
    /* a syntax error in the model names the model file */
    make_case("stroke_m = 0.3;", "stroke_m = = 0.3;", NULL, NULL);
    char where[160];
    snprintf(where, sizeof where, "%s:", tmp_model);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, where, 0, "syntax error", NULL);
}

static void test_missing_files(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    expect_error(lg_config_load_scenario("tests/data/nope.cfg", NULL, 0, &sd, &err), &err,
                 "cannot read tests/data/nope.cfg: No such file or directory", 0, NULL, NULL);
    expect_error(lg_config_load_scenario("tests/data/missing_model.cfg", NULL, 0, &sd, &err), &err,
                 "tests/data/missing_model.cfg", 2, "cannot read model file tests/data/does_not_exist.cfg",
                 "No such file");
}

static void test_missing_required(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case("      stroke_m = 0.3;\n", "", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "    oleo = {"),
                 "gears.left_main.oleo: missing required key 'stroke_m' (m)", NULL);
    make_case(NULL, NULL, "dt_s = 0.0005;\n", "");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, 1, "missing required key 'dt_s' (s)", NULL);
    /* law-specific key missing */
    make_case("      preload_n = 8000.0;\n", "", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "law = \"polytropic\"") - 1,
                 "gears.nose.oleo: missing required key 'preload_n' (N)", "law = polytropic");
    /* the side stay of a four-bar */
    make_case("    side_stay = {", "    side_stayy = {", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "side_stayy"),
                 "unknown key 'side_stayy' in gears.left_main", "did you mean 'side_stay'?");
    /* gust: all three keys once the group is there */
    make_case(NULL, NULL, "start_s = 0.5; ", "");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "gust = {"),
                 "environment.gust: missing required key 'start_s' (s)", NULL);
}

static void test_wrong_type(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case("stroke_m = 0.3;", "stroke_m = \"abc\";", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "\"abc\""),
                 "gears.left_main.oleo.stroke_m must be a number (got string \"abc\")", NULL);
    make_case("hinge_m = [-0.5, -1.2, 0.8];", "hinge_m = [-0.5, -1.2];", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "hinge_m = [-0.5, -1.2]"),
                 "gears.left_main.hinge_m must be a vector of 3 numbers", NULL);
    make_case(NULL, NULL, "stop_on_collapse = false;", "stop_on_collapse = 0;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "stop_on_collapse"),
                 "stop_on_collapse must be true or false (got number 0)", NULL);
    make_case("fold_direction = [0.0, -2.0, 0.0];", "fold_direction = [0.0, 0.0, 0.0];", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "fold_direction"),
                 "gears.left_main.fold_direction must not be the zero vector", NULL);
}

static void test_out_of_range(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case("stroke_m = 0.3;", "stroke_m = -0.3;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "stroke_m = -0.3"),
                 "gears.left_main.oleo.stroke_m must be > 0 (got -0.3)", NULL);
    make_case("mass_kg = 11739.0;", "mass_kg = -11739;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "-11739"),
                 "airframe.mass_kg must be > 0 (got -11739)", NULL);
    make_case(NULL, NULL, "friction = 0.6;", "friction = -0.1;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "friction"),
                 "environment.surface.friction must be >= 0 (got -0.1)", NULL);
    make_case("collapse_angle_deg = 45.0;", "collapse_angle_deg = 180;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "collapse_angle_deg"),
                 "collapse_angle_deg must be > 0 and < 180 (got 180)", NULL);
    make_case("polytropic_index = 1.3;", "polytropic_index = 1.8;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "polytropic_index"),
                 "gears.nose.oleo.polytropic_index must be >= 1 and <= 1.67 (got 1.8)", NULL);
    make_case(NULL, NULL, "roll_deg = 5.0;", "roll_deg = -95;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "roll_deg"),
                 "initial.roll_deg must be > -90 and < 90 (got -95)", NULL);
    /* not finite: libconfig reads 1e999 as inf */
    make_case("radius_m = 0.35;", "radius_m = 1e999;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "1e999"),
                 "gears.left_main.tyre.radius_m is not a finite number", NULL);
    make_case(NULL, NULL, "dt_s = 0.0005;", "dt_s = 3.0;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "dt_s"),
                 "dt_s must be < duration_s = 3 (got 3)", NULL);
    make_case(NULL, NULL, "output_interval_s = 0.002;", "output_interval_s = 0.0001;");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "output_interval_s"),
                 "output_interval_s must be >= dt_s = 0.0005 (got 0.0001)", NULL);
    make_case("strut_attach_m = 0.5;", "strut_attach_m = 1.5;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "strut_attach_m = 1.5"),
                 "gears.nose.actuator.strut_attach_m must be <= strut.length_m = 1 (got 1.5)", NULL);
}

static void test_unknown_key_typo(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case(NULL, NULL, "duration_s = 3.0;", "duraton_s = 3.0;");
    char want[300];
    snprintf(want, sizeof want, "%s:%d: unknown key 'duraton_s' (did you mean 'duration_s'?)", tmp_scenario,
             line_of(tmp_scenario, "duraton_s"));
    assert_int_equal(load_tmp(NULL, 0, &sd, &err), 2);
    assert_string_equal(err.message, want);
    make_case("seal_friction_n = 200.0;", "seal_frcition_n = 200.0;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "seal_frcition_n"),
                 "unknown key 'seal_frcition_n' in gears.left_main.oleo", "(did you mean 'seal_friction_n'?)");
    /* nothing close: no suggestion */
    make_case(NULL, NULL, "stop_on_collapse = false;", "colour = \"red\";");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "colour"),
                 "unknown key 'colour'", NULL);
    assert_null(strstr(err.message, "did you mean"));
}

static void test_enums_and_laws(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case("law = \"polytropic\";", "law = \"poly\";", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "\"poly\""),
                 "gears.nose.oleo.law must be one of linear, polytropic (got \"poly\")", NULL);
    make_case("preload_n = 8000.0;", "preload_n = 8000.0; stiffness_npm = 1e5;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "stiffness_npm = 1e5"),
                 "gears.nose.oleo.stiffness_npm is only used by law = linear", NULL);
    make_case("gas_length_m = 0.35;", "gas_length_m = 0.2;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "gas_length_m"),
                 "gears.nose.oleo: bottom-out stop (stroke_m = 0.25) lies beyond the gas column gas_length_m = 0.2",
                 NULL);
    make_case("type = \"four_bar\";", "type = \"single_bar\";", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "side_stay = {"),
                 "gears.left_main.side_stay is only used by type = four_bar (type is single_bar)", NULL);
    make_case("attach = \"strut\";", "attach = \"knee\";", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "attach = \"knee\"; airframe_point_m = [2.5"),
                 "gears.nose.actuator.strut_attach_m is only used by attach = strut", NULL);
    make_case("strut_attach_m = 0.5; ", "", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, 0,
                 "gears.nose.actuator: missing required key 'strut_attach_m' (m) (needed by attach = strut)", NULL);
    make_case("pressure_pa = 8.0e5;", "stiffness_npm = 8.0e5;", NULL, NULL);
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_model, line_of(tmp_model, "stiffness_npm = 8.0e5"),
                 "gears.nose.tyre.stiffness_npm is only used by vertical = linear (vertical is pressure)", NULL);
}

static void test_drop_test_gear(void **state)
{
    (void)state;
    static lgScenarioDef sd;
    lgError err;
    make_case(NULL, NULL, "stop_on_collapse = false;", "drop_test = { gear = \"nos\"; carriage_mass_kg = 1; };");
    expect_error(load_tmp(NULL, 0, &sd, &err), &err, tmp_scenario, line_of(tmp_scenario, "drop_test"),
                 "drop_test.gear 'nos' is not a gear of model", "did you mean 'nose'?");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_scenario),
        cmocka_unit_test(test_defaults_match_initialisers),
        cmocka_unit_test(test_load_model_alone),
        cmocka_unit_test(test_set_overrides),
        cmocka_unit_test(test_set_errors),
        cmocka_unit_test(test_model_override_errors),
        cmocka_unit_test(test_syntax_error),
        cmocka_unit_test(test_missing_files),
        cmocka_unit_test(test_missing_required),
        cmocka_unit_test(test_wrong_type),
        cmocka_unit_test(test_out_of_range),
        cmocka_unit_test(test_unknown_key_typo),
        cmocka_unit_test(test_enums_and_laws),
        cmocka_unit_test(test_drop_test_gear),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
