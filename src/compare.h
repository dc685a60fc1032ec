/* compare.h - error metrics of a simulated curve against a measured one.
 *
 * Both curves are given at the same n instants t (strictly increasing, any
 * spacing).  Averages are over time, not over rows (trapezoidal rule), so
 * uneven sampling and gaps weigh as the time they span. */
#ifndef MRLG_COMPARE_H
#define MRLG_COMPARE_H

#include <stddef.h>

struct mrlg_compare {
	size_t n;		/* instants compared, whole record */
	size_t n_comp;		/* of them in the compression stroke */
	int sign;		/* direction of the peak: +1 maximum, -1 minimum */
	double peak_meas;	/* measured peak (maximum, or minimum if sign < 0) */
	double peak_sim;	/* simulated peak in the same direction */
	double peak_error;	/* peak_sim - peak_meas */
	double peak_error_pct;	/* 100 peak_error / |peak_meas| (0 if peak_meas is 0) */
	double t_peak_meas;	/* time of the measured peak (parabola through 3 rows) */
	double t_peak_sim;	/* time of the simulated peak */
	double t_peak_error;	/* t_peak_sim - t_peak_meas */
	double rms;		/* RMS of sim - meas over the whole record */
	double nrmse;		/* rms / (max - min of meas), whole record */
	double rms_comp;	/* RMS over the compression stroke */
	double nrmse_comp;	/* rms_comp / (max - min of meas there) */
	double corr;		/* correlation coefficient of sim and meas, whole record */
};

/* Compare sim with meas at the n (>= 3) instants t; the compression stroke
 * is t <= t_comp (rows from the first up to t_comp).  The peak's direction
 * is that of the measured excursion of larger size from the first value
 * (a maximum on a tie).  Returns 0, or -1 with *cause if n < 3 or a
 * measured curve is constant (no range to normalise by). */
int mrlg_compare_curves(const double *t, const double *meas, const double *sim, size_t n,
    double t_comp, struct mrlg_compare *c, char **cause);

/* ∫ f ds over rows 0..n-1 by the trapezoidal rule (the work of a force f
 * over a displacement s), in the product of their units. */
double mrlg_compare_work(const double *f, const double *s, size_t n);

#endif
