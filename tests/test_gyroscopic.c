/* test_gyroscopic.c - the wheels' gyroscopic torque (the wheel_gyroscopic
 * element, src/sim/lg_elements.c) against the precession's closed form.
 *
 * A fork turned at a constant rate p about a vertical swivel carries a
 * wheel spinning at Omega on a horizontal axle; the torque that turns the
 * wheel's angular momentum is I_p Omega p, and the swivel's joint reacts
 * it across its axis. ODE with the body's gyroscopic mode off drops the
 * term -w x (I w) and reacts only I_d Omega p (the axle's constraint turns
 * the spin vector, nothing turns the rest); the element restores I_p
 * Omega p; ODE's implicit step gives it too. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "sim/lg_sim_internal.h"

#include "lg_test.h"

enum { k_none, k_element, k_step_start, k_ode_implicit };

static const double k_spin_inertia_kgm2 = 3.0, k_diametral_kgm2 = 1.5;
static const double k_spin_radps = 160.0, k_swivel_radps = 1.0;

/* The torque across the swivel's axis after 0.05 s of the turn at step h (N m, along z x axle), and the
 * swivel motor's torque about its axis (yaw_nm: what the turn costs; 0 for a wheel turned at a steady
 * rate, whose angular momentum only turns). k_step_start: the term at the step's start's w. */
static double across_torque_nm(int gyro, double h, double *yaw_nm)
{
    lg_ode_acquire();
    dWorldID w = dWorldCreate();
    dWorldSetGravity(w, 0, 0, 0);
    dBodyID fork = dBodyCreate(w), wheel = dBodyCreate(w);
    dMass m;
    dMassSetParameters(&m, 20.0, 0, 0, 0, 1.0, 1.0, 1.0, 0, 0, 0);
    dBodySetMass(fork, &m);
    dMassSetParameters(&m, 60.0, 0, 0, 0, k_diametral_kgm2, k_spin_inertia_kgm2, k_diametral_kgm2, 0, 0, 0);
    dBodySetMass(wheel, &m);
    dBodySetGyroscopicMode(wheel, gyro == k_ode_implicit);
    dJointID axle = dJointCreateHinge(w, 0);
    dJointAttach(axle, wheel, fork);
    dJointSetHingeAnchor(axle, 0, 0, 0);
    dJointSetHingeAxis(axle, 0, 1, 0);
    dJointID swivel = dJointCreateHinge(w, 0);
    dJointAttach(swivel, fork, 0);
    dJointSetHingeAnchor(swivel, 0, 0, 0);
    dJointSetHingeAxis(swivel, 0, 0, 1);
    dJointSetHingeParam(swivel, dParamVel, k_swivel_radps); /* the turn, held by the motor */
    dJointSetHingeParam(swivel, dParamFMax, 1e9);
    dJointFeedback fb;
    dJointSetFeedback(swivel, &fb);
    dBodySetAngularVel(fork, 0, 0, k_swivel_radps);
    dBodySetAngularVel(wheel, 0, -k_spin_radps, k_swivel_radps);
    lgGyroscopicElement ge = {0};
    for (int i = 0, n = (int)lround(0.05 / h); i < n; i++) {
        if (gyro == k_element)
            lg_gyroscopic_add(&ge, wheel);
        if (gyro == k_step_start) {
            lgVec3 t = lg_gyroscopic_torque(wheel, lg_v3_ode(dBodyGetAngularVel(wheel)));
            dBodyAddTorque(wheel, t.x, t.y, t.z);
        }
        dWorldStep(w, h);
    }
    const dReal *r = dBodyGetRotation(wheel);
    lgVec3 axis = lg_v3(r[1], r[5], r[9]); /* the wheel's y axis: the axle */
    lgVec3 across = lg_v3_cross(lg_v3(0, 0, 1), axis);
    double t = lg_v3_dot(lg_v3(fb.t1[0], fb.t1[1], fb.t1[2]), across);
    if (yaw_nm)
        *yaw_nm = fb.t1[2];
    dWorldDestroy(w);
    lg_ode_release();
    return t;
}

static void test_precession_torque(void **state)
{
    (void)state;
    double full = k_spin_inertia_kgm2 * k_spin_radps * k_swivel_radps; /* 480 N m */
    double yaw_element, yaw_start, yaw_implicit;
    double none = fabs(across_torque_nm(k_none, 5e-4, NULL));
    double element = fabs(across_torque_nm(k_element, 5e-4, &yaw_element));
    double start = fabs(across_torque_nm(k_step_start, 5e-4, &yaw_start));
    double implicit = fabs(across_torque_nm(k_ode_implicit, 1e-5, &yaw_implicit));
    print_message("I_p Omega p = %.1f N m: ODE without the term %.1f, with the element %.1f, the term at the step's "
                  "start %.1f, ODE implicit %.1f\n",
                  full, none, element, start, implicit);
    ASSERT_REL(none, k_diametral_kgm2 * k_spin_radps * k_swivel_radps, 1e-3); /* what the element is for */
    ASSERT_REL(element, full, 2e-3);
    ASSERT_REL(implicit, full, 2e-3);
    /* the turn at a steady rate costs no torque about the swivel; the term taken at the step's start lags
     * half a step and asks (I_p - I_d) Omega^2 p h / 2 of the motor (a damping of the yaw); at the middle
     * the lag is second order */
    double lag = (k_spin_inertia_kgm2 - k_diametral_kgm2) * k_spin_radps * k_spin_radps * k_swivel_radps * 5e-4 / 2.0;
    print_message("the swivel motor's torque: %.3g N m with the element, %.3g N m with the term at the step's start "
                  "((I_p - I_d) Omega^2 p h / 2 = %.3g N m)\n",
                  yaw_element, yaw_start, lag);
    ASSERT_REL(fabs(yaw_start), lag, 0.02);
    assert_true(fabs(yaw_element) < 0.01 * lag);
}

/* The term does no work: a wheel spinning free about a tilted axis, stepped with the element alone,
 * keeps its kinetic energy and its angular momentum's size. */
static void test_free_wheel_keeps_energy(void **state)
{
    (void)state;
    lg_ode_acquire();
    dWorldID w = dWorldCreate();
    dWorldSetGravity(w, 0, 0, 0);
    dBodyID wheel = dBodyCreate(w);
    dMass m;
    dMassSetParameters(&m, 60.0, 0, 0, 0, k_diametral_kgm2, k_spin_inertia_kgm2, k_diametral_kgm2, 0, 0, 0);
    dBodySetMass(wheel, &m);
    dBodySetGyroscopicMode(wheel, 0);
    dBodySetAngularVel(wheel, 2.0, -k_spin_radps, 3.0);
    lgGyroscopicElement ge = {0};
    double e0 = NAN, l0 = NAN, e = NAN, l = NAN;
    for (int i = 0; i <= 2000; i++) {
        lgVec3 om = lg_v3_ode(dBodyGetAngularVel(wheel));
        lgVec3 ob = lg_world_to_body_dir(wheel, om);
        lgVec3 lb = lg_v3(k_diametral_kgm2 * ob.x, k_spin_inertia_kgm2 * ob.y, k_diametral_kgm2 * ob.z);
        e = 0.5 * lg_v3_dot(ob, lb), l = lg_v3_len(lb);
        if (i == 0)
            e0 = e, l0 = l;
        lg_gyroscopic_add(&ge, wheel);
        dWorldStep(w, 1e-4);
    }
    dWorldDestroy(w);
    lg_ode_release();
    print_message("free wheel, 0.2 s: energy %.6g -> %.6g J, |L| %.6g -> %.6g N m s\n", e0, e, l0, l);
    ASSERT_REL(e, e0, 1e-4);
    ASSERT_REL(l, l0, 1e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_precession_torque),
        cmocka_unit_test(test_free_wheel_keeps_energy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
