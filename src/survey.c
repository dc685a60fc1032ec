/* survey.c - the survey plan: which keys vary and where each goes, the
 * inputs of sample i, and one sample run (see survey.h). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "case-model.h"
#include "error.h"
#include "geometry.h"
#include "rng.h"
#include "survey.h"
#include "units.h"

enum { TO_STRUT, TO_IMPACT, TO_VALVE };

#define IN_ST(f) TO_STRUT, offsetof(struct mrlg_strut, f)
#define IN_IP(f) TO_IMPACT, offsetof(struct mrlg_impact_params, f)

/* The keys a survey can vary, and the model field each one sets. */
static const struct survey_target {
	const char *key;
	int target;
	size_t field;
} survey_targets[] = {
	{ "strut.Pa0", IN_ST(Pa0) }, { "strut.va0", IN_ST(va0) },
	{ "strut.v20", IN_ST(v20) }, { "strut.a2i", IN_ST(a2i) },
	{ "strut.a2o", IN_ST(a2o) }, { "strut.m", IN_ST(m) },
	{ "strut.stroke", IN_ST(stroke) }, { "fluid.beta", IN_ST(beta) },
	{ "impact.mp", IN_IP(mp) }, { "impact.mw", IN_IP(mw) },
	{ "impact.L", IN_IP(lift) }, { "impact.Vsink", IN_IP(vsink) },
	{ "impact.c", IN_IP(c) }, { "impact.r", IN_IP(r) },
	{ "impact.g", IN_IP(g) }, { "fluid.tau_y_max", IN_IP(tau_y) },
	{ "fluid.mu", TO_VALVE, offsetof(struct mrlg_valve, mu) },
};

static const struct mrlg_survey_output survey_outputs[] = {
	{ "peak_Fs", "N", "peak strut force", offsetof(struct mrlg_survey_row, Fs_max), 0 },
	{ "peak_Ft", "N", "peak tyre force", offsetof(struct mrlg_survey_row, Ft_max), 0 },
	{ "load_factor", "1", "inertia load factor (Ft,max + L) / (mp g)",
	    offsetof(struct mrlg_survey_row, n), 0 },
	{ "max_stroke", "m", "maximum stroke", offsetof(struct mrlg_survey_row, s_max), 0 },
	{ "efficiency", "1", "strut efficiency of the compression stroke",
	    offsetof(struct mrlg_survey_row, eta), 0 },
	{ "bottomed", "1", "1 if the strut bottomed", offsetof(struct mrlg_survey_row, bottomed), 1 },
};

static const char *const status_names[] = {
	[MRLG_SURVEY_OK] = "ok", [MRLG_SURVEY_BOTTOMED] = "bottomed",
	[MRLG_SURVEY_STEP_LIMIT] = "step-limit", [MRLG_SURVEY_TIME_LIMIT] = "time-limit",
	[MRLG_SURVEY_FAILED] = "failed", [MRLG_SURVEY_OUT_OF_RANGE] = "out-of-range",
};

const struct mrlg_survey_output *
mrlg_survey_outputs(size_t *n)
{
	*n = sizeof survey_outputs / sizeof survey_outputs[0];
	return survey_outputs;
}

const struct mrlg_survey_output *
mrlg_survey_output_find(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof survey_outputs / sizeof survey_outputs[0]; i++)
		if (strcmp(survey_outputs[i].name, name) == 0)
			return &survey_outputs[i];
	return NULL;
}

const char *
mrlg_survey_status_name(enum mrlg_survey_status st)
{
	return status_names[st];
}

int
mrlg_survey_status_find(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof status_names / sizeof status_names[0]; i++)
		if (strcmp(status_names[i], name) == 0)
			return (int)i;
	return -1;
}

int
mrlg_survey_var_parse(struct mrlg_survey_var *v, const char *key, const char *dist,
    char **cause)
{
	const struct mrlg_key *k = mrlg_case_key_find(key);
	size_t i;

	memset(v, 0, sizeof *v);
	if (k == NULL)
		return mrlg_error(cause, "unknown key");
	for (i = 0; i < sizeof survey_targets / sizeof survey_targets[0]; i++)
		if (strcasecmp(survey_targets[i].key, key) == 0)
			break;
	if (i == sizeof survey_targets / sizeof survey_targets[0]) {
		if (k->kind == MRLG_KEY_TEXT)
			return mrlg_error(cause, "cannot vary: it is a file name or text");
		if (k->kind == MRLG_KEY_INT)
			return mrlg_error(cause, "cannot vary: a whole number of the geometry or the "
			    "sizing sets the design, which the flow chooses once");
		return mrlg_error(cause, "cannot vary in a survey: it shapes the design, which "
		    "the flow chooses once (vary it with mrlg-report --sweep)");
	}
	v->key = k;
	v->target = survey_targets[i].target;
	v->field = survey_targets[i].field;
	return mrlg_dist_parse(&v->dist, dist, k->unit, k->min, k->max, k->min_open, cause);
}

/* Work out the unit a variable is shown in, as si × scale + offset. */
static int
survey_unit(struct mrlg_survey_var *v, char **cause)
{
	double y0, y1;

	if (v->dist.unit[0] == '\0') {
		snprintf(v->unit, sizeof v->unit, "%s", v->key->unit);
		v->scale = 1;
		v->offset = 0;
		return 0;
	}
	_Static_assert(sizeof v->unit == sizeof v->dist.unit, "unit sizes");
	memcpy(v->unit, v->dist.unit, sizeof v->unit);
	if (mrlg_units_from_si(0, v->key->unit, v->unit, &y0, cause) != 0 ||
	    mrlg_units_from_si(1, v->key->unit, v->unit, &y1, cause) != 0)
		return -1;
	v->offset = y0;
	v->scale = y1 - y0;
	return 0;
}

int
mrlg_survey_init(struct mrlg_survey *s, const struct mrlg_case *c, char **cause)
{
	const struct mrlg_key *keys, *ks = mrlg_case_key_find("survey.samples");
	uint64_t stride = 1;
	char *why = NULL, dotted[128];
	size_t nkeys;
	int i, n_random = 0;

	memset(s, 0, sizeof *s);
	keys = mrlg_case_keys(&nkeys);
	s->seed = (uint64_t)c->survey_seed;
	s->samples = (uint64_t)c->survey_samples;
	s->cells = 1;
	for (i = 0; i < c->n_vary; i++) {
		struct mrlg_survey_var *v = &s->var[s->nvar];

		if (mrlg_survey_var_parse(v, c->vary[i].key, c->vary[i].dist, &why) != 0 ||
		    survey_unit(v, &why) != 0) {
			mrlg_error(cause, "survey.%s: %s", c->vary[i].key, why ? why : "invalid");
			free(why);
			return -1;
		}
		snprintf(dotted, sizeof dotted, "%s.%s", v->key->section, v->key->name);
		v->stream = mrlg_rng_stream(s->seed, dotted);
		s->nvar++;
		if (mrlg_dist_is_random(&v->dist))
			n_random++;
		else if (s->cells > MRLG_SURVEY_MAX_SAMPLES / (uint64_t)v->dist.n)
			return mrlg_error(cause, "survey: the grids make more than %llu samples",
			    (unsigned long long)MRLG_SURVEY_MAX_SAMPLES);
		else
			s->cells *= (uint64_t)v->dist.n;
	}
	/* Strides: the last grid key varies fastest. */
	for (i = s->nvar - 1; i >= 0; i--) {
		if (mrlg_dist_is_random(&s->var[i].dist))
			continue;
		s->var[i].stride = stride;
		stride *= (uint64_t)s->var[i].dist.n;
	}
	if (n_random == 0) {
		/* Grid points alone: one landing each; repeats would be identical. */
		if (c->line[ks - keys] != 0 && c->survey_samples != 1)
			return mrlg_error(cause, "survey.samples: %d draws of a survey with no "
			    "random key would repeat the same landings (give a distribution, or "
			    "leave samples out)", c->survey_samples);
		s->samples = 1;
	}
	if (s->samples > MRLG_SURVEY_MAX_SAMPLES / s->cells)
		return mrlg_error(cause, "survey: %llu grid points × %llu samples is more than "
		    "%llu samples", (unsigned long long)s->cells, (unsigned long long)s->samples,
		    (unsigned long long)MRLG_SURVEY_MAX_SAMPLES);
	s->total = s->cells * s->samples;
	return 0;
}

int
mrlg_survey_design(struct mrlg_survey *s, const struct mrlg_flow *f, enum mrlg_impact_end end,
    char **cause)
{
	struct mrlg_valve v;

	if (!f->sel_ok)
		return mrlg_error(cause, "the design flow chose no design (%s): a survey lands "
		    "the flow's final design", f->sel_why);
	v = mrlg_geometry_valve(&f->selected.geo, f->c.mu);
	mrlg_case_strut(&f->c, &v, &s->st);
	mrlg_case_impact(&f->c, MRLG_WORST, f->c.tau_y_max, &s->ip);
	/* Each sample is an impact of the case's control strategy, its law's
	 * model of the gear the design's (a sample's variations are the
	 * plant's, not the law's, but for the sink speed the aircraft measures
	 * at touchdown: mrlg_survey_sample).  Only the plateau law reads the
	 * coil table. */
	if (mrlg_control_strategy_parse(f->c.strategy) == MRLG_CONTROL_PLATEAU &&
	    mrlg_coil_map_init(&s->map, &f->selected.geo, &f->mat, f->c.tau_y_max,
	    f->c.resistivity, 1.25 * f->c.I_short, cause) != 0)
		return -1;
	if (mrlg_case_control(&f->c, &s->map, f->control.orifice.A, &s->st, &s->ip, &s->law))
		s->ip.control = &s->law;
	s->opts = f->opts;
	s->opts.series = 0;
	s->opts.end = end;
	s->designed = 1;
	return 0;
}

void
mrlg_survey_inputs(const struct mrlg_survey *s, uint64_t i, double *x)
{
	uint64_t cell = i / s->samples, r = i % s->samples;
	const struct mrlg_survey_var *v;
	int j;

	for (j = 0; j < s->nvar; j++) {
		v = &s->var[j];
		if (mrlg_dist_is_random(&v->dist))
			x[j] = mrlg_dist_quantile(&v->dist, mrlg_rng_u01(mrlg_rng_at(v->stream, r)));
		else
			x[j] = mrlg_dist_grid_point(&v->dist, (int)(cell / v->stride %
			    (uint64_t)v->dist.n));
	}
}

double
mrlg_survey_load_factor(const struct mrlg_impact_params *ip, double Ft_max)
{
	return (Ft_max + ip->lift) / (ip->mp * ip->g);
}

static int
survey_in_range(const struct mrlg_key *k, double x)
{
	return (k->min_open ? x > k->min : x >= k->min) && x <= k->max;
}

void
mrlg_survey_sample(const struct mrlg_survey *s, struct mrlg_impact_ws *ws, uint64_t i,
    struct mrlg_survey_row *row)
{
	struct mrlg_strut st = s->st;
	struct mrlg_impact_params ip = s->ip;
	struct mrlg_control law;
	struct mrlg_impact_result res;
	int j, ok = 1, rc;
	char *base;

	memset(row, 0, sizeof *row);
	row->index = i;
	mrlg_survey_inputs(s, i, row->x);
	for (j = 0; j < s->nvar; j++) {
		const struct mrlg_survey_var *v = &s->var[j];

		base = v->target == TO_STRUT ? (char *)&st : v->target == TO_IMPACT ?
		    (char *)&ip : (char *)&st.valve;
		*(double *)(base + v->field) = row->x[j];
		ok = ok && survey_in_range(v->key, row->x[j]);
	}
	if (!ok || mrlg_strut_check(&st, NULL) != 0 || mrlg_impact_params_check(&ip, NULL) != 0) {
		row->status = MRLG_SURVEY_OUT_OF_RANGE;
		return;
	}
	/* The sink speed at touchdown is what the aircraft measures, so the
	 * law's observer starts from the sample's (as mrlg_control_setup sets
	 * it for the envelope's points); the rest of its model stays the
	 * design's. */
	if (ip.control == &s->law) {
		law = s->law;
		law.v_contact = ip.vsink;
		ip.control = &law;
	}
	mrlg_impact_result_init(&res);
	rc = mrlg_impact_run(ws, &st, &ip, &s->opts, &res, NULL);
	row->Fs_max = res.Fs_max;
	row->Ft_max = res.Ft_max;
	row->n = mrlg_survey_load_factor(&ip, res.Ft_max);
	row->s_max = res.s_max;
	row->eta = res.eta;
	row->bottomed = res.bottomed ? 1 : 0;
	if (rc == 0)
		row->status = MRLG_SURVEY_OK;
	else if (res.bottomed)
		row->status = MRLG_SURVEY_BOTTOMED;
	else if (res.nsteps >= s->opts.max_steps)
		row->status = MRLG_SURVEY_STEP_LIMIT;
	else if (res.t_end >= s->opts.t_max)
		row->status = MRLG_SURVEY_TIME_LIMIT;
	else
		row->status = MRLG_SURVEY_FAILED;
	mrlg_impact_result_free(&res);
}
