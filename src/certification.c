/* certification.c - the drop cases of far23 and far25 run as impacts, and
 * the drop-rig figures of each (see certification.h for the formulas). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "certification.h"
#include "design.h"
#include "error.h"

#define CERT_LB 0.45359237	/* kg */
#define CERT_FT 0.3048		/* m */
#define CERT_IN 0.0254		/* m */

/* 23.725(a) and 23.727(a). */
#define FAR23_H_COEF 3.6	/* in per (lb/ft²)^½ */
#define FAR23_H_MIN 9.2		/* in */
#define FAR23_H_MAX 18.7	/* in */
#define FAR23_RESERVE 1.44	/* reserve drop height / limit drop height */
#define FAR23_LIFT 0.667	/* the rule's lift ratio of the limit drop */
/* 23.473(d). */
#define FAR23_V_COEF 4.4	/* ft/s per (lb/ft²)^¼ */
#define FAR23_V_MIN 7.0		/* ft/s */
#define FAR23_V_MAX 10.0	/* ft/s */
/* 25.473(a) and 25.723(b), ft/s. */
#define FAR25_V_LIMIT 10.0
#define FAR25_V_TAKEOFF 6.0
#define FAR25_V_RESERVE 12.0

enum mrlg_cert_basis
mrlg_cert_basis_of(const char *text)
{
	if (strcmp(text, "far23") == 0)
		return MRLG_CERT_FAR23;
	if (strcmp(text, "far25") == 0)
		return MRLG_CERT_FAR25;
	return MRLG_CERT_NONE;
}

/* W/S in lb/ft²: the rules take the mass in pounds as its weight. */
static double
wing_loading_psf(double mass, double wing_area)
{
	return (mass / CERT_LB) / (wing_area / (CERT_FT * CERT_FT));
}

double
mrlg_cert_far23_height(double mass, double wing_area)
{
	double h = FAR23_H_COEF * sqrt(wing_loading_psf(mass, wing_area));

	return fmin(fmax(h, FAR23_H_MIN), FAR23_H_MAX) * CERT_IN;
}

double
mrlg_cert_far23_sink_speed(double mass, double wing_area)
{
	double v = FAR23_V_COEF * pow(wing_loading_psf(mass, wing_area), 0.25);

	return fmin(fmax(v, FAR23_V_MIN), FAR23_V_MAX) * CERT_FT;
}

double
mrlg_cert_effective_mass(double W, double h, double d, double L)
{
	return W * (h + (1.0 - L) * d) / (h + d);
}

void
mrlg_landing_metrics(const struct mrlg_strut *st, const struct mrlg_impact_params *ip,
    const struct mrlg_impact_result *res, int bottoms, struct mrlg_landing *m)
{
	double W = ip->mp * ip->g;

	m->Fs_max = res->Fs_max;
	m->t_Fs_max = res->t_Fs_max;
	m->n_gr = res->Ft_max / W;
	m->n = m->n_gr + ip->lift / W;	/* 23.725(f) */
	m->s_max = res->s_max;
	m->stroke = mrlg_strut_stroke_limit(st);
	m->margin = bottoms ? 0.0 : (m->stroke - res->s_max) / m->stroke;
	m->eta = res->eta;
	m->E_absorbed = res->E_absorbed;
	m->E_dissipated = res->E_dissipated;
}

void
mrlg_cert_init(struct mrlg_cert *ct)
{
	size_t i;

	memset(ct, 0, sizeof *ct);
	for (i = 0; i < MRLG_CERT_CASES_MAX; i++)
		mrlg_impact_result_init(&ct->cases[i].res);
}

void
mrlg_cert_free(struct mrlg_cert *ct)
{
	size_t i;

	for (i = 0; i < MRLG_CERT_CASES_MAX; i++)
		mrlg_impact_result_free(&ct->cases[i].res);
	mrlg_cert_init(ct);
}

/* Add a case given by its height h (m) or, when h is 0, its sink speed v. */
static struct mrlg_cert_case *
cert_add(struct mrlg_cert *ct, const struct mrlg_case *c, enum mrlg_cert_kind kind,
    const char *name, const char *rule, double h, double v, double L, double W)
{
	struct mrlg_cert_case *k = &ct->cases[ct->n++];

	k->kind = kind;
	k->name = name;
	k->rule = rule;
	k->vsink = h > 0 ? sqrt(2.0 * c->g * h) : v;
	k->h = h > 0 ? h : v * v / (2.0 * c->g);
	k->L = L;
	k->W = W;
	return k;
}

/* The powered cases of the basis. */
static void
cert_cases(struct mrlg_cert *ct, const struct mrlg_case *c)
{
	const struct mrlg_case_cert *x = &c->cert;
	double h;

	if (ct->basis == MRLG_CERT_FAR23) {
		h = mrlg_cert_far23_height(x->mass, x->wing_area);
		ct->v_design = mrlg_cert_far23_sink_speed(x->mass, x->wing_area);
		cert_add(ct, c, MRLG_CERT_LIMIT, "limit drop", "23.725(a)", h, 0,
		    x->lift_ratio < 0 ? FAR23_LIFT : x->lift_ratio, x->unit_mass);
		cert_add(ct, c, MRLG_CERT_RESERVE, "reserve energy drop", "23.727(a)",
		    FAR23_RESERVE * h, 0, 1.0, x->unit_mass);
		return;
	}
	/* The unit carries the same share of the take-off mass (the same CG). */
	cert_add(ct, c, MRLG_CERT_LIMIT, "limit drop", "25.473(a)", 0, FAR25_V_LIMIT * CERT_FT,
	    x->lift_ratio < 0 ? 1.0 : x->lift_ratio, x->unit_mass);
	cert_add(ct, c, MRLG_CERT_RESERVE, "reserve energy drop", "25.723(b)", 0,
	    FAR25_V_RESERVE * CERT_FT, 1.0, x->unit_mass);
	cert_add(ct, c, MRLG_CERT_TAKEOFF, "take-off drop", "25.473(a)", 0,
	    FAR25_V_TAKEOFF * CERT_FT, x->lift_ratio < 0 ? 1.0 : x->lift_ratio,
	    x->unit_mass * x->takeoff_mass / x->mass);
}

/* Run case k at yield stress tau_y and work out its drop-rig figures. */
static int
cert_impact(struct mrlg_cert_case *k, const struct mrlg_case *c, const struct mrlg_strut *st,
    struct mrlg_impact_ws *ws, const struct mrlg_impact_opts *opts, double tau_y,
    char **cause)
{
	struct mrlg_landing m;
	char *why = NULL;
	size_t i;

	mrlg_case_impact(c, MRLG_WORST, tau_y, &k->ip);
	k->ip.mp = k->W;
	k->ip.lift = k->L * k->W * c->g;
	k->ip.vsink = k->vsink;
	if (mrlg_impact_run(ws, st, &k->ip, opts, &k->res, &why) != 0) {
		if (!k->res.bottomed) {
			mrlg_error(cause, "%s%s (%s): %s", k->name, k->failsafe ? ", fail-safe" : "",
			    k->rule, why ? why : "failed");
			free(why);
			return -1;
		}
		k->bottoms = 1;
		snprintf(k->why, sizeof k->why, "%s", why ? why : "the strut bottoms");
	}
	free(why);
	k->d = 0;
	for (i = 0; i < k->res.n; i++)
		k->d = fmax(k->d, k->res.series[i].zp);
	k->We = mrlg_cert_effective_mass(k->W, k->h, k->d, k->L);
	mrlg_landing_metrics(st, &k->ip, &k->res, k->bottoms, &m);
	k->n_gr = m.n_gr;
	k->n = m.n;
	k->stroke = m.stroke;
	k->margin = m.margin;
	return 0;
}

int
mrlg_cert_run(struct mrlg_cert *ct, const struct mrlg_case *c, const struct mrlg_strut *st,
    struct mrlg_impact_ws *ws, const struct mrlg_impact_opts *opts, char **cause)
{
	struct mrlg_impact_opts o = *opts;
	const struct mrlg_cert_case *lim;
	size_t i, n;

	mrlg_cert_free(ct);
	ct->basis = mrlg_cert_basis_of(c->cert.basis);
	if (ct->basis == MRLG_CERT_NONE)
		return 0;
	ct->wing_loading = c->cert.mass * c->g / c->cert.wing_area;
	cert_cases(ct, c);
	n = ct->n;
	for (i = 0; i < n; i++) {
		ct->cases[ct->n] = ct->cases[i];
		ct->cases[ct->n++].failsafe = 1;
	}
	o.series = 1;
	for (i = 0; i < ct->n; i++)
		if (cert_impact(&ct->cases[i], c, st, ws, &o,
		    ct->cases[i].failsafe ? 0.0 : c->tau_y_max, cause) != 0)
			return -1;
	/* n = n_gr + L (23.725(f)) at n_limit: the ground force (n_limit - L) W g. */
	if ((lim = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 0)) != NULL) {
		ct->F_limit = (c->cert.n_limit - lim->L) * lim->W * c->g;
		ct->s_margin = lim->stroke * (1 - c->cert.stroke_margin);
	}
	return 0;
}

const struct mrlg_cert_case *
mrlg_cert_find(const struct mrlg_cert *ct, enum mrlg_cert_kind kind, int failsafe)
{
	size_t i;

	for (i = 0; i < ct->n; i++)
		if (ct->cases[i].kind == kind && ct->cases[i].failsafe == failsafe)
			return &ct->cases[i];
	return NULL;
}

/* Getters of the summary rows: x is the row's drop case (NULL on a row of
 * the basis itself). */
#define CG(name, expr)							\
	static double							\
	cert_##name(const struct mrlg_cert *ct, const struct mrlg_cert_case *x)	\
	{								\
		(void)ct;						\
		(void)x;						\
		return (expr);						\
	}

CG(wing_loading, ct->wing_loading)
CG(v_design, ct->v_design)
CG(h, x->h)
CG(vsink, x->vsink)
CG(L, x->L)
CG(We, x->We)
CG(d, x->d)
CG(Fs, x->res.Fs_max)
CG(Ft, x->res.Ft_max)
CG(n_gr, x->n_gr)
CG(n, x->n)
CG(s_max, x->res.s_max)
CG(margin, x->margin)
CG(eta, x->res.eta)
CG(E, x->res.E_absorbed)
CG(bottoms, x->bottoms)

/* Every drop-case row of --summary in order: of the basis itself (under
 * any basis, or only under one), or of the case of kind, powered or at zero
 * field, when the basis has it. */
#define BASIS(k, b, g, u, l) { k, 0, MRLG_CERT_LIMIT, 0, b, cert_##g, u, l }
#define CASE(k, kind, fs, g, u, l) { k, 1, kind, fs, MRLG_CERT_NONE, cert_##g, u, l }
#define LIM MRLG_CERT_LIMIT
#define RES MRLG_CERT_RESERVE
#define TKO MRLG_CERT_TAKEOFF

static const struct cert_row {
	const char *key;
	int of_case;			/* 1: a row of the case kind, failsafe */
	enum mrlg_cert_kind kind;
	int failsafe;
	enum mrlg_cert_basis basis;	/* a basis row: only under this basis (NONE: any) */
	double (*get)(const struct mrlg_cert *, const struct mrlg_cert_case *);
	const char *unit, *label;
} cert_rows[] = {
	BASIS("cert.wing_loading", MRLG_CERT_NONE, wing_loading, "Pa", "wing loading W g / S"),
	CASE("cert.limit.drop_height", LIM, 0, h, "m", "limit drop: drop height h"),
	CASE("cert.limit.sink_speed", LIM, 0, vsink, "m/s", "limit drop: sink speed"),
	CASE("cert.limit.lift_ratio", LIM, 0, L, "1", "limit drop: lift / weight L"),
	CASE("cert.limit.effective_mass", LIM, 0, We, "kg", "limit drop: effective drop-rig mass We"),
	CASE("cert.limit.travel", LIM, 0, d, "m", "limit drop: tyre deflection plus axle travel d"),
	CASE("cert.limit.peak_force", LIM, 0, Fs, "N", "limit drop: peak strut force"),
	CASE("cert.limit.peak_tyre_force", LIM, 0, Ft, "N", "limit drop: peak tyre force"),
	CASE("cert.limit.ground_factor", LIM, 0, n_gr, "1", "limit drop: ground-reaction factor n_gr"),
	CASE("cert.limit.load_factor", LIM, 0, n, "1", "limit drop: inertia load factor n"),
	CASE("cert.limit.max_stroke", LIM, 0, s_max, "m", "limit drop: maximum stroke"),
	CASE("cert.limit.stroke_margin", LIM, 0, margin, "1", "limit drop: usable stroke left"),
	CASE("cert.limit.efficiency", LIM, 0, eta, "1", "limit drop: shock-absorber efficiency"),
	CASE("cert.limit.energy_absorbed", LIM, 0, E, "J", "limit drop: work of Fs, compression"),
	CASE("cert.reserve.drop_height", RES, 0, h, "m", "reserve drop: drop height"),
	CASE("cert.reserve.sink_speed", RES, 0, vsink, "m/s", "reserve drop: sink speed"),
	CASE("cert.reserve.effective_mass", RES, 0, We, "kg", "reserve drop: effective drop-rig mass We"),
	CASE("cert.reserve.peak_force", RES, 0, Fs, "N", "reserve drop: peak strut force"),
	CASE("cert.reserve.load_factor", RES, 0, n, "1", "reserve drop: inertia load factor n"),
	CASE("cert.reserve.max_stroke", RES, 0, s_max, "m", "reserve drop: maximum stroke"),
	CASE("cert.reserve.bottoms", RES, 0, bottoms, "1", "reserve drop: 1 if the strut bottoms"),
	CASE("cert.failsafe.limit.peak_force", LIM, 1, Fs, "N", "fail-safe limit drop: peak strut force"),
	CASE("cert.failsafe.limit.load_factor", LIM, 1, n, "1", "fail-safe limit drop: inertia load factor n"),
	CASE("cert.failsafe.limit.bottoms", LIM, 1, bottoms, "1", "fail-safe limit drop: 1 if the strut bottoms"),
	CASE("cert.failsafe.reserve.peak_force", RES, 1, Fs, "N", "fail-safe reserve drop: peak strut force"),
	CASE("cert.failsafe.reserve.bottoms", RES, 1, bottoms, "1", "fail-safe reserve drop: 1 if the strut bottoms"),
	BASIS("cert.design_sink_speed", MRLG_CERT_FAR23, v_design, "m/s", "23.473(d) design sink speed 4.4 (W/S)^(1/4) ft/s"),
	CASE("cert.takeoff.sink_speed", TKO, 0, vsink, "m/s", "take-off drop: sink speed"),
	CASE("cert.takeoff.effective_mass", TKO, 0, We, "kg", "take-off drop: effective drop-rig mass We"),
	CASE("cert.takeoff.peak_force", TKO, 0, Fs, "N", "take-off drop: peak strut force"),
	CASE("cert.takeoff.load_factor", TKO, 0, n, "1", "take-off drop: inertia load factor n"),
	CASE("cert.takeoff.max_stroke", TKO, 0, s_max, "m", "take-off drop: maximum stroke"),
	CASE("cert.failsafe.takeoff.bottoms", TKO, 1, bottoms, "1", "fail-safe take-off drop: 1 if the strut bottoms"),
};

size_t
mrlg_cert_quantities(const struct mrlg_cert *ct, struct mrlg_quantity *out, size_t max)
{
	const struct cert_row *r;
	const struct mrlg_cert_case *x;
	size_t i, n = 0;

	if (ct->basis == MRLG_CERT_NONE)
		return 0;
	for (i = 0; i < sizeof cert_rows / sizeof cert_rows[0]; i++) {
		r = &cert_rows[i];
		x = NULL;
		if (!r->of_case) {
			if (r->basis != MRLG_CERT_NONE && r->basis != ct->basis)
				continue;
		} else if ((x = mrlg_cert_find(ct, r->kind, r->failsafe)) == NULL) {
			continue;
		}
		if (out != NULL && n < max)
			out[n] = (struct mrlg_quantity){ .key = r->key, .value = r->get(ct, x),
			    .unit = r->unit, .label = r->label };
		n++;
	}
	return n;
}
