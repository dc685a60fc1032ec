/* test-control-study.c - the control study of the built-in case against
 * values found another way: the constant strategy of the envelope engine
 * against Figure 11's impacts of the design flow, and the passive strut on
 * its tuned orifice against an integration of the same orifice law written
 * here from mrlg-model(7), on another formulation and another integrator. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "design.h"
#include "envelope.h"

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
pas_rhs(const struct pas *p, const double y[], double f[])
{
	const struct mrlg_impact_params *ip = p->ip;
	double Ft, Q, Fs = pas_force(p, y, &Ft, &Q), M = ip->mp + ip->mw, sdot, s;

	f[ZP] = y[VP];
	f[ZW] = y[VW];
	if (p->locked) {
		f[VP] = f[VW] = ip->g - (ip->lift + Ft) / M;
		f[X] = f[P2] = 0.0;
		return;
	}
	s = y[ZP] - y[ZW];
	sdot = y[VP] - y[VW];
	f[VP] = ip->g - (ip->lift + Fs) / ip->mp;
	f[VW] = ip->g + (Fs - Ft) / ip->mw;
	f[X] = Q;
	f[P2] = p->st->beta / (p->st->v20 - p->st->a2i * s) * (p->st->a2i * sdot - Q);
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
	check_true(f.control.passive_run.P2_min > MRLG_STRUT_PV,
	    "the engine's passive run does not cavitate (the RK4 here has no cavitation)");
	check_rel(f.control.passive_run.Fs_max, Fs_max, 2e-6,
	    "passive, tuned orifice: the engine's peak strut force is the RK4's, N");
	check_rel(f.control.passive_run.s_max, s_max, 2e-6,
	    "passive, tuned orifice: the engine's most stroke is the RK4's, m");
}

int
main(void)
{
	load();
	test_constant();
	test_passive();
	mrlg_flow_free(&f);
	return check_done();
}
