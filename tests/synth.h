/* synth.h - synthetic rig data written by the engine: one drop of the
 * built-in I-23 case simulated with parameters the caller gives, then
 * treated the way a rig's logger would: sampled unevenly, shifted in time
 * (touchdown at `offset` in the record), with Gaussian noise of a fraction
 * of each channel's peak from a seeded generator, a few rows lost (NaN or
 * an empty field), and written in kN and mm.  For tests and benchmarks
 * only: the fit reads the file, never these parameters. */
#ifndef MRLG_TESTS_SYNTH_H
#define MRLG_TESTS_SYNTH_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "case-model.h"
#include "geometry.h"

struct synth_spec {
	const char *const *sets;	/* --set assignments of the truth, e.g. "fluid.beta=1.2 GPa" */
	int n_sets;
	double tau_y;		/* yield stress of the drop, Pa */
	double mp, vsink;	/* drop mass (kg) and sink velocity (m/s); 0: the case's */
	double offset;		/* time of touchdown in the record, s */
	double rate;		/* mean sampling rate, Hz (each interval 0.5 to 1.5 of its mean) */
	double noise;		/* noise deviation as a fraction of each channel's peak */
	unsigned long seed;
	int nan_every;		/* every nan_every-th row loses a value (0: none) */
	char delim;		/* ',', ';' or '\t' */
};

/* Linear interpolation of the series at time tau (held at either end). */
static inline void
synth_at(const struct mrlg_impact_result *r, double tau, double out[3])
{
	size_t k = 0;
	double w;

	if (tau <= r->series[0].t) {
		out[0] = r->series[0].s, out[1] = r->series[0].Fs, out[2] = r->series[0].Ft;
		return;
	}
	while (k + 2 < r->n && r->series[k + 1].t < tau)
		k++;
	w = (tau - r->series[k].t) / (r->series[k + 1].t - r->series[k].t);
	w = fmin(w, 1.0);
	out[0] = (1 - w) * r->series[k].s + w * r->series[k + 1].s;
	out[1] = (1 - w) * r->series[k].Fs + w * r->series[k + 1].Fs;
	out[2] = (1 - w) * r->series[k].Ft + w * r->series[k + 1].Ft;
}

/* Simulate the drop of spec and write it to fp as CSV; 0, or -1 with a
 * message on stderr. */
static inline int
synth_write(const struct synth_spec *sp, FILE *fp, const char *comment)
{
	struct mrlg_case c;
	struct mrlg_geometry g;
	struct mrlg_valve v;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts o;
	struct mrlg_impact_result r;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
	double peak[3] = { 0 }, t, x[3], dt = 1.0 / sp->rate, end;
	char *cause = NULL, d = sp->delim;
	size_t i, row;

	mrlg_impact_result_init(&r);
	if (mrlg_case_builtin(&c, &cause) != 0 ||
	    mrlg_case_set_all(&c, sp->sets, (size_t)sp->n_sets, &cause) != 0) {
		fprintf(stderr, "synth: %s\n", cause);
		return -1;
	}
	g = (struct mrlg_geometry){ .D = c.D, .l = c.l, .h = c.h, .wire_d = c.wire_d,
	    .stages = c.stages, .wraps = c.wraps };
	if (mrlg_geometry_solve(&g, &cause) != 0) {
		fprintf(stderr, "synth: %s\n", cause);
		return -1;
	}
	v = mrlg_geometry_valve(&g, c.mu);
	mrlg_case_strut(&c, &v, &st);
	mrlg_case_impact(&c, MRLG_WORST, sp->tau_y, &ip);
	if (sp->mp > 0)
		ip.mp = sp->mp;
	if (sp->vsink > 0)
		ip.vsink = sp->vsink;
	mrlg_case_impact_opts(&c, 1, &o);
	if (mrlg_impact_run(ws, &st, &ip, &o, &r, &cause) != 0) {
		fprintf(stderr, "synth: %s\n", cause);
		return -1;
	}
	for (i = 0; i < r.n; i++) {
		peak[0] = fmax(peak[0], fabs(r.series[i].s));
		peak[1] = fmax(peak[1], fabs(r.series[i].Fs));
		peak[2] = fmax(peak[2], fabs(r.series[i].Ft));
	}
	gsl_rng_set(rng, sp->seed);
	fprintf(fp, "%s", comment);
	fprintf(fp, "t (s)%cstroke (mm)%cFs (kN)%cFt (N)%cbridge temperature (degC)\n", d, d, d, d);
	end = sp->offset + r.t_end;
	for (t = 0.0, row = 1; t <= end; row++) {
		synth_at(&r, t - sp->offset, x);
		for (i = 0; i < 3; i++)
			x[i] += sp->noise * peak[i] * gsl_ran_gaussian(rng, 1.0);
		if (sp->nan_every > 0 && row % (size_t)sp->nan_every == 0)
			fprintf(fp, "%.9g%c%.6f%cNaN%c%.3f%c21.4\n", t, d, x[0] * 1e3, d, d, x[2], d);
		else if (sp->nan_every > 0 && row % (size_t)sp->nan_every == 7)
			fprintf(fp, "%.9g%c%c%.6f%c%.3f%c21.4\n", t, d, d, x[1] * 1e-3, d, x[2], d);
		else
			fprintf(fp, "%.9g%c%.6f%c%.6f%c%.3f%c21.4\n", t, d, x[0] * 1e3, d,
			    x[1] * 1e-3, d, x[2], d);
		t += dt * (0.5 + gsl_rng_uniform(rng));
	}
	gsl_rng_free(rng);
	mrlg_impact_result_free(&r);
	mrlg_impact_ws_free(ws);
	return 0;
}

#endif
