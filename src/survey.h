/* survey.h - a landing survey: many impacts of one fixed design, each with
 * inputs drawn from the distributions of the case's [survey] section.
 *
 * The design flow runs once (mrlg_flow_run); every sample is an impact of
 * its final design with the case's control setting (the worst case's
 * yield stress, fluid.tau_y_max), with the varied keys set to the sample's
 * values.  Only keys that enter the impact directly can vary (the strut's
 * gas and areas, the impact's masses, lift, sink speed, tyre and gravity,
 * the fluid's yield stress, bulk modulus and viscosity); a key that shapes
 * the design is mrlg-report --sweep's business.
 *
 * Sample numbering.  With grid keys of n1, n2, ... points (full factorial:
 * cells = n1 n2 ..., the last grid key varying fastest) and S = samples
 * Monte Carlo draws per cell, the survey has cells × S samples; sample i
 * is draw r = i mod S of cell i / S.  Draw r of a random key is
 * mrlg_rng_at(mrlg_rng_stream(seed, key), r) through the distribution's
 * inverse CDF, so sample i's inputs depend on (seed, i) alone, and every
 * cell sees the same S landings (common random numbers: differences between
 * grid points are not blurred by sampling noise). */
#ifndef MRLG_SURVEY_H
#define MRLG_SURVEY_H

#include <stddef.h>
#include <stdint.h>

#include "case.h"
#include "design.h"
#include "dist.h"
#include "impact.h"

#define MRLG_SURVEY_MAX_SAMPLES 1000000000ull	/* 10^9, grid points included */

struct mrlg_survey_var {
	const struct mrlg_key *key;	/* the case-file key varied */
	struct mrlg_dist dist;
	uint64_t stream;		/* its generator key */
	uint64_t stride;		/* grid: cells per step of this key */
	double scale, offset;		/* the shown value is si × scale + offset */
	char unit[32];			/* the unit shown: as typed, else the SI unit */
	int target;			/* where the value goes (survey.c) */
	size_t field;			/* offset in the target struct */
};

struct mrlg_survey {
	int nvar;
	struct mrlg_survey_var var[MRLG_VARY_MAX];
	uint64_t seed;
	uint64_t samples;	/* Monte Carlo draws per grid cell */
	uint64_t cells;		/* grid cells (1 without grid keys) */
	uint64_t total;		/* cells × samples */
	/* The fixed design, filled by mrlg_survey_design. */
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts opts;
	struct mrlg_coil_map map;	/* the design's coil table, for law (plateau only) */
	struct mrlg_control law;	/* the case's control (ip.control points here, or NULL) */
	int designed;
};

/* How a sample ended. */
enum mrlg_survey_status {
	MRLG_SURVEY_OK,
	MRLG_SURVEY_BOTTOMED,		/* the strut bottomed */
	MRLG_SURVEY_STEP_LIMIT,		/* the integration ran out of steps */
	MRLG_SURVEY_TIME_LIMIT,		/* solver.t_end reached before the end */
	MRLG_SURVEY_FAILED,		/* the integration failed */
	MRLG_SURVEY_OUT_OF_RANGE,	/* a drawn value outside its key's range: no landing */
};

/* One sample's inputs and results; the metrics of a failed run describe it
 * up to the failure (finite), those of an out-of-range sample are 0. */
struct mrlg_survey_row {
	uint64_t index;
	double x[MRLG_VARY_MAX];	/* the varied inputs, SI */
	double Fs_max;		/* peak strut force, N */
	double Ft_max;		/* peak tyre force, N */
	double n;		/* load factor (Ft_max + L) / (mp g), see mrlg_survey_load_factor */
	double s_max;		/* maximum stroke, m */
	double eta;		/* strut efficiency of the compression stroke */
	double bottomed;	/* 1 if the strut bottomed, else 0 */
	enum mrlg_survey_status status;
};

/* One output column of a survey: the table every writer and reader loops over. */
struct mrlg_survey_output {
	const char *name;	/* column name, e.g. "load_factor" */
	const char *unit;	/* SI unit, "1" for a pure number */
	const char *label;	/* what it is, in words */
	size_t offset;		/* of its double in struct mrlg_survey_row */
	int flag;		/* 1: a 0/1 flag, counted by status, no percentiles */
};

/* The output columns after the inputs, in order, and their number. */
const struct mrlg_survey_output *mrlg_survey_outputs(size_t *n);

/* The output named name, or NULL. */
const struct mrlg_survey_output *mrlg_survey_output_find(const char *name);

/* The name of a status as written in a row ("ok", "bottomed", "step-limit",
 * "time-limit", "failed", "out-of-range"). */
const char *mrlg_survey_status_name(enum mrlg_survey_status st);

/* The status called name; -1 if none is. */
int mrlg_survey_status_find(const char *name);

/* Parse "key = dist" of a [survey] section into v, refusing a key that cannot
 * vary.  Returns 0, or -1 with *cause "reason" (the caller names the key). */
int mrlg_survey_var_parse(struct mrlg_survey_var *v, const char *key, const char *dist,
    char **cause);

/* The survey of case c: its [survey] keys, samples and seed; checks the
 * sample count (at most MRLG_SURVEY_MAX_SAMPLES).  Returns 0 or -1, *cause. */
int mrlg_survey_init(struct mrlg_survey *s, const struct mrlg_case *c, char **cause);

/* Fix the design: the final valve of flow f (which must have chosen one)
 * in the strut of f's case, impacts ending at end.  Returns 0 or -1, *cause. */
int mrlg_survey_design(struct mrlg_survey *s, const struct mrlg_flow *f,
    enum mrlg_impact_end end, char **cause);

/* The inputs of sample i < s->total, SI, into x[0 .. nvar-1]. */
void mrlg_survey_inputs(const struct mrlg_survey *s, uint64_t i, double *x);

/* Run sample i with workspace ws (one per thread) into row.  Never fails: a
 * failure is the row's status. */
void mrlg_survey_sample(const struct mrlg_survey *s, struct mrlg_impact_ws *ws, uint64_t i,
    struct mrlg_survey_row *row);

/* The inertia load factor of an impact, n = n_gr + L / (mp g) with the
 * ground-reaction factor n_gr = Ft_max / (mp g) (14 CFR 23.725(f), with the
 * drop mass mp as the weight W). */
double mrlg_survey_load_factor(const struct mrlg_impact_params *ip, double Ft_max);

#endif
