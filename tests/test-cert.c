/* test-cert.c - the drop cases of [certification] and the verdicts of
 * requirements.c, against worked examples computed by hand below. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "design.h"

#define LB 0.45359237
#define FT 0.3048
#define IN 0.0254

/* The formulas of 23.725(a), 23.473(d) and 23.725(b), by hand:
 *
 * Middle: W = 1000 kg, S = 10 m².  W = 1000 / 0.45359237 = 2204.6226 lb,
 *   S = 10 / 0.3048² = 107.63910 ft², W/S = 20.481614 lb/ft²;
 *   h = 3.6 √20.481614 = 3.6 × 4.5256617 = 16.292382 in = 0.41382650 m;
 *   V = 4.4 × 20.481614^¼ = 4.4 × 2.1273625 = 9.36039 ft/s = 2.853045 m/s.
 * Light (the 9.2 in floor): W = 300 kg, S = 15 m²: W/S = 661.38679 /
 *   161.45865 = 4.096323 lb/ft²; 3.6 √4.096323 = 7.286 in < 9.2 in, so
 *   h = 9.2 in = 0.23368 m; V = 4.4 × 1.42265 = 6.26 ft/s < 7, so 7 ft/s =
 *   2.1336 m/s.
 * Heavy (the 18.7 in cap): W = 5000 kg, S = 20 m²: W/S = 11023.113 /
 *   215.27821 = 51.204036 lb/ft²; 3.6 √51.204036 = 25.76 in > 18.7 in, so
 *   h = 18.7 in = 0.47498 m; V = 4.4 × 2.67501 = 11.77 ft/s > 10, so 10 ft/s
 *   = 3.048 m/s.
 * We = W [h + (1 - L) d] / (h + d): W = 473 kg, h = 0.3 m, d = 0.2 m,
 *   L = 0.667: 473 × (0.3 + 0.333 × 0.2) / 0.5 = 473 × 0.7332 = 346.8036 kg;
 *   L = 1 (the reserve drop): 473 × 0.3 / 0.5 = 283.8 kg. */
static void
test_formulas(void)
{
	check_rel(mrlg_cert_far23_height(1000, 10), 0.41382650, 1e-7,
	    "23.725(a) h at W/S = 20.48 lb/ft2, m");
	check_rel(mrlg_cert_far23_sink_speed(1000, 10), 2.853045, 1e-6,
	    "23.473(d) V at W/S = 20.48 lb/ft2, m/s");
	check_rel(mrlg_cert_far23_height(300, 15), 9.2 * IN, 1e-12,
	    "23.725(a) light wing loading (4.10 lb/ft2) takes the 9.2 in floor, m");
	check_rel(mrlg_cert_far23_sink_speed(300, 15), 7 * FT, 1e-12,
	    "23.473(d) light wing loading takes the 7 ft/s floor, m/s");
	check_rel(mrlg_cert_far23_height(5000, 20), 18.7 * IN, 1e-12,
	    "23.725(a) heavy wing loading (51.2 lb/ft2) is capped at 18.7 in, m");
	check_rel(mrlg_cert_far23_sink_speed(5000, 20), 10 * FT, 1e-12,
	    "23.473(d) heavy wing loading is capped at 10 ft/s, m/s");
	check_rel(mrlg_cert_effective_mass(473, 0.3, 0.2, 0.667), 346.8036, 1e-9,
	    "23.725(b) We with L = 0.667, kg");
	check_rel(mrlg_cert_effective_mass(473, 0.3, 0.2, 1.0), 283.8, 1e-12,
	    "23.727 We = W h / (h + d) with L = 1, kg");
	check_true(mrlg_cert_basis_of("far23") == MRLG_CERT_FAR23 &&
	    mrlg_cert_basis_of("far25") == MRLG_CERT_FAR25 &&
	    mrlg_cert_basis_of("none") == MRLG_CERT_NONE, "the basis names");
}

static const struct mrlg_requirement *
req_find(const struct mrlg_flow *f, const char *id)
{
	size_t i;

	for (i = 0; i < f->n_req; i++)
		if (strcmp(f->req[i].id, id) == 0)
			return &f->req[i];
	return NULL;
}

static double
quantity(const struct mrlg_flow *f, const char *key)
{
	struct mrlg_quantity q[256];
	size_t n = mrlg_flow_quantities(f, q, 256), i;

	for (i = 0; i < n && i < 256; i++)
		if (strcmp(q[i].key, key) == 0)
			return q[i].value;
	return NAN;
}

/* Every drop case: the rig figures follow from its own run. */
static void
test_case_figures(const struct mrlg_flow *f, const struct mrlg_cert_case *k)
{
	const struct mrlg_case *c = &f->c;
	double tyre = pow(k->res.Ft_max / c->c, 1.0 / c->r), E_in;
	char what[160];

	snprintf(what, sizeof what, "%s%s: n_gr = max Ft / (W g)", k->failsafe ? "fail-safe " :
	    "", k->name);
	check_rel(k->n_gr, k->res.Ft_max / (k->W * c->g), 1e-12, what);
	snprintf(what, sizeof what, "%s%s: n = n_gr + L", k->failsafe ? "fail-safe " : "",
	    k->name);
	check_rel(k->n, k->n_gr + k->L, 1e-12, what);
	snprintf(what, sizeof what, "%s%s: the travel d is the stroke plus at most the tyre's "
	    "deflection at its peak force (%.4g <= %.4g <= %.4g mm)", k->failsafe ?
	    "fail-safe " : "", k->name, k->res.s_max * 1e3, k->d * 1e3,
	    (k->res.s_max + tyre) * 1e3);
	check_true(k->d >= k->res.s_max && k->d <= (k->res.s_max + tyre) * (1 + 1e-6), what);
	/* The strut cannot absorb more than the drop brings: the kinetic energy
	 * and the work of the net weight over the travel. */
	E_in = 0.5 * (k->W + c->mw) * k->vsink * k->vsink + ((1 - k->L) * k->W + c->mw) * c->g *
	    k->d;
	snprintf(what, sizeof what, "%s%s: the strut absorbs no more than the drop brings "
	    "(%.4g <= %.4g J)", k->failsafe ? "fail-safe " : "", k->name, k->res.E_absorbed,
	    E_in);
	check_true(k->res.E_absorbed > 0 && k->res.E_absorbed <= E_in, what);
	snprintf(what, sizeof what, "%s%s: We = W [h + (1 - L) d] / (h + d)", k->failsafe ?
	    "fail-safe " : "", k->name);
	check_rel(k->We, k->W * (k->h + (1 - k->L) * k->d) / (k->h + k->d), 1e-12, what);
}

/* The illustrative far23 template: W = 1080 kg, S = 18 m², W/S = 1080 /
 * 0.45359237 / (18 / 0.3048²) = 2380.9924 / 193.75038 = 12.288969 lb/ft²;
 * h = 3.6 √12.288969 = 12.620025 in = 0.32054864 m; Vsink = √(2 × 9.81 ×
 * 0.32054864) = 2.507821 m/s; reserve 1.44 h = 0.46159004 m, √(2 × 9.81 ×
 * 0.46159004) = 3.009385 m/s. */
static void
test_far23(const struct mrlg_flow *f)
{
	const struct mrlg_cert *ct = &f->cert;
	const struct mrlg_cert_case *lim = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 0);
	const struct mrlg_cert_case *res = mrlg_cert_find(ct, MRLG_CERT_RESERVE, 0);
	const struct mrlg_cert_case *fsl = mrlg_cert_find(ct, MRLG_CERT_LIMIT, 1);
	const struct mrlg_requirement *q;
	size_t i;

	check_true(ct->basis == MRLG_CERT_FAR23 && ct->n == 4 && lim && res && fsl &&
	    mrlg_cert_find(ct, MRLG_CERT_TAKEOFF, 0) == NULL,
	    "far23: a limit and a reserve drop, each powered and at zero field, no take-off");
	if (!lim || !res || !fsl)
		return;
	check_rel(lim->h, 0.32054864, 1e-7, "far23 example: limit drop height, m");
	check_rel(lim->vsink, 2.507821, 1e-6, "far23 example: limit sink speed, m/s");
	check_rel(lim->L, 0.667, 1e-12, "far23 example: limit lift ratio");
	check_rel(res->h, 0.46159004, 1e-7, "far23 example: reserve drop height 1.44 h, m");
	check_rel(res->vsink, 3.009385, 1e-6, "far23 example: reserve sink speed, m/s");
	check_rel(res->L, 1.0, 1e-12, "far23 example: reserve lift ratio 1");
	check_rel(lim->ip.lift, 0.667 * 473 * 9.81, 1e-12, "limit drop lift L W g, N");
	check_rel(lim->ip.mp, 473, 1e-12, "the unit mass is the drop mass, kg");
	check_true(lim->ip.tau_y == f->c.tau_y_max && fsl->ip.tau_y == 0,
	    "the powered case at tau_y,max, the fail-safe one at zero field");
	check_true(fsl->res.Fs_max > lim->res.Fs_max, "without field the limit drop peaks higher");
	check_rel(ct->v_design, 8.23818 * FT, 1e-5, "23.473(d) V = 4.4 (12.289)^(1/4) ft/s, m/s");
	/* The certification figure's lines, worked by hand: (4.4 - 0.667) x 473 kg
	 * x 9.81 m/s2 = 17321.6 N; 90 % of the usable stroke. */
	check_rel(ct->F_limit, 3.733 * 473 * 9.81, 1e-12,
	    "the ground force at n_limit, (4.4 - 0.667) W g = 17.32 kN");
	check_rel(ct->s_margin, 0.9 * lim->stroke, 1e-12,
	    "the stroke that leaves the 10 % margin, 0.9 x usable stroke");
	for (i = 0; i < ct->n; i++)
		test_case_figures(f, &ct->cases[i]);
	check_rel(quantity(f, "cert.limit.drop_height"), lim->h, 1e-15,
	    "summary key cert.limit.drop_height");
	check_rel(quantity(f, "cert.reserve.bottoms") + 1, res->bottoms + 1, 1e-15,
	    "summary key cert.reserve.bottoms");
	check_true(isnan(quantity(f, "cert.takeoff.sink_speed")),
	    "far23 has no cert.takeoff keys");

	q = req_find(f, "cert.limit.load_factor");
	check_true(q && q->verdict == (lim->n <= 4.4 ? MRLG_MET : MRLG_NOT_MET) &&
	    q->limit == 4.4 && q->value == lim->n, "limit drop: n judged against n_limit");
	q = req_find(f, "cert.reserve.load_factor");
	check_true(q && res->n > 4.4 && res->n <= 6.6 && q->verdict == MRLG_CONDITIONAL,
	    "reserve drop: 4.4 < n <= 1.5 n_limit is conditional, not met nor not met");
	q = req_find(f, "cert.limit.efficiency");
	check_true(q && q->value == lim->res.eta && q->limit == 0.80 &&
	    q->verdict == (lim->res.eta >= 0.8 ? MRLG_MET : MRLG_NOT_MET),
	    "limit drop: efficiency judged against efficiency_min");
	q = req_find(f, "cert.limit.stroke_margin");
	check_true(q && q->verdict == (lim->margin >= 0.1 ? MRLG_MET : MRLG_NOT_MET) &&
	    fabs(q->margin - (lim->margin - 0.1)) < 1e-15,
	    "limit drop: the stroke margin judged against 10 %");
	check_true(req_find(f, "cert.reserve.bottoms") != NULL &&
	    req_find(f, "cert.failsafe.limit.bottoms") != NULL &&
	    req_find(f, "cert.failsafe.reserve.bottoms") != NULL,
	    "the reserve drop and the fail-safe cases are judged on bottoming");
}

/* far25 on the same aircraft with a take-off mass of 1150 kg: 10, 12 and
 * 6 ft/s = 3.048, 3.6576 and 1.8288 m/s; the take-off unit mass 473 × 1150 /
 * 1080 = 503.65741 kg. */
static void
test_far25(const struct mrlg_case *c0)
{
	const char *sets[] = { "certification.basis=far25", "certification.lift_ratio=-1",
		"certification.takeoff_mass=1150 kg" };
	const struct mrlg_cert_case *lim, *res, *to;
	struct mrlg_case c = *c0;
	struct mrlg_flow f;
	char *cause = NULL;

	if (mrlg_case_set_all(&c, sets, 3, &cause) != 0 || mrlg_flow_run(&f, &c, NULL,
	    &cause) != 0) {
		check_true(0, cause ? cause : "far25 flow");
		free(cause);
		return;
	}
	lim = mrlg_cert_find(&f.cert, MRLG_CERT_LIMIT, 0);
	res = mrlg_cert_find(&f.cert, MRLG_CERT_RESERVE, 0);
	to = mrlg_cert_find(&f.cert, MRLG_CERT_TAKEOFF, 0);
	check_true(f.cert.n == 6 && lim && res && to, "far25: limit, reserve, take-off, x2");
	if (lim && res && to) {
		check_rel(lim->vsink, 3.048, 1e-12, "25.473 limit 10 ft/s, m/s");
		check_rel(res->vsink, 3.6576, 1e-12, "25.723(b) reserve 12 ft/s, m/s");
		check_rel(to->vsink, 1.8288, 1e-12, "25.473 take-off 6 ft/s, m/s");
		check_rel(to->W, 503.65741, 1e-7, "take-off unit mass, kg");
		check_rel(lim->L, 1.0, 1e-12, "far25 lift = weight");
		check_rel(lim->h, 3.048 * 3.048 / (2 * 9.81), 1e-12, "far25 h = V^2 / 2g, m");
		check_rel(quantity(&f, "cert.takeoff.load_factor"), to->n, 1e-15,
		    "summary key cert.takeoff.load_factor");
		check_true(req_find(&f, "cert.takeoff.load_factor") != NULL &&
		    req_find(&f, "cert.failsafe.takeoff.bottoms") != NULL,
		    "far25: the take-off drop is judged");
	}
	mrlg_flow_free(&f);
}

/* The built-in case: basis none changes nothing; the current verdict. */
static void
test_builtin(void)
{
	const struct mrlg_requirement *q;
	struct mrlg_case c;
	struct mrlg_flow f;
	char *cause = NULL;
	size_t i;
	int any = 0;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_flow_run(&f, &c, NULL, &cause) != 0) {
		check_true(0, cause ? cause : "built-in flow");
		free(cause);
		return;
	}
	check_true(f.cert.basis == MRLG_CERT_NONE && f.cert.n == 0 &&
	    isnan(quantity(&f, "cert.limit.drop_height")),
	    "basis none: no drop cases and no cert keys");
	for (i = 0; i < f.n_req; i++)
		any |= strncmp(f.req[i].id, "cert.", 5) == 0;
	check_true(!any, "basis none: no certification requirements");
	/* I = 2.593 A against the 2.5 A rating and the 2.65 A allowance. */
	q = req_find(&f, "valve.current");
	check_true(q && q->value > 2.5 && q->value <= 2.65 && q->verdict == MRLG_CONDITIONAL &&
	    q->limit == 2.5, "the I-23's 2.59 A above the 2.5 A rating is conditional, never met");
	if (q)
		check_rel(q->margin, 2.5 - q->value, 1e-15, "current margin = rating - I, A");
	q = req_find(&f, "check.target");
	check_true(q && q->kind == MRLG_REQ_CHECK, "the sizing target is a check, not a "
	    "requirement");
	q = req_find(&f, "check.prelim_tuned");
	check_true(q && q->kind == MRLG_REQ_CHECK && q->verdict == MRLG_MET,
	    "the preliminary gap is an interior minimum (a check)");
	check_true(mrlg_requirements_count(f.req, f.n_req, MRLG_REQ_DESIGN, MRLG_NOT_MET) == 0,
	    "the I-23 meets every requirement of the design");
	mrlg_flow_free(&f);
	/* A lower allowance makes the same current not met. */
	if (mrlg_case_set(&c, "limits.I_short", "2.55 A", &cause) == 0 &&
	    mrlg_flow_run(&f, &c, NULL, &cause) == 0) {
		q = req_find(&f, "valve.current");
		check_true(q && q->verdict == MRLG_NOT_MET,
		    "2.59 A beyond a 2.55 A short-time allowance is not met");
		mrlg_flow_free(&f);
	} else {
		check_true(0, cause ? cause : "I_short 2.55 A");
		free(cause);
	}
}

int
main(void)
{
	const char *top = getenv("top_srcdir");
	char path[4096];
	struct mrlg_case c;
	struct mrlg_flow f;
	char *cause = NULL;

	test_formulas();
	test_builtin();
	snprintf(path, sizeof path, "%s/templates/far23-example.ini", top ? top : ".");
	if (mrlg_case_read_file(&c, path, &cause) != 0 || mrlg_flow_run(&f, &c, NULL,
	    &cause) != 0) {
		check_true(0, cause ? cause : "far23 example");
		free(cause);
		return check_done();
	}
	test_far23(&f);
	mrlg_flow_free(&f);
	test_far25(&c);
	return check_done();
}
