/* test-measure.c - the measurement reader, its refusals, the noise and
 * touchdown estimates, and the comparison metrics against closed forms. */
#include <config.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "compare.h"
#include "measure.h"

/* Read text as a measurement named "m.csv"; the cause (or NULL) in *cause. */
static int
read_text(struct mrlg_measure *m, const char *text, char **cause)
{
	*cause = NULL;
	return mrlg_measure_read_text(m, text, strlen(text), "m.csv", cause);
}

/* A CSV of n rows t = i ms, stroke i mm, Fs 2i kN with the given header,
 * delimiter and a decimal comma or point. */
static char *
rows(const char *header, int n, char delim, int decimal_comma)
{
	size_t size = 64 * (size_t)n + 256, used;
	char *s = malloc(size), num[3][32];
	int i, k;

	used = (size_t)snprintf(s, size, "# a comment line\n%s\n", header);
	for (i = 0; i < n; i++) {
		snprintf(num[0], sizeof num[0], "%.4f", i * 1e-3);
		snprintf(num[1], sizeof num[1], "%.4f", (double)i);
		snprintf(num[2], sizeof num[2], "%.4f", 2.0 * i);
		for (k = 0; k < 3 && decimal_comma; k++)
			*strchr(num[k], '.') = ',';
		used += (size_t)snprintf(s + used, size - used, "%s%c%s%c%s\n", num[0], delim,
		    num[1], delim, num[2]);
	}
	return s;
}

static void
test_formats(void)
{
	struct mrlg_measure m;
	char *cause, *text;
	static const struct {
		const char *header;
		char delim;
		int comma;
	} f[] = {
		{ "t (s),stroke (mm),Fs (kN)", ',', 0 },
		{ "t (s);stroke (mm);Fs (kN)", ';', 1 },
		{ "t (ms)\tstroke (mm)\tFs (kN)", '\t', 0 },
	};
	size_t i;

	for (i = 0; i < sizeof f / sizeof f[0]; i++) {
		text = rows(f[i].header, 30, f[i].delim, f[i].comma);
		check_true(read_text(&m, text, &cause) == 0, f[i].header);
		if (cause == NULL) {
			double tscale = strstr(f[i].header, "(ms)") ? 1e-3 : 1.0;

			check_abs((double)m.n, 30, 0, "rows read");
			check_rel(m.t[29], 29e-3 * tscale, 1e-12, "t converted to s");
			check_rel(m.v[MRLG_MQ_STROKE][29], 29e-3, 1e-12, "29 mm is 0.029 m");
			check_rel(m.v[MRLG_MQ_FS][29], 58e3, 1e-12, "58 kN is 58000 N");
			check_true(m.v[MRLG_MQ_FT] == NULL, "Ft not measured");
		}
		free(cause);
		mrlg_measure_free(&m);
		free(text);
	}
}

static void
test_gaps(void)
{
	struct mrlg_measure m;
	char *cause, text[4096];
	size_t used;
	int i;

	/* Uneven steps, NaN, an empty field, an ignored channel with a bad value. */
	used = (size_t)snprintf(text, sizeof text, "t (s),other channel,Ft (N)\n");
	for (i = 0; i < 30; i++)
		used += (size_t)snprintf(text + used, sizeof text - used, "%g,%s,%s\n",
		    i * i * 1e-4, i == 3 ? "junk" : "1", i == 5 ? "NaN" : i == 9 ? "" : "100");
	check_true(read_text(&m, text, &cause) == 0, "uneven rows, gaps, another channel");
	check_abs((double)m.n, 28, 0, "rows used");
	check_abs((double)m.skipped, 2, 0, "rows skipped (NaN and empty)");
	free(cause);
	mrlg_measure_free(&m);
}

/* text must be refused with a message holding want. */
static void
refused(const char *text, const char *want)
{
	struct mrlg_measure m;
	char *cause;
	int rc = read_text(&m, text, &cause);

	check_report(rc != 0 && cause != NULL && strstr(cause, want) != NULL,
	    "refused with '%s': got '%s'", want, cause ? cause : "(accepted)");
	free(cause);
	mrlg_measure_free(&m);
}

static void
test_refusals(void)
{
	char *text;

	refused("stroke (mm),Fs (kN)\n1,2\n", "m.csv:1: no time column");
	refused("t (s)\n0\n1\n", "m.csv:1: no measured quantity");
	refused("t (s),Fs (kg)\n0,1\n", "m.csv:1: column 2 'Fs (kg)': unit 'kg' cannot be "
	    "converted to N");
	refused("t (s),stroke (furlongs per fortnight)\n", "m.csv:1: column 2");
	refused("t (s),stroke\n0,1\n", "no unit");
	refused("t (s),Fs (N),Fs (kN)\n", "Fs is given twice");
	refused("# only comments\n", "no header row");
	refused("t (s),Fs (N)\n0,1\n0.1,x2\n", "m.csv:3: column 2 (Fs): 'x2' is not a number");
	/* Found by the fuzz target "measure": finite in the file, infinite in SI. */
	refused("t (s),Fs (GN)\n0,1\n0.001,1e300\n", "m.csv:3: column 2 (Fs): '1e300' is out "
	    "of range once converted to N");
	refused("", "m.csv:1: no header row");
	refused("t (s),Fs (N)\n0,1\n0.1,inf\n", "'inf' is not a number");
	refused("t (s),Fs (N)\n0,1\n0.1,2,3\n", "m.csv:3: 3 fields where the header has 2");
	text = rows("t (s),stroke (mm),Fs (kN)", 25, ',', 0);
	/* Swap two rows: time goes back on line 12 (comment, header, 10 rows). */
	{
		char *l11 = text, *l12, *l13, tmp[256];
		int i;

		for (i = 0; i < 11; i++)
			l11 = strchr(l11, '\n') + 1;
		l12 = strchr(l11, '\n') + 1;
		l13 = strchr(l12, '\n') + 1;
		snprintf(tmp, sizeof tmp, "%.*s%.*s", (int)(l13 - l12), l12, (int)(l12 - l11), l11);
		memcpy(l11, tmp, strlen(tmp));
	}
	refused(text, "m.csv:13: time 0.009 s does not increase (0.01 s on line 12)");
	free(text);
	text = rows("t (s),stroke (mm),Fs (kN)", 19, ',', 0);
	refused(text, "19 usable rows (0 skipped for missing values); a drop test needs at "
	    "least 20");
	free(text);
}

static void
test_files(void)
{
	char path[] = "/tmp/mrlg-test-measure-XXXXXX", *cause = NULL;
	struct mrlg_measure m;
	int fd = mkstemp(path), rc;

	/* A 1 GB file (sparse: no disk used) is refused by its size, unread. */
	check_true(fd >= 0 && ftruncate(fd, 1L << 30) == 0, "a 1 GB file made");
	rc = mrlg_measure_read_file(&m, path, &cause);
	check_report(rc != 0 && cause && strstr(cause, ": 1073741824 bytes is too large for a drop test"),
	    "1 GB refused: %s", cause ? cause : "(accepted)");
	free(cause);
	close(fd);
	unlink(path);
	cause = NULL;
	rc = mrlg_measure_read_file(&m, "/tmp", &cause);
	check_report(rc != 0 && cause && strstr(cause, "/tmp: not a regular file"),
	    "a directory refused: %s", cause ? cause : "(accepted)");
	free(cause);
	cause = NULL;
	rc = mrlg_measure_read_file(&m, "/nonexistent/drop.csv", &cause);
	check_report(rc != 0 && cause && strstr(cause, "No such file"),
	    "a missing file refused: %s", cause ? cause : "(accepted)");
	free(cause);
}

/* The noise of a straight line plus deterministic ±sigma noise, and the
 * touchdown of a ramp starting at 0.05 s. */
static void
test_noise_touchdown(void)
{
	struct mrlg_measure m = { 0 };
	double t0, t[400], y[400];
	char *cause = NULL;
	int i;

	m.n = 400;
	m.t = t;
	m.v[MRLG_MQ_FT] = y;
	for (i = 0; i < 400; i++) {
		t[i] = i * 1e-3;
		y[i] = t[i] < 0.05 ? 0.0 : 1e5 * (t[i] - 0.05);
	}
	check_true(mrlg_measure_touchdown(&m, &t0, &cause) == 0, "touchdown of a ramp found");
	check_abs(t0, 0.05, 1e-9, "touchdown of a clean ramp at 0.05 s");
	free(cause);
	/* Noise-free data: the floor, 1e-4 of the range. */
	check_rel(mrlg_measure_noise(&m, MRLG_MQ_FT), 1e-4 * 1e5 * 0.349, 1e-9,
	    "noise of clean data is the floor");
	/* y = 3 t + e with e = ±1 alternating: each row against the line through its
	 * neighbours is off by 2, over √(1 + 1/4 + 1/4), so σ = 2 / √1.5 / 0.6745. */
	for (i = 0; i < 400; i++)
		y[i] = 3.0 * t[i] + (i % 2 ? 1.0 : -1.0);
	check_rel(mrlg_measure_noise(&m, MRLG_MQ_FT), 2.0 / sqrt(1.5) / 0.6745, 1e-9,
	    "noise of alternating +-1 on a line");
}

/* A sine and its copy shifted by d: closed forms over whole periods. */
static void
test_metrics_sine(void)
{
	enum { N = 4001 };
	static double t[N], a[N], b[N];
	const double d = 0.03, w = 2.0 * M_PI;
	struct mrlg_compare c;
	char *cause = NULL;
	int i;

	for (i = 0; i < N; i++) {
		t[i] = i * (2.0 / (N - 1));	/* two periods, t = 0.25 on a row */
		a[i] = sin(w * t[i]);
		b[i] = sin(w * (t[i] - d));
	}
	check_true(mrlg_compare_curves(t, a, b, N, 1.0 + 1e-9, &c, &cause) == 0, "sine compared");
	free(cause);
	/* sin x - sin(x - wd) = 2 cos(x - wd/2) sin(wd/2): RMS √2 |sin(wd/2)|. */
	check_rel(c.rms, sqrt(2.0) * fabs(sin(w * d / 2.0)), 1e-9, "RMS of sine vs shifted sine");
	check_rel(c.nrmse, sqrt(2.0) * fabs(sin(w * d / 2.0)) / 2.0, 1e-9, "NRMSE (range 2)");
	check_rel(c.rms_comp, sqrt(2.0) * fabs(sin(w * d / 2.0)), 1e-9, "RMS over one period");
	check_rel(c.corr, cos(w * d), 1e-9, "correlation cos(w d)");
	check_abs(c.peak_error, 0.0, 1e-6, "peak error of a shifted copy");
	check_abs(c.peak_error_pct, 0.0, 1e-4, "peak error %");
	check_abs(c.t_peak_meas, 0.25, 1e-9, "time of the measured peak");
	check_abs(c.t_peak_error, d, 1e-7, "time-of-peak error = the shift");
	check_abs((double)c.sign, 1, 0, "peak direction: maximum on a tie");
	/* Uneven sampling (every other row dropped in the first period) keeps
	 * the time averages: the trapezoidal rule weighs rows by their time. */
	{
		static double t2[N], a2[N], b2[N];
		int n = 0;

		for (i = 0; i < N; i++) {
			if (i < N / 2 && i % 2)
				continue;
			t2[n] = t[i], a2[n] = a[i], b2[n] = b[i];
			n++;
		}
		mrlg_compare_curves(t2, a2, b2, (size_t)n, 1.0 + 1e-9, &c, NULL);
		check_rel(c.rms, sqrt(2.0) * fabs(sin(w * d / 2.0)), 1e-4, "RMS, uneven rows");
		check_rel(c.corr, cos(w * d), 1e-4, "correlation, uneven rows");
	}
	/* A work integral: ∫ k s ds from 0 to 0.1 is k 0.1² / 2. */
	for (i = 0; i < 101; i++) {
		a[i] = i * 1e-3;
		b[i] = 2e5 * a[i];
	}
	check_rel(mrlg_compare_work(b, a, 101), 2e5 * 0.1 * 0.1 / 2.0, 1e-12, "work of a spring");
}

int
main(void)
{
	test_formats();
	test_gaps();
	test_refusals();
	test_files();
	test_noise_touchdown();
	test_metrics_sine();
	return check_done();
}
