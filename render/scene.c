/* scene.c - scene.json (body shapes) and states.csv (poses) of a run. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lg_render_internal.h"

static void copy_str(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src ? src : "");
}

static void read_vec3(const lgJson *obj, const char *key, double v[3])
{
    const lgJson *a = lg_json_get(obj, key);
    if (a && a->type == lg_json_array && a->n == 3)
        for (int i = 0; i < 3; i++)
            v[i] = a->items[i].number;
}

static lgrShape shape_of(const char *s)
{
    if (!s) return lgr_shape_none;
    if (strcmp(s, "airframe") == 0) return lgr_shape_airframe;
    if (strcmp(s, "cylinder") == 0) return lgr_shape_cylinder;
    if (strcmp(s, "box") == 0) return lgr_shape_box;
    if (strcmp(s, "wheel") == 0) return lgr_shape_wheel;
    if (strcmp(s, "sphere") == 0) return lgr_shape_sphere;
    return lgr_shape_none;   /* unknown shapes are not drawn */
}

int lgr_gear_index(const lgrScene *s, const char *name)
{
    for (int i = 0; i < s->ngears; i++)
        if (strcmp(s->gears[i].name, name) == 0)
            return i;
    return -1;
}

static int add_gear(lgrScene *s, const char *name)
{
    int gi = lgr_gear_index(s, name);
    if (gi >= 0 || !name || !*name)
        return gi;
    lgrGear *ng = realloc(s->gears, (size_t)(s->ngears + 1) * sizeof *ng);
    if (!ng)
        return -1;
    s->gears = ng;
    lgrGear *g = &s->gears[s->ngears];
    memset(g, 0, sizeof *g);
    copy_str(g->name, sizeof g->name, name);
    g->wheel_body = -1;
    return s->ngears++;
}

static void parse_cameras(lgrScene *s, const lgJson *cams)
{
    if (!cams || cams->type != lg_json_array || cams->n == 0)
        return;
    s->cameras = calloc((size_t)cams->n, sizeof *s->cameras);
    if (!s->cameras)
        return;
    for (int i = 0; i < cams->n; i++) {
        const lgJson *c = &cams->items[i];
        lgrCameraDef *d = &s->cameras[s->ncameras];
        if (c->type == lg_json_string) {          /* "side" */
            copy_str(d->name, sizeof d->name, c->string);
            copy_str(d->preset, sizeof d->preset, c->string);
        } else if (c->type == lg_json_object) {   /* {"name", "preset", "fov_deg", offsets} */
            const char *name = lg_json_string_or(c, "name", NULL);
            const char *preset = lg_json_string_or(c, "preset", name ? name : "chase");
            copy_str(d->name, sizeof d->name, name ? name : preset);
            copy_str(d->preset, sizeof d->preset, preset);
            d->fov_deg = lg_json_number_or(c, "fov_deg", 0);
            d->has_eye = lg_json_get(c, "eye_offset_m") != NULL;
            d->has_target = lg_json_get(c, "target_offset_m") != NULL;
            read_vec3(c, "eye_offset_m", d->eye_offset_m);
            read_vec3(c, "target_offset_m", d->target_offset_m);
        } else {
            continue;
        }
        s->ncameras++;
    }
}

int lgr_scene_load(const char *run_dir, lgrScene *s, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    s->airframe_body = -1;
    char path[4096];
    snprintf(path, sizeof path, "%s/scene.json", run_dir);
    char *text = lgr_read_file(path, NULL);
    if (!text) {
        lgr_seterr(err, errlen, "%s: cannot read", path);
        return -1;
    }
    char jerr[256];
    lgJson *root = lg_json_parse(text, jerr, sizeof jerr);
    free(text);
    if (!root || root->type != lg_json_object) {
        lgr_seterr(err, errlen, "%s: %s", path, root ? "not an object" : jerr);
        lg_json_free(root);
        return -1;
    }
    /* scenario name: scene.json, else the directory name */
    const char *base = strrchr(run_dir, '/');
    base = (base && base[1]) ? base + 1 : run_dir;
    copy_str(s->scenario, sizeof s->scenario, lg_json_string_or(root, "scenario", base));
    copy_str(s->model, sizeof s->model, lg_json_string_or(root, "model", ""));
    const lgJson *surf = lg_json_get(root, "surface");
    copy_str(s->surface_kind, sizeof s->surface_kind, lg_json_string_or(surf, "kind", "runway"));
    s->surface_height_m = lg_json_number_or(surf, "height_m", 0.0);
    s->friction = lg_json_number_or(surf, "friction", 0.8);
    const lgJson *af = lg_json_get(root, "airframe");
    s->af_length_m = lg_json_number_or(af, "length_m", 8.86);
    s->af_span_m = lg_json_number_or(af, "span_m", 4.3);
    s->af_height_m = lg_json_number_or(af, "height_m", 2.3);
    s->af_nose_x_m = lg_json_number_or(af, "nose_x_m", 0.5 * s->af_length_m);
    const char *af_body = lg_json_string_or(af, "body", "airframe");

    const lgJson *bodies = lg_json_get(root, "bodies");
    int nb = (bodies && bodies->type == lg_json_array) ? bodies->n : 0;
    s->bodies = calloc((size_t)(nb ? nb : 1), sizeof *s->bodies);
    if (!s->bodies) {
        lg_json_free(root);
        lgr_seterr(err, errlen, "out of memory");
        return -1;
    }
    for (int i = 0; i < nb; i++) {
        const lgJson *b = &bodies->items[i];
        lgrBody *d = &s->bodies[s->nbodies];
        const char *name = lg_json_string_or(b, "name", NULL);
        if (!name)
            continue;
        copy_str(d->name, sizeof d->name, name);
        copy_str(d->role, sizeof d->role, lg_json_string_or(b, "role", ""));
        copy_str(d->gear, sizeof d->gear, lg_json_string_or(b, "gear", ""));
        d->shape = shape_of(lg_json_string_or(b, "shape", NULL));
        d->radius_m = lg_json_number_or(b, "radius_m", 0.05);
        d->length_m = lg_json_number_or(b, "length_m", 0.5);
        d->width_m = lg_json_number_or(b, "width_m", 0.2);
        d->size_m[0] = d->size_m[1] = d->size_m[2] = 0.1;
        read_vec3(b, "size_m", d->size_m);
        d->axis[0] = 0; d->axis[1] = 0; d->axis[2] = 1;
        read_vec3(b, "axis", d->axis);
        for (int k = 0; k < 7; k++)
            d->col[k] = -1;
        if (strcmp(d->name, af_body) == 0 || d->shape == lgr_shape_airframe)
            if (s->airframe_body < 0)
                s->airframe_body = s->nbodies;
        if (d->gear[0]) {
            int gi = add_gear(s, d->gear);
            if (gi >= 0 && (d->shape == lgr_shape_wheel || strcmp(d->role, "wheel") == 0)
                && s->gears[gi].wheel_body < 0)
                s->gears[gi].wheel_body = s->nbodies;
        }
        s->nbodies++;
    }
    const lgJson *gears = lg_json_get(root, "gears");
    if (gears && gears->type == lg_json_array)
        for (int i = 0; i < gears->n; i++)
            if (gears->items[i].type == lg_json_string)
                add_gear(s, gears->items[i].string);
    parse_cameras(s, lg_json_get(root, "cameras"));
    lg_json_free(root);

    /* states.csv columns */
    snprintf(path, sizeof path, "%s/states.csv", run_dir);
    s->states = lg_csv_load(path, err, errlen);
    if (!s->states) {
        lgr_scene_free(s);
        return -1;
    }
    if (s->states->nrows < 1 || lg_csv_col(s->states, "t_s") != 0) {
        lgr_seterr(err, errlen, "%s: needs a t_s first column and at least one row", path);
        lgr_scene_free(s);
        return -1;
    }
    static const char *pose_sfx[7] = { "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz" };
    char col[256];
    for (int i = 0; i < s->nbodies; i++)
        for (int k = 0; k < 7; k++) {
            snprintf(col, sizeof col, "%s.%s", s->bodies[i].name, pose_sfx[k]);
            s->bodies[i].col[k] = lg_csv_col(s->states, col);
        }
    static const char *xyz[3] = { "x", "y", "z" };
    for (int i = 0; i < s->ngears; i++) {
        lgrGear *g = &s->gears[i];
        for (int k = 0; k < 3; k++) {
            snprintf(col, sizeof col, "%s.actuator_a_%s_m", g->name, xyz[k]);
            g->act_a[k] = lg_csv_col(s->states, col);
            snprintf(col, sizeof col, "%s.actuator_b_%s_m", g->name, xyz[k]);
            g->act_b[k] = lg_csv_col(s->states, col);
            snprintf(col, sizeof col, "%s.contact_%s_m", g->name, xyz[k]);
            g->contact[k] = lg_csv_col(s->states, col);
            snprintf(col, sizeof col, "%s.tyre_f%s_n", g->name, xyz[k]);
            g->force[k] = lg_csv_col(s->states, col);
        }
        snprintf(col, sizeof col, "%s.stroke_m", g->name);
        g->stroke = lg_csv_col(s->states, col);
        snprintf(col, sizeof col, "%s.strut_angle_deg", g->name);
        g->angle = lg_csv_col(s->states, col);
        snprintf(col, sizeof col, "%s.bearing_force_n", g->name);
        g->bearing = lg_csv_col(s->states, col);
    }
    return 0;
}

void lgr_scene_free(lgrScene *s)
{
    free(s->bodies);
    free(s->gears);
    free(s->cameras);
    lg_csv_free(s->states);
    memset(s, 0, sizeof *s);
}

int lgr_frame_alloc(const lgrScene *s, lgrFrame *f)
{
    memset(f, 0, sizeof *f);
    f->pose = calloc((size_t)(s->nbodies + 1), sizeof *f->pose);
    f->gear = calloc((size_t)(s->ngears + 1), sizeof *f->gear);
    if (!f->pose || !f->gear) {
        lgr_frame_free(f);
        return -1;
    }
    return 0;
}

void lgr_frame_free(lgrFrame *f)
{
    free(f->pose);
    free(f->gear);
    f->pose = NULL;
    f->gear = NULL;
}

static void slerp(const double a[4], const double b_in[4], double u, double out[4])
{
    double b[4] = { b_in[0], b_in[1], b_in[2], b_in[3] };
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {   /* take the short way round */
        d = -d;
        for (int i = 0; i < 4; i++) b[i] = -b[i];
    }
    double wa = 1 - u, wb = u;
    if (d < 0.9995) {
        double th = acos(d), sn = sin(th);
        wa = sin((1 - u) * th) / sn;
        wb = sin(u * th) / sn;
    }
    double n = 0;
    for (int i = 0; i < 4; i++) {
        out[i] = wa * a[i] + wb * b[i];
        n += out[i] * out[i];
    }
    n = sqrt(n);
    for (int i = 0; i < 4; i++) out[i] = n > 0 ? out[i] / n : (i == 0);
}

/* Value of column c at the lerp point (row i, fraction u); NaN if absent. */
static double val(const lgCsv *c, int col, int i, int j, double u)
{
    if (col < 0)
        return NAN;
    double a = lg_csv_at(c, i, col), b = lg_csv_at(c, j, col);
    if (isnan(b)) return a;
    if (isnan(a)) return b;
    return a + (b - a) * u;
}

static bool vec3(const lgCsv *c, const int cols[3], int i, int j, double u, double out[3])
{
    bool ok = true;
    for (int k = 0; k < 3; k++) {
        out[k] = val(c, cols[k], i, j, u);
        ok = ok && isfinite(out[k]);
    }
    return ok;
}

void lgr_frame_sample(const lgrScene *s, double t, lgrFrame *f)
{
    const lgCsv *c = s->states;
    int n = c->nrows;
    /* binary search for the row pair bracketing t */
    int lo = 0, hi = n - 1;
    if (t <= lg_csv_at(c, 0, 0)) hi = 0;
    else if (t >= lg_csv_at(c, n - 1, 0)) lo = hi = n - 1;
    else {
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (lg_csv_at(c, mid, 0) <= t) lo = mid; else hi = mid;
        }
    }
    if (hi == 0) lo = 0;
    double ta = lg_csv_at(c, lo, 0), tb = lg_csv_at(c, hi, 0);
    double u = (hi != lo && tb > ta) ? (t - ta) / (tb - ta) : 0.0;
    f->t_s = t;
    for (int b = 0; b < s->nbodies; b++) {
        const lgrBody *bd = &s->bodies[b];
        lgrPose *p = &f->pose[b];
        p->valid = vec3(c, bd->col, lo, hi, u, p->p);
        double qa[4] = { 1, 0, 0, 0 }, qb[4] = { 1, 0, 0, 0 };
        bool qok = true;
        for (int k = 0; k < 4; k++) {
            if (bd->col[3 + k] < 0) { qok = false; break; }
            qa[k] = lg_csv_at(c, lo, bd->col[3 + k]);
            qb[k] = lg_csv_at(c, hi, bd->col[3 + k]);
        }
        if (qok && isfinite(qa[0] + qa[1] + qa[2] + qa[3] + qb[0] + qb[1] + qb[2] + qb[3]))
            slerp(qa, qb, u, p->q);
        else { p->q[0] = 1; p->q[1] = p->q[2] = p->q[3] = 0; }
    }
    for (int g = 0; g < s->ngears; g++) {
        const lgrGear *gd = &s->gears[g];
        lgrGearState *gs = &f->gear[g];
        gs->has_act = vec3(c, gd->act_a, lo, hi, u, gs->act_a) && vec3(c, gd->act_b, lo, hi, u, gs->act_b);
        gs->has_contact = vec3(c, gd->contact, lo, hi, u, gs->contact);
        gs->has_force = vec3(c, gd->force, lo, hi, u, gs->force);
        gs->stroke_m = val(c, gd->stroke, lo, hi, u);
        gs->angle_deg = val(c, gd->angle, lo, hi, u);
        gs->bearing_n = val(c, gd->bearing, lo, hi, u);
    }
}
