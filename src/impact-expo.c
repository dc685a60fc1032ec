/* impact-expo.c - the exponential Cash-Karp stepper ("expo"): Cash-Karp
 * 5(4) on every state but the valve drop w, which relaxes with the rate
 * lambda = -dw'/dw, up to a few 1e5 1/s on the passive orifice near a flow
 * reversal (its conductance is 1/klam there), far beyond Cash-Karp's real
 * stability interval (h lambda <= 3.7).
 *
 * lambda is frozen over the step (a difference quotient of dw/dt in w at
 * its start, one RHS more), and w' = -lambda (w - w0) + N(y) is integrated
 * by variation of constants: each stage of w and the new w are
 * h sum_j a_ij(z) N_j with N_j = f_w(Y_j) + lambda (W_j - w0), z = -h lambda,
 * and a_ij(z) = sum_k G_ij,k phi_k(c_i z) the weights whose moments
 * sum_j a_ij(z) c_j^(k-1) / (k-1)! are Cash-Karp's times k! phi_k(c_i z),
 * the moment of the kernel e^(z (c_i - s)) over that of 1 (phi_k the
 * phi-functions of exponential integrators, phi_k(0) = 1/k!): so
 * a_ij(0) = a_ij, the step is Cash-Karp's at z = 0 (to rounding), and in
 * the stiff limit w takes the quasi-steady value N / lambda instead of
 * growing.  The error of w is the same construction on b - b^.  Below
 * h lambda = EXPO_HL_MIN Cash-Karp is stable and lambda is taken as 0.
 *
 * The coupling conditions of Cash-Karp hold only at z = 0, so the other
 * states lose order where w is stiff.  On the MR valve's worst case
 * (tau_w ~55 us, h lambda near 3.7) it takes 641 steps and 5487 RHS
 * against Cash-Karp's 594 and 3930, and under the plateau law 12738 RHS
 * against 11467, so the landings stay on Cash-Karp; it pays on the
 * passive orifice's tuning runs, whose metrics (the peak force and its
 * time against the end of the stroke) it gets as well as Cash-Karp, in a
 * third of the steps (orifice.c gives the figures).  The G tables are the
 * exact (rational) solutions of the moment conditions, rounded. */
#include <config.h>

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "impact-ck.h"
#include "impact-expo.h"

#define EXPO_HL_MIN	3.5	/* h lambda below which Cash-Karp's own weights are used */
#define NPHI		5	/* phi_1 .. phi_5 */

const gsl_odeiv2_step_type mrlg_impact_expo_type = { .name = "expo" };

/* Cash-Karp's nodes and weights of the other states (impact-ck.h), as
 * arrays indexed by stage. */
static const double ck_c[6] = { 0.0, C2, C3, C4, 1.0, C6 };
static const double ck_a[6][5] = {
	{ 0.0 },
	{ A21 },
	{ A31, A32 },
	{ A41, A42, A43 },
	{ A51, A52, A53, A54 },
	{ A61, A62, A63, A64, A65 },
};
static const double ck_b[6] = { B1, 0.0, B3, B4, 0.0, B6 };
static const double ck_e[6] = { E1, 0.0, E3, E4, E5, E6 };

/* w's weights: G<i>[j][k - 1] is the factor of phi_k(c_i z) in a_ij(z) for
 * stage i (2..6, over its nodes j = 1 .. i-1), GB of b_j(z) and GE of
 * b_j(z) - b^_j(z), both at c = 1. */
static const double G2[1][1] = {
	{ 0.2 },
};
static const double G3[2][2] = {
	{ 0.3, -0.45 },
	{ 0.0, 0.45 },
};
static const double G4[3][3] = {
	{ 0.6, -3.0, 7.2 },
	{ 0.0, 5.4, -21.6 },
	{ 0.0, -2.4, 14.4 },
};
static const double G5[4][4] = {
	{ 1.0, -10.0, 61.111111111111114, -153.33333333333334 },
	{ 0.0, 22.5, -225.0, 690.0 },
	{ 0.0, -13.333333333333334, 177.77777777777777, -613.3333333333334 },
	{ 0.0, 0.8333333333333334, -13.88888888888889, 76.66666666666667 },
};
static const double G6[5][5] = {
	{ 0.875, -8.421875, 54.338107638888886, -212.939453125, 381.787109375 },
	{ 0.0, 21.533203125, -226.0986328125, 1083.709716796875, -2147.552490234375 },
	{ 0.0, -14.583333333333334, 195.65972222222223, -1042.96875, 2181.640625 },
	{ 0.0, 1.5950520833333333, -26.05251736111111, 190.12451171875, -477.23388671875 },
	{ 0.0, -0.123046875, 2.1533203125, -17.926025390625, 61.358642578125 },
};
static const double GB[6][4] = {
	{ 1.0, -6.142857142857143, 22.53968253968254, -38.095238095238095 },
	{ 0.0, 0.0, 0.0, 0.0 },
	{ 0.0, 10.144927536231885, -57.00483091787439, 115.94202898550725 },
	{ 0.0, -5.303030303030303, 47.474747474747474, -121.21212121212122 },
	{ 0.0, 0.0, 0.0, 0.0 },
	{ 0.0, 1.3009599096555617, -13.009599096555618, 43.36533032185206 },
};
static const double GE[6][5] = {
	{ 0.0, 1.0, -12.285714285714286, 67.61904761904762, -152.89620535714286 },
	{ 0.0, 0.0, 0.0, 0.0, 0.0 },
	{ 0.0, -4.3478260869565215, 53.41614906832298, -293.9958592132505, 664.7661102484471 },
	{ 0.0, 7.954545454545454, -97.72727272727273, 537.8787878787879, -1216.219815340909 },
	{ 0.0, 4.5, -55.285714285714285, 304.2857142857143, -688.0329241071429 },
	{ 0.0, -9.106719367588934, 111.88255223037832, -615.7876905702992, 1392.3828345567476 },
};
/* phi_1(x) .. phi_5(x) for x <= 0 into p[0 .. 5): near 0 phi_5 by its
 * series and the others downwards, phi_(k-1) = x phi_k + 1/(k-1)!, which
 * is stable there; further out upwards from e^x, phi_k = (phi_(k-1) -
 * 1/(k-1)!) / x, which loses at most a factor k! / |x|^k <= 120. */
static void
phi(double x, double p[])
{
	static const double ifact[] = { 1.0, 1.0, 1.0 / 2.0, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0,
		1.0 / 720.0, 1.0 / 5040.0, 1.0 / 40320.0, 1.0 / 362880.0, 1.0 / 3628800.0,
		1.0 / 39916800.0, 1.0 / 479001600.0, 1.0 / 6227020800.0, 1.0 / 87178291200.0,
		1.0 / 1307674368000.0, 1.0 / 20922789888000.0, 1.0 / 355687428096000.0,
		1.0 / 6402373705728000.0, 1.0 / 121645100408832000.0,
		1.0 / 2432902008176640000.0 };
	double s;
	int k;

	if (x > -1.0) {
		/* The terms to x^15: the first left out is below 1e-19. */
		for (s = ifact[NPHI + 15], k = 14; k >= 0; k--)
			s = s * x + ifact[NPHI + k];
		p[NPHI - 1] = s;
		for (k = NPHI - 1; k >= 1; k--)
			p[k - 1] = x * p[k] + ifact[k];
		return;
	}
	for (s = exp(x), k = 1; k <= NPHI; k++) {
		s = (s - ifact[k - 1]) / x;
		p[k - 1] = s;
	}
}

/* The weights a[j] = sum_k g[j][k] phi_k of j = 0 .. nj-1 over nk phi's. */
static void
weights(int nj, int nk, const double *g, const double p[], double a[])
{
	int j, k;

	for (j = 0; j < nj; j++) {
		a[j] = 0.0;
		for (k = 0; k < nk; k++)
			a[j] += g[j * nk + k] * p[k];
	}
}

/* lambda = -dw'/dw at (t, y) by a forward difference against k1 = f(t, y),
 * 0 when w does not relax; -1 when the RHS fails. */
static int
relax_rate(struct mrlg_impact_ws *ws, double t, const double y[], const double k1[],
    double *lambda)
{
	double yt[MRLG_IMPACT_NY_MAX], f[MRLG_IMPACT_NY_MAX];
	double d = 1e-7 * fmax(fabs(y[Y_W]), 1e3);	/* Pa */

	memcpy(yt, y, ws->ny * sizeof *yt);
	yt[Y_W] += d;
	if (mrlg_impact_rhs_stage(t, yt, f, ws) != GSL_SUCCESS)
		return -1;
	*lambda = fmax(-(f[Y_W] - k1[Y_W]) / d, 0.0);
	return 0;
}

int
mrlg_impact_expo_apply(struct mrlg_impact_ws *ws, double t, double h, double y[],
    const double k1[], double kout[])
{
	double k[6][MRLG_IMPACT_NY_MAX], N[6], a[6][5], b[6], e[6], p[6][NPHI];
	double *yt = ws->ytmp, *err = ws->yerr, lambda, z, s, sw, ew;
	int i, j, q, n = ws->ny;

	if (relax_rate(ws, t, y, k1, &lambda) != 0)
		return -1;
	if (h * lambda < EXPO_HL_MIN)
		lambda = 0.0;
	z = -h * lambda;
	for (i = 1; i < 6; i++)
		phi(ck_c[i] * z, p[i]);
	weights(1, 1, &G2[0][0], p[1], a[1]);
	weights(2, 2, &G3[0][0], p[2], a[2]);
	weights(3, 3, &G4[0][0], p[3], a[3]);
	weights(4, 4, &G5[0][0], p[4], a[4]);
	weights(5, 5, &G6[0][0], p[5], a[5]);
	weights(6, 4, &GB[0][0], p[4], b);
	weights(6, 5, &GE[0][0], p[4], e);
	memcpy(k[0], k1, n * sizeof *k1);
	N[0] = k1[Y_W];
	for (i = 1; i < 6; i++) {
		for (q = 0; q < n; q++) {
			for (s = 0.0, j = 0; j < i; j++)
				s += ck_a[i][j] * k[j][q];
			yt[q] = y[q] + h * s;
		}
		for (sw = 0.0, j = 0; j < i; j++)
			sw += a[i][j] * N[j];
		yt[Y_W] = y[Y_W] + h * sw;
		if (mrlg_impact_rhs_stage(t + ck_c[i] * h, yt, k[i], ws) != GSL_SUCCESS)
			return -1;
		N[i] = k[i][Y_W] + lambda * (yt[Y_W] - y[Y_W]);
	}
	for (q = 0; q < n; q++) {
		for (s = 0.0, ew = 0.0, j = 0; j < 6; j++) {
			s += ck_b[j] * k[j][q];
			ew += ck_e[j] * k[j][q];
		}
		yt[q] = y[q] + h * s;
		err[q] = h * ew;
	}
	for (sw = 0.0, ew = 0.0, j = 0; j < 6; j++) {
		sw += b[j] * N[j];
		ew += e[j] * N[j];
	}
	yt[Y_W] = y[Y_W] + h * sw;
	err[Y_W] = h * ew;
	if (mrlg_impact_rhs(t + h, yt, kout, ws) != GSL_SUCCESS)
		return -1;
	memcpy(y, yt, n * sizeof *y);
	return 0;
}
