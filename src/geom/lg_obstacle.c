/* lg_obstacle.c - wheel-obstacle contact: convex extruded sections against a
 * flat-cylinder tyre, penetration by libccd's MPR. See lg_obstacle.h. */
#include "geom/lg_obstacle.h"

#include <math.h>
#include <string.h>

#include <ccd/ccd.h>

/* MPR stops when the portal is this close to the Minkowski boundary (m). */
#define LG_OBSTACLE_MPR_TOL 1e-7
#define LG_OBSTACLE_MPR_ITER 200
/* The interior point handed to MPR moves this fraction of the way from the
 * obstacle's closest point toward its middle, and at most this fraction of
 * the tyre's radius or half width (see lg_obstacle_contact). */
#define LG_OBSTACLE_INSET_FRAC 0.05
#define LG_OBSTACLE_INSET_MAX 0.25
/* Extra MPR passes along the last normal, until it moves less than this (rad). */
#define LG_OBSTACLE_REFINE 4
#define LG_OBSTACLE_NORMAL_TOL 1e-6

typedef struct lgObstacleQuery {
    const lgObstacle *ob;
    double centre[3];               /* per-query interior point (see inset) */
} lgObstacleQuery;

typedef struct lgWheelQuery {
    double c[3], a[3], r, half_w;
    double centre[3];               /* interior point handed to MPR (see the ray alignment) */
} lgWheelQuery;

static double lg_clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* ---- definition check and build ---------------------------------------- */

static bool lg_pos_finite(double v) { return isfinite(v) && v > 0.0; }

const char *lg_obstacle_check(const lgObstacleDef *def)
{
    if (!def)
        return "no obstacle definition";
    if (!lg_pos_finite(def->width_m))
        return "width_m must be > 0";
    if (!isfinite(def->x_m) || !isfinite(def->y_m))
        return "x_m and y_m must be finite";
    switch (def->shape) {
    case lg_obstacle_box:
    case lg_obstacle_bump:
    case lg_obstacle_ramp:
        if (!lg_pos_finite(def->length_m))
            return "length_m must be > 0";
        if (!lg_pos_finite(def->height_m))
            return "height_m must be > 0";
        return NULL;
    case lg_obstacle_profile: {
        int n = def->profile_count;
        if (n < 2 || n > LG_MAX_PROFILE_POINTS)
            return "a profile needs 2 to LG_MAX_PROFILE_POINTS points";
        double hmax = 0.0;
        for (int i = 0; i < n; i++) {
            if (!isfinite(def->profile_x_m[i]) || !isfinite(def->profile_h_m[i]))
                return "profile points must be finite";
            if (def->profile_h_m[i] < 0.0)
                return "profile heights must be >= 0";
            if (i > 0 && !(def->profile_x_m[i] > def->profile_x_m[i - 1]))
                return "profile x must increase strictly";
            if (def->profile_h_m[i] > hmax)
                hmax = def->profile_h_m[i];
        }
        if (!(hmax > 0.0))
            return "a profile needs some height > 0";
        for (int i = 1; i + 1 < n; i++) {
            double dx0 = def->profile_x_m[i] - def->profile_x_m[i - 1];
            double dh0 = def->profile_h_m[i] - def->profile_h_m[i - 1];
            double dx1 = def->profile_x_m[i + 1] - def->profile_x_m[i];
            double dh1 = def->profile_h_m[i + 1] - def->profile_h_m[i];
            /* a left turn in (x, h) is a dip: MPR needs convex, so refuse
             * rather than silently fill it (split it into two profiles) */
            double turn = dx0 * dh1 - dh0 * dx1;
            if (turn > 1e-12 * (fabs(dx0) + fabs(dh0)) * (fabs(dx1) + fabs(dh1)))
                return "profile is not convex (h must be concave in x)";
        }
        return NULL;
    }
    }
    return "unknown obstacle shape";
}

static void lg_poly_add(lgObstacle *ob, double x, double z)
{
    int n = ob->vertex_count;
    if (n > 0 && ob->vx_m[n - 1] == x && ob->vz_m[n - 1] == z)
        return; /* profile end at h = 0 coincides with its baseline corner */
    ob->vx_m[n] = x;
    ob->vz_m[n] = z;
    ob->vertex_count = n + 1;
}

int lg_obstacle_init(lgObstacle *ob, const lgObstacleDef *def)
{
    memset(ob, 0, sizeof *ob);
    if (lg_obstacle_check(def))
        return -1;
    ob->shape = def->shape;
    ob->y_min_m = def->y_m - 0.5 * def->width_m;
    ob->y_max_m = def->y_m + 0.5 * def->width_m;
    double L = def->length_m, h = def->height_m, x = def->x_m;
    /* polygons all go: baseline forward, then back over the top */
    switch (def->shape) {
    case lg_obstacle_box:
        lg_poly_add(ob, x - 0.5 * L, 0.0);
        lg_poly_add(ob, x + 0.5 * L, 0.0);
        lg_poly_add(ob, x + 0.5 * L, -h);
        lg_poly_add(ob, x - 0.5 * L, -h);
        break;
    case lg_obstacle_ramp:
        lg_poly_add(ob, x, 0.0);
        lg_poly_add(ob, x + L, 0.0);
        lg_poly_add(ob, x + L, -h);
        break;
    case lg_obstacle_profile: {
        int n = def->profile_count;
        lg_poly_add(ob, x + def->profile_x_m[0], 0.0);
        lg_poly_add(ob, x + def->profile_x_m[n - 1], 0.0);
        for (int i = n - 1; i >= 0; i--)
            lg_poly_add(ob, x + def->profile_x_m[i], -def->profile_h_m[i]);
        if (ob->vertex_count > 1 && ob->vx_m[ob->vertex_count - 1] == ob->vx_m[0] &&
            ob->vz_m[ob->vertex_count - 1] == ob->vz_m[0])
            ob->vertex_count--; /* closed back onto the first corner */
        break;
    }
    case lg_obstacle_bump:
        /* circle through the chord ends (x -+ L/2, 0) and the crest (x, -h) */
        ob->bump_r_m = (0.25 * L * L + h * h) / (2.0 * h);
        ob->bump_cx_m = x;
        ob->bump_cz_m = ob->bump_r_m - h;
        ob->chord_x0_m = x - 0.5 * L;
        ob->chord_x1_m = x + 0.5 * L;
        ob->interior_x_m = x;
        ob->interior_z_m = -0.5 * h;
        break;
    }

    if (ob->shape == lg_obstacle_bump) {
        /* taller than a half disc: the section bulges past the chord ends */
        double half = ob->bump_cz_m < 0.0 ? ob->bump_r_m : 0.5 * L;
        ob->lo_m[0] = x - half;
        ob->hi_m[0] = x + half;
        ob->lo_m[2] = -h;
    } else {
        double sx = 0.0, sz = 0.0;
        ob->lo_m[0] = ob->hi_m[0] = ob->vx_m[0];
        ob->lo_m[2] = 0.0;
        for (int i = 0; i < ob->vertex_count; i++) {
            sx += ob->vx_m[i];
            sz += ob->vz_m[i];
            ob->lo_m[0] = fmin(ob->lo_m[0], ob->vx_m[i]);
            ob->hi_m[0] = fmax(ob->hi_m[0], ob->vx_m[i]);
            ob->lo_m[2] = fmin(ob->lo_m[2], ob->vz_m[i]);
        }
        /* vertex mean of a convex polygon with area: strictly inside */
        ob->interior_x_m = sx / ob->vertex_count;
        ob->interior_z_m = sz / ob->vertex_count;
    }
    ob->lo_m[1] = ob->y_min_m;
    ob->hi_m[1] = ob->y_max_m;
    ob->hi_m[2] = 0.0;
    return 0;
}

/* ---- section geometry (x, z) -------------------------------------------- */

/* Orientation of the stored polygons: baseline forward then back over the
 * top is clockwise in (x, z) with z down, so inside is cross <= 0. */
static bool lg_poly_inside(const lgObstacle *ob, double px, double pz)
{
    int n = ob->vertex_count;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        double ex = ob->vx_m[j] - ob->vx_m[i], ez = ob->vz_m[j] - ob->vz_m[i];
        double cr = ex * (pz - ob->vz_m[i]) - ez * (px - ob->vx_m[i]);
        if (cr > 0.0)
            return false;
    }
    return true;
}

/* Closest point of the (filled) section to (px, pz). */
static void lg_section_closest(const lgObstacle *ob, double px, double pz, double *qx, double *qz)
{
    if (ob->shape == lg_obstacle_bump) {
        double dx = px - ob->bump_cx_m, dz = pz - ob->bump_cz_m;
        double d = sqrt(dx * dx + dz * dz);
        if (d <= ob->bump_r_m && pz <= 0.0) {
            *qx = px;
            *qz = pz;
            return;
        }
        /* on the chord ... */
        double bx = lg_clamp(px, ob->chord_x0_m, ob->chord_x1_m), bz = 0.0;
        double best = (px - bx) * (px - bx) + pz * pz;
        /* ... or on the arc, if the radial projection lies above the surface */
        if (d > 0.0) {
            double ax = ob->bump_cx_m + ob->bump_r_m * dx / d, az = ob->bump_cz_m + ob->bump_r_m * dz / d;
            double da = (px - ax) * (px - ax) + (pz - az) * (pz - az);
            if (az <= 0.0 && da < best) {
                bx = ax;
                bz = az;
            }
        }
        *qx = bx;
        *qz = bz;
        return;
    }
    if (lg_poly_inside(ob, px, pz)) {
        *qx = px;
        *qz = pz;
        return;
    }
    double best = INFINITY;
    int n = ob->vertex_count;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        double ex = ob->vx_m[j] - ob->vx_m[i], ez = ob->vz_m[j] - ob->vz_m[i];
        double ee = ex * ex + ez * ez;
        double t = ee > 0.0 ? lg_clamp(((px - ob->vx_m[i]) * ex + (pz - ob->vz_m[i]) * ez) / ee, 0.0, 1.0) : 0.0;
        double cx = ob->vx_m[i] + t * ex, cz = ob->vz_m[i] + t * ez;
        double d = (px - cx) * (px - cx) + (pz - cz) * (pz - cz);
        if (d < best) {
            best = d;
            *qx = cx;
            *qz = cz;
        }
    }
}

/* ---- ccd callbacks ------------------------------------------------------ */

static void lg_obstacle_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out)
{
    const lgObstacle *ob = ((const lgObstacleQuery *)obj)->ob;
    double dx = dir->v[0], dy = dir->v[1], dz = dir->v[2];
    double sx = ob->interior_x_m, sz = ob->interior_z_m;
    double sy = dy > 0.0 ? ob->y_max_m : (dy < 0.0 ? ob->y_min_m : 0.5 * (ob->y_min_m + ob->y_max_m));
    if (ob->shape == lg_obstacle_bump) {
        double n = sqrt(dx * dx + dz * dz);
        if (n > 0.0) {
            double az = ob->bump_cz_m + ob->bump_r_m * dz / n;
            if (az <= 0.0) { /* the disc's extreme point is on the arc above the surface */
                sx = ob->bump_cx_m + ob->bump_r_m * dx / n;
                sz = az;
            } else { /* else the best point of the segment is a chord end */
                sx = dx >= 0.0 ? ob->chord_x1_m : ob->chord_x0_m;
                sz = 0.0;
            }
        }
    } else {
        double best = -INFINITY;
        for (int i = 0; i < ob->vertex_count; i++) {
            double s = dx * ob->vx_m[i] + dz * ob->vz_m[i];
            if (s > best) {
                best = s;
                sx = ob->vx_m[i];
                sz = ob->vz_m[i];
            }
        }
    }
    out->v[0] = sx;
    out->v[1] = sy;
    out->v[2] = sz;
}

static void lg_obstacle_centre(const void *obj, ccd_vec3_t *c)
{
    const lgObstacleQuery *q = obj;
    for (int k = 0; k < 3; k++)
        c->v[k] = q->centre[k];
}

static void lg_wheel_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out)
{
    const lgWheelQuery *w = obj;
    double d[3] = {dir->v[0], dir->v[1], dir->v[2]};
    double da = d[0] * w->a[0] + d[1] * w->a[1] + d[2] * w->a[2];
    double p[3] = {d[0] - da * w->a[0], d[1] - da * w->a[1], d[2] - da * w->a[2]};
    double pn = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    double rs = pn > 1e-15 ? w->r / pn : 0.0;
    double as = da > 0.0 ? w->half_w : (da < 0.0 ? -w->half_w : 0.0);
    for (int k = 0; k < 3; k++)
        out->v[k] = w->c[k] + rs * p[k] + as * w->a[k];
}

static void lg_wheel_centre(const void *obj, ccd_vec3_t *c)
{
    const lgWheelQuery *w = obj;
    for (int k = 0; k < 3; k++)
        c->v[k] = w->centre[k];
}

static bool lg_unit_dir(const ccd_vec3_t *dir, double n[3])
{
    double l = sqrt(dir->v[0] * dir->v[0] + dir->v[1] * dir->v[1] + dir->v[2] * dir->v[2]);
    if (!(l > 0.0) || !isfinite(l))
        return false;
    for (int k = 0; k < 3; k++)
        n[k] = dir->v[k] / l;
    return true;
}

/* ---- queries -------------------------------------------------------------- */

/* Normalised copy of the wheel; false if it is degenerate. */
static bool lg_wheel_query(const lgWheelShape *wheel, lgWheelQuery *w)
{
    double an = sqrt(wheel->axle[0] * wheel->axle[0] + wheel->axle[1] * wheel->axle[1] + wheel->axle[2] * wheel->axle[2]);
    if (!(an > 0.0) || !isfinite(an) || !(wheel->radius_m > 0.0) || !(wheel->width_m >= 0.0))
        return false;
    for (int k = 0; k < 3; k++) {
        w->c[k] = w->centre[k] = wheel->centre_m[k];
        w->a[k] = wheel->axle[k] / an;
        if (!isfinite(w->c[k]))
            return false;
    }
    w->r = wheel->radius_m;
    w->half_w = 0.5 * wheel->width_m;
    return true;
}

static bool lg_bounds_overlap(const lgObstacle *ob, const lgWheelQuery *w)
{
    for (int k = 0; k < 3; k++) {
        /* a disc's extent along axis k: r sin(angle to the axle) + half width cos */
        double e = w->r * sqrt(fmax(0.0, 1.0 - w->a[k] * w->a[k])) + w->half_w * fabs(w->a[k]);
        if (w->c[k] - e > ob->hi_m[k] || w->c[k] + e < ob->lo_m[k])
            return false;
    }
    return true;
}

bool lg_obstacle_may_touch(const lgObstacle *ob, const lgWheelShape *wheel)
{
    lgWheelQuery w;
    return lg_wheel_query(wheel, &w) && lg_bounds_overlap(ob, &w);
}

bool lg_obstacle_contact(const lgObstacle *ob, const lgWheelShape *wheel, lgObstacleContact *out)
{
    memset(out, 0, sizeof *out);
    lgWheelQuery w;
    if (!lg_wheel_query(wheel, &w) || !lg_bounds_overlap(ob, &w))
        return false;

    /* MPR measures depth along the ray through the two centres. Put the
     * obstacle's centre just inside its point closest to the wheel centre,
     * and shift the wheel's centre by the same vector, so the ray is the
     * closest-point direction - the exact normal for a wheel rolling in the
     * section's plane - and a wheel near a step's edge gets the top face or
     * the corner, not whatever face the obstacle's middle looks at. */
    lgObstacleQuery q = {.ob = ob};
    double qc[3], in[3], s[3];
    lg_section_closest(ob, w.c[0], w.c[2], &qc[0], &qc[2]);
    qc[1] = lg_clamp(w.c[1], ob->y_min_m, ob->y_max_m);
    in[0] = ob->interior_x_m;
    in[1] = 0.5 * (ob->y_min_m + ob->y_max_m);
    in[2] = ob->interior_z_m;
    double gap = 0.0, reach = 0.0;
    for (int k = 0; k < 3; k++) {
        s[k] = in[k] - qc[k];
        gap += (w.c[k] - qc[k]) * (w.c[k] - qc[k]);
        reach += s[k] * s[k];
    }
    reach = sqrt(reach);
    /* any fraction in (0, 1] is strictly inside a convex section; keep the
     * shift small against the wheel so the wheel's centre stays inside too */
    double f = reach > 0.0 ? fmin(LG_OBSTACLE_INSET_FRAC, LG_OBSTACLE_INSET_MAX * fmin(w.r, w.half_w) / reach) : 0.0;
    if (!(f > 0.0))
        f = LG_OBSTACLE_INSET_FRAC; /* zero-width tyre: leave its centre, accept a slightly skewed ray */
    double sa = 0.0;
    for (int k = 0; k < 3; k++) {
        s[k] *= f;
        q.centre[k] = qc[k] + s[k];
        sa += s[k] * w.a[k];
    }
    if (gap > 0.0 && fabs(sa) < w.half_w && sqrt(fmax(0.0, f * f * reach * reach - sa * sa)) < w.r)
        for (int k = 0; k < 3; k++)
            w.centre[k] += s[k]; /* the wheel centre outside the obstacle: align the ray exactly */

    ccd_t ccd;
    CCD_INIT(&ccd);
    ccd.support1 = lg_obstacle_support;
    ccd.support2 = lg_wheel_support;
    ccd.center1 = lg_obstacle_centre;
    ccd.center2 = lg_wheel_centre;
    ccd.max_iterations = LG_OBSTACLE_MPR_ITER;
    ccd.mpr_tolerance = LG_OBSTACLE_MPR_TOL;

    ccd_real_t depth;
    ccd_vec3_t dir, pos;
    if (ccdMPRPenetration(&q, &w, &ccd, &depth, &dir, &pos) != 0)
        return false;
    double n[3], p[3], d = depth;
    if (!lg_unit_dir(&dir, n) || !(d > 0.0) || !isfinite(d))
        return false; /* grazing touch: no force to apply */
    for (int k = 0; k < 3; k++)
        p[k] = pos.v[k];

    /* A steered or cambered tyre breaks the plane symmetry the closest point
     * relies on. Refine: any point nearer the origin than the depth is
     * inside the Minkowski difference, so cast the next ray exactly along
     * the last normal (centres straddling the last contact point keep ccd's
     * pos meaningful). When the first ray was already exact one pass
     * confirms it. */
    for (int it = 0; it < LG_OBSTACLE_REFINE; it++) {
        for (int k = 0; k < 3; k++) {
            double v0 = -0.25 * d * n[k]; /* obstacle minus wheel: into the obstacle */
            q.centre[k] = p[k] + 0.5 * v0;
            w.centre[k] = p[k] - 0.5 * v0;
        }
        double n2[3];
        if (ccdMPRPenetration(&q, &w, &ccd, &depth, &dir, &pos) != 0 || !lg_unit_dir(&dir, n2) ||
            !(depth > 0.0) || !isfinite(depth))
            break; /* keep the last good answer */
        double change = fabs(n2[0] - n[0]) + fabs(n2[1] - n[1]) + fabs(n2[2] - n[2]);
        d = depth;
        for (int k = 0; k < 3; k++) {
            n[k] = n2[k];
            p[k] = pos.v[k];
        }
        if (change < LG_OBSTACLE_NORMAL_TOL)
            break;
    }
    out->touching = true;
    out->depth_m = d;
    for (int k = 0; k < 3; k++) {
        out->normal[k] = n[k];
        out->point_m[k] = p[k];
    }
    return true;
}

double lg_obstacle_height_at(const lgObstacle *ob, double x_m, double y_m)
{
    if (y_m < ob->y_min_m || y_m > ob->y_max_m)
        return 0.0;
    if (ob->shape == lg_obstacle_bump) {
        double dx = x_m - ob->bump_cx_m;
        double rr = ob->bump_r_m * ob->bump_r_m - dx * dx;
        return rr > 0.0 ? fmax(0.0, sqrt(rr) - ob->bump_cz_m) : 0.0;
    }
    double top = 0.0;
    int n = ob->vertex_count;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        double x0 = ob->vx_m[i], x1 = ob->vx_m[j];
        if (x0 == x1 || x_m < fmin(x0, x1) || x_m > fmax(x0, x1))
            continue; /* vertical walls add nothing their neighbours miss */
        double t = (x_m - x0) / (x1 - x0);
        top = fmax(top, -(ob->vz_m[i] + t * (ob->vz_m[j] - ob->vz_m[i])));
    }
    return top;
}
