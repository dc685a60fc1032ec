/* test-flow.c - the design flow of Figure 3 on the built-in I-23 case:
 * the findings of Figures 7, 10 and 11 and the fail-safe case. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "design.h"

static void
test_preliminary(const struct mrlg_flow *f)
{
	check_true(f->prelim.h >= 0.55e-3 && f->prelim.h <= 0.59e-3,
	    "Figure 7: the preliminary optimal gap lies in 0.55-0.59 mm (seed 0.57 mm)");
	printf("# preliminary gap %.4f mm, peak force %.0f N\n", f->prelim.h * 1e3, f->prelim.Fs_max);
	check_rel(f->prelim.Q_max, 2.0e-3, 0.05, "§4.2: Q_max at the optimum, m3/s");
	check_rel(f->prelim.dP_Qmax, 12.2e6, 0.05, "§4.2: dP at Q_max at the optimum, Pa");
	check_true(!f->target_given && f->Q_max == f->prelim.Q_max && f->dP_target == f->prelim.dP_Qmax,
	    "steps F-I take their target from the preliminary impact");
}

static void
test_final(const struct mrlg_flow *f)
{
	check_rel(f->final_run.Fs_max, f->prelim.Fs_max, 0.03,
	    "Figure 10: the final valve's worst-case peak force within 3 % of the preliminary's");
	check_true(f->final_run.eta > 0.85 && f->final_run.eta < 1.0,
	    "Figure 10: the MR strut is efficient (0.85 < eta < 1)");
	check_rel(f->worst_run.Fs_max, f->final_run.Fs_max, 0.03,
	    "the case's valve (Table 2) performs as the flow's final valve");
}

static void
test_soft(const struct mrlg_flow *f)
{
	const struct mrlg_flow_soft *s = &f->soft, *v = &f->vsoft;

	check_true(s->best.tau_y >= 3e3 && s->best.tau_y <= 10e3,
	    "Figure 11: the soft impact's best constant tau_y lies in 3-10 kPa (seed 6 kPa)");
	printf("# soft best tau_y %.0f Pa at %.3f A: %.0f N (0: %.0f N, 55 kPa: %.0f N)\n",
	    s->best.tau_y, s->best_current, s->best.Fs_max, s->best.Fs_zero, s->best.Fs_top);
	check_true(s->best.Fs_max < s->best.Fs_zero && s->best.Fs_max < s->best.Fs_top,
	    "Figure 11: it beats both 0 and 55 kPa");
	check_true(s->best_current > 0 && s->best_current < f->valve.mag.current,
	    "the current for the soft impact's tau_y lies below the maximum");
	check_abs(v->best.tau_y, 0.0, 1e3, "Figure 11: the very soft impact's best tau_y is 0, Pa");
	check_abs(s->n, 3, 0, "three tau_y levels by default");
	check_true(s->level[0].Fs_max > 0 && s->level[2].Fs_max > s->level[0].Fs_max,
	    "soft impact: 55 kPa gives more force than 0 kPa");
}

static void
test_failsafe(const struct mrlg_flow *f)
{
	const struct mrlg_impact_result *r = &f->failsafe_run;

	printf("# fail-safe: peak %.0f N, stroke %.1f mm, bottoms %d\n", r->Fs_max, r->s_max * 1e3,
	    f->failsafe_bottoms);
	check_true(isfinite(r->Fs_max) && r->Fs_max > f->worst_run.Fs_max,
	    "fail-safe: with the power lost the peak force rises");
	check_true(r->s_max > f->worst_run.s_max, "fail-safe: and the stroke grows");
}

static void
test_quantities(const struct mrlg_flow *f)
{
	static const char *const want[] = {
		"prelim.gap", "prelim.peak_force", "prelim.q_max", "prelim.dp_at_q_max",
		"final.peak_force", "final.max_stroke", "final.efficiency", "soft.best_yield_stress",
		"vsoft.best_yield_stress", "failsafe.peak_force", "failsafe.max_stroke",
	};
	struct mrlg_quantity q[256];
	size_t n = mrlg_flow_quantities(f, q, 256), i, j;
	int finite = 1, found;

	for (i = 0; i < n; i++)
		finite &= isfinite(q[i].value);
	check_true(finite, "every summary quantity is finite");
	for (j = 0; j < sizeof want / sizeof want[0]; j++) {
		for (found = 0, i = 0; i < n; i++)
			found |= strcmp(q[i].key, want[j]) == 0;
		check_true(found, want[j]);
	}
}

static void
test_bottoming(const struct mrlg_case *builtin)
{
	static const char *const tiny_gas[] = { "strut.va0=20 cm3" };
	struct mrlg_case c = *builtin;
	struct mrlg_flow f;
	char *cause = NULL;
	int rc;

	rc = mrlg_case_set_all(&c, tiny_gas, 1, &cause) == 0 ? mrlg_flow_run(&f, &c, NULL, &cause) : -2;
	printf("# %s\n", cause ? cause : "(no message)");
	check_true(rc == -1 && cause != NULL && strstr(cause, "bottoms at t = ") != NULL,
	    "20 cm3 of gas: the flow stops with 'the strut bottoms at t = ...'");
	if (rc != -2)
		mrlg_flow_free(&f);
	free(cause);
}

int
main(void)
{
	struct mrlg_case c;
	struct mrlg_flow f;
	struct mrlg_flow_opts o = { .series = 1 };
	char *cause = NULL;

	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_flow_run(&f, &c, &o, &cause) != 0) {
		printf("Bail out! %s\n", cause);
		return 1;
	}
	test_preliminary(&f);
	test_final(&f);
	test_soft(&f);
	test_failsafe(&f);
	test_quantities(&f);
	check_true(f.worst_run.n > 10 && f.soft.level[0].n > 10, "the figure runs keep time series");
	mrlg_flow_free(&f);
	test_bottoming(&c);
	return check_done();
}
