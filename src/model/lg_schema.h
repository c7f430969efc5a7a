/* lg_schema.h - the key tables of model and scenario files (internal).
 *
 * One lgKey row per key is the single source of its name, type, unit, range,
 * default and one-line meaning. The tables live in lg_keys.c; the loader reads files with them, the lg_default_*
 * initialisers (lg_model.c) apply their defaults, and lg_schema.c prints the
 * reference (lgsim_schema.h, docs/reference/). */
#ifndef LG_SCHEMA_H
#define LG_SCHEMA_H

#include <stddef.h>

#include "model/lg_model.h"

typedef enum lgKind {
    K_NUM,      /* double; int, int64 or float in the file */
    K_BOOL,     /* bool */
    K_STR,      /* char[size] */
    K_ENUM,     /* int, value = index into names */
    K_VEC3,     /* double[3]; array or list of 3 numbers */
    K_GROUP,    /* fixed sub-schema; offset = sub-object (0: the same object) */
    K_INT,      /* int; an integer in the file (no float) */
    K_LIST,     /* list of groups with the sub-schema (contact points); count at count_offset */
    K_PAIRS,    /* list of [x, y] number pairs (schedules, profiles), see lgPairs */
    K_GEARS,    /* group of gear groups named by the user; sub = the gear schema, offset/count_offset in lgModelDef */
    K_OVERRIDE, /* scenario model_override: must be a group, merged into the model tree */
} lgKind;

/* lgKey flags */
enum { OPT = 0, REQ = 1, UNIT_VEC = 2, NOSTORE = 4 };

typedef enum lgOp { R_NONE, R_GT, R_GE, R_LT, R_LE } lgOp;
typedef struct lgRange {
    lgOp lo_op;
    double lo;
    lgOp hi_op;
    double hi;
} lgRange;

/* K_PAIRS: where the count and the two arrays are, how many points, what the
 * numbers are called in messages, and the range of y; x must strictly increase. */
typedef struct lgPairs {
    size_t count_offset, x_offset, y_offset; /* into the group's object */
    int min, max;
    const char *x_name, *y_name;
    lgRange y_range;
} lgPairs;

struct lgSchema;
struct lgCtx;                  /* the loader's context (lg_config.c) */
struct config_setting_t;       /* libconfig */
typedef int (*lgCheckFn)(struct lgCtx *c, struct config_setting_t *grp, const char *path, void *obj);

/* The rule checks a table names (lg_config.c applies them). */
typedef enum lgCheckId {
    LG_CHECK_NONE = 0,
    LG_CHECK_ACTUATOR,
    LG_CHECK_AERO,
    LG_CHECK_AIRFRAME,
    LG_CHECK_ARRESTING,
    LG_CHECK_BRAKE,
    LG_CHECK_BRAKING,
    LG_CHECK_DECK,
    LG_CHECK_DROP_TEST,
    LG_CHECK_ROLLING_ROAD,
    LG_CHECK_HOOK,
    LG_CHECK_SHAPE,
    LG_CHECK_LIFT,
    LG_CHECK_LINK,
    LG_CHECK_SURFACE_SHAPE,
    LG_CHECK_INERTIA,
    LG_CHECK_LOCK,
    LG_CHECK_OBSTACLE,
    LG_CHECK_OLEO,
    LG_CHECK_PATCH,
    LG_CHECK_SCENARIO,
    LG_CHECK_SIDE_STAY,
    LG_CHECK_SINUSOID,
    LG_CHECK_STEERING,
    LG_CHECK_LOADS_DATA,
    LG_CHECK_STATIC_LOADS,
    LG_CHECK_COMMAND,
    LG_CHECK_COUNT
} lgCheckId;

typedef struct lgKey {
    const char *name;
    lgKind kind;
    unsigned flags;             /* REQ, UNIT_VEC, NOSTORE */
    const char *unit;           /* "-" when dimensionless or not a number; shown in "missing required key" */
    double def;                 /* default of an optional K_NUM / K_BOOL / K_ENUM / K_INT */
    lgRange range;              /* K_NUM, K_INT */
    size_t offset;              /* into the group's object */
    size_t size;                /* K_STR buffer size */
    const char *const *names;   /* K_ENUM, NULL-terminated */
    const struct lgSchema *sub; /* K_GROUP, K_LIST, K_GEARS */
    const char *when;           /* set: key is used (and required) only when the K_ENUM key */
    unsigned when_mask;         /* `when` of the same group has one of these values (bit v = value v); an error otherwise */
    size_t count_offset;        /* K_LIST, K_GEARS: the int count field in the same object */
    const lgPairs *pairs;       /* K_PAIRS */
    const char *doc;            /* one-line meaning (the reference's "Meaning" column) */
    const char *rule;           /* a rule a check function applies with other keys, e.g. "> stroke_m"; NULL: none */
    const char *def_text;       /* the default when it is not `def`: derived from other keys, or what an absent
                                 * optional group, list or string means; NULL: `def` (or none when required) */
} lgKey;

typedef struct lgSchema {
    const lgKey *keys;
    size_t count;
    lgCheckId check;     /* rules relating keys, run after the keys were read */
    size_t elem_size;    /* K_LIST, K_GEARS: element size ... */
    int max;             /* ... and maximum count */
} lgSchema;

/* The tables (lg_keys.c): the roots and the ones lg_model.c initialises. */
extern const lgSchema lg_model_schema;    /* a model file */
extern const lgSchema lg_scenario_schema; /* a scenario file (model_override: a model tree) */
extern const lgSchema lg_gear_schema;     /* gears.<name> */
extern const lgSchema lg_oleo_schema;     /* gears.<name>.oleo */
extern const lgSchema lg_tyre_schema;     /* gears.<name>.tyre */

/* Enum names the loader quotes in messages (lg_keys.c). */
extern const char *const lg_gear_types[];
extern const char *const lg_deck_motions[];
#define BIT(v) (1u << (v)) /* a `when_mask` bit */

/* Writes every key's table default into obj (the object the schema fills),
 * through sub-groups, list elements and gears; obj should be zeroed first.
 * Required keys get 0 (their `def`). */
void lg_schema_defaults(const lgSchema *sc, void *obj);

/* Whether v satisfies r; r as text with var the value's name, or NULL:
 * "> 0", "1 <= x <= 1.67" (var NULL), "h_m >= 0", "any". */
int lg_range_contains(const lgRange *r, double v);
const char *lg_range_text(const lgRange *r, const char *var, char *buf, size_t n);

/* The physical bounds every number of a unit keeps, whatever its key's own
 * range: masses, inertias and dampings far outside what any aircraft or
 * landing gear has (4.9e-324 kg, 1e300 N s/m) would make the solver's
 * arithmetic meaningless. Returns 1 and the magnitude bounds for a bounded
 * unit (|v| <= max_abs and, if v != 0, |v| >= min_abs), 0 for others. */
int lg_unit_bounds(const char *unit, double *min_abs, double *max_abs);

/* Shortest "%.15g" / "%.17g" text that reads back to the same double. */
const char *lg_schema_num(double v, char *buf, size_t n);

#endif
