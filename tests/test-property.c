/* test-property.c - thousands of random valid cases: every impact ends with
 * finite results and a closed energy balance, or with a clear diagnostic
 * (the strut bottoms, a limit is reached); never NaN, infinity or a hang. */
#include <config.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "case-model.h"
#include "check.h"
#include "geometry.h"

#define N_CASES 3000

/* A small deterministic generator (splitmix64), so a failure reproduces. */
static uint64_t rng_state = 0x6d726c67u;

static double
uniform(double lo, double hi)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	z ^= z >> 31;
	return lo + (hi - lo) * (double)(z >> 11) / 9007199254740992.0;
}

static int
result_finite(const struct mrlg_impact_result *r)
{
	const double v[] = {
		r->Fs_max, r->t_Fs_max, r->Ft_max, r->s_max, r->decel_max, r->Q_max, r->dP_Qmax,
		r->td, r->t_end, r->eta, r->E_impact, r->E_absorbed, r->E_dissipated, r->E_strut,
		r->E_gas, r->E_fluid, r->E_residual,
	};
	size_t i;

	for (i = 0; i < sizeof v / sizeof v[0]; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

/* Draw case values across their legal ranges. */
static void
draw_case(struct mrlg_case *c)
{
	c->h = uniform(0.2e-3, 1.2e-3);
	c->stages = 1 + (int)uniform(0, 4);
	c->wraps = 4 + (int)uniform(0, 10);
	c->mp = uniform(50, 2000);
	c->mw = uniform(1, 50);
	c->L = uniform(0, 1.2) * c->mp * 9.81;
	c->Vsink = uniform(0.1, 5.0);
	c->va0 = uniform(40e-6, 500e-6);
	c->v20 = uniform(60e-6, 300e-6);
	c->Pa0 = uniform(2e5, 40e5);
	c->beta = uniform(0.2e9, 3e9);
	c->mu = uniform(0.02, 1.0);
	c->m = uniform(1.0, 1.4);
	c->tau_y_max = 55e3;
}

int
main(void)
{
	struct mrlg_case base, c;
	struct mrlg_impact_ws *ws = mrlg_impact_ws_new();
	struct mrlg_impact_opts o;
	struct mrlg_impact_result r;
	struct mrlg_impact_params ip;
	struct mrlg_geometry g;
	struct mrlg_strut st;
	struct mrlg_valve v;
	char *cause = NULL;
	int i, valid = 0, ran = 0, ended = 0, diagnosed = 0, bad = 0, unbalanced = 0;

	if (ws == NULL || mrlg_case_builtin(&base, &cause) != 0) {
		printf("Bail out! %s\n", cause ? cause : "out of memory");
		return 1;
	}
	mrlg_impact_result_init(&r);
	for (i = 0; i < N_CASES; i++) {
		c = base;
		draw_case(&c);
		if (mrlg_case_check(&c, NULL) != 0)
			continue;
		valid++;
		g = (struct mrlg_geometry){ .D = c.D, .l = c.l, .h = c.h, .wire_d = c.wire_d,
		    .stages = c.stages, .wraps = c.wraps };
		if (mrlg_geometry_solve(&g, NULL) != 0)
			continue;
		v = mrlg_geometry_valve(&g, c.mu);
		mrlg_case_strut(&c, &v, &st);
		mrlg_case_impact(&c, MRLG_WORST, uniform(0, c.tau_y_max), &ip);
		mrlg_case_impact_opts(&c, 0, &o);
		ran++;
		free(cause);
		cause = NULL;
		if (mrlg_impact_run(ws, &st, &ip, &o, &r, &cause) == 0) {
			ended++;
			if (!result_finite(&r)) {
				bad++;
				printf("# case %d: non-finite metrics\n", i);
			} else if (fabs(r.E_residual) > 1e-4 * fmax(r.E_impact, fabs(r.E_strut))) {
				/* A slow landing has little kinetic energy but the
				 * weight still works on the strut: the scale is the
				 * larger of the two. */
				unbalanced++;
				printf("# case %d: energy residual %g J of impact %g J, strut work %g J "
				    "(valve %g, gas %g, fluid %g, top-out %g J), P2_min %g Pa, stop %d; "
				    "mp %g mw %g L %g Vsink %g va0 %g v20 %g Pa0 %g beta %g mu %g m %g "
				    "h %g n %d w %d tau %g\n", i, r.E_residual, r.E_impact, r.E_strut,
				    r.E_dissipated, r.E_gas, r.E_fluid, r.E_topout, r.P2_min, (int)r.stop,
				    c.mp, c.mw, c.L, c.Vsink, c.va0, c.v20, c.Pa0, c.beta, c.mu, c.m, c.h,
				    c.stages, c.wraps, ip.tau_y);
			}
		} else {
			diagnosed++;
			if (cause == NULL || strstr(cause, " t = ") == NULL || !result_finite(&r)) {
				bad++;
				printf("# case %d: failure without a timed diagnostic: %s\n", i,
				    cause ? cause : "(none)");
			}
		}
	}
	printf("# %d drawn, %d valid, %d run: %d ended, %d diagnosed\n", N_CASES, valid, ran,
	    ended, diagnosed);
	check_true(ran >= 1000, "at least 1000 random valid cases were run");
	check_abs(bad, 0, 0, "runs with NaN, infinity or an undiagnosed failure");
	check_abs(unbalanced, 0, 0, "finished runs whose energy balance misses 1e-4 of the energy (impact or strut work)");
	check_true(ended > diagnosed, "most random cases end normally");
	free(cause);
	mrlg_impact_result_free(&r);
	mrlg_impact_ws_free(ws);
	return check_done();
}
