/* control-study.c - the worst case under every strategy, the coil-speed
 * study and the envelope, for the design flow. */
#include <config.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case-model.h"
#include "control-study.h"
#include "error.h"

/* The seed's series supply and the aircraft bus of the drive comparison, V. */
#define STUDY_V_SERIES	6.3
#define STUDY_V_BUS	28.0

void
mrlg_control_study_law(const struct mrlg_case *c, const struct mrlg_coil_map *map,
    struct mrlg_control *law)
{
	*law = (struct mrlg_control){
		.strategy = MRLG_CONTROL_PLATEAU,
		.driver = mrlg_control_driver_parse(c->driver) == MRLG_DRIVER_VOLTAGE ?
		    MRLG_DRIVER_VOLTAGE : MRLG_DRIVER_CURRENT,
		.V_supply = c->supply_voltage, .I_max = c->I_short,
		.R = map->R, .L = map->L * c->L_scale, .w_loop = 2.0 * M_PI * c->bandwidth,
		.delay = c->delay, .t_fluid = c->response_time, .map = map,
		/* The gear's design sink speed: the worst case's (the speed the
		 * observer starts from at every landing, mrlg-model(7)). */
		.v_contact = c->Vsink,
	};
}

int
mrlg_case_control(const struct mrlg_case *c, const struct mrlg_coil_map *map, double A,
    const struct mrlg_strut *st, const struct mrlg_impact_params *ip, struct mrlg_control *ctl)
{
	switch (mrlg_control_strategy_parse(c->strategy)) {
	case MRLG_CONTROL_PLATEAU:
		mrlg_control_study_law(c, map, ctl);
		mrlg_control_setup(ctl, st, ip, c->stroke_use);
		return 1;
	case MRLG_CONTROL_PASSIVE:
		mrlg_orifice_control(ctl, c->rho, c->Cd, A);
		return 1;
	default:
		return 0;
	}
}

/* The runs of the study that failed, of one thread: how many, and why the
 * first did. */
struct study_fails {
	int n;
	char why[256];
};

/* One run of the study.  A run that fails (the strut bottoms, the law
 * chatters past the step limit) is a finding of the study, not a failure
 * of the flow: the first such is kept in fails->why. */
static void
study_impact(struct study_fails *fails, struct mrlg_impact_ws *ws,
    const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    const struct mrlg_impact_opts *o, struct mrlg_impact_result *res, const char *what)
{
	char *why = NULL;

	if (mrlg_impact_run(ws, st, ip, o, res, &why) != 0) {
		if (fails->n++ == 0)
			snprintf(fails->why, sizeof fails->why, "%s: %s", what, why ? why : "failed");
	}
	free(why);
}

/* A copy of run src in dst (an initialised result, empty): its series
 * copied too, so that each is freed once.  0, or -1 when out of memory. */
static int
study_copy(struct mrlg_impact_result *dst, const struct mrlg_impact_result *src)
{
	*dst = *src;
	dst->series = NULL;
	dst->alloc = 0;
	if (src->n == 0)
		return 0;
	if ((dst->series = malloc(src->n * sizeof *src->series)) == NULL) {
		dst->n = 0;
		return -1;
	}
	memcpy(dst->series, src->series, src->n * sizeof *src->series);
	dst->alloc = src->n;
	return 0;
}

int
mrlg_control_study_orifice(struct mrlg_control_study *cs, struct mrlg_impact_ws *ws,
    const struct mrlg_case *c, const struct mrlg_geometry *g,
    const struct mrlg_impact_result *worst, char **cause)
{
	struct mrlg_valve v = mrlg_geometry_valve(g, c->mu);
	struct mrlg_impact_params ip;
	struct mrlg_strut st;

	mrlg_case_strut(c, &v, &st);
	mrlg_case_impact(c, MRLG_WORST, 0.0, &ip);
	/* From the worst run's peak flow, not the design flow: the kink found
	 * depends on where the search starts (issue 12's design-only flow met
	 * an area on the edge of cavitation from the design flow). */
	if (mrlg_orifice_tune(ws, &st, &ip, c->rho, c->Cd, worst->Q_max, &cs->orifice,
	    cause) != 0)
		return -1;
	mrlg_orifice_control(&cs->passive, c->rho, c->Cd, cs->orifice.A);
	return 0;
}

/* The runs of the case's plateau law: the worst case as the case sets it,
 * under the two drives compared and, when study is set, the coil-speed
 * study.  They need only the law, not the passive strut's orifice, so they
 * run on a thread of their own while the orifice is tuned. */
struct law_runs {
	struct mrlg_control_study *cs;
	const struct mrlg_strut *st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts o;
	int study;
	struct study_fails fails;
	int oom;
};

static void *
law_runs(void *arg)
{
	static const double factors[MRLG_STUDY_N_L] = MRLG_STUDY_L_FACTORS;
	struct law_runs *lr = arg;
	struct mrlg_control_study *cs = lr->cs;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_control law;
	struct mrlg_impact_result r;
	int i, plateau_failed;

	if (ws == NULL) {
		lr->oom = 1;
		return NULL;
	}
	lr->ip.control = &cs->plateau;
	study_impact(&lr->fails, ws, lr->st, &lr->ip, &lr->o, &cs->plateau_run,
	    "plateau, worst case");
	plateau_failed = lr->fails.n;
	law = cs->plateau;
	law.driver = MRLG_DRIVER_VOLTAGE;
	law.V_supply = STUDY_V_SERIES;
	lr->ip.control = &law;
	study_impact(&lr->fails, ws, lr->st, &lr->ip, &lr->o, &cs->volt_run,
	    "plateau, 6.3 V voltage drive");
	law = cs->plateau;
	law.driver = MRLG_DRIVER_CURRENT;
	law.V_supply = STUDY_V_BUS;
	if (cs->plateau.driver == law.driver && cs->plateau.V_supply == law.V_supply) {
		/* The case's own law is this drive: the same run again. */
		if (study_copy(&cs->curr_run, &cs->plateau_run) != 0)
			lr->oom = 1;
		lr->fails.n += plateau_failed;
	} else {
		study_impact(&lr->fails, ws, lr->st, &lr->ip, &lr->o, &cs->curr_run,
		    "plateau, 28 V current driver");
	}
	/* Coil speed: the case's law under the seed's 6.3 V voltage drive,
	 * the inductance scaled.  Under voltage drive the coil's time constant
	 * is what the current waits for; a current driver with headroom hides
	 * it (its loop forces the current) until its supply saturates. */
	mrlg_impact_result_init(&r);
	lr->o.series = 0;
	for (i = 0; lr->study && !lr->oom && i < MRLG_STUDY_N_L; i++) {
		law = cs->plateau;
		law.driver = MRLG_DRIVER_VOLTAGE;
		law.V_supply = STUDY_V_SERIES;
		law.L = cs->map.L * factors[i];
		lr->ip.control = &law;
		cs->L_factor[i] = factors[i];
		cs->L_tau[i] = law.L / law.R;
		cs->L_ok[i] = mrlg_impact_run(ws, lr->st, &lr->ip, &lr->o, &r, NULL) == 0;
		cs->L_peak[i] = r.Fs_max;
		cs->L_eta[i] = r.eta;
	}
	mrlg_impact_result_free(&r);
	mrlg_impact_ws_free(ws);
	return NULL;
}

int
mrlg_control_study_run(struct mrlg_control_study *cs, const struct mrlg_case *c,
    const struct mrlg_geometry *g, const struct mrlg_materials *mat,
    const struct mrlg_impact_result *worst, int series, int study, const atomic_int *cancel,
    char **cause)
{
	struct mrlg_impact_ws *ws;
	struct mrlg_impact_opts o;
	struct mrlg_impact_params ip;
	struct mrlg_strut st;
	struct mrlg_valve v = mrlg_geometry_valve(g, c->mu);
	struct mrlg_envelope_spec es;
	struct law_runs lr;
	struct study_fails passive = { 0 };
	pthread_t tid;
	int threaded, rc = -1;

	memset(cs, 0, sizeof *cs);
	cs->strategy = mrlg_control_strategy_parse(c->strategy);
	if (mrlg_coil_map_init(&cs->map, g, mat, c->tau_y_max, c->resistivity,
	    1.25 * c->I_short, cause) != 0)
		return -1;
	if ((ws = mrlg_impact_ws_new()) == NULL)
		return mrlg_error(cause, "out of memory");
	mrlg_case_strut(c, &v, &st);
	mrlg_case_impact(c, MRLG_WORST, 0.0, &ip);
	mrlg_case_impact_opts(c, series, &o);
	cs->re_per_q = mrlg_valve_reynolds(&v, 1.0, c->rho);
	cs->re_worst = cs->re_per_q * worst->Q_max;
	cs->bound = mrlg_control_bound(&st, &ip, 1.0, &cs->bound_stroke);

	/* The plateau law as the case sets it; its runs beside the orifice's
	 * tuning and run (on one processor, after them), with the same
	 * results either way: each run has its own workspace. */
	mrlg_control_study_law(c, &cs->map, &cs->plateau);
	mrlg_control_setup(&cs->plateau, &st, &ip, c->stroke_use);
	memset(&lr, 0, sizeof lr);
	lr.cs = cs;
	lr.st = &st;
	lr.ip = ip;
	lr.o = o;
	lr.study = study;
	threaded = sysconf(_SC_NPROCESSORS_ONLN) > 1 &&
	    pthread_create(&tid, NULL, law_runs, &lr) == 0;
	rc = mrlg_control_study_orifice(cs, ws, c, g, worst, cause);
	if (rc == 0) {
		ip.control = &cs->passive;
		study_impact(&passive, ws, &st, &ip, &o, &cs->passive_run,
		    "passive strut, worst case");
	}
	if (threaded)
		pthread_join(tid, NULL);
	else
		law_runs(&lr);
	if (rc != 0)
		goto done;
	rc = -1;
	if (lr.oom) {
		mrlg_error(cause, "out of memory");
		goto done;
	}
	/* The failures in the order of the runs: the law's, the passive's. */
	cs->n_failed = lr.fails.n + passive.n;
	snprintf(cs->why, sizeof cs->why, "%s", lr.fails.n > 0 ? lr.fails.why : passive.why);
	if (!study) {
		rc = 0;
		goto done;
	}

	/* The envelope. */
	o.series = 0;
	ip.control = NULL;
	es = (struct mrlg_envelope_spec){
		.v_min = c->env_v_min, .v_max = c->env_v_max, .n_v = c->env_n_v,
		.m_min = c->env_m_min * c->mp, .m_max = c->env_m_max * c->mp,
		.n_m = c->env_n_m, .plateau = &cs->plateau, .passive = &cs->passive,
		.tau_max = c->tau_y_max, .re_per_q = cs->re_per_q, .opts = &o,
		.cancel = cancel,
	};
	if (mrlg_envelope_run(&cs->env, &es, &st, &ip, cause) != 0)
		goto done;
	cs->have_envelope = 1;
	rc = 0;
done:
	mrlg_impact_ws_free(ws);
	return rc;
}

void
mrlg_control_study_free(struct mrlg_control_study *cs)
{
	mrlg_impact_result_free(&cs->plateau_run);
	mrlg_impact_result_free(&cs->volt_run);
	mrlg_impact_result_free(&cs->curr_run);
	mrlg_impact_result_free(&cs->passive_run);
	mrlg_envelope_free(&cs->env);
}
