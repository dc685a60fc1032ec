/* test-fit.c - calibration on synthetic rig data that cannot be tuned to.
 *
 * synth.h simulates a drop of the I-23 case with known parameters
 * (β 1.2 GPa, μ 0.12 Pa s, seal friction 150 N; the case has 1.7 GPa,
 * 0.1 Pa s and none) at 55 kPa, where the fluid's compressibility shapes
 * the force's rise before the valve yields and writes it as a rig's logger would: uneven
 * sampling, touchdown 52.3 ms into the record, seeded noise of 2 % of each
 * channel's peak, a few lost values, kN and mm.  The fit reads only that
 * file and the case; the truth is known here alone.  It must recover each
 * parameter within 3 standard errors and within 5 %, and from noise-free
 * data within 1e-4.  Three drops at other conditions fitted at once must
 * do the same. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "design.h"
#include "synth.h"

static const char *const truth_sets[] = {
	"fluid.beta=1.2 GPa", "fluid.mu=0.12 Pa s", "strut.friction=150 N",
};
static const double truth[] = { 1.2e9, 0.12, 150.0 };
static const char *const names[] = { "fluid.beta", "fluid.mu", "strut.friction" };

/* Write a synthetic drop to a new temporary file; its path in path. */
static void
write_drop(char *path, double noise, unsigned long seed, double mp, double vsink,
    double offset, double tau_y)
{
	struct synth_spec sp = {
		.sets = truth_sets, .n_sets = 3, .tau_y = tau_y, .mp = mp, .vsink = vsink,
		.offset = offset, .rate = 20e3, .noise = noise, .seed = seed,
		.nan_every = 397, .delim = ',',
	};
	int fd = mkstemp(path);
	FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;

	if (fp == NULL || synth_write(&sp, fp, "# SYNTHETIC drop for test-fit\n") != 0) {
		printf("Bail out! cannot write %s\n", path);
		exit(1);
	}
	fclose(fp);
}

/* Run the flow with the fit on the built-in case and the given
 * [measurement] assignments. */
static void
run_fit(struct mrlg_flow *f, struct mrlg_case *c, const char *const *sets, size_t n)
{
	struct mrlg_flow_opts o = { .fit = 1 };
	char *cause = NULL;

	if (mrlg_case_builtin(c, &cause) != 0 || mrlg_case_set_all(c, sets, n, &cause) != 0 ||
	    mrlg_flow_run(f, c, &o, &cause) != 0 || f->fit == NULL) {
		printf("Bail out! %s\n", cause ? cause : "no fit");
		exit(1);
	}
}

static void
check_recovered(const struct mrlg_fit *fit, double tol, int with_stderr, const char *what)
{
	char label[160];
	int k;

	check_abs(fit->np, 3, 0, "three parameters fitted");
	for (k = 0; k < fit->np && k < 3; k++) {
		const struct mrlg_fit_param *p = &fit->p[k];

		check_true(strcmp(p->k->key, names[k]) == 0, names[k]);
		snprintf(label, sizeof label, "%s: %s within %g of the truth", what, names[k], tol);
		check_rel(p->value, truth[k], tol, label);
		if (with_stderr) {
			snprintf(label, sizeof label, "%s: %s within 3 standard errors (%g)", what,
			    names[k], p->stderr_);
			check_abs(p->value, truth[k], 3.0 * p->stderr_, label);
			check_true(p->lo95 < p->value && p->value < p->hi95 && p->stderr_ > 0,
			    "the 95 % interval holds the value");
		}
	}
}

static void
one_drop(double noise, double tol)
{
	char path[] = "/tmp/mrlg-test-fit-XXXXXX", file[300];
	const char *sets[] = { file, "measurement.tau_y=55 kPa",
	    "measurement.fit=fluid.beta, fluid.mu, strut.friction" };
	struct mrlg_flow f;
	struct mrlg_case c;
	struct mrlg_test *t;
	char *cause = NULL;

	write_drop(path, noise, 20261216, 0, 0, 0.0523, 55e3);
	snprintf(file, sizeof file, "measurement.file=%s", path);
	run_fit(&f, &c, sets, 3);
	check_recovered(f.fit, tol, noise > 0, noise > 0 ? "2 % noise" : "noise-free");
	t = &f.fitval->test[0];
	check_abs(t->offset, 0.0523, noise > 0 ? 2e-4 : 1e-7, "time offset recovered");
	check_true(t->m.skipped > 0, "rows with NaN or empty fields were skipped");
	check_true(f.fit->residual_after < f.fit->residual_before, "the fit lowers the residual");
	if (noise > 0)
		check_abs(f.fit->residual_after, 1.0, 0.1, "residual after the fit is the noise");
	else
		check_true(f.fit->residual_after < 1e-2, "noise-free residual after the fit is ~0");
	/* The case's own comparison is not the fit's. */
	check_true(f.val->test[0].cmp[MRLG_MQ_FS].nrmse > t->cmp[MRLG_MQ_FS].nrmse,
	    "the fitted force is closer than the case's");
	printf("# %d iterations, %lu impacts, corr(beta, mu) %.3f\n", f.fit->iterations,
	    f.fit->impacts, f.fit->corr[0][1]);
	/* A fit's trial runs carry a step budget: over it, the run fails. */
	check_true(mrlg_validate_simulate(f.fitval, t, &c, t->offset, 50, &cause) != 0 &&
	    cause != NULL && strstr(cause, "step limit (50)") != NULL,
	    "a simulated test over its step budget fails, naming the limit");
	free(cause);
	cause = NULL;
	check_true(mrlg_validate_simulate(f.fitval, t, &c, t->offset, 0, &cause) == 0,
	    "the same test within the impact's own limit runs");
	free(cause);
	mrlg_flow_free(&f);
	unlink(path);
}

static void
three_drops(void)
{
	char p1[] = "/tmp/mrlg-test-fit-XXXXXX", p2[] = "/tmp/mrlg-test-fit-XXXXXX";
	char p3[] = "/tmp/mrlg-test-fit-XXXXXX", file[1000];
	const char *sets[] = { file, "measurement.tau_y=55 kPa, 30 kPa, 55 kPa",
	    "measurement.Vsink=2.43 m/s, 2 m/s, 1.5 m/s", "measurement.mp=473 kg, 400 kg, 473 kg",
	    "measurement.time_offset=auto, 0.03 s, auto",
	    "measurement.fit=fluid.beta, fluid.mu, strut.friction" };
	struct mrlg_flow f;
	struct mrlg_case c;

	write_drop(p1, 0.02, 1, 473, 2.43, 0.0523, 55e3);
	write_drop(p2, 0.02, 2, 400, 2.0, 0.03, 30e3);
	write_drop(p3, 0.02, 3, 473, 1.5, 0.011, 55e3);
	snprintf(file, sizeof file, "measurement.file=%s, %s, %s", p1, p2, p3);
	run_fit(&f, &c, sets, 6);
	check_recovered(f.fit, 0.05, 1, "three drops");
	check_abs(f.fit->noffsets, 2, 0, "two offsets fitted, one given");
	printf("# three drops: %d iterations, %lu impacts\n", f.fit->iterations, f.fit->impacts);
	mrlg_flow_free(&f);
	unlink(p1);
	unlink(p2);
	unlink(p3);
}

int
main(void)
{
	one_drop(0.02, 0.05);
	one_drop(0.0, 1e-4);
	three_drops();
	return check_done();
}
