/* lg_swivel_roll.h - the swivel subsystem of a gear in a steady straight
 * roll, as the force laws the simulation steps give it, and its numerical
 * linearisation (pure functions, no ODE).
 *
 * States x = (psi, psi', F): the swivel angle (rad, + wheel heading to the
 * right), its rate (rad/s) and the tyre's side force (N, + to the wheel's
 * right): the tyre element's own state (lg_elements.c keeps the force and
 * takes the patch deflection as y = -F / k). The rates x' come from the
 * laws themselves, not from their hand-derived slopes:
 *
 *   - the swivel torque: lg_swivel_torque (the torque link's stiffness and
 *     damping through its free play, the shimmy damper, linear or orifice)
 *     at the deflection psi (theta_ref 0: castoring, or held by its
 *     actuator);
 *   - the tyre's lateral relaxation: lg_tyre_lateral_step advanced over a
 *     step h much shorter than L / V, F' = (F(h) - F) / h, with the contact
 *     point's speeds for the swivelled wheel rolling at V with its axle the
 *     trail e behind the swivel axis: along the heading V cos psi, across
 *     it v_y = -V sin psi - e psi';
 *   - the side force's moment about the swivel axis, -e F, and the
 *     aligning moment, lg_tyre_aligning_moment_nm (about the upward normal,
 *     so -M_z about the swivel axis, which points down);
 *   - I psi'' = the sum, with I the swivel's inertia.
 *
 * With the strut's lateral bending (bending.on) two states follow:
 * x = (psi, psi', F, phi, phi'), phi the strut's rotation at its root that
 * moves the contact point to the right (rad) and its rate. Then, with the
 * swivel and the bending as the two coordinates q = (psi, phi):
 *
 *   - the contact point moves across the heading by L_c phi' as well
 *     (L_c the root-to-contact lever): v_y = -V sin psi - e psi' + L_c phi' cos psi;
 *   - the side force bends the strut, + L_c F, against the spring-damper
 *     the strut_bending element applies, - k_phi phi - c_phi phi', and the
 *     vertical load leans on the tilt, + N L_c phi (the load rises with
 *     the contact point: a negative stiffness);
 *   - the wheel's spin H couples the two gyroscopically: - g phi' on the
 *     swivel, + g psi' on the bending, with g = H . (d x u_phi), d the
 *     swivel axis and u_phi the bending axis;
 *   - M q'' = the torques, with the mass matrix M = [[I, S], [S, J]]: J the
 *     gear below the root about the bending axis, S the swivelling masses'
 *     product (their lateral speed is a_h psi' + L phi' for a mass a_h
 *     ahead of the swivel axis and L below the root).
 * The airframe is held (its 10^4 kg against the gear's 10^2 kg) and the
 * load and speed are constant.
 *
 * The state matrix A = dx'/dx at x = 0 by central differences. The
 * three-state model leaves out what the rigid-mount model
 * (lg_shimmy_linear.h) leaves out: the strut's lateral bending, the
 * airframe's motion and the load's variation; for linear laws it is that
 * model's matrix, and the five-state one the matrix written out in
 * tests/test_swivel_roll.c. */
#ifndef LG_SWIVEL_ROLL_H
#define LG_SWIVEL_ROLL_H

#include "laws/lg_swivel.h"
#include "model/lg_model.h"

#include <stdbool.h>

#define LG_SWIVEL_ROLL_MAX_STATES 5

/* The strut's lateral bending at its root (models' strut_bending), seen
 * from the swivel: the five-state model. */
typedef struct lgSwivelBendingDef {
    bool on;
    double stiffness_nmprad;     /* k_phi */
    double damping_nmsprad;      /* c_phi */
    double inertia_kgm2;         /* J: the strut, its extension, fork and wheel about the bending axis at the root */
    double coupling_kgm2;        /* S: sum of m a_h L over the fork and wheel (< 0 for masses behind the axis) */
    double contact_lever_m;      /* L_c: the root to the contact point */
    double spin_momentum_nms;    /* g = H . (d x u_phi), H the wheel's spin angular momentum */
} lgSwivelBendingDef;

typedef struct lgSwivelRollDef {
    lgSwivelDef swivel;          /* link, free play, damper (the linear damper in damper_nmsprad) */
    const lgTyreDef *tyre;
    double inertia_kgm2;         /* I, the fork and wheel about the swivel axis */
    double trail_m;              /* e, the axle behind the swivel axis */
    double normal_n;             /* N, the tyre's load in the steady roll */
    double deflection_m;         /* the tyre's radial deflection there (pneumatic trail) */
    double relaxation_m;         /* L at that deflection (lg_tyre_relaxation_length_m) */
    double friction;             /* the surface's: the side force's limit mu N */
    double speed_mps;            /* V > 0 */
    lgSwivelBendingDef bending;  /* off: a rigid mount (three states) */
} lgSwivelRollDef;

/* The number of states n: 3 on a rigid mount, 5 with the bending. */
int lg_swivel_roll_states(const lgSwivelRollDef *d);
/* x' at the state x (n of each). */
void lg_swivel_roll_rates(const lgSwivelRollDef *d, const double *x, double *dx);
/* A = dx'/dx at x = 0, n x n row major, by central differences of lg_swivel_roll_rates. */
void lg_swivel_roll_jacobian(const lgSwivelRollDef *d, double *a);

#endif
