/* lg_shimmy_linear.c - the rigid-mount shimmy model's eigenvalues; see lg_shimmy_linear.h. */
#include "laws/lg_shimmy_linear.h"

#include <lapacke.h>
#include <math.h>

void lg_shimmy_linear_matrix(const lgShimmyLinearDef *d, double a[9])
{
    double i = d->inertia_kgm2, v = d->speed_mps, s = d->relaxation_m;
    a[0] = 0.0, a[1] = 1.0, a[2] = 0.0;
    a[3] = -d->stiffness_nmprad / i, a[4] = -d->damping_nmsprad / i, a[5] = -(d->trail_m + d->pneumatic_trail_m) / i;
    a[6] = v * d->cornering_npr / s, a[7] = d->trail_m * d->cornering_npr / s, a[8] = -v / s;
}

static lgShimmyMode mode_of(double re, double im)
{
    double mag = hypot(re, im);
    return (lgShimmyMode){.re = re, .im = im, .frequency_hz = fabs(im) / (2.0 * M_PI),
                          .damping_ratio = mag > 0.0 ? -re / mag : 0.0};
}

int lg_shimmy_matrix_modes(int n, const double *a, lgShimmyMode *modes)
{
    enum { N = LG_SHIMMY_MAX_STATES };
    if (n < 1 || n > N)
        return -1;
    double m[N * N], wr[N], wi[N], vl[1], vr[N * N];
    for (int k = 0; k < n * n; k++)
        m[k] = a[k]; /* dgeev overwrites its matrix */
    lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', n, m, n, wr, wi, vl, 1, vr, n);
    if (info != 0)
        return -1;
    for (int k = 0; k < n; k++) {
        modes[k] = mode_of(wr[k], wi[k]);
        /* dgeev's vectors: column k real, or for a pair the columns k, k + 1 the real and imaginary parts
         * of the first (+ imaginary) one, the conjugate the second's */
        int re_col = k, im_col = -1;
        if (wi[k] != 0.0)
            re_col = wi[k] > 0.0 ? k : k - 1, im_col = re_col + 1;
        double largest = 0.0;
        for (int s = 0; s < n; s++) {
            double im = im_col >= 0 ? vr[n * s + im_col] : 0.0;
            modes[k].shape[s] = hypot(vr[n * s + re_col], im);
            largest = fmax(largest, modes[k].shape[s]);
        }
        for (int s = 0; s < n && largest > 0.0; s++)
            modes[k].shape[s] /= largest;
    }
    for (int i = 0; i < n; i++) /* by decreasing real part (then + imaginary first) */
        for (int j = i + 1; j < n; j++)
            if (modes[j].re > modes[i].re || (modes[j].re == modes[i].re && modes[j].im > modes[i].im)) {
                lgShimmyMode t = modes[i];
                modes[i] = modes[j], modes[j] = t;
            }
    return 0;
}

int lg_shimmy_oscillatory_mode(int n, const lgShimmyMode *modes, lgShimmyMode *out)
{
    for (int k = 0; k < n; k++)
        if (modes[k].im > 0.0) {
            *out = modes[k];
            return 0;
        }
    return -1;
}

int lg_shimmy_mode_led_by(int n, const lgShimmyMode *modes, int i, int j, lgShimmyMode *out)
{
    int best = -1;
    double best_ratio = -1.0;
    for (int k = 0; k < n; k++) {
        if (!(modes[k].im > 0.0))
            continue;
        double ratio = modes[k].shape[i] / fmax(modes[k].shape[j], 1e-300);
        if (ratio > best_ratio)
            best = k, best_ratio = ratio;
    }
    if (best < 0)
        return -1;
    *out = modes[best];
    return 0;
}

int lg_shimmy_linear_modes(const lgShimmyLinearDef *d, lgShimmyMode modes[3])
{
    double a[9];
    lg_shimmy_linear_matrix(d, a);
    return lg_shimmy_matrix_modes(3, a, modes);
}

int lg_shimmy_linear_shimmy_mode(const lgShimmyLinearDef *d, lgShimmyMode *out)
{
    lgShimmyMode m[3];
    if (lg_shimmy_linear_modes(d, m) != 0)
        return -1;
    return lg_shimmy_oscillatory_mode(3, m, out);
}
