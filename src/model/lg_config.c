/* lg_config.c - scenario and model files (libconfig) -> definition structs.
 *
 * How it works:
 *  1. the scenario file is read; scenario-tree --set overrides are written into
 *     its libconfig tree; the tree is validated against the scenario schema;
 *  2. the model file is read; the scenario's `model_override` group is merged
 *     into the model tree (groups merge, everything else replaces); model
 *     --set overrides are written into it; the tree is validated.
 * Settings created by a merge or a --set carry an lgOrigin in their libconfig
 * hook, so every message names where the offending value really came from.
 *
 * Each group has a schema table (lgKey rows, types in model/lg_schema.h):
 * name, kind, required or not, unit, default, range, offset into the struct,
 * for law-specific keys the enum key and value under which the key is used,
 * and the key's one-line meaning. The tables are the only place these facts
 * are written: the lg_default_* initialisers apply their defaults and
 * lg_schema.c prints the reference (docs/reference/) from them. One generic
 * walker reads any group with its table; a few small check functions hold
 * the rules that relate two keys (each named in its key's `rule` text). */
#include "model/lg_config.h"
#include "model/lg_commands.h"
#include "model/lg_schema.h"
#include "base/lg_file.h"
#include "base/lg_words.h"

#include <ctype.h>
#include <errno.h>
#include <libconfig.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Enum fields are read and written through int pointers. */
_Static_assert(sizeof(lgOleoLaw) == sizeof(int), "enum size");
_Static_assert(sizeof(lgTyreVertical) == sizeof(int), "enum size");
_Static_assert(sizeof(lgGearType) == sizeof(int), "enum size");
_Static_assert(sizeof(lgActuatorAttach) == sizeof(int), "enum size");
_Static_assert(sizeof(lgActuatorLaw) == sizeof(int), "enum size");
_Static_assert(sizeof(lgGearCommandKind) == sizeof(int), "enum size");
_Static_assert(sizeof(lgSteeringMode) == sizeof(int), "enum size");
_Static_assert(sizeof(lgObstacleShape) == sizeof(int), "enum size");

#define LG_MSG_MAX 768
/* The largest model or scenario file (or include) read: libconfig reads a
 * long line in time quadratic in its length, and no real file is near this. */
#define LG_CONFIG_FILE_MAX (4 << 20)

/* ------------------------------------------------------------------ */
/* Loader context and origins                                          */

/* Where a value came from when libconfig's own file/line do not say it:
 * a copy from model_override (file/line of the copied setting) or a --set. */
typedef struct lgOrigin {
    struct lgOrigin *next;
    const char *file; /* owned by the scenario config_t, alive while loading */
    int line;
    const char *set;  /* the caller's "PATH=VALUE" string, or NULL */
} lgOrigin;

/* A tree read from text in memory (lg_config_load_scenario_text): libconfig
 * records no file for its settings, so messages name its label instead. */
typedef struct lgTextTree {
    const config_t *cfg;
    const char *label; /* LG_MODEL_TEXT_ORIGIN or LG_SCENARIO_TEXT_ORIGIN */
} lgTextTree;

typedef struct lgCtx {
    lgError *err;
    const char *file; /* file of the tree being handled, for settings without one (the root) */
    lgOrigin *origins;
    int oom;
    lgTextTree texts[2];
    int text_count;
} lgCtx;

/* The file a setting was read from: libconfig's record of it, the label of
 * a tree read from text, else the file of the tree being handled. */
static const char *lg_source_file(const lgCtx *c, const config_setting_t *s)
{
    if (s && config_setting_source_file(s))
        return config_setting_source_file(s);
    for (int i = 0; s && i < c->text_count; i++)
        if (s->config == c->texts[i].cfg)
            return c->texts[i].label;
    return c->file;
}

static lgOrigin *lg_new_origin(lgCtx *c, const char *file, int line, const char *set)
{
    lgOrigin *o = malloc(sizeof *o);
    if (!o) {
        c->oom = 1;
        return NULL;
    }
    o->file = file;
    o->line = line;
    o->set = set;
    o->next = c->origins;
    c->origins = o;
    return o;
}

static void lg_free_origins(lgCtx *c)
{
    while (c->origins) {
        lgOrigin *next = c->origins->next;
        free(c->origins);
        c->origins = next;
    }
}

/* "FILE:LINE" or "--set PATH=VALUE" for a setting. */
static void lg_origin_text(const lgCtx *c, const config_setting_t *s, char *buf, size_t n)
{
    const lgOrigin *o = s ? s->hook : NULL;
    if (o && o->set) {
        snprintf(buf, n, "--set %.100s%s", o->set, strlen(o->set) > 100 ? "..." : ""); /* the token, not a novel */
    } else if (o) {
        snprintf(buf, n, "%s:%d", o->file, o->line > 0 ? o->line : 1);
    } else {
        const char *file = lg_source_file(c, s);
        int line = s ? (int)config_setting_source_line(s) : 0;
        snprintf(buf, n, "%s:%d", file, line > 0 ? line : 1);
    }
}

static void lg_origin_of(const lgCtx *c, const config_setting_t *s, const char **file, int *line)
{
    const lgOrigin *o = s->hook;
    if (o && !o->set) {
        *file = o->file;
        *line = o->line;
    } else {
        *file = lg_source_file(c, s);
        *line = (int)config_setting_source_line(s);
    }
}

/* Writes "PREFIX: message" and returns 2 (the loader's exit code). */
static int lg_fail_prefix(lgCtx *c, const char *prefix, const char *fmt, va_list ap)
{
    char msg[LG_MSG_MAX];
    vsnprintf(msg, sizeof msg, fmt, ap);
    size_t n = sizeof c->err->message;
    int len = prefix ? snprintf(c->err->message, n, "%s: %s", prefix, msg) : snprintf(c->err->message, n, "%s", msg);
    if (len >= (int)n) /* mark a cut message rather than end it mid-word silently */
        memcpy(c->err->message + n - 4, "...", 4);
    return 2;
}

static int lg_fail(lgCtx *c, const config_setting_t *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int lg_fail(lgCtx *c, const config_setting_t *at, const char *fmt, ...)
{
    char where[LG_PATH_MAX + 64];
    lg_origin_text(c, at, where, sizeof where);
    va_list ap;
    va_start(ap, fmt);
    int rc = lg_fail_prefix(c, where, fmt, ap);
    va_end(ap);
    return rc;
}

/* For errors that have no setting: a file that cannot be read, a bad --set. */
static int lg_fail_text(lgCtx *c, const char *prefix, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int lg_fail_text(lgCtx *c, const char *prefix, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = lg_fail_prefix(c, prefix, fmt, ap);
    va_end(ap);
    return rc;
}

/* ------------------------------------------------------------------ */
/* Small helpers                                                       */

/* Shortest "%g" that reads back to the same double. */
static const char *lg_fmt_num(double v, char *buf, size_t n)
{
    return lg_schema_num(v, buf, n);
}

static void lg_join(char *dst, size_t n, const char *base, const char *name)
{
    /* "base.name", cut to fit (paths are far shorter than LG_PATH_MAX in practice) */
    size_t at = strlen(base), len = strlen(name);
    if (at > n - 1)
        at = n - 1;
    memcpy(dst, base, at);
    if (at && at < n - 1)
        dst[at++] = '.';
    if (len > n - 1 - at)
        len = n - 1 - at;
    memcpy(dst + at, name, len);
    dst[at + len] = '\0';
}

/* What a setting is, for "must be a number (got ...)". */
static const char *lg_describe(const config_setting_t *s, char *buf, size_t n)
{
    char num[32];
    switch (config_setting_type(s)) {
    case CONFIG_TYPE_INT: snprintf(buf, n, "number %d", config_setting_get_int(s)); break;
    case CONFIG_TYPE_INT64: snprintf(buf, n, "number %lld", config_setting_get_int64(s)); break;
    case CONFIG_TYPE_FLOAT:
        snprintf(buf, n, "number %s", lg_fmt_num(config_setting_get_float(s), num, sizeof num));
        break;
    case CONFIG_TYPE_STRING: snprintf(buf, n, "string \"%.60s\"", config_setting_get_string(s)); break;
    case CONFIG_TYPE_BOOL: snprintf(buf, n, "%s", config_setting_get_bool(s) ? "true" : "false"); break;
    case CONFIG_TYPE_GROUP: snprintf(buf, n, "a group"); break;
    case CONFIG_TYPE_ARRAY: snprintf(buf, n, "an array of %d", config_setting_length(s)); break;
    case CONFIG_TYPE_LIST: snprintf(buf, n, "a list of %d", config_setting_length(s)); break;
    default: snprintf(buf, n, "nothing"); break;
    }
    return buf;
}

/* " (did you mean 'x'?)" for the nearest candidate, or "" when none is close:
 * at most half the word, 2 edits under 6 letters and 3 above, so short words do not match everything;
 * failing that, a candidate that is the word plus a "_..." suffix. */
static const char *lg_suggest(const char *word, const char *const *cands, size_t n, char *buf, size_t bn)
{
    size_t wlen = strlen(word);
    int limit = (int)(wlen + 1) / 2;
    if (limit > (wlen < 6 ? 2 : 3))
        limit = wlen < 6 ? 2 : 3; /* "naem" is "name", "angle" is not */
    const char *best = NULL;
    int best_d = limit + 1;
    for (size_t i = 0; i < n; i++) {
        int d = lg_edit_distance(word, cands[i]);
        if (d < best_d) {
            best_d = d;
            best = cands[i];
        }
    }
    /* none close: the word may lack a unit suffix ("angle" for "angle_deg", "arresting" for "arresting_gear") */
    size_t wl = strlen(word);
    for (size_t i = 0; !best && wl >= 4 && i < n; i++)
        if (strncmp(cands[i], word, wl) == 0 && cands[i][wl] == '_')
            best = cands[i];
    if (best)
        snprintf(buf, bn, " (did you mean '%s'?)", best);
    else
        buf[0] = '\0';
    return buf;
}

/* Names of a group's children (gear names), for suggestions. */
static size_t lg_child_names(const config_setting_t *grp, const char **names, size_t max)
{
    size_t n = 0;
    int len = grp ? config_setting_length(grp) : 0;
    for (int i = 0; i < len && n < max; i++) {
        const char *name = config_setting_name(config_setting_get_elem(grp, (unsigned)i));
        if (name)
            names[n++] = name;
    }
    return n;
}

/* ------------------------------------------------------------------ */
/* Schema (the types are in model/lg_schema.h)                         */


/* --- cross-key checks (the keys of the group were read already) --- */

static config_setting_t *lg_member(config_setting_t *grp, const char *name)
{
    return grp ? config_setting_get_member(grp, name) : NULL;
}

static int lg_check_within_strut(lgCtx *c, config_setting_t *grp, const char *path, const char *key,
                                 double value, const lgGearDef *g)
{
    char a[32], b[32];
    if (value <= g->strut.length_m)
        return 0;
    return lg_fail(c, lg_member(grp, key), "%s.%s must be <= strut.length_m = %s (got %s)", path, key,
                   lg_fmt_num(g->strut.length_m, a, sizeof a), lg_fmt_num(value, b, sizeof b));
}

static int lg_check_side_stay(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgGearDef *g = obj;
    return lg_check_within_strut(c, grp, path, "strut_attach_m", g->stay_strut_attach_m, g);
}

static config_setting_t *lg_member_or_group(config_setting_t *grp, const char *name);

/* a < b for two keys of a group: "PATH.KEY_A must be < KEY_B = x (got y)" */
static int lg_check_less(lgCtx *c, config_setting_t *grp, const char *path, const char *key_a, double a,
                         const char *key_b, double b, const char *blame)
{
    char x[32], y[32];
    if (a < b)
        return 0;
    if (strcmp(blame, key_a) == 0)
        return lg_fail(c, lg_member_or_group(grp, key_a), "%s.%s must be < %s = %s (got %s)", path, key_a, key_b,
                       lg_fmt_num(b, x, sizeof x), lg_fmt_num(a, y, sizeof y));
    return lg_fail(c, lg_member_or_group(grp, key_b), "%s.%s must be > %s = %s (got %s)", path, key_b, key_a,
                   lg_fmt_num(a, x, sizeof x), lg_fmt_num(b, y, sizeof y));
}

static int lg_check_actuator(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgGearDef *g = obj;
    const lgJackDef *j = &g->jack;
    int rc;
    if (g->actuator_attach == lg_attach_knee && g->type != lg_gear_four_bar)
        return lg_fail(c, lg_member(grp, "attach"),
                       "%s.attach = knee needs a side stay (type = four_bar); this gear is %s", path,
                       lg_gear_types[g->type]);
    if (g->actuator_attach == lg_attach_strut &&
        (rc = lg_check_within_strut(c, grp, path, "strut_attach_m", g->actuator_strut_attach_m, g)))
        return rc;
    if (g->actuator_law != lg_actuator_hydraulic)
        return 0;
    if ((rc = lg_check_less(c, grp, path, "rod_area_m2", j->rod_area_m2, "piston_area_m2", j->piston_area_m2,
                            "rod_area_m2")) ||
        (rc = lg_check_less(c, grp, path, "return_pressure_pa", j->return_pressure_pa, "supply_pressure_pa",
                            j->supply_pressure_pa, "return_pressure_pa")) ||
        (rc = lg_check_less(c, grp, path, "supply_pressure_pa", j->supply_pressure_pa, "relief_pressure_pa",
                            j->relief_pressure_pa, "relief_pressure_pa")))
        return rc;
    if (j->cushion_length_m > 0.0) {
        char x[32];
        if ((rc = lg_check_less(c, grp, path, "cushion_length_m", j->cushion_length_m, "stroke_m", j->stroke_m,
                                "cushion_length_m")))
            return rc;
        if (!(j->cushion_area_m2 > 0.0))
            return lg_fail(c, lg_member_or_group(grp, "cushion_area_m2"),
                           "%s.cushion_area_m2 must be > 0 when cushion_length_m > 0 (got %s)", path,
                           lg_fmt_num(j->cushion_area_m2, x, sizeof x));
        if ((rc = lg_check_less(c, grp, path, "cushion_area_m2", j->cushion_area_m2, "port_area_m2", j->port_area_m2,
                                "cushion_area_m2")))
            return rc;
    }
    return 0;
}

static int lg_check_lock(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgGearDef *)obj)->lock_present = true; /* the group's presence fits the lock */
    return 0;
}

static int lg_check_oleo(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgOleoDef *o = obj;
    char a[32], b[32];
    if (o->law == lg_oleo_polytropic && o->gas_length_m <= o->stroke_m)
        return lg_fail(c, lg_member(grp, "gas_length_m"),
                       "%s: bottom-out stop (stroke_m = %s) lies beyond the gas column gas_length_m = %s", path,
                       lg_fmt_num(o->stroke_m, a, sizeof a), lg_fmt_num(o->gas_length_m, b, sizeof b));
    return 0;
}

static int lg_check_scenario(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgScenarioDef *sd = obj;
    char a[32], b[32];
    (void)path;
    /* the name becomes the default output folder out/<name>/ */
    for (const char *q = sd->name; *q; q++)
        if (!(isalnum((unsigned char)*q) || *q == '_' || *q == '-' || *q == '.') || strcmp(sd->name, "..") == 0 ||
            strcmp(sd->name, ".") == 0)
            return lg_fail(c, lg_member(grp, "name"),
                           "name may hold only letters, digits, '_', '-' and '.' (it names the output folder; got \"%s\")",
                           sd->name);
    if (sd->dt_s >= sd->duration_s)
        return lg_fail(c, lg_member(grp, "dt_s"), "dt_s must be < duration_s = %s (got %s)",
                       lg_fmt_num(sd->duration_s, a, sizeof a), lg_fmt_num(sd->dt_s, b, sizeof b));
    double steps = ceil(sd->duration_s / sd->dt_s);
    if (steps > (double)sd->max_steps) {
        char n[32], m[32];
        snprintf(n, sizeof n, "%.3g", steps);
        snprintf(m, sizeof m, "%d", sd->max_steps);
        return lg_fail(c, lg_member(grp, "dt_s"),
                       "duration_s / dt_s asks for %s steps, more than max_steps = %s (set max_steps to run it)", n, m);
    }
    if (!lg_member(grp, "output_interval_s"))
        sd->output_interval_s = sd->dt_s; /* absent: one sample per step */
    else if (sd->output_interval_s < sd->dt_s)
        return lg_fail(c, lg_member(grp, "output_interval_s"), "output_interval_s must be >= dt_s = %s (got %s)",
                       lg_fmt_num(sd->dt_s, a, sizeof a), lg_fmt_num(sd->output_interval_s, b, sizeof b));
    for (int i = 1; i < sd->gear_command_count; i++)
        if (sd->gear_commands[i].t_s < sd->gear_commands[i - 1].t_s) {
            config_setting_t *list = lg_member(grp, "gear_commands");
            config_setting_t *e = list ? config_setting_get_elem(list, (unsigned)i) : NULL;
            return lg_fail(c, e ? e : grp, "gear_commands[%d].t_s must be >= %s, the previous command's (got %s)", i,
                           lg_fmt_num(sd->gear_commands[i - 1].t_s, a, sizeof a),
                           lg_fmt_num(sd->gear_commands[i].t_s, b, sizeof b));
        }
    for (int i = 1; i < sd->command_count; i++)
        if (sd->commands[i].t_s < sd->commands[i - 1].t_s) {
            config_setting_t *list = lg_member(grp, "commands");
            config_setting_t *e = list ? config_setting_get_elem(list, (unsigned)i) : NULL;
            return lg_fail(c, e ? lg_member_or_group(e, "t_s") : grp,
                           "commands[%d].t_s must be >= %s, the previous command's (got %s)", i,
                           lg_fmt_num(sd->commands[i - 1].t_s, a, sizeof a), lg_fmt_num(sd->commands[i].t_s, b, sizeof b));
        }
    for (int i = 0; i < sd->obstacle_count; i++) /* unnamed: "obstacle<i>", i as in obstacles[i] */
        if (!sd->obstacles[i].name[0])
            snprintf(sd->obstacles[i].name, sizeof sd->obstacles[i].name, "obstacle%d", i);
    return 0;
}

static int lg_check_drop_test(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgDropTestDef *)obj)->enabled = true; /* the group's presence turns the rig on */
    return 0;
}

static int lg_check_rolling_road(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgRollingRoadDef *)obj)->enabled = true; /* the group's presence turns the rig on */
    return 0;
}

/* Presence of the group turns the part on (brake, hook, arresting gear). */
static int lg_check_brake(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgBrakeDef *)obj)->present = true;
    return 0;
}

static int lg_check_aero(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgAeroDef *)obj)->lift_scale = 1.0; /* the data's own until the simulation scales it */
    return 0;
}

/* An aero group gives the drag itself: a drag area besides would count it twice. */
static int lg_check_airframe(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgAirframeDef *af = obj;
    af->source_line = config_setting_source_line(grp);
    af->aero_present = lg_member(grp, "aero") != NULL;
    if (af->aero_present && lg_member(grp, "drag_area_m2"))
        return lg_fail(c, lg_member(grp, "drag_area_m2"),
                       "%s%sdrag_area_m2 and aero both give the drag (aero's drag_0 and drag_lift2); keep one",
                       path, path[0] ? "." : "");
    return 0;
}

/* A rigid body's inertia tensor (here with the one product Ixz of a
 * symmetric airframe) is positive definite and its principal moments obey
 * the triangle inequalities (each at most the sum of the other two). */
static int lg_check_inertia(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgAirframeDef *af = obj;
    double a = af->ixx_kgm2, b = af->ixz_kgm2, d = af->izz_kgm2;
    double mid = 0.5 * (a + d), half = sqrt(0.25 * (a - d) * (a - d) + b * b);
    double principal[3] = {mid + half, af->iyy_kgm2, mid - half};
    char p0[32], p1[32], p2[32];
    config_setting_t *at = lg_member_or_group(grp, lg_member(grp, "ixz_kgm2") ? "ixz_kgm2" : "ixx_kgm2");
    if (!(principal[2] > 0.0))
        return lg_fail(c, at, "%s is not positive definite: Ixx Izz - Ixz^2 = %s kg^2 m^4 must be > 0", path,
                       lg_fmt_num(a * d - b * b, p0, sizeof p0));
    for (int i = 0; i < 3; i++) {
        double others = principal[(i + 1) % 3] + principal[(i + 2) % 3];
        if (principal[i] > others * (1.0 + 1e-12))
            return lg_fail(c, at,
                           "%s principal moments %s, %s, %s kg m^2 break the triangle inequality (no rigid "
                           "body has one moment above the sum of the other two)",
                           path, lg_fmt_num(principal[0], p0, sizeof p0), lg_fmt_num(principal[1], p1, sizeof p1),
                           lg_fmt_num(principal[2], p2, sizeof p2));
    }
    return 0;
}

/* A deck sinusoid's period: 0 (a constant offset) or a ship's motion, not
 * a vibration the step cannot resolve (1e-300 s made the deck speed NaN). */
static int lg_check_sinusoid(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgSinusoidDef *sd = obj;
    char got[32];
    if (sd->period_s > 0.0 && sd->period_s < 0.1)
        return lg_fail(c, lg_member_or_group(grp, "period_s"),
                       "%s.period_s must be 0 (a constant) or at least 0.1 s, a ship's motion (got %s)", path,
                       lg_fmt_num(sd->period_s, got, sizeof got));
    return 0;
}

static int lg_check_hook(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgHookDef *)obj)->present = true;
    return 0;
}

static int lg_resolve_path(lgCtx *c, const char *scenario_path, const config_setting_t *s, const char *what,
                           char *out);
static int lg_unreadable(const char *path);

/* The airframe's drawing: a mesh file (resolved from the file that names
 * it) or a parametric body, whose fuselage is then needed. */
static int lg_check_shape(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgAirframeShapeDef *sh = obj;
    sh->present = true;
    sh->fuselage_present = lg_member(grp, "fuselage") != NULL;
    config_setting_t *mesh = lg_member(grp, "mesh_file");
    static const char *const parts[] = {"fuselage", "wing", "horizontal_tail", "vertical_tail"};
    if (mesh) {
        for (int i = 0; i < 4; i++)
            if (lg_member(grp, parts[i]))
                return lg_fail(c, lg_member(grp, parts[i]),
                               "%s: give either mesh_file or the parametric body, not both (%s.%s is given too)",
                               path, path, parts[i]);
        char kp[LG_PATH_MAX];
        lg_join(kp, sizeof kp, path, "mesh_file");
        const char *from = lg_source_file(c, mesh);
        for (int i = 0; i < c->text_count; i++)
            if (from == c->texts[i].label) {
                /* text in memory has no folder: the name stands as given (from the working directory when
                 * frames are drawn), and the drawing is not the run's concern */
                snprintf(sh->mesh_path, sizeof sh->mesh_path, "%s", config_setting_get_string(mesh));
                return 0;
            }
        int rc = lg_resolve_path(c, from, mesh, kp, sh->mesh_path);
        if (rc)
            return rc;
        int e = lg_unreadable(sh->mesh_path);
        if (e)
            return lg_fail(c, mesh, "cannot read %s %s: %s", kp, sh->mesh_path, lg_file_error_text(e));
        return 0;
    }
    sh->mesh_path[0] = 0;
    if (!sh->fuselage_present)
        return lg_fail(c, grp, "%s: needs mesh_file or a fuselage group (the parametric body)", path);
    return 0;
}

static int lg_check_surface_shape(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgLiftingSurfaceShapeDef *ls = obj;
    ls->present = true;
    if (ls->count == 0)
        ls->count = 1; /* a wing or tail: one surface across the centreline */
    if (ls->count == 2 && !(ls->y_m > 0.0))
        return lg_fail(c, lg_member_or_group(grp, "y_m"), "%s: a pair of fins (count = 2) needs y_m > 0", path);
    return 0;
}

/* Where the lift's reference state was given: a build-time check of the
 * aero data at that state names it. */
static int lg_check_lift(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)path;
    lgEnvironmentDef *env = obj;
    config_setting_t *at = lg_member(grp, "reference_alpha_deg");
    lg_origin_text(c, at ? at : grp, env->lift_origin, sizeof env->lift_origin);
    return 0;
}

/* A link's derived mass (density x section x length) within what a gear
 * link can weigh: a section or density typed a few decades off gives a body
 * that ODE cannot step. */
static int lg_check_link(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgLinkDef *l = obj;
    double mass = l->density_kgpm3 * l->section_m2 * l->length_m;
    if (mass >= 1e-3 && mass <= 1e5 && isfinite(mass))
        return 0;
    char m[32];
    return lg_fail(c, lg_member_or_group(grp, "section_m2"),
                   "%s: mass = density_kgpm3 x section_m2 x length_m = %s kg, outside what a gear link weighs "
                   "(0.001 .. 1e5 kg)",
                   path, lg_fmt_num(mass, m, sizeof m));
}

static int lg_check_arresting(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    (void)c, (void)grp, (void)path;
    ((lgArrestingDef *)obj)->present = true; /* the model's hook is checked once the model is read */
    return 0;
}

/* The member if given, else the group (where a message about it points). */
static config_setting_t *lg_member_or_group(config_setting_t *grp, const char *name)
{
    config_setting_t *s = lg_member(grp, name);
    return s ? s : grp;
}

static int lg_check_steering(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgSteeringDef *st = obj;
    char a[32];
    if (st->mode == lg_steer_castoring && !(st->trail_m > 0.0))
        return lg_fail(c, lg_member_or_group(grp, "trail_m"), "%s: castoring needs a positive trail_m (got %s)", path,
                       lg_fmt_num(st->trail_m, a, sizeof a));
    return 0;
}

/* The file a scenario key names, relative to the scenario file's folder. */
static int lg_resolve_path(lgCtx *c, const char *scenario_path, const config_setting_t *s, const char *what,
                           char *out)
{
    const char *name = config_setting_get_string(s);
    const char *slash = strrchr(scenario_path, '/');
    int n;
    if (name[0] == '/' || !slash)
        n = snprintf(out, LG_PATH_MAX, "%s", name);
    else
        n = snprintf(out, LG_PATH_MAX, "%.*s/%s", (int)(slash - scenario_path), scenario_path, name);
    if (n < 0 || n >= LG_PATH_MAX)
        return lg_fail(c, s, "%s path too long (at most %d characters)", what, LG_PATH_MAX - 1);
    return 0;
}

/* 0 if path can be opened and read, else the errno. */
static int lg_unreadable(const char *path)
{
    FILE *f = lg_fopen_regular(path);
    int e = errno;
    if (!f)
        return e ? e : EIO;
    errno = 0;
    int bad = fgetc(f) == EOF && ferror(f); /* fopen succeeds on a folder; the first read says EISDIR */
    e = errno;
    fclose(f);
    return bad ? (e ? e : EIO) : 0;
}

static int lg_check_deck(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgDeckDef *d = obj;
    config_setting_t *h = lg_member(grp, "history_file");
    if (!h)
        return 0;
    for (int a = 0; a < lg_deck_axes; a++)
        if (lg_member(grp, lg_deck_motions[a]))
            return lg_fail(c, h, "%s: give either sinusoids or history_file, not both (%s.%s is given too)", path,
                           path, lg_deck_motions[a]);
    char kp[LG_PATH_MAX];
    lg_join(kp, sizeof kp, path, "history_file");
    int rc = lg_resolve_path(c, c->file, h, kp, d->history_path);
    if (rc)
        return rc;
    int e = lg_unreadable(d->history_path);
    if (e)
        return lg_fail(c, h, "cannot read %s %s: %s", kp, d->history_path, lg_file_error_text(e));
    return 0;
}

/* Profile points (relative x, height): a convex solid on the baseline, so the
 * slopes between successive points must not increase. */
static int lg_check_obstacle(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgObstacleDef *o = obj;
    o->source_line = config_setting_source_line(grp);
    if (o->shape != lg_obstacle_profile)
        return 0;
    const double *x = o->profile_x_m, *h = o->profile_h_m;
    double hmax = 0.0;
    for (int i = 0; i < o->profile_count; i++)
        hmax = fmax(hmax, h[i]);
    if (!(hmax > 0.0)) /* nothing stands on the surface: a flat profile is no obstacle */
        return lg_fail(c, lg_member_or_group(grp, "profile"), "%s.profile needs some h_m > 0 (every point is at 0)",
                       path);
    for (int i = 1; i + 1 < o->profile_count; i++) {
        /* slope(i-1, i) >= slope(i, i+1), multiplied out (the x steps are > 0) */
        double left = (h[i] - h[i - 1]) * (x[i + 1] - x[i]);
        double right = (h[i + 1] - h[i]) * (x[i] - x[i - 1]);
        double tol = 1e-12 * (fabs(left) + fabs(right));
        if (right > left + tol) {
            config_setting_t *p = lg_member(grp, "profile");
            config_setting_t *at = p ? config_setting_get_elem(p, (unsigned)(i + 1)) : NULL;
            return lg_fail(c, at ? at : lg_member_or_group(grp, "profile"),
                           "%s.profile must be convex (slopes non-increasing): the slope rises at point %d", path,
                           i + 1);
        }
    }
    return 0;
}

static int lg_check_patch(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgPatchDef *p = obj;
    char a[32], b[32];
    if (!(p->end_x_m > p->start_x_m))
        return lg_fail(c, lg_member(grp, "end_x_m"), "%s.end_x_m must be > start_x_m = %s (got %s)", path,
                       lg_fmt_num(p->start_x_m, a, sizeof a), lg_fmt_num(p->end_x_m, b, sizeof b));
    return 0;
}

static int lg_check_braking(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    const lgBrakingDef *b = obj;
    char x[32], y[32];
    if (!(b->release_slip > b->target_slip))
        return lg_fail(c, lg_member_or_group(grp, lg_member(grp, "release_slip") ? "release_slip" : "target_slip"),
                       "%s.release_slip must be > target_slip = %s (got %s)", path,
                       lg_fmt_num(b->target_slip, x, sizeof x), lg_fmt_num(b->release_slip, y, sizeof y));
    return 0;
}

/* The ground-load design data: the group's presence is what `lgsim loads`
 * asks for; its line goes into that command's messages. */
static int lg_check_loads_data(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgLoadsDataDef *l = obj;
    char a[32], b[32];
    l->present = true;
    l->source_line = config_setting_source_line(grp);
    if (!(l->vl2_mps >= l->vl1_mps))
        return lg_fail(c, lg_member(grp, "vl2_mps"), "%s.vl2_mps must be >= vl1_mps = %s (got %s)", path,
                       lg_fmt_num(l->vl1_mps, a, sizeof a), lg_fmt_num(l->vl2_mps, b, sizeof b));
    return 0;
}

/* A quasi-static case: its presence turns the mode on; a gear takes at most
 * one reaction (the gears' names are checked once the model is read). */
static int lg_check_static_loads(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgStaticLoadsDef *s = obj;
    s->enabled = true;
    config_setting_t *list = lg_member(grp, "reactions");
    for (int i = 0; i < s->reaction_count; i++)
        for (int j = 0; j < i; j++)
            if (strcmp(s->reactions[i].gear, s->reactions[j].gear) == 0)
                return lg_fail(c, list ? config_setting_get_elem(list, (unsigned)i) : grp,
                               "%s.reactions[%d].gear '%s' is already loaded by reactions[%d]", path, i,
                               s->reactions[i].gear, j);
    return 0;
}

/* A `commands` entry: which channels it sets (its keys' presence), and it
 * sets at least one; a gear name needs a gear-level command to name. */
static int lg_check_command(lgCtx *c, config_setting_t *grp, const char *path, void *obj)
{
    lgCommandDef *cmd = obj;
    bool per_gear = false;
    cmd->given = 0;
    cmd->source_line = config_setting_source_line(grp);
    for (int ch = 0; ch < lg_cmd_channels; ch++)
        if (lg_member(grp, lg_command_channel_key((lgCommandChannel)ch))) {
            cmd->given |= 1u << ch;
            per_gear |= lg_command_channel_per_gear((lgCommandChannel)ch);
        }
    if (!cmd->given)
        return lg_fail(c, grp,
                       "%s sets no command (give one of brake_left, brake_right, parking_brake, steer_angle_deg, "
                       "tiller, steering, gear_command, actuator_force_n, supply_pressure_pa, hook, arresting_wire)",
                       path);
    if (cmd->gear[0] && !per_gear)
        return lg_fail(c, lg_member(grp, "gear"),
                       "%s.gear names a gear, but the entry has no gear-level command (steer_angle_deg, tiller, "
                       "steering, gear_command, actuator_force_n, supply_pressure_pa)",
                       path);
    return 0;
}

/* The tables name their rule checks by id (lg_schema.h); these are they. */
static const lgCheckFn k_checks[LG_CHECK_COUNT] = {
    [LG_CHECK_NONE] = NULL,
    [LG_CHECK_ACTUATOR] = lg_check_actuator,
    [LG_CHECK_AERO] = lg_check_aero,
    [LG_CHECK_AIRFRAME] = lg_check_airframe,
    [LG_CHECK_ARRESTING] = lg_check_arresting,
    [LG_CHECK_BRAKE] = lg_check_brake,
    [LG_CHECK_BRAKING] = lg_check_braking,
    [LG_CHECK_DECK] = lg_check_deck,
    [LG_CHECK_DROP_TEST] = lg_check_drop_test,
    [LG_CHECK_ROLLING_ROAD] = lg_check_rolling_road,
    [LG_CHECK_HOOK] = lg_check_hook,
    [LG_CHECK_SHAPE] = lg_check_shape,
    [LG_CHECK_LIFT] = lg_check_lift,
    [LG_CHECK_LINK] = lg_check_link,
    [LG_CHECK_SURFACE_SHAPE] = lg_check_surface_shape,
    [LG_CHECK_INERTIA] = lg_check_inertia,
    [LG_CHECK_LOCK] = lg_check_lock,
    [LG_CHECK_OBSTACLE] = lg_check_obstacle,
    [LG_CHECK_OLEO] = lg_check_oleo,
    [LG_CHECK_PATCH] = lg_check_patch,
    [LG_CHECK_SCENARIO] = lg_check_scenario,
    [LG_CHECK_SIDE_STAY] = lg_check_side_stay,
    [LG_CHECK_SINUSOID] = lg_check_sinusoid,
    [LG_CHECK_STEERING] = lg_check_steering,
    [LG_CHECK_LOADS_DATA] = lg_check_loads_data,
    [LG_CHECK_STATIC_LOADS] = lg_check_static_loads,
    [LG_CHECK_COMMAND] = lg_check_command,
};



static const lgKey *lg_find_key(const lgSchema *sc, const char *name)
{
    for (size_t i = 0; i < sc->count; i++)
        if (strcmp(sc->keys[i].name, name) == 0)
            return &sc->keys[i];
    return NULL;
}

static const char *lg_suggest_key(const lgSchema *sc, const char *word, char *buf, size_t n)
{
    const char *names[32];
    size_t count = 0;
    for (size_t i = 0; i < sc->count && count < 32; i++)
        names[count++] = sc->keys[i].name;
    return lg_suggest(word, names, count, buf, n);
}

/* ------------------------------------------------------------------ */
/* Reading values                                                      */

static int lg_read_number(lgCtx *c, const config_setting_t *s, const char *kp, double *v)
{
    char got[96];
    switch (config_setting_type(s)) {
    case CONFIG_TYPE_INT: *v = config_setting_get_int(s); break;
    case CONFIG_TYPE_INT64: *v = (double)config_setting_get_int64(s); break;
    case CONFIG_TYPE_FLOAT: *v = config_setting_get_float(s); break;
    default: return lg_fail(c, s, "%s must be a number (got %s)", kp, lg_describe(s, got, sizeof got));
    }
    if (!isfinite(*v))
        return lg_fail(c, s, "%s is not a finite number (got %g)", kp, *v);
    return 0;
}

static const char *lg_op_text(lgOp op)
{
    switch (op) {
    case R_GT: return ">";
    case R_GE: return ">=";
    case R_LT: return "<";
    case R_LE: return "<=";
    default: return "";
    }
}

static int lg_check_range(lgCtx *c, const config_setting_t *s, const char *kp, const lgRange *r, double v)
{
    if (lg_range_contains(r, v))
        return 0;
    char lo[32], hi[32], got[32], want[96];
    lg_fmt_num(r->lo, lo, sizeof lo);
    lg_fmt_num(r->hi, hi, sizeof hi);
    if (r->lo_op != R_NONE && r->hi_op != R_NONE)
        snprintf(want, sizeof want, "%s %s and %s %s", lg_op_text(r->lo_op), lo, lg_op_text(r->hi_op), hi);
    else if (r->lo_op != R_NONE)
        snprintf(want, sizeof want, "%s %s", lg_op_text(r->lo_op), lo);
    else
        snprintf(want, sizeof want, "%s %s", lg_op_text(r->hi_op), hi);
    return lg_fail(c, s, "%s must be %s (got %s)", kp, want, lg_fmt_num(v, got, sizeof got));
}

static int lg_check_unit_bounds(lgCtx *c, const config_setting_t *s, const char *kp, const char *unit,
                                const lgRange *range, double v)
{
    double min_abs, max_abs;
    if (!lg_unit_bounds(unit, &min_abs, &max_abs) || v == 0.0)
        return 0;
    if (!range || range->lo_op == R_NONE)
        min_abs = 0.0; /* a signed quantity (a product of inertia, an offset) has no smallest magnitude */
    if (fabs(v) >= min_abs && fabs(v) <= max_abs)
        return 0;
    char lo[32], hi[32], got[32];
    return lg_fail(c, s, "%s = %s %s is outside any physical value (a magnitude between %s and %s %s)", kp,
                   lg_fmt_num(v, got, sizeof got), unit, lg_fmt_num(min_abs, lo, sizeof lo),
                   lg_fmt_num(max_abs, hi, sizeof hi), unit);
}

static int lg_read_vec3(lgCtx *c, const config_setting_t *s, const char *kp, double v[3])
{
    char got[96];
    int type = config_setting_type(s);
    if ((type != CONFIG_TYPE_ARRAY && type != CONFIG_TYPE_LIST) || config_setting_length(s) != 3)
        return lg_fail(c, s, "%s must be a vector of 3 numbers like [0.0, 1.0, 0.0] (got %s)", kp,
                       lg_describe(s, got, sizeof got));
    for (unsigned i = 0; i < 3; i++) {
        char ep[LG_PATH_MAX + 8];
        snprintf(ep, sizeof ep, "%s[%u]", kp, i);
        int rc = lg_read_number(c, config_setting_get_elem(s, i), ep, &v[i]);
        if (rc)
            return rc;
    }
    return 0;
}

static int lg_read_enum(lgCtx *c, const config_setting_t *s, const char *kp, const char *const *names, int *out)
{
    char got[96], list[256] = "";
    if (config_setting_type(s) == CONFIG_TYPE_STRING) {
        const char *str = config_setting_get_string(s);
        for (int i = 0; names[i]; i++)
            if (strcmp(str, names[i]) == 0) {
                *out = i;
                return 0;
            }
        snprintf(got, sizeof got, "\"%.60s\"", str);
    } else {
        lg_describe(s, got, sizeof got);
    }
    for (int i = 0; names[i]; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, names[i], sizeof list - strlen(list) - 1);
    }
    return lg_fail(c, s, "%s must be one of %s (got %s)", kp, list, got);
}

/* Valid UTF-8 without control characters (the names go into JSON, CSV
 * headers and frame overlays): no overlong forms, no surrogates, nothing
 * above U+10FFFF. Returns the byte offset of the first bad byte, or -1. */
static long lg_text_bad_at(const char *text)
{
    const unsigned char *s = (const unsigned char *)text;
    for (long i = 0; s[i];) {
        unsigned c = s[i];
        int n = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
        if (n < 0 || (n == 0 && (c < 0x20 || c == 0x7F)))
            return i;
        unsigned cp = n == 0 ? c : c & (0x3F >> n);
        for (int k = 1; k <= n; k++) {
            if ((s[i + k] & 0xC0) != 0x80)
                return i;
            cp = cp << 6 | (s[i + k] & 0x3F);
        }
        static const unsigned least[4] = {0, 0x80, 0x800, 0x10000};
        if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return i;
        i += n + 1;
    }
    return -1;
}

static int lg_read_string(lgCtx *c, const config_setting_t *s, const char *kp, char *dst, size_t size)
{
    char got[96];
    if (config_setting_type(s) != CONFIG_TYPE_STRING)
        return lg_fail(c, s, "%s must be a string (got %s)", kp, lg_describe(s, got, sizeof got));
    const char *str = config_setting_get_string(s);
    if (!str[0])
        return lg_fail(c, s, "%s must not be empty", kp);
    long bad = lg_text_bad_at(str);
    if (bad >= 0)
        return lg_fail(c, s, "%s is not valid UTF-8 text without control characters (byte %ld, 0x%02X)", kp, bad + 1,
                       (unsigned)(unsigned char)str[bad]);
    if (dst) {
        if (strlen(str) >= size)
            return lg_fail(c, s, "%s is too long (at most %zu characters)", kp, size - 1);
        memcpy(dst, str, strlen(str) + 1);
    }
    return 0;
}

/* ------------------------------------------------------------------ */
/* The walker                                                          */

static int lg_walk(lgCtx *c, const lgSchema *sc, config_setting_t *grp, const char *path, char *obj);

static int lg_check_unknown(lgCtx *c, const lgSchema *sc, config_setting_t *grp, const char *path)
{
    int n = config_setting_length(grp);
    for (int i = 0; i < n; i++) {
        config_setting_t *s = config_setting_get_elem(grp, (unsigned)i);
        const char *name = config_setting_name(s);
        char hint[LG_NAME_MAX + 32];
        if (lg_find_key(sc, name))
            continue;
        lg_suggest_key(sc, name, hint, sizeof hint);
        if (path[0])
            return lg_fail(c, s, "unknown key '%s' in %s%s", name, path, hint);
        return lg_fail(c, s, "unknown key '%s'%s", name, hint);
    }
    return 0;
}

static int lg_walk_gears(lgCtx *c, config_setting_t *s, const char *kp, lgModelDef *m)
{
    char got[96];
    if (!config_setting_is_group(s))
        return lg_fail(c, s, "%s must be a group of gear groups (got %s)", kp, lg_describe(s, got, sizeof got));
    int n = config_setting_length(s);
    if (n < 1 || n > LG_MAX_GEARS)
        return lg_fail(c, s, "%s must hold 1 to %d gear groups (got %d)", kp, LG_MAX_GEARS, n);
    for (int i = 0; i < n; i++) {
        config_setting_t *g = config_setting_get_elem(s, (unsigned)i);
        lgGearDef *gear = &m->gears[i];
        char gp[LG_PATH_MAX];
        const char *file;
        lg_join(gp, sizeof gp, kp, config_setting_name(g));
        if (!config_setting_is_group(g))
            return lg_fail(c, g, "%s must be a gear group (got %s)", gp, lg_describe(g, got, sizeof got));
        if (strlen(config_setting_name(g)) >= LG_NAME_MAX)
            return lg_fail(c, g, "gear name '%s' is too long (at most %d characters)", config_setting_name(g),
                           LG_NAME_MAX - 1);
        lg_default_gear(gear);
        strcpy(gear->name, config_setting_name(g));
        lg_origin_of(c, g, &file, &gear->source_line);
        snprintf(gear->source_file, sizeof gear->source_file, "%s", file);
        int rc = lg_walk(c, &lg_gear_schema, g, gp, (char *)gear);
        if (rc)
            return rc;
    }
    m->gear_count = n;
    return 0;
}

static int lg_walk_list(lgCtx *c, const lgKey *k, config_setting_t *s, const char *kp, char *obj)
{
    char got[96];
    const lgSchema *sub = k->sub;
    int n = config_setting_length(s);
    /* an empty list may be written () or [] */
    if (config_setting_type(s) != CONFIG_TYPE_LIST && !(config_setting_type(s) == CONFIG_TYPE_ARRAY && n == 0))
        return lg_fail(c, s, "%s must be a list of groups ( {...}, {...} ) (got %s)", kp,
                       lg_describe(s, got, sizeof got));
    if (n > sub->max)
        return lg_fail(c, s, "%s holds %d entries, at most %d allowed", kp, n, sub->max);
    for (int i = 0; i < n; i++) {
        config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
        char ep[LG_PATH_MAX + 16];
        snprintf(ep, sizeof ep, "%s[%d]", kp, i);
        if (!config_setting_is_group(e))
            return lg_fail(c, e, "%s must be a group (got %s)", ep, lg_describe(e, got, sizeof got));
        int rc = lg_walk(c, sub, e, ep, obj + k->offset + (size_t)i * sub->elem_size);
        if (rc)
            return rc;
    }
    *(int *)(obj + k->count_offset) = n;
    return 0;
}

/* The element of s with a source line, else s (so a message points at a line). */
static const config_setting_t *lg_at(const config_setting_t *e, const config_setting_t *s)
{
    return e && (e->hook || config_setting_source_line(e) > 0) ? e : s;
}

/* A list of [x, y] pairs: ( [0.0, 0.0], [1.0, 1.0] ), each pair an array or a list. */
static int lg_read_pairs(lgCtx *c, const lgKey *k, config_setting_t *s, const char *kp, char *obj)
{
    const lgPairs *p = k->pairs;
    char got[96], a[32], b[32];
    int n = config_setting_length(s);
    if (config_setting_type(s) != CONFIG_TYPE_LIST && !(config_setting_type(s) == CONFIG_TYPE_ARRAY && n == 0))
        return lg_fail(c, s, "%s must be a list of [%s, %s] pairs like ( [0.0, 0.0], [1.0, 1.0] ) (got %s)", kp,
                       p->x_name, p->y_name, lg_describe(s, got, sizeof got));
    if (n < p->min || n > p->max)
        return lg_fail(c, s, "%s must hold %d to %d [%s, %s] points (got %d)", kp, p->min, p->max, p->x_name,
                       p->y_name, n);
    double *x = (double *)(obj + p->x_offset), *y = (double *)(obj + p->y_offset);
    for (int i = 0; i < n; i++) {
        const config_setting_t *e = lg_at(config_setting_get_elem(s, (unsigned)i), s);
        int type = config_setting_type(e);
        char ep[LG_PATH_MAX + 48];
        int rc;
        if ((type != CONFIG_TYPE_ARRAY && type != CONFIG_TYPE_LIST) || config_setting_length(e) != 2)
            return lg_fail(c, e, "%s[%d] must be a pair [%s, %s] of numbers (got %s)", kp, i, p->x_name, p->y_name,
                           lg_describe(e, got, sizeof got));
        snprintf(ep, sizeof ep, "%s[%d] %s", kp, i, p->x_name);
        if ((rc = lg_read_number(c, lg_at(config_setting_get_elem(e, 0), e), ep, &x[i])))
            return rc;
        if (i > 0 && !(x[i] > x[i - 1]))
            return lg_fail(c, e, "%s must be > %s, the previous point's (%s must increase) (got %s)", ep,
                           lg_fmt_num(x[i - 1], a, sizeof a), p->x_name, lg_fmt_num(x[i], b, sizeof b));
        snprintf(ep, sizeof ep, "%s[%d] %s", kp, i, p->y_name);
        if ((rc = lg_read_number(c, lg_at(config_setting_get_elem(e, 1), e), ep, &y[i])) ||
            (rc = lg_check_range(c, e, ep, &p->y_range, y[i])))
            return rc;
    }
    *(int *)(obj + p->count_offset) = n;
    return 0;
}

/* Default of an absent optional key. */
static void lg_apply_default(lgCtx *c, const lgKey *k, char *obj)
{
    switch (k->kind) {
    case K_NUM: *(double *)(obj + k->offset) = k->def; break;
    case K_BOOL: *(bool *)(obj + k->offset) = k->def != 0.0; break;
    case K_ENUM: *(int *)(obj + k->offset) = (int)k->def; break;
    case K_GROUP: lg_walk(c, k->sub, NULL, "", obj + k->offset); break; /* defaults of its keys */
    case K_INT: *(int *)(obj + k->offset) = (int)k->def; break;
    case K_LIST: *(int *)(obj + k->count_offset) = 0; break;
    case K_PAIRS: *(int *)(obj + k->pairs->count_offset) = 0; break;
    default: break;
    }
}

static int lg_read_key(lgCtx *c, const lgKey *k, config_setting_t *s, const char *kp, char *obj)
{
    char got[96];
    int rc = 0;
    switch (k->kind) {
    case K_NUM: {
        double v;
        if ((rc = lg_read_number(c, s, kp, &v)) || (rc = lg_check_range(c, s, kp, &k->range, v)) ||
            (rc = lg_check_unit_bounds(c, s, kp, k->unit, &k->range, v)))
            return rc;
        *(double *)(obj + k->offset) = v;
        return 0;
    }
    case K_INT: {
        long long v;
        if (config_setting_type(s) == CONFIG_TYPE_INT)
            v = config_setting_get_int(s);
        else if (config_setting_type(s) == CONFIG_TYPE_INT64)
            v = config_setting_get_int64(s);
        else
            return lg_fail(c, s, "%s must be an integer (got %s)", kp, lg_describe(s, got, sizeof got));
        if ((rc = lg_check_range(c, s, kp, &k->range, (double)v)))
            return rc;
        *(int *)(obj + k->offset) = (int)v; /* the range keeps it within int */
        return 0;
    }
    case K_BOOL:
        if (config_setting_type(s) != CONFIG_TYPE_BOOL)
            return lg_fail(c, s, "%s must be true or false (got %s)", kp, lg_describe(s, got, sizeof got));
        *(bool *)(obj + k->offset) = config_setting_get_bool(s) != 0;
        return 0;
    case K_STR:
        return lg_read_string(c, s, kp, (k->flags & NOSTORE) ? NULL : obj + k->offset, k->size);
    case K_ENUM:
        return lg_read_enum(c, s, kp, k->names, (int *)(obj + k->offset));
    case K_VEC3: {
        double v[3];
        if ((rc = lg_read_vec3(c, s, kp, v)))
            return rc;
        for (unsigned i = 0; i < 3; i++) {
            char ep[LG_PATH_MAX + 8];
            snprintf(ep, sizeof ep, "%s[%u]", kp, i);
            if ((rc = lg_check_unit_bounds(c, s, ep, k->unit, NULL, v[i])))
                return rc;
        }
        if (k->flags & UNIT_VEC) {
            double norm = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (!(norm > 0.0))
                return lg_fail(c, s, "%s must not be the zero vector", kp);
            for (int i = 0; i < 3; i++)
                v[i] /= norm;
        }
        memcpy(obj + k->offset, v, sizeof v);
        return 0;
    }
    case K_GROUP:
        if (!config_setting_is_group(s))
            return lg_fail(c, s, "%s must be a group { ... } (got %s)", kp, lg_describe(s, got, sizeof got));
        return lg_walk(c, k->sub, s, kp, obj + k->offset);
    case K_LIST:
        return lg_walk_list(c, k, s, kp, obj);
    case K_PAIRS:
        return lg_read_pairs(c, k, s, kp, obj);
    case K_GEARS:
        return lg_walk_gears(c, s, kp, (lgModelDef *)obj);
    case K_OVERRIDE:
        if (!config_setting_is_group(s))
            return lg_fail(c, s, "%s must be a group { ... } (got %s)", kp, lg_describe(s, got, sizeof got));
        return 0; /* merged into the model tree, validated there */
    }
    return 0;
}

/* "box, bump or ramp": the enum names whose bits are set in mask. */
static void lg_mask_names(const char *const *names, unsigned mask, char *buf, size_t n)
{
    int count = 0, total = 0;
    for (int i = 0; names[i]; i++)
        total += (mask & BIT(i)) != 0;
    buf[0] = '\0';
    for (int i = 0; names[i]; i++) {
        if (!(mask & BIT(i)))
            continue;
        count++;
        if (count > 1)
            strncat(buf, count == total ? " or " : ", ", n - strlen(buf) - 1);
        strncat(buf, names[i], n - strlen(buf) - 1);
    }
}

/* Reads group `grp` (NULL: an absent optional group, only defaults apply)
 * into obj with schema sc. path names the group in messages ("" = root). */
static int lg_walk(lgCtx *c, const lgSchema *sc, config_setting_t *grp, const char *path, char *obj)
{
    int rc;
    /* unknown keys first: a typo explains a "missing" key better than the missing message */
    if (grp && (rc = lg_check_unknown(c, sc, grp, path)))
        return rc;
    for (size_t i = 0; i < sc->count; i++) {
        const lgKey *k = &sc->keys[i];
        config_setting_t *s = lg_member(grp, k->name);
        char kp[LG_PATH_MAX], need[128] = "";
        lg_join(kp, sizeof kp, path, k->name);
        if (k->when) {
            const lgKey *sel = lg_find_key(sc, k->when);
            int v = *(int *)(obj + sel->offset);
            char which[96];
            lg_mask_names(sel->names, k->when_mask, which, sizeof which);
            if (!(k->when_mask & BIT(v))) {
                if (s)
                    return lg_fail(c, s, "%s is only used by %s = %s (%s is %s)", kp, sel->name, which, sel->name,
                                   sel->names[v]);
                continue;
            }
            snprintf(need, sizeof need, " (needed by %s = %s)", sel->name, which);
        }
        if (s) {
            if ((rc = lg_read_key(c, k, s, kp, obj)))
                return rc;
        } else if ((k->flags & REQ) && grp) {
            int is_group = k->kind == K_GROUP || k->kind == K_GEARS;
            char unit[48] = "";
            if ((k->kind == K_NUM || k->kind == K_VEC3) && k->unit && strcmp(k->unit, "-") != 0)
                snprintf(unit, sizeof unit, " (%s)", k->unit);
            return lg_fail(c, grp, "%s%smissing required %s '%s'%s%s", path, path[0] ? ": " : "",
                           is_group ? "group" : "key", k->name, unit, need);
        } else if (!(k->flags & REQ)) {
            lg_apply_default(c, k, obj);
        }
    }
    if (grp && k_checks[sc->check])
        return k_checks[sc->check](c, grp, path, obj);
    return 0;
}

/* ------------------------------------------------------------------ */
/* model_override: merge a scenario group into the model tree          */

static int lg_copy_setting(lgCtx *c, config_setting_t *parent, const char *name, const config_setting_t *from)
{
    int type = config_setting_type(from);
    config_setting_t *to = config_setting_add(parent, name, type);
    char got[96];
    if (!to)
        return lg_fail(c, from, "cannot merge %s here (got %s)", name ? name : "element",
                       lg_describe(from, got, sizeof got));
    lgOrigin *o = lg_new_origin(c, lg_source_file(c, from), (int)config_setting_source_line(from), NULL);
    if (!o)
        return lg_fail(c, from, "out of memory");
    config_setting_set_hook(to, o);
    switch (type) {
    case CONFIG_TYPE_INT: config_setting_set_int(to, config_setting_get_int(from)); break;
    case CONFIG_TYPE_INT64: config_setting_set_int64(to, config_setting_get_int64(from)); break;
    case CONFIG_TYPE_FLOAT: config_setting_set_float(to, config_setting_get_float(from)); break;
    case CONFIG_TYPE_BOOL: config_setting_set_bool(to, config_setting_get_bool(from)); break;
    case CONFIG_TYPE_STRING: config_setting_set_string(to, config_setting_get_string(from)); break;
    default: {
        int n = config_setting_length(from);
        for (int i = 0; i < n; i++) {
            const config_setting_t *e = config_setting_get_elem(from, (unsigned)i);
            int rc = lg_copy_setting(c, to, type == CONFIG_TYPE_GROUP ? config_setting_name(e) : NULL, e);
            if (rc)
                return rc;
        }
    }
    }
    return 0;
}

/* Groups merge key by key; any other value replaces the model's. An override
 * naming a gear the model does not have is an error (almost always a typo). */
static int lg_merge(lgCtx *c, config_setting_t *dst, const config_setting_t *src, const char *path)
{
    int n = config_setting_length(src);
    for (int i = 0; i < n; i++) {
        const config_setting_t *from = config_setting_get_elem(src, (unsigned)i);
        const char *name = config_setting_name(from);
        config_setting_t *to = config_setting_get_member(dst, name);
        char kp[LG_PATH_MAX];
        int rc;
        lg_join(kp, sizeof kp, path, name);
        if (!to && strcmp(path, "gears") == 0) {
            const char *names[64];
            char hint[LG_NAME_MAX + 32];
            size_t count = lg_child_names(dst, names, 64);
            return lg_fail(c, from, "model_override: unknown gear '%s' in gears%s", name,
                           lg_suggest(name, names, count, hint, sizeof hint));
        }
        if (to && config_setting_is_group(to) && config_setting_is_group(from)) {
            rc = lg_merge(c, to, from, kp);
        } else {
            if (to)
                config_setting_remove(dst, name);
            rc = lg_copy_setting(c, dst, name, from);
        }
        if (rc)
            return rc;
    }
    return 0;
}

/* ------------------------------------------------------------------ */
/* --set PATH=VALUE                                                    */

/* Parses "1,2,3" or "[1, 2, 3]". */
static int lg_parse_vec3(const char *text, double v[3])
{
    const char *p = text;
    while (*p == ' ')
        p++;
    int bracket = *p == '[';
    if (bracket)
        p++;
    for (int i = 0; i < 3; i++) {
        char *end;
        v[i] = strtod(p, &end);
        if (end == p || !isfinite(v[i]))
            return -1;
        p = end;
        while (*p == ' ')
            p++;
        if (i < 2 && *p++ != ',')
            return -1;
    }
    if (bracket && *p++ != ']')
        return -1;
    while (*p == ' ')
        p++;
    return *p ? -1 : 0;
}

/* Replaces (or creates) key k in grp with the --set value, typed by the schema. */
static int lg_set_leaf(lgCtx *c, config_setting_t *grp, const lgKey *k, const char *value, const char *set,
                       const char *shown)
{
    double num = 0.0, vec[3] = {0, 0, 0};
    long long inum = 0;
    int type;
    switch (k->kind) {
    case K_INT: {
        char *end;
        errno = 0;
        inum = strtoll(value, &end, 10);
        if (end == value || *end || errno)
            return lg_fail_text(c, NULL, "--set %s: %s must be an integer (got \"%s\")", set, shown, value);
        type = CONFIG_TYPE_INT64;
        break;
    }
    case K_NUM: {
        char *end;
        num = strtod(value, &end);
        if (end == value || *end)
            return lg_fail_text(c, NULL, "--set %s: %s must be a number (got \"%s\")", set, shown, value);
        if (!isfinite(num))
            return lg_fail_text(c, NULL, "--set %s: %s is not a finite number (got \"%s\")", set, shown, value);
        type = CONFIG_TYPE_FLOAT;
        break;
    }
    case K_BOOL:
        if (strcmp(value, "true") && strcmp(value, "false"))
            return lg_fail_text(c, NULL, "--set %s: %s must be true or false (got \"%s\")", set, shown, value);
        type = CONFIG_TYPE_BOOL;
        break;
    case K_VEC3:
        if (lg_parse_vec3(value, vec))
            return lg_fail_text(c, NULL, "--set %s: %s must be 3 finite numbers like [0,1,0] or 0,1,0 (got \"%s\")", set,
                                shown, value);
        type = CONFIG_TYPE_ARRAY;
        break;
    default: /* K_STR, K_ENUM: validated like a file value by the walk */
        type = CONFIG_TYPE_STRING;
        break;
    }
    config_setting_remove(grp, k->name);
    config_setting_t *s = config_setting_add(grp, k->name, type);
    lgOrigin *o = lg_new_origin(c, NULL, 0, set);
    if (!s || !o)
        return lg_fail_text(c, NULL, "--set %s: cannot store the value", set);
    config_setting_set_hook(s, o);
    switch (type) {
    case CONFIG_TYPE_FLOAT: config_setting_set_float(s, num); break;
    case CONFIG_TYPE_INT64: config_setting_set_int64(s, inum); break;
    case CONFIG_TYPE_BOOL: config_setting_set_bool(s, value[0] == 't'); break;
    case CONFIG_TYPE_ARRAY:
        for (int i = 0; i < 3; i++)
            config_setting_set_float_elem(s, -1, vec[i]);
        break;
    default: {
        /* allow --set name='"x"' as well as name=x */
        size_t n = strlen(value);
        if (n >= 2 && value[0] == '"' && value[n - 1] == '"') {
            char buf[LG_PATH_MAX];
            snprintf(buf, sizeof buf, "%.*s", (int)(n - 2), value + 1);
            config_setting_set_string(s, buf);
        } else {
            config_setting_set_string(s, value);
        }
    }
    }
    return 0;
}

/* Applies one "PATH=VALUE" to tree cfg (schema root). prefix is "model" for
 * the model tree, shown in messages; the path must follow the schema. */
static int lg_apply_set(lgCtx *c, config_t *cfg, const lgSchema *root, const char *set, const char *prefix)
{
    const char *eq = strchr(set, '=');
    char path[LG_PATH_MAX], shown[LG_PATH_MAX];
    size_t skip = prefix[0] ? strlen(prefix) + 1 : 0;
    if (!eq || eq == set)
        return lg_fail_text(c, NULL, "--set %s: expected PATH=VALUE", set);
    if ((size_t)(eq - set) >= sizeof path)
        return lg_fail_text(c, NULL, "--set %s: path too long", set);
    snprintf(path, sizeof path, "%.*s", (int)(eq - set), set);
    snprintf(shown, sizeof shown, "%s", prefix);

    const lgSchema *sc = root;
    config_setting_t *grp = config_root_setting(cfg);
    int in_gears = 0;
    char *comp = path + skip;
    for (;;) {
        char *dot = strchr(comp, '.');
        int last = dot == NULL;
        char hint[LG_NAME_MAX + 32], parent[LG_PATH_MAX];
        if (dot)
            *dot = '\0';
        if (!comp[0])
            return lg_fail_text(c, NULL, "--set %s: empty key in path", set);
        snprintf(parent, sizeof parent, "%s", shown);
        lg_join(shown, sizeof shown, parent, comp);
        if (in_gears) {
            config_setting_t *g = config_setting_get_member(grp, comp);
            if (!g || !config_setting_is_group(g)) {
                const char *names[64];
                size_t n = lg_child_names(grp, names, 64);
                return lg_fail_text(c, NULL, "--set %s: unknown gear '%s' in %s%s", set, comp, parent,
                                    lg_suggest(comp, names, n, hint, sizeof hint));
            }
            grp = g;
            sc = &lg_gear_schema;
            in_gears = 0;
            if (last)
                return lg_fail_text(c, NULL, "--set %s: %s is a group; name a key inside it", set, shown);
            comp = dot + 1;
            continue;
        }
        const lgKey *k = lg_find_key(sc, comp);
        if (!k) {
            lg_suggest_key(sc, comp, hint, sizeof hint);
            if (parent[0])
                return lg_fail_text(c, NULL, "--set %s: unknown key '%s' in %s%s", set, comp, parent, hint);
            return lg_fail_text(c, NULL, "--set %s: unknown key '%s'%s", set, comp, hint);
        }
        if (k->kind == K_LIST || k->kind == K_PAIRS)
            return lg_fail_text(c, NULL, "--set %s: %s is a list and cannot be set with --set (lists such as "
                                "contact_points, obstacles, patches, deck motions and schedules are given in the file)",
                                set, shown);
        if (k->kind == K_OVERRIDE)
            return lg_fail_text(c, NULL, "--set %s: %s cannot be set with --set", set, shown);
        if (k->kind == K_GROUP || k->kind == K_GEARS) {
            if (last)
                return lg_fail_text(c, NULL, "--set %s: %s is a group; name a key inside it", set, shown);
            config_setting_t *child = config_setting_get_member(grp, comp);
            if (!child && k->kind == K_GEARS)
                return lg_fail_text(c, NULL, "--set %s: the model has no gears group", set);
            if (!child) {
                /* absent optional group: create it, the walk then checks what it needs */
                lgOrigin *o = lg_new_origin(c, NULL, 0, set);
                child = config_setting_add(grp, comp, CONFIG_TYPE_GROUP);
                if (!child || !o)
                    return lg_fail_text(c, NULL, "--set %s: cannot create %s", set, shown);
                config_setting_set_hook(child, o);
            } else if (!config_setting_is_group(child)) {
                char got[96];
                return lg_fail(c, child, "%s must be a group { ... } (got %s)", shown + skip,
                               lg_describe(child, got, sizeof got));
            }
            grp = child;
            if (k->kind == K_GEARS)
                in_gears = 1;
            else
                sc = k->sub;
            comp = dot + 1;
            continue;
        }
        if (!last)
            return lg_fail_text(c, NULL, "--set %s: %s is a value, not a group", set, shown);
        return lg_set_leaf(c, grp, k, eq + 1, set, shown);
    }
}

/* ------------------------------------------------------------------ */
/* Files and the public API                                            */

/* Whether gear g can take a command: extend, retract and hold move the
 * valve of a hydraulic jack; unlock works the down-lock. */
static bool lg_gear_takes(const lgGearDef *g, lgGearCommandKind k)
{
    return k == lg_command_unlock ? g->lock_present : g->actuator_law == lg_actuator_hydraulic;
}

static const char *const k_command_needs[] = {"actuator.law = hydraulic", "actuator.law = hydraulic",
                                              "actuator.law = hydraulic", "a side_stay.lock"};
static const char *const k_command_names[] = {"extend", "retract", "hold", "unlock"};

/* The scenario's gear commands against the model: named gears exist and
 * can take their command; an unnamed command reaches at least one gear. */
static int lg_check_gear_commands(lgCtx *c, config_setting_t *list, const lgScenarioDef *sd)
{
    const lgModelDef *m = &sd->model;
    for (int i = 0; i < sd->gear_command_count; i++) {
        const lgGearCommandDef *cmd = &sd->gear_commands[i];
        config_setting_t *e = list ? config_setting_get_elem(list, (unsigned)i) : NULL;
        config_setting_t *at = e ? lg_member_or_group(e, cmd->gear[0] ? "gear" : "command") : list;
        const char *what = k_command_names[cmd->command];
        if (!cmd->gear[0]) {
            int takers = 0;
            for (int g = 0; g < m->gear_count; g++)
                takers += lg_gear_takes(&m->gears[g], cmd->command);
            if (!takers)
                return lg_fail(c, at, "gear_commands[%d]: no gear of model %s can take '%s' (it needs %s)", i,
                               m->name, what, k_command_needs[cmd->command]);
            continue;
        }
        const lgGearDef *found = NULL;
        const char *names[LG_MAX_GEARS];
        for (int g = 0; g < m->gear_count; g++) {
            names[g] = m->gears[g].name;
            if (strcmp(m->gears[g].name, cmd->gear) == 0)
                found = &m->gears[g];
        }
        if (!found) {
            char hint[LG_NAME_MAX + 32];
            return lg_fail(c, at, "gear_commands[%d].gear '%s' is not a gear of model %s%s", i, cmd->gear, m->name,
                           lg_suggest(cmd->gear, names, (size_t)m->gear_count, hint, sizeof hint));
        }
        if (!lg_gear_takes(found, cmd->command))
            return lg_fail(c, at, "gear_commands[%d]: gear %s cannot take '%s' (it needs %s)", i, cmd->gear, what,
                           k_command_needs[cmd->command]);
    }
    return 0;
}

/* The scenario's `commands` against the model, with the rules a host's
 * lg_sim_command meets (model/lg_commands.h); a message points at the key. */
static int lg_check_commands(lgCtx *c, config_setting_t *list, const lgScenarioDef *sd)
{
    const lgGearDef *gears[LG_MAX_GEARS];
    for (int g = 0; g < sd->model.gear_count; g++)
        gears[g] = &sd->model.gears[g];
    for (int i = 0; i < sd->command_count; i++) {
        const lgCommandDef *cmd = &sd->commands[i];
        config_setting_t *e = list ? config_setting_get_elem(list, (unsigned)i) : NULL;
        for (int ch = 0; ch < lg_cmd_channels; ch++) {
            if (!(cmd->given & (1u << ch)))
                continue;
            char why[LG_MSG_MAX];
            const char *gear = lg_command_channel_per_gear((lgCommandChannel)ch) ? cmd->gear : NULL;
            if (lg_command_check(sd, gears, sd->model.gear_count, (lgCommandChannel)ch, gear,
                                 lg_command_def_value(cmd, (lgCommandChannel)ch), why, sizeof why)) {
                const char *key = lg_command_channel_key((lgCommandChannel)ch);
                config_setting_t *at = e ? lg_member_or_group(e, strstr(why, "' is not a gear") ? "gear" : key) : list;
                return lg_fail(c, at, "commands[%d]: %s", i, why);
            }
        }
    }
    return 0;
}

/* Every `@include "X"` of a file, before libconfig opens any: X must be a
 * regular file (libconfig would block on a FIFO). X resolves as libconfig
 * resolves it here: absolute as given, else from dir, the top file's folder
 * (libconfig 1.5 has one include folder per read, so an include inside an
 * include also resolves from the top file's folder). */
static int lg_check_includes(lgCtx *c, const char *path, const char *dir, int depth)
{
    if (depth > 10)
        return lg_fail_text(c, NULL, "%s: @include nests deeper than 10 files", path);
    FILE *f = lg_fopen_regular(path);
    if (!f)
        return 0; /* the caller reports an unreadable top file; an include's own error was given by its parent */
    char *line = NULL;
    size_t cap = 0;
    int lineno = 0, rc = 0;
    while (rc == 0 && getline(&line, &cap, f) >= 0) {
        lineno++;
        const char *q = line + strspn(line, " \t");
        if (strncmp(q, "@include", 8) != 0)
            continue;
        const char *open = strchr(q + 8, '"');
        const char *close = open ? strchr(open + 1, '"') : NULL;
        if (!close)
            continue; /* libconfig reports the syntax */
        char target[LG_PATH_MAX], full[2 * LG_PATH_MAX + 2];
        snprintf(target, sizeof target, "%.*s", (int)(close - open - 1), open + 1);
        if (target[0] == '/') { /* libconfig puts the include folder in front of every path */
            rc = lg_fail_text(c, NULL,
                              "%s:%d: @include \"%.200s\": an absolute path; an include is relative to the folder of "
                              "the file that includes it",
                              path, lineno, target);
            break;
        }
        if (!dir[0])
            snprintf(full, sizeof full, "%s", target);
        else
            snprintf(full, sizeof full, "%s/%s", dir, target);
        if (depth > 0) {
            /* libconfig (1.5 here) resolves every include from the top file's folder: an include inside an
             * included file in another folder would not be read from that file's folder, so it is refused
             * rather than read from elsewhere */
            char own[LG_PATH_MAX];
            snprintf(own, sizeof own, "%s", path);
            char *slash = strrchr(own, '/');
            if (slash)
                *slash = '\0';
            if (strcmp(own, dir) != 0 && !(strcmp(dir, ".") == 0 && !slash)) {
                rc = lg_fail_text(c, NULL,
                                  "%s:%d: @include \"%.200s\": an include inside a file included from another folder "
                                  "(%.200s) cannot be resolved from that file's own folder (libconfig %d.%d resolves "
                                  "every include from the top file's, %.200s): include the file from the top file",
                                  path, lineno, target, own, LIBCONFIG_VER_MAJOR, LIBCONFIG_VER_MINOR, dir);
                break;
            }
        }
        FILE *inc = lg_fopen_regular(full);
        if (!inc) {
            rc = lg_fail_text(c, NULL, "%s:%d: @include \"%.200s\": cannot read %.400s: %s", path, lineno, target,
                              full, lg_file_error_text(errno));
            break;
        }
        struct stat sb;
        if (fstat(fileno(inc), &sb) == 0 && sb.st_size > LG_CONFIG_FILE_MAX) {
            fclose(inc);
            rc = lg_fail_text(c, NULL, "%s:%d: @include \"%.200s\": %lld bytes, larger than a model or scenario file "
                                       "may be (%d MB)",
                              path, lineno, target, (long long)sb.st_size, LG_CONFIG_FILE_MAX >> 20);
            break;
        }
        fclose(inc);
        rc = lg_check_includes(c, full, dir, depth + 1);
    }
    free(line);
    fclose(f);
    return rc;
}

/* `from` (may be NULL): the scenario's `model =` setting, named in the message. */
static int lg_read_file(lgCtx *c, config_t *cfg, const char *path, const config_setting_t *from)
{
    FILE *f = lg_fopen_regular(path); /* never a FIFO (a hang) or a device */
    int e = errno;
    struct stat sb;
    if (f && fstat(fileno(f), &sb) == 0 && sb.st_size > LG_CONFIG_FILE_MAX) {
        /* libconfig's reader slows with the square of a line's length: a huge file would stall the run */
        fclose(f);
        return lg_fail_text(c, NULL, "%s: %lld bytes, larger than a model or scenario file may be (%d MB)", path,
                            (long long)sb.st_size, LG_CONFIG_FILE_MAX >> 20);
    }
    if (f) {
        /* a file that opens but cannot be read fails on its first byte */
        errno = 0;
        int unreadable = fgetc(f) == EOF && ferror(f);
        e = errno;
        fclose(f);
        if (!unreadable) {
            /* includes resolve from the including file's folder, not the current directory */
            char dir[LG_PATH_MAX];
            snprintf(dir, sizeof dir, "%s", path);
            char *slash = strrchr(dir, '/');
            if (slash)
                slash[slash == dir ? 1 : 0] = '\0'; /* "/x.cfg": the root */
            else
                snprintf(dir, sizeof dir, ".");
            int rc = lg_check_includes(c, path, dir, 0);
            if (rc)
                return rc;
            config_set_include_dir(cfg, dir);
            /* by name, so that libconfig records each setting's file */
            if (config_read_file(cfg, path) == CONFIG_TRUE)
                return 0;
            if (config_error_type(cfg) != CONFIG_ERR_FILE_IO) {
                const char *file = config_error_file(cfg) ? config_error_file(cfg) : path;
                return lg_fail_text(c, NULL, "%s:%d: %s", file, config_error_line(cfg), config_error_text(cfg));
            }
            e = errno ? errno : EIO;
        }
    }
    if (from)
        return lg_fail(c, from, "cannot read model file %s: %s", path, lg_file_error_text(e));
    return lg_fail_text(c, NULL, "cannot read %s: %s", path, lg_file_error_text(e));
}

/* A tree from text in memory, named LABEL in messages. An @include needs
 * the folder of a file to resolve from, which text has not: refused. */
static int lg_read_text(lgCtx *c, config_t *cfg, const char *label, const char *text)
{
    size_t size = strlen(text);
    if (size > LG_CONFIG_FILE_MAX)
        return lg_fail_text(c, NULL, "%s: %zu bytes, larger than a model or scenario may be (%d MB)", label, size,
                            LG_CONFIG_FILE_MAX >> 20);
    int lineno = 1;
    for (const char *line = text; *line; lineno++) {
        const char *q = line + strspn(line, " \t");
        if (strncmp(q, "@include", 8) == 0) { /* libconfig takes @include only at the start of a line */
            const char *open = strchr(q + 8, '"');
            const char *end = strchr(q, '\n');
            const char *close = open && (!end || open < end) ? strchr(open + 1, '"') : NULL;
            int n = close && (!end || close < end) ? (int)(close - open - 1) : 0;
            return lg_fail_text(c, NULL,
                                "%s:%d: @include \"%.*s\": text in memory has no folder to resolve an include "
                                "from; put the included settings into the text, or load it from a file",
                                label, lineno, n > 200 ? 200 : n, n ? open + 1 : "");
        }
        const char *nl = strchr(line, '\n');
        if (!nl)
            break;
        line = nl + 1;
    }
    if (c->text_count < (int)(sizeof c->texts / sizeof c->texts[0]))
        c->texts[c->text_count++] = (lgTextTree){cfg, label};
    if (config_read_string(cfg, text) == CONFIG_TRUE)
        return 0;
    return lg_fail_text(c, NULL, "%s:%d: %s", label, config_error_line(cfg), config_error_text(cfg));
}

static int lg_copy_path(lgCtx *c, char *dst, const char *src)
{
    if (strlen(src) >= LG_PATH_MAX)
        return lg_fail_text(c, NULL, "%s: path too long (at most %d characters)", src, LG_PATH_MAX - 1);
    strcpy(dst, src);
    return 0;
}

/* The model tree: merge override, apply model --sets, validate. */
static int lg_build_model(lgCtx *c, config_t *mdl, const config_setting_t *override, const char *const *sets,
                          int set_count, lgModelDef *out)
{
    int rc;
    if (override && (rc = lg_merge(c, config_root_setting(mdl), override, "")))
        return rc;
    for (int i = 0; i < set_count; i++)
        if (strncmp(sets[i], "model.", 6) == 0 && (rc = lg_apply_set(c, mdl, &lg_model_schema, sets[i], "model")))
            return rc;
    return lg_walk(c, &lg_model_schema, config_root_setting(mdl), "", (char *)out);
}

int lg_config_load_model(const char *model_path, lgModelDef *out, lgError *err)
{
    lgCtx c = {.err = err, .file = model_path};
    config_t mdl;
    int rc;
    err->message[0] = '\0';
    lg_default_model(out);
    config_init(&mdl);
    if (!(rc = lg_read_file(&c, &mdl, model_path, NULL)) && !(rc = lg_copy_path(&c, out->source_path, model_path)))
        rc = lg_build_model(&c, &mdl, NULL, NULL, 0, out);
    if (!rc && c.oom)
        rc = lg_fail_text(&c, NULL, "out of memory");
    config_destroy(&mdl);
    lg_free_origins(&c);
    return rc;
}

/* The model path is relative to the scenario file's folder. */
static int lg_model_path(lgCtx *c, const char *scenario_path, const config_setting_t *ms, char *out)
{
    return lg_resolve_path(c, scenario_path, ms, "model", out);
}

/* The static case's gears are the model's, and it is no drop test. */
static int lg_check_static_gears(lgCtx *c, config_t *scn, const char *scenario_path, const char *model_path,
                                 const lgScenarioDef *out)
{
    const char *names[LG_MAX_GEARS];
    char hint[LG_NAME_MAX + 32];
    c->file = scenario_path;
    if (out->drop_test.enabled)
        return lg_fail(c, config_lookup(scn, "static_loads"),
                       "static_loads and drop_test cannot be combined: a static case holds the airframe fixed");
    for (int i = 0; i < out->model.gear_count; i++)
        names[i] = out->model.gears[i].name;
    config_setting_t *list = config_lookup(scn, "static_loads.reactions");
    for (int r = 0; r < out->static_loads.reaction_count; r++) {
        const char *gear = out->static_loads.reactions[r].gear;
        int found = 0;
        for (int i = 0; i < out->model.gear_count; i++)
            found |= strcmp(names[i], gear) == 0;
        if (!found) {
            config_setting_t *el = list ? config_setting_get_elem(list, (unsigned)r) : NULL;
            return lg_fail(c, el ? config_setting_get_member(el, "gear") : list,
                           "static_loads.reactions[%d].gear '%s' is not a gear of model %s%s", r, gear, model_path,
                           lg_suggest(gear, names, (size_t)out->model.gear_count, hint, sizeof hint));
        }
        const lgStaticReactionDef *rd = &out->static_loads.reactions[r];
        config_setting_t *el = list ? config_setting_get_elem(list, (unsigned)r) : NULL;
        if (rd->stroke_m >= 0.0) {
            for (int i = 0; i < out->model.gear_count; i++)
                if (strcmp(names[i], gear) == 0 && rd->stroke_m > out->model.gears[i].oleo.stroke_m)
                    return lg_fail(c, el ? config_setting_get_member(el, "stroke_m") : list,
                                   "static_loads.reactions[%d].stroke_m = %g is beyond gear '%s''s oleo stroke_m = %g",
                                   r, rd->stroke_m, gear, out->model.gears[i].oleo.stroke_m);
        } else if (rd->stroke_m != -1.0) {
            return lg_fail(c, el ? config_setting_get_member(el, "stroke_m") : list,
                           "static_loads.reactions[%d].stroke_m = %g: -1 (free) or a stroke >= 0", r, rd->stroke_m);
        }
        if (rd->twist_nm != 0.0 && rd->pivot_friction != 0.0)
            return lg_fail(c, el ? config_setting_get_member(el, "twist_nm") : list,
                           "static_loads.reactions[%d]: twist_nm and pivot_friction both twist the patch; give one", r);
        if (rd->swivel_deg != 0.0) {
            const lgGearDef *g = NULL;
            for (int i = 0; i < out->model.gear_count; i++)
                if (strcmp(names[i], gear) == 0)
                    g = &out->model.gears[i];
            config_setting_t *at = el ? config_setting_get_member(el, "swivel_deg") : list;
            if (g->steering.mode == lg_steer_fixed)
                return lg_fail(c, at,
                               "static_loads.reactions[%d].swivel_deg: gear '%s' has no swivel (steering.mode fixed)",
                               r, gear);
            if (fabs(rd->swivel_deg) > g->steering.max_angle_deg)
                return lg_fail(c, at,
                               "static_loads.reactions[%d].swivel_deg = %g is beyond gear '%s''s swivel limit "
                               "steering.max_angle_deg = %g",
                               r, rd->swivel_deg, gear, g->steering.max_angle_deg);
        }
    }
    return 0;
}

/* The scenario from its file, or from scenario_text (then scenario_path is
 * its label); the model from model_text when given, else from the file the
 * scenario's model key names. */
static int lg_load_scenario(const char *scenario_path, const char *scenario_text, const char *model_text,
                            const char *const *sets, int set_count, lgScenarioDef *out, lgError *err)
{
    lgCtx c = {.err = err, .file = scenario_path};
    config_t scn, mdl;
    char model_path[LG_PATH_MAX];
    int rc;
    err->message[0] = '\0';
    lg_default_scenario(out);
    config_init(&scn);
    config_init(&mdl);

    rc = scenario_text ? lg_read_text(&c, &scn, scenario_path, scenario_text)
                       : lg_read_file(&c, &scn, scenario_path, NULL);
    if (rc || (rc = lg_copy_path(&c, out->source_path, scenario_path)))
        goto done;
    for (int i = 0; i < set_count; i++)
        if (strncmp(sets[i], "model.", 6) != 0 && (rc = lg_apply_set(&c, &scn, &lg_scenario_schema, sets[i], "")))
            goto done;
    config_setting_t *root = config_root_setting(&scn);
    if (!config_setting_get_member(root, "model") && config_setting_get_member(root, "airframe") &&
        config_setting_get_member(root, "gears"))
        rc = lg_fail_text(&c, NULL,
                          "%s: this is a model file (it has airframe and gears); lgsim runs a scenario, which names "
                          "its model with model = \"...\" (see docs/reference/scenario.md and lgsim list)",
                          scenario_path);
    if (!rc && model_text && !config_setting_get_member(root, "model")) {
        /* the model is the text: the scenario need not name a file */
        config_setting_t *ms = config_setting_add(root, "model", CONFIG_TYPE_STRING);
        if (!ms || !config_setting_set_string(ms, LG_MODEL_TEXT_ORIGIN))
            c.oom = 1;
    }
    if (rc || (rc = lg_walk(&c, &lg_scenario_schema, root, "", (char *)out)))
        goto done;

    config_setting_t *ms = config_setting_get_member(root, "model"); /* a string: checked by the walk */
    if (model_text) {
        snprintf(model_path, sizeof model_path, "%s", LG_MODEL_TEXT_ORIGIN);
        rc = lg_read_text(&c, &mdl, model_path, model_text);
    } else if (!(rc = lg_model_path(&c, scenario_path, ms, model_path))) {
        rc = lg_read_file(&c, &mdl, model_path, ms);
    }
    if (rc || (rc = lg_copy_path(&c, out->model.source_path, model_path)))
        goto done;
    c.file = model_path;
    if ((rc = lg_build_model(&c, &mdl, config_setting_get_member(root, "model_override"), sets, set_count,
                             &out->model)))
        goto done;

    if (out->drop_test.enabled) {
        const char *names[LG_MAX_GEARS];
        char hint[LG_NAME_MAX + 32];
        int found = 0;
        for (int i = 0; i < out->model.gear_count; i++) {
            names[i] = out->model.gears[i].name;
            found |= strcmp(names[i], out->drop_test.gear) == 0;
        }
        if (!found) {
            c.file = scenario_path;
            rc = lg_fail(&c, config_lookup(&scn, "drop_test.gear"), "drop_test.gear '%s' is not a gear of model %s%s",
                         out->drop_test.gear, model_path,
                         lg_suggest(out->drop_test.gear, names, (size_t)out->model.gear_count, hint, sizeof hint));
        }
    }
    if (!rc && out->static_loads.enabled)
        rc = lg_check_static_gears(&c, &scn, scenario_path, model_path, out);
    if (!rc && out->rolling_road.enabled) {
        bool deck_moves = out->deck.history_path[0] != '\0';
        for (int k = 0; k < lg_deck_axes; k++)
            deck_moves = deck_moves || out->deck.sinusoid_count[k] > 0;
        const char *other = out->drop_test.enabled ? "drop_test (the carriage is the rig)"
                            : out->static_loads.enabled ? "static_loads (a static case holds the airframe already)"
                            : deck_moves ? "deck motion (the rig's road is level and at rest but for its run)"
                                         : NULL;
        if (other) {
            c.file = scenario_path;
            rc = lg_fail(&c, config_lookup(&scn, "rolling_road"), "rolling_road cannot be combined with %s", other);
        }
    }
    if (!rc && out->model.airframe.aero_present && config_lookup(&scn, "environment.lift.zero_lift_alpha_deg")) {
        c.file = scenario_path;
        rc = lg_fail(&c, config_lookup(&scn, "environment.lift.zero_lift_alpha_deg"),
                     "environment.lift.zero_lift_alpha_deg is not used with model %s: its airframe.aero gives the lift "
                     "against the angle of attack (lift_0, lift_alpha_per_rad); remove it",
                     model_path);
    }
    if (!rc && !out->model.airframe.aero_present && !out->environment.lift_scaled) {
        c.file = scenario_path;
        rc = lg_fail(&c, config_lookup(&scn, "environment.lift.scaled"),
                     "environment.lift.scaled = false keeps the data's own lift, but model %s has no airframe.aero "
                     "group",
                     model_path);
    }
    if (!rc) {
        c.file = scenario_path;
        rc = lg_check_gear_commands(&c, config_setting_get_member(root, "gear_commands"), out);
    }
    if (!rc) {
        c.file = scenario_path;
        rc = lg_check_commands(&c, config_setting_get_member(root, "commands"), out);
    }
    if (!rc && out->arresting.present && !out->model.hook.present) {
        c.file = scenario_path;
        rc = lg_fail(&c, config_lookup(&scn, "arresting_gear"),
                     "arresting_gear needs a model with a hook (model %s has no hook group)", model_path);
    }
done:
    if (!rc && c.oom)
        rc = lg_fail_text(&c, NULL, "out of memory");
    config_destroy(&scn);
    config_destroy(&mdl);
    lg_free_origins(&c);
    return rc;
}

int lg_config_load_scenario(const char *scenario_path, const char *const *sets, int set_count, lgScenarioDef *out,
                            lgError *err)
{
    return lg_load_scenario(scenario_path, NULL, NULL, sets, set_count, out, err);
}

int lg_config_load_scenario_text(const char *model_text, const char *scenario_text, const char *const *sets,
                                 int set_count, lgScenarioDef *out, lgError *err)
{
    return lg_load_scenario(LG_SCENARIO_TEXT_ORIGIN, scenario_text, model_text, sets, set_count, out, err);
}
