/* lg_swivel_roll.c - the swivel subsystem's rates from the force laws and
 * their numerical Jacobian; see lg_swivel_roll.h. */
#include "laws/lg_swivel_roll.h"

#include <math.h>

#include "laws/lg_tyre.h"

/* The relaxation's step: short against L / V (at most 2e-7 of it), so the
 * one-step difference is the rate to about 1e-7. */
static double relaxation_step_s(const lgSwivelRollDef *d)
{
    return 2e-7 * d->relaxation_m / fmax(d->speed_mps, 1e-3);
}

int lg_swivel_roll_states(const lgSwivelRollDef *d)
{
    return d->bending.on ? 5 : 3;
}

void lg_swivel_roll_rates(const lgSwivelRollDef *d, const double *x, double *dx)
{
    const lgSwivelBendingDef *b = &d->bending;
    double psi = x[0], rate = x[1], fy = x[2];
    double phi = b->on ? x[3] : 0.0, phi_rate = b->on ? x[4] : 0.0;
    double v = d->speed_mps, e = d->trail_m, n = d->normal_n;
    /* the tyre: the patch deflection of the force now, advanced over h by the element's own law, with
     * the contact point's speeds across the heading from the swivel and the strut's bending */
    double k_lat = d->tyre->cornering_per_rad * n / d->relaxation_m;
    double y = -fy / k_lat, h = relaxation_step_s(d);
    double v_x = v * cos(psi) + b->contact_lever_m * phi_rate * sin(psi);
    double v_y = -v * sin(psi) - e * rate + b->contact_lever_m * phi_rate * cos(psi);
    double f1 = lg_tyre_lateral_step(d->tyre, &y, n, d->relaxation_m, v_x, v_y,
                                     lg_tyre_lateral_limit_n(d->friction, n, 0.0), h);
    /* the swivel: its own torques, the side force at the trail, the aligning moment */
    lgSwivelTorque t = lg_swivel_torque(&d->swivel, psi, rate);
    double torque = t.total_nm - e * fy - lg_tyre_aligning_moment_nm(d->tyre, d->deflection_m, fy);
    dx[0] = rate;
    dx[2] = (f1 - fy) / h;
    if (!b->on) {
        dx[1] = torque / d->inertia_kgm2;
        return;
    }
    /* the bending: its spring-damper, the side force's and the load's moments about the root, and the
     * spin's gyroscopic torques on both coordinates */
    double lever = b->contact_lever_m;
    double bend = -b->stiffness_nmprad * phi - b->damping_nmsprad * phi_rate + lever * fy + n * lever * sin(phi) +
                  b->spin_momentum_nms * rate;
    torque -= b->spin_momentum_nms * phi_rate;
    /* M q'' = (torque, bend), M = [[I, S], [S, J]] */
    double i = d->inertia_kgm2, s = b->coupling_kgm2, j = b->inertia_kgm2, det = i * j - s * s;
    dx[1] = (j * torque - s * bend) / det;
    dx[3] = phi_rate;
    dx[4] = (i * bend - s * torque) / det;
}

void lg_swivel_roll_jacobian(const lgSwivelRollDef *d, double *a)
{
    /* perturbations: a micro-radian of swivel and of bending, their rates over the relaxation time, and
     * the side force of a micro-radian of slip; small against the free play's ramp and the friction limit */
    int n = lg_swivel_roll_states(d);
    double tau = d->relaxation_m / fmax(d->speed_mps, 1e-3);
    double step[LG_SWIVEL_ROLL_MAX_STATES] = {1e-6, 1e-6 / tau, 1e-6 * d->tyre->cornering_per_rad * d->normal_n,
                                              1e-6, 1e-6 / tau};
    for (int j = 0; j < n; j++) {
        double xp[LG_SWIVEL_ROLL_MAX_STATES] = {0}, xm[LG_SWIVEL_ROLL_MAX_STATES] = {0};
        double fp[LG_SWIVEL_ROLL_MAX_STATES], fm[LG_SWIVEL_ROLL_MAX_STATES];
        xp[j] = step[j], xm[j] = -step[j];
        lg_swivel_roll_rates(d, xp, fp);
        lg_swivel_roll_rates(d, xm, fm);
        for (int i = 0; i < n; i++)
            a[n * i + j] = (fp[i] - fm[i]) / (2.0 * step[j]);
    }
}
