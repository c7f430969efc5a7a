/* test_obstacle.c - wheel-obstacle contact geometry (src/geom/lg_obstacle.c), no ODE.
 *
 * Expected values are closed forms: a wheel placed at distance R - d from a
 * face (or from a point of the bump's circle, along its normal) penetrates
 * by d along that normal. Deck axes: x forward, y right, z down. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "geom/lg_obstacle.h"

#include "lg_test.h"
#define ASSERT_VEC_NEAR(v, x, y, z, tol)                                                           \
    do {                                                                                           \
        ASSERT_NEAR((v)[0], x, tol);                                                               \
        ASSERT_NEAR((v)[1], y, tol);                                                               \
        ASSERT_NEAR((v)[2], z, tol);                                                               \
    } while (0)

#define R 0.4      /* tyre radius */
#define W 0.2      /* tyre width */
#define DEPTH_TOL 1e-6  /* measured errors are ~1e-8 m and ~1e-7 */
#define NORMAL_TOL 1e-5

static lgObstacleDef def_of(lgObstacleShape shape, double x, double len, double width, double h)
{
    lgObstacleDef d;
    memset(&d, 0, sizeof d);
    d.shape = shape;
    d.x_m = x;
    d.y_m = 0.0;
    d.length_m = len;
    d.width_m = width;
    d.height_m = h;
    return d;
}

static lgObstacle make(const lgObstacleDef *d)
{
    lgObstacle ob;
    assert_int_equal(lg_obstacle_init(&ob, d), 0);
    return ob;
}

/* A straight-ahead wheel (axle along y) at (x, y, z). */
static lgWheelShape wheel_at(double x, double y, double z)
{
    lgWheelShape w = {{x, y, z}, {0.0, 1.0, 0.0}, R, W};
    return w;
}

/* The wheel whose circle penetrates by d the surface point s with outward normal n (x-z plane). */
static lgWheelShape wheel_pressing(double sx, double sz, double nx, double nz, double d)
{
    return wheel_at(sx + (R - d) * nx, 0.0, sz + (R - d) * nz);
}

/* 2 m long, 1 m wide, 0.1 m high step centred at the origin */
static lgObstacle box_low(void)
{
    lgObstacleDef d = def_of(lg_obstacle_box, 0.0, 2.0, 1.0, 0.1);
    return make(&d);
}

static void test_box_top(void **state)
{
    (void)state;
    lgObstacle ob = box_low();
    lgObstacleContact c;
    /* lowest point 1 cm below the top (z = -0.1) */
    lgWheelShape w = wheel_at(0.3, 0.0, -0.1 - R + 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    assert_true(c.touching);
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
    ASSERT_NEAR(c.point_m[0], 0.3, 1e-3);
    assert_true(c.point_m[2] >= -0.1 - 1e-6 && c.point_m[2] <= -0.09 + 1e-6);

    /* near the front edge the top face still wins (the wheel is 5 cm in from the edge) */
    w = wheel_at(-0.95, 0.0, -0.1 - R + 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);

    /* half the tyre width hangs over the side: still the top */
    w = wheel_at(0.0, 0.5, -0.1 - R + 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
}

static void test_box_cambered_wheel(void **state)
{
    (void)state;
    lgObstacle ob = box_low();
    lgObstacleContact c;
    double g = 10.0 * M_PI / 180.0;
    /* a tilted flat cylinder's lowest point: R cos(g) + (W/2) sin(g) below the centre */
    double drop = R * cos(g) + 0.5 * W * sin(g);
    lgWheelShape w = {{0.2, 0.1, -0.1 - drop + 0.01}, {0.0, cos(g), sin(g)}, R, W};
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
    /* the low point is on the +axle rim: y = W/2 cos(g) - R sin(g) from the centre */
    ASSERT_NEAR(c.point_m[1], 0.1 + 0.5 * W * cos(g) - R * sin(g), 2e-3);

    /* a steered wheel (axle yawed 30 deg) resting on the top */
    double s = 30.0 * M_PI / 180.0;
    lgWheelShape ws = {{0.0, 0.0, -0.1 - R + 0.005}, {sin(s), cos(s), 0.0}, R, W};
    assert_true(lg_obstacle_contact(&ob, &ws, &c));
    ASSERT_NEAR(c.depth_m, 0.005, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
}

static void test_box_front_face(void **state)
{
    (void)state;
    /* a wall taller than the wheel, so its front face (x = -1) is hit square on */
    lgObstacleDef d = def_of(lg_obstacle_box, 0.0, 2.0, 1.0, 1.0);
    lgObstacle ob = make(&d);
    lgObstacleContact c;
    lgWheelShape w = wheel_at(-1.0 - R + 0.01, 0.0, -R - 0.05);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, -1.0, 0.0, 0.0, NORMAL_TOL);
    ASSERT_NEAR(c.point_m[2], -R - 0.05, 1e-3);
    assert_true(c.point_m[0] >= -1.0 - 1e-6 && c.point_m[0] <= -0.99 + 1e-6);

    /* its side face (y = +0.5), the tyre sidewall 5 mm in */
    w = wheel_at(0.0, 0.5 + 0.5 * W - 0.005, -R - 0.05);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.005, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 1.0, 0.0, NORMAL_TOL);
}

static void test_box_edge(void **state)
{
    (void)state;
    /* a low step met at its front top edge (x = -1, z = -0.1): the normal is
     * along the edge-to-centre line, here 60 deg above the horizontal (the
     * wheel's bottom stays above the surface) */
    lgObstacle ob = box_low();
    lgObstacleContact c;
    double a = 60.0 * M_PI / 180.0;
    double nx = -cos(a), nz = -sin(a);
    lgWheelShape w = wheel_pressing(-1.0, -0.1, nx, nz, 0.01);
    assert_true(lg_obstacle_may_touch(&ob, &w));
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, nx, 0.0, nz, NORMAL_TOL);

    /* 1 cm clear of the edge: the bounds overlap but MPR finds no contact */
    w = wheel_pressing(-1.0, -0.1, nx, nz, -0.01);
    assert_true(lg_obstacle_may_touch(&ob, &w));
    assert_false(lg_obstacle_contact(&ob, &w, &c));
    assert_false(c.touching);
    ASSERT_NEAR(c.depth_m, 0.0, 0.0);
}

static void test_clear_and_far(void **state)
{
    (void)state;
    lgObstacle ob = box_low();
    lgObstacleContact c;
    /* 1 cm above the top */
    lgWheelShape w = wheel_at(0.0, 0.0, -0.1 - R - 0.01);
    assert_false(lg_obstacle_may_touch(&ob, &w));
    assert_false(lg_obstacle_contact(&ob, &w, &c));
    /* far down the runway */
    w = wheel_at(100.0, 0.0, -R + 0.05);
    assert_false(lg_obstacle_may_touch(&ob, &w));
    assert_false(lg_obstacle_contact(&ob, &w, &c));
    /* a degenerate axle never touches */
    w = wheel_at(0.0, 0.0, -0.1 - R + 0.01);
    w.axle[1] = 0.0;
    assert_false(lg_obstacle_contact(&ob, &w, &c));
}

static void test_deep_and_thin(void **state)
{
    (void)state;
    lgObstacleContact c;
    /* the wheel's centre inside a wall: still a contact, deeper than the radius, finite */
    lgObstacleDef d = def_of(lg_obstacle_box, 0.0, 2.0, 1.0, 1.0);
    lgObstacle ob = make(&d);
    lgWheelShape w = wheel_at(-0.95, 0.0, -0.5);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    assert_true(c.depth_m > R && isfinite(c.depth_m));
    ASSERT_NEAR(c.normal[0] * c.normal[0] + c.normal[1] * c.normal[1] + c.normal[2] * c.normal[2], 1.0, 1e-9);
    /* a zero-width disc on the low box's top */
    ob = box_low();
    w = wheel_at(0.2, 0.0, -0.1 - R + 0.01);
    w.width_m = 0.0;
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
}

static void test_beside(void **state)
{
    (void)state;
    lgObstacle ob = box_low();
    lgObstacleContact c;
    /* 1 cm outside the box's width, low enough to touch if it were wider */
    lgWheelShape w = wheel_at(0.0, 0.5 + 0.5 * W + 0.01, -0.1 - R + 0.05);
    assert_false(lg_obstacle_contact(&ob, &w, &c));
    w.centre_m[1] = -w.centre_m[1];
    assert_false(lg_obstacle_contact(&ob, &w, &c));

    /* a steered wheel whose bounds reach over the side but whose disc does not:
     * yawed 60 deg its half extent in y is R sin 60 + W/2 cos 60 = 0.396 m */
    double s = 60.0 * M_PI / 180.0;
    lgWheelShape ws = {{0.0, 0.5 + 0.3, -0.1 - R + 0.02}, {sin(s), cos(s), 0.0}, R, W};
    assert_true(lg_obstacle_may_touch(&ob, &ws));
    /* the disc's footprint at the box top height reaches y only up to
     * 0.8 - sin(60) sqrt(R^2 - 0.38^2) - W/2 cos(60) = 0.64 > 0.5 */
    assert_false(lg_obstacle_contact(&ob, &ws, &c));
}

/* bump: chord 1 m, 0.1 m high -> r = (0.25 + 0.01) / 0.2 = 1.3 m, centre z = 1.2 m */
static lgObstacle bump(void)
{
    lgObstacleDef d = def_of(lg_obstacle_bump, 0.0, 1.0, 1.0, 0.1);
    return make(&d);
}

static void test_bump_crest(void **state)
{
    (void)state;
    lgObstacle ob = bump();
    ASSERT_NEAR(ob.bump_r_m, 1.3, 1e-12);
    lgObstacleContact c;
    lgWheelShape w = wheel_at(0.0, 0.0, -0.1 - R + 0.02);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.02, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);
}

static void test_bump_slope(void **state)
{
    (void)state;
    lgObstacle ob = bump();
    lgObstacleContact c;
    const double r = 1.3, cz = 1.2;
    /* points of the arc at x = -0.4 .. 0.4 (the chord ends are at -+0.5) */
    for (int i = -4; i <= 4; i++) {
        double phi = asin(0.1 * i / r); /* angle from the crest */
        double nx = sin(phi), nz = -cos(phi);
        lgWheelShape w = wheel_pressing(r * nx, cz + r * nz, nx, nz, 0.015);
        assert_true(lg_obstacle_contact(&ob, &w, &c));
        ASSERT_NEAR(c.depth_m, 0.015, DEPTH_TOL);
        ASSERT_VEC_NEAR(c.normal, nx, 0.0, nz, NORMAL_TOL);
        /* the normal tilts from the vertical by the slope angle */
        ASSERT_NEAR(atan2(c.normal[0], -c.normal[2]), phi, NORMAL_TOL);
    }
    /* rolling on the surface into the bump's foot: circle against circle,
     * centres r + R - d apart, the wheel's at height R */
    double dz = cz + R, dx = -sqrt((r + R - 0.01) * (r + R - 0.01) - dz * dz);
    lgWheelShape w = wheel_at(dx, 0.0, -R);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, dx / (r + R - 0.01), 0.0, -dz / (r + R - 0.01), NORMAL_TOL);
}

static void test_ramp(void **state)
{
    (void)state;
    /* 2 m long to 0.2 m: slope atan(0.1) */
    lgObstacleDef d = def_of(lg_obstacle_ramp, 0.0, 2.0, 1.0, 0.2);
    lgObstacle ob = make(&d);
    lgObstacleContact c;
    double th = atan(0.2 / 2.0);
    double nx = -sin(th), nz = -cos(th);
    lgWheelShape w = wheel_pressing(1.0, -0.1, nx, nz, 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, nx, 0.0, nz, NORMAL_TOL);
    ASSERT_NEAR(atan2(-c.normal[0], -c.normal[2]), th, NORMAL_TOL);

    /* rolling off the far end: the wheel meets the top corner (2, -0.2) */
    double a = 60.0 * M_PI / 180.0;
    w = wheel_pressing(2.0, -0.2, cos(a), -sin(a), 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, cos(a), 0.0, -sin(a), NORMAL_TOL);

    /* the drop face, with the wheel low against it (allowed geometrically) */
    lgObstacleDef tall = def_of(lg_obstacle_ramp, 0.0, 2.0, 1.0, 1.2);
    ob = make(&tall);
    w = wheel_at(2.0 + R - 0.01, 0.0, -R - 0.05);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, 1.0, 0.0, 0.0, NORMAL_TOL);
}

static lgObstacleDef profile_def(int n, const double *x, const double *h)
{
    lgObstacleDef d = def_of(lg_obstacle_profile, 10.0, 0.0, 1.0, 0.0);
    d.profile_count = n;
    for (int i = 0; i < n; i++) {
        d.profile_x_m[i] = x[i];
        d.profile_h_m[i] = h[i];
    }
    return d;
}

static void test_profile(void **state)
{
    (void)state;
    const double x[] = {-1.0, -0.5, 0.0, 0.5, 1.0};
    const double h[] = {0.0, 0.1, 0.15, 0.1, 0.0};
    lgObstacleDef d = profile_def(5, x, h);
    lgObstacle ob = make(&d);
    assert_int_equal(ob.vertex_count, 5); /* the h = 0 ends are the baseline corners */
    lgObstacleContact c;
    /* on the facet from (0, 0.15) to (0.5, 0.1): falling at slope 0.1 */
    double th = atan(0.1);
    double nx = sin(th), nz = -cos(th);
    lgWheelShape w = wheel_pressing(10.25, -0.125, nx, nz, 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL);
    ASSERT_VEC_NEAR(c.normal, nx, 0.0, nz, NORMAL_TOL);
    /* over the apex vertex (0, 0.15): the normal is straight up */
    w = wheel_at(10.0, 0.0, -0.15 - R + 0.01);
    assert_true(lg_obstacle_contact(&ob, &w, &c));
    ASSERT_NEAR(c.depth_m, 0.01, DEPTH_TOL); /* the apex is deepest: straight up beats either facet normal */
    ASSERT_VEC_NEAR(c.normal, 0.0, 0.0, -1.0, NORMAL_TOL);

    /* walls at the ends (h > 0 there) and collinear points are both convex */
    const double xw[] = {0.0, 0.5, 1.0, 1.5};
    const double hw[] = {0.05, 0.1, 0.15, 0.1};
    lgObstacleDef dw = profile_def(4, xw, hw);
    assert_null(lg_obstacle_check(&dw));
    ob = make(&dw);
    assert_int_equal(ob.vertex_count, 6);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 10.0, 0.0), 0.05, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 10.75, 0.0), 0.125, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 11.6, 0.0), 0.0, 0.0);

    /* a dip is not convex: refused, not filled in */
    const double hd[] = {0.0, 0.1, 0.05, 0.1, 0.0};
    lgObstacleDef dd = profile_def(5, x, hd);
    assert_non_null(lg_obstacle_check(&dd));
    lgObstacle bad;
    assert_int_equal(lg_obstacle_init(&bad, &dd), -1);
    /* nor are unordered x, negative h, or too few points */
    const double xu[] = {0.0, 1.0, 0.5};
    const double hu[] = {0.1, 0.1, 0.1};
    lgObstacleDef du = profile_def(3, xu, hu);
    assert_non_null(lg_obstacle_check(&du));
    const double hn[] = {0.1, -0.1, 0.1};
    lgObstacleDef dn = profile_def(3, x, hn);
    assert_non_null(lg_obstacle_check(&dn));
    lgObstacleDef d1 = profile_def(1, x, h);
    assert_non_null(lg_obstacle_check(&d1));
}

static void test_height_at(void **state)
{
    (void)state;
    lgObstacle ob = box_low();
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.0, 0.0), 0.1, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, -1.0, 0.49), 0.1, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, -1.01, 0.0), 0.0, 0.0);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.0, 0.51), 0.0, 0.0);

    ob = bump();
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.0, 0.0), 0.1, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.3, 0.0), sqrt(1.3 * 1.3 - 0.09) - 1.2, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.5, 0.0), 0.0, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, -0.7, 0.0), 0.0, 0.0);

    lgObstacleDef d = def_of(lg_obstacle_ramp, 5.0, 2.0, 1.0, 0.2);
    ob = make(&d);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 6.0, 0.0), 0.1, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 7.0, 0.0), 0.2, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 7.01, 0.0), 0.0, 0.0);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 4.99, 0.0), 0.0, 0.0);

    /* a bump taller than half its chord bulges past the chord ends */
    lgObstacleDef t = def_of(lg_obstacle_bump, 0.0, 0.2, 1.0, 0.15);
    ob = make(&t);
    double r = (0.01 + 0.0225) / 0.3;
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.0, 0.0), 0.15, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, 0.1, 0.0), sqrt(r * r - 0.01) - (r - 0.15), 1e-12);
    ASSERT_NEAR(ob.hi_m[0], r, 1e-12);
    ASSERT_NEAR(lg_obstacle_height_at(&ob, r + 1e-3, 0.0), 0.0, 0.0);
}

static void test_bad_definitions(void **state)
{
    (void)state;
    lgObstacle ob;
    lgObstacleDef d = def_of(lg_obstacle_box, 0.0, 2.0, 0.0, 0.1);
    assert_int_equal(lg_obstacle_init(&ob, &d), -1);
    d = def_of(lg_obstacle_bump, 0.0, 1.0, 1.0, 0.0);
    assert_int_equal(lg_obstacle_init(&ob, &d), -1);
    d = def_of(lg_obstacle_ramp, 0.0, -1.0, 1.0, 0.1);
    assert_int_equal(lg_obstacle_init(&ob, &d), -1);
    d = def_of(lg_obstacle_box, NAN, 1.0, 1.0, 0.1);
    assert_int_equal(lg_obstacle_init(&ob, &d), -1);
    d = def_of((lgObstacleShape)7, 0.0, 1.0, 1.0, 0.1);
    assert_non_null(lg_obstacle_check(&d));
    assert_non_null(lg_obstacle_check(NULL));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box_top),
        cmocka_unit_test(test_box_cambered_wheel),
        cmocka_unit_test(test_box_front_face),
        cmocka_unit_test(test_box_edge),
        cmocka_unit_test(test_clear_and_far),
        cmocka_unit_test(test_deep_and_thin),
        cmocka_unit_test(test_beside),
        cmocka_unit_test(test_bump_crest),
        cmocka_unit_test(test_bump_slope),
        cmocka_unit_test(test_ramp),
        cmocka_unit_test(test_profile),
        cmocka_unit_test(test_height_at),
        cmocka_unit_test(test_bad_definitions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
