/* test-control-study.c - the control study of the built-in case against
 * values found another way: the constant strategy of the envelope engine
 * against Figure 11's impacts of the design flow, and the passive strut on
 * its tuned orifice against an integration of the same orifice law written
 * here from mrlg-model(7), on another formulation and another integrator;
 * the Reynolds number of the gap flow along the impacts, and its finding. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "design.h"
#include "envelope.h"
#include "gaptune.h"

static struct mrlg_flow f;

static void
load(void)
{
	struct mrlg_case c;
	struct mrlg_flow_opts o = { 0 };
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_flow_run(&f, &c, &o, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
}

/* The envelope's constant strategy at a grid of one point, the soft and the
 * very soft impact of Figure 11, searches the best yield stress and lands it
 * as the flow does for Figure 11: the same yield stress and the same peak
 * force, stroke and efficiency, bit for bit. */
static void
test_constant(void)
{
	const struct mrlg_flow_soft *fig[2] = { &f.soft, &f.vsoft };
	const char *name[2] = { "soft", "very soft" };
	const struct mrlg_envelope_run *r;
	struct mrlg_envelope e;
	struct mrlg_envelope_spec es;
	struct mrlg_strut st;
	char what[160], *cause = NULL;
	int k;

	mrlg_case_strut(&f.c, &f.case_valve, &st);
	for (k = 0; k < 2; k++) {
		es = (struct mrlg_envelope_spec){
			.v_min = fig[k]->ip.vsink, .v_max = fig[k]->ip.vsink, .n_v = 1,
			.m_min = fig[k]->ip.mp, .m_max = fig[k]->ip.mp, .n_m = 1,
			.plateau = &f.control.plateau, .passive = &f.control.passive,
			.tau_max = f.c.tau_y_max, .re_per_q = f.control.re_per_q, .opts = &f.opts,
			.nthreads = 1,
		};
		if (mrlg_envelope_run(&e, &es, &st, &fig[k]->ip, &cause) != 0) {
			printf("Bail out! %s\n", cause);
			exit(1);
		}
		r = &e.run[MRLG_ENVELOPE_AT(&e, 0, 0, MRLG_CONTROL_CONSTANT)];
		printf("# %s: best tau_y %.1f Pa, peak %.1f N, stroke %.3f mm, eta %.4f\n", name[k],
		    r->tau_y, r->Fs_max, r->s_max * 1e3, r->eta);
		snprintf(what, sizeof what, "constant, %s impact: the envelope's best yield stress, "
		    "peak force, stroke and efficiency are Figure 11's bit for bit", name[k]);
		check_true(r->ok && r->tau_y == fig[k]->best.tau_y &&
		    r->Fs_max == fig[k]->best_run.Fs_max && r->s_max == fig[k]->best_run.s_max &&
		    r->eta == fig[k]->best_run.eta, what);
		mrlg_envelope_free(&e);
	}
}

/* The least peak of impact ip over yield stresses [0, tau_max], found
 * another way than the engine's search: a scan in 1 kPa steps, then golden
 * sections down to 1 Pa about its least. */
static double
reference_peak(struct mrlg_impact_ws *ws, const struct mrlg_strut *st,
    struct mrlg_impact_params ip, double tau_max)
{
	const double g = 0.5 * (sqrt(5.0) - 1.0);
	double x, F, best = HUGE_VAL, xb = 0.0, a, b, c, d, Fc, Fd;
	int i, n = (int)ceil(tau_max / 1e3);

	for (i = 0; i <= n; i++) {
		ip.tau_y = fmin(tau_max, 1e3 * i);
		if (mrlg_gaptune_peak(ws, st, &ip, &F, NULL, NULL) == 0 && F < best) {
			best = F;
			xb = ip.tau_y;
		}
	}
	a = fmax(0.0, xb - 1e3);
	b = fmin(tau_max, xb + 1e3);
	c = b - g * (b - a);
	d = a + g * (b - a);
	ip.tau_y = c;
	Fc = mrlg_gaptune_peak(ws, st, &ip, &Fc, NULL, NULL) == 0 ? Fc : HUGE_VAL;
	ip.tau_y = d;
	Fd = mrlg_gaptune_peak(ws, st, &ip, &Fd, NULL, NULL) == 0 ? Fd : HUGE_VAL;
	while (b - a > 1.0) {
		if (Fc < Fd) {
			b = d;
			d = c;
			Fd = Fc;
			c = b - g * (b - a);
			x = c;
		} else {
			a = c;
			c = d;
			Fc = Fd;
			d = a + g * (b - a);
			x = d;
		}
		ip.tau_y = x;
		F = mrlg_gaptune_peak(ws, st, &ip, &F, NULL, NULL) == 0 ? F : HUGE_VAL;
		if (x == c)
			Fc = F;
		else
			Fd = F;
	}
	return fmin(best, fmin(Fc, Fd));
}

/* The constant strategy over a 6 x 4 envelope (the case's ranges): each
 * point's peak at its best yield stress, searched from the point before it,
 * within 0.01 % of the reference's least (a search to 1 Pa: on the steep
 * side of the kink some 0.1 N a pascal), so the gains move by at most 0.01
 * points; and the same on 1 thread as on 3. */
static void
test_constant_reference(void)
{
	const struct mrlg_case *c = &f.c;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_envelope e1, e3;
	struct mrlg_envelope_spec es;
	struct mrlg_impact_params ip, p;
	const struct mrlg_envelope_run *r;
	struct mrlg_strut st;
	double Fref, worst = -HUGE_VAL;
	char what[160], *cause = NULL;
	int iv, im, runs = 0, same = 1;

	mrlg_case_strut(c, &f.case_valve, &st);
	mrlg_case_impact(c, MRLG_WORST, 0.0, &ip);
	es = (struct mrlg_envelope_spec){
		.v_min = c->env_v_min, .v_max = c->env_v_max, .n_v = 6,
		.m_min = c->env_m_min * c->mp, .m_max = c->env_m_max * c->mp, .n_m = 4,
		.plateau = &f.control.plateau, .passive = &f.control.passive,
		.tau_max = c->tau_y_max, .re_per_q = f.control.re_per_q, .opts = &f.opts,
		.nthreads = 1,
	};
	if (ws == NULL || mrlg_envelope_run(&e1, &es, &st, &ip, &cause) != 0) {
		printf("Bail out! %s\n", cause != NULL ? cause : "out of memory");
		exit(1);
	}
	es.nthreads = 3;
	if (mrlg_envelope_run(&e3, &es, &st, &ip, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	for (im = 0; im < e1.n_m; im++)
		for (iv = 0; iv < e1.n_v; iv++) {
			r = &e1.run[MRLG_ENVELOPE_AT(&e1, iv, im, MRLG_CONTROL_CONSTANT)];
			same &= memcmp(r, &e3.run[MRLG_ENVELOPE_AT(&e3, iv, im,
			    MRLG_CONTROL_CONSTANT)], sizeof *r) == 0;
			runs += r->search_runs;
			p = ip;
			p.vsink = e1.vsink[iv];
			p.mp = e1.mp[im];
			p.control = NULL;
			Fref = reference_peak(ws, &st, p, es.tau_max);
			printf("# (%.2f m/s, %.0f kg): tau_y %.1f Pa in %u runs, peak %.3f N, "
			    "reference %.3f N\n", p.vsink, p.mp, r->tau_y, r->search_runs, r->Fs_max,
			    Fref);
			if (r->ok)
				worst = fmax(worst, (r->Fs_max - Fref) / Fref);
			else
				worst = HUGE_VAL;
		}
	printf("# %d search runs for %d points\n", runs, e1.n_v * e1.n_m);
	snprintf(what, sizeof what, "constant, 6 x 4 envelope: every point's peak within 0.01 %% "
	    "of a 1 kPa scan refined to 1 Pa (worst %+.2g)", worst);
	check_true(worst <= 1e-4, what);
	check_true(same, "constant, 6 x 4 envelope: 1 and 3 threads give the same runs, bit for "
	    "bit");
	mrlg_envelope_free(&e1);
	mrlg_envelope_free(&e3);
	mrlg_impact_ws_free(ws);
}

/* The passive strut, integrated here: the two masses of Eqs. 1, 2 and 4 (the
 * strut topped out until the tyre overcomes the gas preload), the tyre
 * Ft = c zw^r, the gas on its polytropic P1 = Pa0 (va0 / va)^m with
 * va = va0 - (a2o - a2i) s - X (P1 algebraic here, not carried as the
 * engine's state), chamber 2 by continuity dP2/dt = beta / v2 (a2i ds/dt - Q),
 * v2 = v20 - a2i s, and the orifice kor Q² + klam Q = P2 - P1 solved for Q,
 * dX/dt = Q; Fs = P2 a2i + P1 (a2o - a2i).  Classical RK4 at a fixed step of
 * 1 us to the end of the compression stroke (no step-size control, no event
 * location: the break-out and the end are found to within a step). */
struct pas {
	const struct mrlg_strut *st;
	const struct mrlg_impact_params *ip;
	double kor, klam;
	int locked;
};

enum { ZP, VP, ZW, VW, X, P2, N };

static double
pas_force(const struct pas *p, const double y[], double *Ft, double *Q)
{
	const struct mrlg_strut *st = p->st;
	double s = p->locked ? 0.0 : y[ZP] - y[ZW], va = st->va0 - (st->a2o - st->a2i) * s - y[X];
	double P1 = st->Pa0 * pow(st->va0 / va, st->m), w = y[P2] - P1;

	*Ft = y[ZW] > 0.0 ? p->ip->c * pow(y[ZW], p->ip->r) : 0.0;
	*Q = copysign(2.0 * fabs(w) / (p->klam + sqrt(p->klam * p->klam + 4.0 * p->kor * fabs(w))),
	    w);
	return y[P2] * st->a2i + P1 * (st->a2o - st->a2i);
}

static void
pas_rhs(const struct pas *p, const double y[], double dy[])
{
	const struct mrlg_impact_params *ip = p->ip;
	double Ft, Q, Fs = pas_force(p, y, &Ft, &Q), M = ip->mp + ip->mw, sdot, s;

	dy[ZP] = y[VP];
	dy[ZW] = y[VW];
	if (p->locked) {
		dy[VP] = dy[VW] = ip->g - (ip->lift + Ft) / M;
		dy[X] = dy[P2] = 0.0;
		return;
	}
	s = y[ZP] - y[ZW];
	sdot = y[VP] - y[VW];
	dy[VP] = ip->g - (ip->lift + Fs) / ip->mp;
	dy[VW] = ip->g + (Fs - Ft) / ip->mw;
	dy[X] = Q;
	dy[P2] = p->st->beta / (p->st->v20 - p->st->a2i * s) * (p->st->a2i * sdot - Q);
}

static void
pas_run(struct pas *p, double *Fs_max, double *s_max)
{
	const struct mrlg_impact_params *ip = p->ip;
	double y[N] = { 0.0, ip->vsink, 0.0, ip->vsink, 0.0, p->st->Pa0 }, k[4][N], t[N];
	double h = 1e-6, Ft, Q, Fs, M = ip->mp + ip->mw;
	int i, j;

	p->locked = 1;
	*Fs_max = *s_max = 0.0;
	for (i = 0; i < 1000000; i++) {
		pas_rhs(p, y, k[0]);
		for (j = 0; j < N; j++)
			t[j] = y[j] + 0.5 * h * k[0][j];
		pas_rhs(p, t, k[1]);
		for (j = 0; j < N; j++)
			t[j] = y[j] + 0.5 * h * k[1][j];
		pas_rhs(p, t, k[2]);
		for (j = 0; j < N; j++)
			t[j] = y[j] + h * k[2][j];
		pas_rhs(p, t, k[3]);
		for (j = 0; j < N; j++)
			y[j] += h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
		Fs = pas_force(p, y, &Ft, &Q);
		/* Topped out, the stop's reaction Fs + (mw L - mp Ft) / M; the
		 * strut breaks out when it falls through zero. */
		if (p->locked) {
			if (Fs + (ip->mw * ip->lift - ip->mp * Ft) / M < 0.0)
				p->locked = 0;
			continue;
		}
		*Fs_max = fmax(*Fs_max, Fs);
		*s_max = fmax(*s_max, y[ZP] - y[ZW]);
		if (y[VP] - y[VW] < 0.0)
			return;	/* the end of the compression stroke */
	}
}

static void
test_passive(void)
{
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct pas p;
	double Fs_max, s_max;

	mrlg_case_strut(&f.c, &f.case_valve, &st);
	mrlg_case_impact(&f.c, MRLG_WORST, 0.0, &ip);
	p = (struct pas){ &st, &ip, f.control.passive.kor, f.control.passive.klam, 1 };
	check_rel(p.kor, f.c.rho / (2.0 * f.c.Cd * f.c.Cd * f.control.orifice.A *
	    f.control.orifice.A), 1e-15, "the passive strut's kor is rho / (2 Cd^2 A^2) of the "
	    "tuned area, Pa s2/m6");
	pas_run(&p, &Fs_max, &s_max);
	printf("# passive, A = %.4g mm2: engine peak %.2f N, stroke %.4f mm; RK4 here %.2f N, "
	    "%.4f mm\n", f.control.orifice.A * 1e6, f.control.passive_run.Fs_max,
	    f.control.passive_run.s_max * 1e3, Fs_max, s_max * 1e3);
	/* In the compression stroke, which the RK4 is compared over: the run
	 * goes on to the rebound, where it cavitates at every area near the
	 * kink, and P2_min is then the vapour pressure give or take rounding. */
	check_true(f.control.passive_run.t_cav < 0.0 ||
	    f.control.passive_run.t_cav > f.control.passive_run.t_s_max,
	    "the engine's passive run does not cavitate in the compression stroke (the RK4 "
	    "here has no cavitation)");
	check_rel(f.control.passive_run.Fs_max, Fs_max, 2e-6,
	    "passive, tuned orifice: the engine's peak strut force is the RK4's, N");
	check_rel(f.control.passive_run.s_max, s_max, 2e-6,
	    "passive, tuned orifice: the engine's most stroke is the RK4's, m");
}

/* The requirement on the gap's Reynolds number, by id. */
static const struct mrlg_requirement *
req_find(const struct mrlg_flow *fl, const char *id)
{
	size_t i;

	for (i = 0; i < fl->n_req; i++)
		if (strcmp(fl->req[i].id, id) == 0)
			return &fl->req[i];
	return NULL;
}

/* Re = rho |Q| / (mu pi d) (Eq. 8) along every row of the worst case's time
 * series, and its peak over the flow's landings of the case's valve (worst,
 * fail-safe, Figure 11's, the controlled worst cases) judged against
 * limits.Re_max: met on the built-in case (critical 1000), and a finding
 * (not met) with a critical number between the design flow's Re (Table 2,
 * at Qmax) and the landings' peak, where the design row alone is met. */
static void
test_reynolds(void)
{
	const struct mrlg_impact_result *runs[] = { &f.worst_run, &f.failsafe_run,
	    &f.soft.best_run, &f.vsoft.best_run, &f.control.plateau_run, &f.control.volt_run };
	const struct mrlg_requirement *r;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_result res;
	struct mrlg_impact_opts o;
	struct mrlg_impact_params ip;
	struct mrlg_strut st;
	struct mrlg_case c2 = f.c;
	struct mrlg_flow f2;
	struct mrlg_flow_opts fo = { 0 };
	double per_q = f.c.rho / (f.c.mu * M_PI * f.valve.geo.d), worst = 0.0, peak = 0.0, mid;
	char buf[32], *cause = NULL;
	size_t i;

	mrlg_case_strut(&f.c, &f.case_valve, &st);
	mrlg_case_impact(&f.c, MRLG_WORST, f.c.tau_y_max, &ip);
	mrlg_case_impact_opts(&f.c, 1, &o);
	mrlg_impact_result_init(&res);
	mrlg_impact_run(ws, &st, &ip, &o, &res, NULL);
	for (i = 0; i < res.n; i++)
		worst = fmax(worst, fabs(res.series[i].Re - per_q * fabs(res.series[i].Q)));
	check_true(res.n > 0 && worst <= 1e-12 * per_q * res.Q_max,
	    "the worst case's time series carries Re = rho |Q| / (mu pi d) in every row");
	mrlg_impact_result_free(&res);
	mrlg_impact_ws_free(ws);
	for (i = 0; i < sizeof runs / sizeof runs[0]; i++)
		peak = fmax(peak, per_q * runs[i]->Q_max);
	r = req_find(&f, "impacts.reynolds");
	printf("# peak Re of the landings %.2f (design, at Qmax: %.2f), critical %g\n", peak,
	    f.valve.reynolds, f.c.Re_max);
	check_true(r != NULL && r->verdict == MRLG_MET, "built-in case: impacts.reynolds met");
	check_rel(r ? r->value : 0.0, peak, 1e-12,
	    "impacts.reynolds: the peak Re over the landings of the case's valve");
	mid = 0.5 * (f.valve.reynolds + peak);
	snprintf(buf, sizeof buf, "%.17g", mid);
	if (mrlg_case_set(&c2, "limits.Re_max", buf, &cause) != 0 ||
	    mrlg_flow_run(&f2, &c2, &fo, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		exit(1);
	}
	r = req_find(&f2, "impacts.reynolds");
	check_true(r != NULL && r->verdict == MRLG_NOT_MET && req_find(&f2, "valve.reynolds") &&
	    req_find(&f2, "valve.reynolds")->verdict == MRLG_MET,
	    "limits.Re_max between the design's Re and the landings' peak: impacts.reynolds is a "
	    "finding (not met), valve.reynolds met");
	mrlg_flow_free(&f2);
}

/* The 28 V current-driver run of the study where the case's own law is that
 * drive (the built-in case's): reused from the plateau run, not run again,
 * it is bit for bit a run of that law made here, time series and all, in
 * a copy of its own (each freed once: run under ASan); at 24 V it is run. */
static void
test_current_run(void)
{
	static const char *const v24[] = { "control.supply_voltage=24 V" };
	struct mrlg_flow_opts o = { .series = 1 };
	struct mrlg_flow *g = calloc(1, sizeof *g);
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	const struct mrlg_control_study *cs = &g->control;
	struct mrlg_valve v;
	struct mrlg_strut st;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts io;
	struct mrlg_impact_result res;
	struct mrlg_control law;
	struct mrlg_case c;
	char *cause = NULL;
	int k, rc;

	for (k = 0; k < 2; k++) {
		rc = mrlg_case_builtin(&c, &cause) || (k == 1 &&
		    mrlg_case_set_all(&c, v24, 1, &cause)) || mrlg_flow_run(g, &c, &o, &cause);
		if (rc != 0) {
			printf("Bail out! %s\n", cause);
			exit(1);
		}
		v = mrlg_geometry_valve(&g->valve.geo, c.mu);
		mrlg_case_strut(&c, &v, &st);
		mrlg_case_impact(&c, MRLG_WORST, 0.0, &ip);
		mrlg_case_impact_opts(&c, 1, &io);
		law = cs->plateau;
		law.driver = MRLG_DRIVER_CURRENT;
		law.V_supply = 28.0;
		ip.control = &law;
		mrlg_impact_result_init(&res);
		rc = mrlg_impact_run(ws, &st, &ip, &io, &res, NULL);
		printf("# %s: 28 V current driver %.3f N, %lu steps; plateau run %.3f N\n",
		    k ? "24 V case" : "built-in case", cs->curr_run.Fs_max, cs->curr_run.nsteps,
		    cs->plateau_run.Fs_max);
		check_true(rc == 0 && cs->curr_run.Fs_max == res.Fs_max &&
		    cs->curr_run.eta == res.eta && cs->curr_run.I_max == res.I_max &&
		    cs->curr_run.nsteps == res.nsteps && cs->curr_run.nrhs == res.nrhs &&
		    cs->curr_run.n == res.n && res.n > 0 &&
		    memcmp(cs->curr_run.series, res.series, res.n * sizeof *res.series) == 0,
		    k ? "24 V case: the study's 28 V current-driver run is that law's run, bit "
		    "for bit, series and all" : "built-in case (28 V current driver): the study's "
		    "28 V current-driver run is that law's run, bit for bit, series and all");
		check_true(k == 1 ? cs->curr_run.Fs_max != cs->plateau_run.Fs_max :
		    cs->curr_run.series != cs->plateau_run.series,
		    k ? "24 V case: the 28 V run is not the case's own" : "built-in case: the "
		    "reused run holds a series of its own");
		mrlg_impact_result_free(&res);
		mrlg_flow_free(g);
	}
	mrlg_impact_ws_free(ws);
	free(g);
}

/* Low sink speeds, where the valve's zero-field force alone is above the
 * plateau the energy calls for (the best constant yield stress there is
 * 0): the law, measuring what the gear can, must then do as well as no
 * field.  It used to lock the strut on the tyre before the break-out and
 * peak 16 % above the zero-field run at 0.5 m/s and 90 % of mp. */
static void
test_plateau_low_speed(void)
{
	static const double pt[][2] = { { 0.5, 0.7 }, { 0.5, 0.8 }, { 0.5, 0.9 }, { 0.75, 0.9 } };
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_result r0, r1;
	struct mrlg_impact_params ip;
	struct mrlg_impact_opts o = f.opts;
	struct mrlg_control law;
	struct mrlg_strut st;
	char what[160];
	size_t k;
	int rc0, rc1;

	mrlg_case_strut(&f.c, &f.case_valve, &st);
	mrlg_case_impact(&f.c, MRLG_WORST, 0.0, &ip);
	mrlg_impact_result_init(&r0);
	mrlg_impact_result_init(&r1);
	o.end = MRLG_IMPACT_END_STROKE;
	for (k = 0; k < sizeof pt / sizeof pt[0]; k++) {
		ip.vsink = pt[k][0];
		ip.mp = pt[k][1] * f.c.mp;
		ip.tau_y = 0.0;
		ip.control = NULL;
		rc0 = mrlg_impact_run(ws, &st, &ip, &o, &r0, NULL);
		law = f.control.plateau;
		mrlg_control_setup(&law, &st, &ip, f.c.stroke_use);
		ip.control = &law;
		rc1 = mrlg_impact_run(ws, &st, &ip, &o, &r1, NULL);
		printf("# %.2f m/s, %.1f kg: zero field %.2f N, plateau %.2f N, %.3f A\n",
		    ip.vsink, ip.mp, r0.Fs_max, r1.Fs_max, r1.I_max);
		snprintf(what, sizeof what, "plateau at %.2f m/s, %.0f %% of mp: peak force within "
		    "0.1 %% of the zero-field run's", ip.vsink, 100.0 * pt[k][1]);
		check_true(rc0 == 0 && rc1 == 0, "both runs finish");
		check_rel(r1.Fs_max, r0.Fs_max, 1e-3, what);
	}
	mrlg_impact_result_free(&r0);
	mrlg_impact_result_free(&r1);
	mrlg_impact_ws_free(ws);
}

int
main(void)
{
	load();
	test_constant();
	test_constant_reference();
	test_passive();
	test_reynolds();
	test_current_run();
	test_plateau_low_speed();
	mrlg_flow_free(&f);
	return check_done();
}
