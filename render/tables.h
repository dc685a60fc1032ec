/* tables.h - the rows of Table 2 (the valve's geometry and indicators, each
 * limit met or not), built once from the engine's named results so that the
 * text, PDF, XLSX and CSV outputs show the same numbers as --summary. */
#ifndef MRLG_TABLES_H
#define MRLG_TABLES_H

#include <stddef.h>

#include "design.h"

enum limit_status {
	LIMIT_NONE = -1,	/* no limit applies */
	LIMIT_NOT_MET = 0,
	LIMIT_MET = 1,
	LIMIT_SHORT_TIME = 2,	/* above the rating, within the short-time allowance */
};

struct table2_row {
	const char *label;	/* in words, as the seed's Table 2 */
	const char *symbol;	/* Pango markup, "" if none */
	const char *plain;	/* the symbol in plain text, "" if none */
	const char *unit;	/* the unit shown, "-" for a pure number */
	const char *key;	/* the --summary key of the value */
	double si;		/* the value in SI, as --summary gives it */
	double value;		/* in the unit shown */
	int is_int;
	char limit[96];		/* the limit in words, "" if none */
	enum limit_status status;
};

#define TABLE2_MAX 32

/* How close the valve's ΔPmax at Qmax must come to the target of steps F-I,
 * and the final valve's worst-case peak force to the preliminary one's. */
#define REVIEW_TOLERANCE 0.05

/* Fill rows (at least TABLE2_MAX) with Table 2 of f's valve; returns the count. */
size_t table2_rows(const struct mrlg_flow *f, struct table2_row *rows);

/* The value of --summary key in f, or NAN. */
double summary_value(const struct mrlg_flow *f, const char *key);

/* "met", "NOT MET", "short-time only" or "". */
const char *limit_word(enum limit_status s);



/* Pango markup as plain text: tags dropped, &amp; &lt; &gt; decoded. */
void markup_plain(const char *in, char *out, size_t size);
/* A unit as Pango markup: "cm3" -> "cm<sup>3</sup>", "ohm" -> "Ω", "1" -> "-". */
void unit_markup(const char *unit, char *out, size_t size);

/* Table 1's value of key k in c split into a number (or text) and its unit. */
void table1_value(const struct mrlg_case *c, const struct mrlg_key *k, char *value,
    size_t vsize, char *unit, size_t usize);

/* Where key i's value came from: "line 12", "default" or "--set". */
void table1_source(const struct mrlg_case *c, size_t i, char *buf, size_t size);

#endif
