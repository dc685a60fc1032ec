/* harness.h - one fuzz input through the case reader, --set and the design
 * flow, checking the promises the engine makes about each.
 *
 * An input is a case file, optionally followed by sections that each start
 * with a line of their own:
 *	%%set	lines "section.key=value", applied all at once with
 *		mrlg_case_set_all as mrlg-report's --set options are (to the
 *		built-in case if the file is refused; at most 64, its limit)
 *	%%bh	the text of fuzz.bh, a steel curve the case may name
 *	%%bht	the text of fuzz.bht, a fluid curve the case may name
 * The libFuzzer targets and the replay test of make check share this code. */
#ifndef MRLG_FUZZ_HARNESS_H
#define MRLG_FUZZ_HARNESS_H

#include <stddef.h>
#include <stdint.h>

/* What happened to one input. */
struct fuzz_result {
	int accepted;		/* the case (with its --set lines) was accepted */
	int ran;		/* the design flow (or the curve checks) ran to the end */
	int faults;		/* broken promises: NaN, no message, changed case... */
	char what[256];		/* the first message, or the first fault */
};

/* 1: abort() on the first fault, so that libFuzzer keeps the input. */
extern int fuzz_abort_on_fault;

/* Set up the private directory the curve files are written to; 0 or -1. */
int fuzz_init(void);

/* Remove that directory. */
void fuzz_cleanup(void);

/* Run one input: the case reader, --set, the write/read round trip and the
 * design flow (the whole-flow target and the corpus replay). */
void fuzz_one(const uint8_t *data, size_t size, struct fuzz_result *res);

/* The same without the design flow: the reader, --set and the round trip
 * only, at reading speed. */
void fuzz_case_only(const uint8_t *data, size_t size, struct fuzz_result *res);

/* The curve readers alone: the input's %%bh and %%bht segments (or, with
 * neither marker, the whole input as both curves) loaded as the built-in
 * case's steel and fluid curves; a refusal must come with a message, an
 * accepted curve must give finite values over and beyond its data. */
void fuzz_curves(const uint8_t *data, size_t size, struct fuzz_result *res);

/* A survey's distribution parser alone: the input is "KEY=DIST" (the key
 * gives the unit and range; impact.Vsink when there is no "=" or the key is
 * unknown).  A refusal must come with a message; an accepted distribution
 * must give finite values inside the key's range at every probability and
 * grid point. */
void fuzz_dist(const uint8_t *data, size_t size, struct fuzz_result *res);

/* The measured-data reader alone: the input is a rig-data CSV file.  A
 * refusal must come with a message naming the file and line; an accepted
 * measurement must hold at least MRLG_MEASURE_MIN_ROWS rows, time finite
 * and strictly rising, finite values and noise, and a touchdown inside the
 * record or a message why there is none. */
void fuzz_measure(const uint8_t *data, size_t size, struct fuzz_result *res);

#endif
