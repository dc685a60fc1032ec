/* test-sweep.c - a threaded sweep gives the serial results bit for bit, and
 * names the first point that fails. */
#include <config.h>

#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sweep.h"

#define N 240

static int
same(const struct mrlg_impact_result *a, const struct mrlg_impact_result *b)
{
	return a->Fs_max == b->Fs_max && a->t_Fs_max == b->t_Fs_max && a->s_max == b->s_max &&
	    a->Q_max == b->Q_max && a->dP_Qmax == b->dP_Qmax && a->eta == b->eta &&
	    a->E_dissipated == b->E_dissipated && a->t_end == b->t_end && a->td == b->td &&
	    a->nsteps == b->nsteps && a->nrhs == b->nrhs && a->stop == b->stop;
}

static double calls, last;

static void
progress(void *arg, double fraction)
{
	(void)arg;
	calls++;
	last = fraction;
}

int
main(void)
{
	static struct mrlg_sweep_point pts[N];
	static struct mrlg_impact_result serial[N], threaded[N];
	static int status[N];
	struct mrlg_strut st;
	struct mrlg_impact_params base;
	char *cause = NULL;
	int i, rc1, rc2, all_same = 1, all_ok = 1;

	mrlg_strut_set_i23(&st);
	mrlg_impact_params_set_i23(&base);
	for (i = 0; i < N; i++) {
		pts[i].vsink = 1.0 + 1.43 * (i % 10) / 9.0;
		pts[i].mp = 284.0 + 189.0 * ((i / 10) % 4) / 3.0;
		pts[i].tau_y = 55e3 * (i / 40) / 5.0;
	}
	rc1 = mrlg_sweep_run(&st, &base, NULL, pts, N, 1, serial, status, NULL, NULL, &cause);
	check_true(rc1 == 0, "serial sweep succeeds");
	rc2 = mrlg_sweep_run(&st, &base, NULL, pts, N, 2, threaded, status, progress, NULL, &cause);
	check_true(rc2 == 0, "sweep on 2 threads succeeds");
	for (i = 0; i < N; i++) {
		all_same &= same(&serial[i], &threaded[i]);
		all_ok &= status[i] == 0 && isfinite(threaded[i].Fs_max) && threaded[i].Fs_max > 0.0;
	}
	check_true(all_same, "2 threads give the serial metrics bit for bit (240 impacts)");
	check_true(all_ok, "every point ran and has a finite peak force");
	check_true(calls > 0 && last == 1.0, "progress reaches 1 from the calling thread");

	/* A strut with too little gas for the hardest point fails, named. */
	st.va0 = 20e-6;
	st.valve.h = 0.65e-3;
	rc1 = mrlg_sweep_run(&st, &base, NULL, pts, N, 2, threaded, status, NULL, NULL, &cause);
	printf("# %s\n", cause != NULL ? cause : "(none)");
	check_true(rc1 == -1 && cause != NULL && strstr(cause, "point") != NULL &&
	    strstr(cause, "bottoms") != NULL, "a bottoming point fails the sweep with its index and cause");
	free(cause);
	return check_done();
}
