/* lg_obstacle.h - wheel-obstacle contact geometry (libccd MPR), no ODE.
 *
 * Deck axes: x forward along the runway, y right, z down; the surface is
 * z = 0 and heights above it are -z. Every obstacle is a convex 2-D section
 * in the (x, z) plane extruded across the runway over width_m (centred on
 * y_m): a polygon for box / ramp / profile, a circular segment for bump.
 * The wheel is a flat cylinder (tyre radius and width) with any axle
 * direction, so steer, camber and roll are handled in 3-D by MPR. */
#ifndef LG_OBSTACLE_H
#define LG_OBSTACLE_H

#include <stdbool.h>

#include "model/lg_model.h"

/* profile points + two baseline corners */
#define LG_OBSTACLE_MAX_VERTS (LG_MAX_PROFILE_POINTS + 2)

typedef struct lgWheelShape {
    double centre_m[3];              /* deck axes */
    double axle[3];                  /* unit, deck axes */
    double radius_m, width_m;
} lgWheelShape;

typedef struct lgObstacleContact {
    bool touching;
    double depth_m;                  /* penetration along the normal */
    double normal[3];                /* unit, deck axes: the way the obstacle pushes the wheel (out of the obstacle) */
    double point_m[3];               /* contact point (ccd's pos: the middle of the penetration) */
} lgObstacleContact;

/* Built once from the definition (lg_obstacle_init), read-only afterwards,
 * so one instance may be queried from several threads. */
typedef struct lgObstacle {
    lgObstacleShape shape;
    double y_min_m, y_max_m;         /* extrusion across the runway */
    /* polygon section (box, ramp, profile): convex, baseline forward then back over the top */
    int vertex_count;
    double vx_m[LG_OBSTACLE_MAX_VERTS], vz_m[LG_OBSTACLE_MAX_VERTS];
    /* bump section: disc centre (x, z) and radius, cut by z <= 0 */
    double bump_cx_m, bump_cz_m, bump_r_m;
    double chord_x0_m, chord_x1_m;   /* where the bump's arc meets the surface */
    double interior_x_m, interior_z_m; /* a point strictly inside the section */
    double lo_m[3], hi_m[3];         /* axis-aligned bounds, for the quick reject */
} lgObstacle;

/* NULL if DEF describes a valid obstacle, else a short reason (static text).
 * Box / bump / ramp need length, width and height > 0; a profile needs 2..
 * LG_MAX_PROFILE_POINTS points with x strictly increasing, h >= 0, some
 * h > 0, and h concave in x (convex solid) - a dip is rejected, not filled. */
const char *lg_obstacle_check(const lgObstacleDef *def);

/* 0 on success, -1 (OB zeroed) if lg_obstacle_check rejects DEF. */
int lg_obstacle_init(lgObstacle *ob, const lgObstacleDef *def);

/* Cheap bounds test: false means the wheel surely does not touch. */
bool lg_obstacle_may_touch(const lgObstacle *ob, const lgWheelShape *wheel);

/* Penetration of WHEEL into OB. Returns out->touching; out is zeroed when
 * not touching. */
bool lg_obstacle_contact(const lgObstacle *ob, const lgWheelShape *wheel, lgObstacleContact *out);

/* Height (m, + up) of the obstacle's top at (x, y); 0 outside it. */
double lg_obstacle_height_at(const lgObstacle *ob, double x_m, double y_m);

#endif
