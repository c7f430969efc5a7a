/* test_swivel_roll.c - the numerical linearisation of the swivel subsystem
 * (src/laws/lg_swivel_roll.c): central differences of the force laws the
 * simulation steps (lg_swivel_torque, lg_tyre_lateral_step,
 * lg_tyre_aligning_moment_nm) against the hand-derived rigid-mount matrix
 * of lg_shimmy_linear.h, entry by entry, and their eigenvalues; what the
 * free play and the orifice damper do to it (no link stiffness inside the
 * band, no orifice damping at rest); and the rates themselves against the
 * closed form at a state away from 0; with the strut's lateral bending,
 * the five-state matrix written out from the mass matrix and the
 * generalised forces, and its limit on a stiff strut. No ODE. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "laws/lg_shimmy_linear.h"
#include "laws/lg_swivel_roll.h"
#include "laws/lg_tyre.h"
#include "laws/lg_tyre_limits.h"

#include "lg_test.h"

#define DEG (M_PI / 180.0)

static lgTyreDef tyre;

/* The HL-20 nose of scenarios/hl20_shimmy.cfg at its static load: 17.4 kN on the 0.76 m tyre, 11 mm
 * deflection, c_alpha 8/rad, the brush model's trail a third of the contact half-length; a torque
 * link of 2e4 N m/rad with 30 N m s/rad beside a 60 N m s/rad damper. */
static lgSwivelRollDef roll(double speed_mps)
{
    lg_default_tyre(&tyre);
    tyre.radius_m = 0.38, tyre.width_m = 0.22, tyre.cornering_per_rad = 8.0;
    tyre.pneumatic_trail_m = 0.0, tyre.pneumatic_trail_per_half_length = 0.3333;
    lgTyreLimitsDef limits = lg_tyre_limits_from(&tyre);
    double defl = 0.011;
    return (lgSwivelRollDef){
        .swivel = {.stiffness_nmprad = 2e4, .damping_nmsprad = 30.0, .damper_law = lg_swivel_damper_linear,
                   .damper_nmsprad = 60.0},
        .tyre = &tyre, .inertia_kgm2 = 2.92, .trail_m = 0.08, .normal_n = 17400.0, .deflection_m = defl,
        .relaxation_m = lg_tyre_relaxation_length_m(&limits, &tyre, defl), .friction = 0.8, .speed_mps = speed_mps};
}

static lgShimmyLinearDef hand(const lgSwivelRollDef *r, double stiffness, double damping)
{
    return (lgShimmyLinearDef){.inertia_kgm2 = r->inertia_kgm2, .damping_nmsprad = damping,
                               .stiffness_nmprad = stiffness, .trail_m = r->trail_m,
                               .pneumatic_trail_m = lg_tyre_pneumatic_trail_m(r->tyre, r->deflection_m),
                               .cornering_npr = r->tyre->cornering_per_rad * r->normal_n,
                               .relaxation_m = r->relaxation_m, .speed_mps = r->speed_mps};
}

/* n x n: each entry within 1e-5 of the largest entry of its row (the rows differ by orders of magnitude). */
static void assert_matrix_near(int n, const double *num, const double *ref)
{
    for (int i = 0; i < n; i++) {
        double scale = 0.0;
        for (int j = 0; j < n; j++)
            scale = fmax(scale, fabs(ref[n * i + j]));
        for (int j = 0; j < n; j++)
            ASSERT_NEAR(num[n * i + j], ref[n * i + j], 1e-5 * scale);
    }
}

static void test_linear_laws_give_the_hand_derived_matrix(void **state)
{
    (void)state;
    const double speeds[] = {5.0, 20.0, 60.0, 100.0};
    for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; k++) {
        lgSwivelRollDef r = roll(speeds[k]);
        double a[9], b[9];
        lg_swivel_roll_jacobian(&r, a);
        lgShimmyLinearDef h = hand(&r, 2e4, 90.0);
        lg_shimmy_linear_matrix(&h, b);
        if (k == 1)
            print_message("V 20 m/s: A[1][*] = %.6g %.6g %.6g (hand %.6g %.6g %.6g); A[2][*] = %.6g %.6g %.6g "
                          "(hand %.6g %.6g %.6g)\n",
                          a[3], a[4], a[5], b[3], b[4], b[5], a[6], a[7], a[8], b[6], b[7], b[8]);
        assert_matrix_near(3, a, b);
        /* and so the eigenvalues */
        lgShimmyMode mn[3], mh[3];
        assert_int_equal(lg_shimmy_matrix_modes(3, a, mn), 0);
        assert_int_equal(lg_shimmy_linear_modes(&h, mh), 0);
        for (int i = 0; i < 3; i++) {
            double mag = hypot(mh[i].re, mh[i].im);
            ASSERT_NEAR(mn[i].re, mh[i].re, 1e-5 * mag);
            ASSERT_NEAR(mn[i].im, mh[i].im, 1e-5 * mag);
        }
    }
}

/* Inside the free play the link neither holds nor damps: the linearisation at the band's centre has
 * no stiffness and only the damper's damping. The orifice damper's torque -c theta'|theta'| has no
 * slope at rest: only the link's damping is left. */
static void test_free_play_and_orifice(void **state)
{
    (void)state;
    lgSwivelRollDef r = roll(30.0);
    r.swivel.free_play_rad = 1.0 * DEG, r.swivel.smoothing_rad = 0.2 * DEG;
    double a[9], b[9];
    lg_swivel_roll_jacobian(&r, a);
    lgShimmyLinearDef h = hand(&r, 0.0, 60.0);
    lg_shimmy_linear_matrix(&h, b);
    assert_matrix_near(3, a, b);
    assert_true(a[3] == 0.0); /* no link stiffness at all, not just a small one */
    r = roll(30.0);
    r.swivel.damper_law = lg_swivel_damper_orifice, r.swivel.damper_nms2prad2 = 500.0;
    lg_swivel_roll_jacobian(&r, a);
    h = hand(&r, 2e4, 30.0);
    lg_shimmy_linear_matrix(&h, b);
    assert_matrix_near(3, a, b);
}

/* The rates at a state away from 0 against the equations written out: the swivel's torque balance and
 * the relaxation dF/dt = k (v_y's negative) - V F / L, with the contact's speeds of the swivelled wheel. */
static void test_rates_closed_form(void **state)
{
    (void)state;
    lgSwivelRollDef r = roll(40.0);
    double x[3] = {0.5 * DEG, 0.3, -800.0}, dx[3];
    lg_swivel_roll_rates(&r, x, dx);
    double t = lg_tyre_pneumatic_trail_m(&tyre, r.deflection_m), k = 8.0 * r.normal_n / r.relaxation_m;
    double torque = -2e4 * x[0] - 90.0 * x[1] - (r.trail_m + t) * x[2];
    double vy = -40.0 * sin(x[0]) - r.trail_m * x[1];
    double fdot = -k * vy - 40.0 * cos(x[0]) * x[2] / r.relaxation_m;
    ASSERT_NEAR(dx[0], 0.3, 0.0);
    ASSERT_REL(dx[1], torque / r.inertia_kgm2, 1e-12);
    ASSERT_REL(dx[2], fdot, 1e-5);
}

/* The HL-20 nose's bending as lgsim takes it from the bodies (lg_sim_swivel_modes on hl20_shimmy at
 * 60 m/s): J 555 kg m^2, S -7.9 kg m^2, L_c 1.78 m, H 487 N m s; the strut 1.45e7 N m/rad, 1e4 N m s/rad. */
static lgSwivelBendingDef bending(void)
{
    return (lgSwivelBendingDef){.on = true, .stiffness_nmprad = 1.45e7, .damping_nmsprad = 1e4, .inertia_kgm2 = 555.0,
                                .coupling_kgm2 = -7.9, .contact_lever_m = 1.78, .spin_momentum_nms = 487.0};
}

/* x = (psi, psi', F, phi, phi'): M q'' = Q with M = [[I, S], [S, J]],
 *   Q_psi = -k psi - c psi' - (e + t) F - H phi',
 *   Q_phi = -k_phi phi - c_phi phi' + L_c F + N L_c phi + H psi',
 *   F' = (K / sigma) (V psi + e psi' - L_c phi') - (V / sigma) F. */
static void test_bending_gives_the_written_out_matrix(void **state)
{
    (void)state;
    lgSwivelRollDef r = roll(60.0);
    r.bending = bending();
    assert_int_equal(lg_swivel_roll_states(&r), 5);
    double a[25];
    lg_swivel_roll_jacobian(&r, a);
    const lgSwivelBendingDef *b = &r.bending;
    double i = r.inertia_kgm2, s = b->coupling_kgm2, j = b->inertia_kgm2, det = i * j - s * s;
    double t = lg_tyre_pneumatic_trail_m(&tyre, r.deflection_m), kc = 8.0 * r.normal_n, sigma = r.relaxation_m;
    double lc = b->contact_lever_m, h = b->spin_momentum_nms, v = r.speed_mps, e = r.trail_m;
    double q_psi[5] = {-2e4, -90.0, -(e + t), 0.0, -h};
    double q_phi[5] = {0.0, h, lc, -b->stiffness_nmprad + r.normal_n * lc, -b->damping_nmsprad};
    double ref[25] = {0.0, 1.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 5; k++) {
        ref[5 + k] = (j * q_psi[k] - s * q_phi[k]) / det;
        ref[20 + k] = (i * q_phi[k] - s * q_psi[k]) / det;
    }
    double f_row[5] = {v * kc / sigma, e * kc / sigma, -v / sigma, 0.0, -lc * kc / sigma};
    for (int k = 0; k < 5; k++)
        ref[10 + k] = f_row[k];
    ref[15 + 4] = 1.0;
    assert_matrix_near(5, a, ref);
    print_message("60 m/s: A[1][*] = %.5g %.5g %.5g %.5g %.5g\n", a[5], a[6], a[7], a[8], a[9]);
}

/* On a strut ever stiffer, with no coupling, the mode the swivel leads tends to the rigid mount's; the
 * spin's coupling moves it (the wheel's gyroscopic torque is not small on the HL-20's nose). */
static void test_stiff_strut_is_the_rigid_mount(void **state)
{
    (void)state;
    lgSwivelRollDef r = roll(60.0);
    double a3[9], a5[25];
    lg_swivel_roll_jacobian(&r, a3);
    lgShimmyMode m3[3], m5[5], rigid, led;
    assert_int_equal(lg_shimmy_matrix_modes(3, a3, m3), 0);
    assert_int_equal(lg_shimmy_oscillatory_mode(3, m3, &rigid), 0);
    r.bending = bending();
    r.bending.stiffness_nmprad = 1e11, r.bending.coupling_kgm2 = 0.0, r.bending.spin_momentum_nms = 0.0;
    lg_swivel_roll_jacobian(&r, a5);
    assert_int_equal(lg_shimmy_matrix_modes(5, a5, m5), 0);
    assert_int_equal(lg_shimmy_mode_led_by(5, m5, 0, 3, &led), 0);
    ASSERT_NEAR(led.re, rigid.re, 1e-3 * fabs(rigid.im));
    ASSERT_NEAR(led.im, rigid.im, 1e-3 * fabs(rigid.im));
    assert_true(led.shape[3] < 1e-3 * led.shape[0]); /* the strut hardly moves in it */
    r.bending = bending();
    lg_swivel_roll_jacobian(&r, a5);
    assert_int_equal(lg_shimmy_matrix_modes(5, a5, m5), 0);
    assert_int_equal(lg_shimmy_mode_led_by(5, m5, 0, 3, &led), 0);
    print_message("60 m/s: rigid mount zeta %+.5f at %.4f Hz; with the HL-20's strut %+.5f at %.4f Hz\n",
                  rigid.damping_ratio, rigid.frequency_hz, led.damping_ratio, led.frequency_hz);
    assert_true(fabs(led.damping_ratio - rigid.damping_ratio) > 1e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_laws_give_the_hand_derived_matrix),
        cmocka_unit_test(test_free_play_and_orifice),
        cmocka_unit_test(test_rates_closed_form),
        cmocka_unit_test(test_bending_gives_the_written_out_matrix),
        cmocka_unit_test(test_stiff_strut_is_the_rigid_mount),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
