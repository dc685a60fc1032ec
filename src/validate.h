/* validate.h - the case's strut against measured drop tests ([measurement]).
 *
 * Each test of measurement.file is simulated with the case's own valve at
 * that test's drop conditions (measurement.mp, Vsink, L and the yield stress
 * measurement.tau_y, or the one measurement.current makes in the valve,
 * times measurement.tau_scale).  The record's time axis is the rig's: the
 * simulation's t = 0 (first tyre contact) lies at the measured time offset,
 * given or found from the data (mrlg_measure_touchdown) and then refined to
 * the offset that best fits the simulation (the same weighted residual as
 * the fit, varying the offset alone).  The rows compared are those from the
 * offset to the end of the simulated run (the first rebound); "the whole
 * record" of the metrics is that span, "the compression stroke" its part up
 * to the simulated maximum stroke. */
#ifndef MRLG_VALIDATE_H
#define MRLG_VALIDATE_H

#include "case.h"
#include "compare.h"
#include "geometry.h"
#include "impact.h"
#include "material.h"
#include "measure.h"

#define MRLG_TESTS_MAX 8	/* most measured drops of a case */

/* One measured drop and the simulation of it. */
struct mrlg_test {
	struct mrlg_measure m;		/* the data, SI, rig time */
	struct mrlg_impact_params ip;	/* its drop conditions (tau_y scaled) */
	double tau_y;			/* its yield stress before the scale, Pa */
	int offset_auto;		/* 1: time offset found from the data */
	double offset_est;		/* the touchdown found in the data, s (auto) */
	double offset;			/* the time offset used, s */
	double sigma[MRLG_MQ_N];	/* noise of each measured quantity */
	size_t i0, i1;			/* rows compared: [i0, i1) */
	struct mrlg_impact_result run;	/* the simulation, with its series */
	double *sim[MRLG_MQ_N];		/* simulated at every measured row (NULL if
					   not measured); rows outside the run hold
					   its first or last value */
	struct mrlg_compare cmp[MRLG_MQ_N];	/* metrics of each measured quantity */
	double s_max_meas, s_max_sim;	/* maximum stroke, m (0 without stroke) */
	double E_meas, E_sim;		/* ∫Fs ds to the maximum stroke, J (0 without
					   stroke and Fs) */
};

struct mrlg_quantity;

/* Summary keys of one test: "measured.peak_force_error" for the first,
 * "measured2.peak_force_error" for the second ... */
#define MRLG_VALIDATE_NKEYS 16

struct mrlg_validation {
	int n;				/* tests */
	struct mrlg_test test[MRLG_TESTS_MAX];
	struct mrlg_geometry geo;	/* the case's valve */
	const struct mrlg_materials *mat;	/* its materials (not owned) */
	unsigned long impacts;		/* impacts run, refinement included */
	char key[MRLG_TESTS_MAX][MRLG_VALIDATE_NKEYS][48];	/* the summary keys */
};

/* Quantity q (SI) of a row of a simulated time series. */
double mrlg_validate_sample(const struct mrlg_impact_sample *s, enum mrlg_mq q);

/* The yield stress of test i of case c in valve geometry geo: the given
 * measurement.tau_y, or the one the given current makes; Pa. */
int mrlg_validate_tau(const struct mrlg_case *c, int i, const struct mrlg_geometry *geo,
    const struct mrlg_materials *mat, double *tau_y, char **cause);

/* Read every test of case c's [measurement] and compare the case's valve
 * (geometry geo, materials mat) with them.  Returns 0, or -1 with *cause
 * naming the case's file:line and key, or the data file's file:line.  Free
 * with mrlg_validate_free (also after a failure). */
int mrlg_validate_run(struct mrlg_validation *v, const struct mrlg_case *c,
    const struct mrlg_geometry *geo, const struct mrlg_materials *mat, char **cause);

/* Simulate test t again for case c (parameters possibly changed) at time
 * offset `offset`, refilling t->run and t->sim; metrics are not touched.
 * max_steps caps the run's steps (0: the impact's own limit).  Returns 0,
 * or -1 with *cause if the impact fails. */
int mrlg_validate_simulate(struct mrlg_validation *v, struct mrlg_test *t,
    const struct mrlg_case *c, double offset, unsigned long max_steps, char **cause);

/* Refill t->sim from t->run at time offset `offset`. */
void mrlg_validate_align(struct mrlg_test *t, double offset);

/* The weighted residuals of test t at offset `offset` from its last
 * simulation: (sim - meas) / sigma for each measured quantity (in enum
 * order) and row of [i0, i1), into r (mrlg_validate_nres values). */
void mrlg_validate_residuals(const struct mrlg_test *t, double offset, double *r);

/* Residuals test t contributes. */
size_t mrlg_validate_nres(const struct mrlg_test *t);

/* Work out the metrics of test t from its simulation and offset. */
int mrlg_validate_metrics(struct mrlg_test *t, char **cause);

/* Fill out[] (NULL: count only) with at most max summary results of v;
 * returns how many there are. */
size_t mrlg_validate_quantities(const struct mrlg_validation *v, struct mrlg_quantity *out,
    size_t max);

void mrlg_validate_free(struct mrlg_validation *v);

#endif
