/* lg_shimmy_linear.h - the linearised shimmy of a swivelling wheel on a
 * rigid mount (pure functions; the eigen-solve is LAPACK's dgeev).
 *
 * States x = (psi, psi', F): the swivel angle (rad, + right), its rate and
 * the tyre's side force (N, + to the wheel's right). With the swivel's
 * inertia I, its damping c (damper and link), the link's stiffness k, the
 * mechanical trail e, the pneumatic trail t, the tyre's cornering stiffness
 * K = c_alpha N (N/rad), its relaxation length sigma and the speed V:
 *
 *   I psi'' = -k psi - c psi' - (e + t) F
 *   (sigma / V) F' + F = K (psi + e psi' / V)     (first-order relaxation of
 *                                                  the contact point's slip)
 *
 *        | 0          1           0          |
 *   A =  | -k/I       -c/I        -(e+t)/I   |
 *        | V K/sigma  e K/sigma   -V/sigma   |
 *
 * The same laws as the time simulation (docs/physics.md), without the
 * strut's bending or the airframe's motion. */
#ifndef LG_SHIMMY_LINEAR_H
#define LG_SHIMMY_LINEAR_H

typedef struct lgShimmyLinearDef {
    double inertia_kgm2;       /* I about the swivel */
    double damping_nmsprad;    /* c */
    double stiffness_nmprad;   /* k */
    double trail_m;            /* e */
    double pneumatic_trail_m;  /* t */
    double cornering_npr;      /* K = c_alpha N, N/rad */
    double relaxation_m;       /* sigma */
    double speed_mps;          /* V > 0 */
} lgShimmyLinearDef;

#define LG_SHIMMY_MAX_STATES 5

typedef struct lgShimmyMode {
    double re, im;             /* eigenvalue (1/s) */
    double frequency_hz;       /* |im| / 2 pi */
    double damping_ratio;      /* -re / |lambda| */
    double shape[LG_SHIMMY_MAX_STATES]; /* |eigenvector|, each state's, the largest 1 */
} lgShimmyMode;

/* The eigenvalues and the moduli of the right eigenvectors of an n x n
 * state matrix (row major, n <= LG_SHIMMY_MAX_STATES), sorted by
 * decreasing real part (then + imaginary first); 0, or -1 when LAPACK
 * fails or n is out of range. */
int lg_shimmy_matrix_modes(int n, const double *a, lgShimmyMode *modes);
/* Of n sorted modes, the complex pair (im > 0) with the largest real part;
 * 0, or -1 when there is none. */
int lg_shimmy_oscillatory_mode(int n, const lgShimmyMode *modes, lgShimmyMode *out);
/* Of n sorted modes, the complex pair (im > 0) in which state i moves most
 * against state j (the largest shape[i] / shape[j]: which coordinate leads
 * the mode); 0, or -1 when there is no complex pair. */
int lg_shimmy_mode_led_by(int n, const lgShimmyMode *modes, int i, int j, lgShimmyMode *out);

/* The state matrix (row major). */
void lg_shimmy_linear_matrix(const lgShimmyLinearDef *d, double a[9]);
/* The three eigenvalues, sorted by decreasing real part; 0, or -1 when LAPACK fails. */
int lg_shimmy_linear_modes(const lgShimmyLinearDef *d, lgShimmyMode modes[3]);
/* The shimmy mode: the complex pair (im > 0) with the largest real part;
 * 0, or -1 when there is no complex pair (an overdamped swivel). */
int lg_shimmy_linear_shimmy_mode(const lgShimmyLinearDef *d, lgShimmyMode *out);

#endif
