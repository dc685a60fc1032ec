/* bench-fit.c - make bench: how long --fit takes.
 *
 * A three-parameter fit (fluid.beta, fluid.mu, strut.friction) of the I-23
 * case to one synthetic drop and to three at once (tests/synth.h: 20 kHz
 * uneven sampling, 2 % noise, auto time offsets), from the case's values.
 * Prints medians of repeated runs of the measurement read, the comparison
 * and the fit (the design flow before it is not counted), in wall-clock
 * and CPU time, with the iterations and impacts the fit ran, against the
 * targets of 1 s and 3 s. */
#include <config.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench-util.h"
#include "design.h"
#include "synth.h"

#define REPS 5

static const char *const truth_sets[] = {
	"fluid.beta=1.2 GPa", "fluid.mu=0.12 Pa s", "strut.friction=150 N",
};

static void
die(const char *what, const char *cause)
{
	fprintf(stderr, "mrlg-bench-fit: %s: %s\n", what, cause ? cause : "failed");
	exit(1);
}

static void
drop(char *path, unsigned long seed, double mp, double vsink, double tau_y, double offset)
{
	struct synth_spec sp = {
		.sets = truth_sets, .n_sets = 3, .tau_y = tau_y, .mp = mp, .vsink = vsink,
		.offset = offset, .rate = 20e3, .noise = 0.02, .seed = seed, .nan_every = 397,
		.delim = ',',
	};
	int fd = mkstemp(path);
	FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;

	if (fp == NULL || synth_write(&sp, fp, "# SYNTHETIC\n") != 0)
		die(path, "cannot write");
	fclose(fp);
}

/* Time the read, comparison and fit of case c, REPS times. */
static void
bench(const char *what, const struct mrlg_case *c, double target)
{
	double wall[REPS], cpu[REPS], w0, c0;
	struct mrlg_validation *v = calloc(1, sizeof *v);
	struct mrlg_fit *fit = calloc(1, sizeof *fit);
	struct mrlg_flow f;
	char *cause = NULL;
	size_t rows = 0;
	int k, i;

	if (v == NULL || fit == NULL)
		die(what, "out of memory");
	if (mrlg_flow_run(&f, c, NULL, &cause) != 0)
		die(what, cause);
	for (k = 0; k < REPS; k++) {
		w0 = bench_clock(CLOCK_MONOTONIC);
		c0 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
		if (mrlg_validate_run(v, c, &f.valve.geo, &f.mat, &cause) != 0 ||
		    mrlg_fit_run(fit, v, c, &cause) != 0)
			die(what, cause);
		wall[k] = bench_clock(CLOCK_MONOTONIC) - w0;
		cpu[k] = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - c0;
		for (i = 0, rows = 0; i < v->n; i++)
			rows += v->test[i].i1 - v->test[i].i0;
		if (k + 1 < REPS)
			mrlg_validate_free(v);
	}
	printf("%s: median wall %.0f ms (runs", what, 1e3 * bench_median(wall, REPS));
	for (k = 0; k < REPS; k++)
		printf(" %.0f", 1e3 * wall[k]);
	printf("), CPU %.0f ms; target %.0f s: %s\n", 1e3 * bench_median(cpu, REPS), target,
	    bench_median(wall, REPS) <= target ? "met" : "MISSED");
	printf("  %d iterations, %lu impacts in the fit (%lu with the comparison), %zu rows, "
	    "residual %.4f -> %.4f noise deviations\n", fit->iterations, fit->impacts,
	    v->impacts, rows, fit->residual_before, fit->residual_after);
	for (k = 0; k < fit->np; k++)
		printf("  %s = %.6g +- %.3g\n", fit->p[k].k->key, fit->p[k].value, fit->p[k].stderr_);
	mrlg_validate_free(v);
	mrlg_flow_free(&f);
	free(v);
	free(fit);
}

int
main(void)
{
	char p1[] = "/tmp/mrlg-bench-fit-XXXXXX", p2[] = "/tmp/mrlg-bench-fit-XXXXXX";
	char p3[] = "/tmp/mrlg-bench-fit-XXXXXX", file[1000];
	const char *one[] = { file, "measurement.tau_y=55 kPa",
	    "measurement.fit=fluid.beta, fluid.mu, strut.friction" };
	const char *three[] = { file, "measurement.tau_y=55 kPa, 30 kPa, 55 kPa",
	    "measurement.Vsink=2.43 m/s, 2 m/s, 1.5 m/s", "measurement.mp=473 kg, 400 kg, 473 kg",
	    "measurement.fit=fluid.beta, fluid.mu, strut.friction" };
	struct mrlg_case c;
	char *cause = NULL;
	FILE *fp;
	char load[64] = "?";

	drop(p1, 1, 473, 2.43, 55e3, 0.0523);
	drop(p2, 2, 400, 2.0, 30e3, 0.03);
	drop(p3, 3, 473, 1.5, 55e3, 0.011);
	if ((fp = fopen("/proc/loadavg", "r")) != NULL) {
		if (fgets(load, sizeof load, fp) == NULL)
			strcpy(load, "?");
		load[strcspn(load, "\n")] = '\0';
		fclose(fp);
	}
	printf("mrlg --fit, 3 parameters, medians of %d runs; load %s\n", REPS, load);
	snprintf(file, sizeof file, "measurement.file=%s", p1);
	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_case_set_all(&c, one, 3, &cause) != 0)
		die("one drop", cause);
	bench("fit to one drop", &c, 1.0);
	snprintf(file, sizeof file, "measurement.file=%s, %s, %s", p1, p2, p3);
	if (mrlg_case_builtin(&c, &cause) != 0 || mrlg_case_set_all(&c, three, 5, &cause) != 0)
		die("three drops", cause);
	bench("fit to three drops", &c, 3.0);
	unlink(p1);
	unlink(p2);
	unlink(p3);
	return 0;
}
