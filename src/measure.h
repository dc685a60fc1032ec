/* measure.h - a measured drop test read from a CSV file of rig data.
 *
 * The file has a header row naming quantities with units in the style mrlg
 * writes them, "t (s)", "stroke (mm)", "Fs (kN)", "Ft (N)",
 * "acceleration (m/s2)", "P1 (bar)", "P2 (MPa)": t and any of the others, in
 * any order, separated by commas, semicolons or tabs (with semicolons a
 * decimal comma is read too), with '#' comment lines anywhere.  Columns of
 * other names (a rig's other channels) are ignored.  Units are converted to
 * SI by units.c.  Rows with an empty or NaN field are skipped and counted;
 * rig data have gaps and uneven sampling, and both are kept as they are.
 * A file that cannot be a drop test is refused with "file:line: reason". */
#ifndef MRLG_MEASURE_H
#define MRLG_MEASURE_H

#include <stddef.h>

/* The quantities a measurement may hold besides time. */
enum mrlg_mq {
	MRLG_MQ_STROKE,		/* strut stroke, m */
	MRLG_MQ_FS,		/* strut force, N */
	MRLG_MQ_FT,		/* tyre force, N */
	MRLG_MQ_ACC,		/* drop-mass acceleration, m/s², positive downward */
	MRLG_MQ_P1,		/* chamber-1 (gas) pressure, Pa */
	MRLG_MQ_P2,		/* chamber-2 pressure, Pa */
	MRLG_MQ_N
};

/* The largest measurement file read, bytes: a 2 s drop sampled at 100 kHz
 * on 8 channels is about 20 MB. */
#define MRLG_MEASURE_MAX_BYTES (64L << 20)

/* Fewest usable rows of a measurement. */
#define MRLG_MEASURE_MIN_ROWS 20

struct mrlg_measure {
	char file[256];		/* the file, as named in messages */
	size_t n;		/* rows used */
	size_t skipped;		/* rows skipped for an empty or NaN field */
	double *t;		/* time, s, strictly increasing; n values */
	double *v[MRLG_MQ_N];	/* each quantity in SI, or NULL if not measured */
	int line[MRLG_MQ_N + 1];	/* header line of the file (last slot: t) */
};

/* The quantity's name in a header ("stroke", "Fs", ...), its SI unit and
 * its label in words. */
const char *mrlg_mq_name(enum mrlg_mq q);
const char *mrlg_mq_unit(enum mrlg_mq q);
const char *mrlg_mq_label(enum mrlg_mq q);

/* Read the measurement in file path.  Refused before reading: a path that is
 * not a regular file, or over MRLG_MEASURE_MAX_BYTES.  Returns 0, or -1 with
 * *cause = "path:line: reason"; m is then empty (free is still allowed). */
int mrlg_measure_read_file(struct mrlg_measure *m, const char *path, char **cause);

/* The same from text of len bytes, naming it file in messages. */
int mrlg_measure_read_text(struct mrlg_measure *m, const char *text, size_t len,
    const char *file, char **cause);

/* Free what m holds and empty it (m itself is the caller's). */
void mrlg_measure_free(struct mrlg_measure *m);

/* Noise of quantity q, in its SI unit: the standard deviation that the
 * scatter of its second differences (median absolute value, 0.6745 for a
 * normal distribution, √6 for the three samples combined) implies, which a
 * smooth signal sampled densely hardly moves; never less than 1e-4 of the
 * quantity's range, so that noise-free data weigh finitely. */
double mrlg_measure_noise(const struct mrlg_measure *m, enum mrlg_mq q);

/* The touchdown time of the record, s: where the tyre force (or, without
 * it, the stroke, then the strut force) first rises above its noise.  The
 * baseline and its noise are those of the record's first 5 % (at least 10
 * rows); the rise is the first row 5 noise deviations (and 2 % of the
 * peak) above the baseline, traced back along the rising edge to the
 * baseline by a straight line through that row and the one at twice the
 * threshold.  Returns 0, or -1 with *cause when no such rise exists. */
int mrlg_measure_touchdown(const struct mrlg_measure *m, double *t0, char **cause);

#endif
