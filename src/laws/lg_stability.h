/* lg_stability.h - step-size limits of explicit force elements.
 *
 * ODE integrates velocities then positions (semi-implicit Euler). For a mass
 * on a spring k and damper c that scheme is stable while
 *   k h^2 + 2 c h < 4 m,   i.e.   h < (sqrt(c^2 + 4 k m) - c) / k,
 * (h < 2 m / c when k = 0): York's low update-rate pitfall in numbers. */
#ifndef LG_STABILITY_H
#define LG_STABILITY_H

double lg_stable_step_s(double mass_kg, double stiffness_npm, double damping_nspm);

#endif
