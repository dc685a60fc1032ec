/* tables.h - the rows of Table 2 (the valve's geometry and indicators, each
 * limit met or not), built once from the engine's quantity table so that the
 * text, PDF, XLSX and CSV outputs show the same numbers as --summary and the
 * TUI; and the cells of Table 1. */
#ifndef MRLG_TABLES_H
#define MRLG_TABLES_H

#include <stddef.h>

#include "design.h"

struct table2_row {
	const struct mrlg_qty *q;	/* label, symbol, unit shown */
	char key[48];		/* the --summary key of the value */
	double si;		/* the value in SI, as --summary gives it */
	double value;		/* in the unit shown */
	char text[32];		/* the value as shown, to the quantity's digits */
	char limit[96];		/* the limit in words, plain text; "" if none */
	int judged;		/* 1: a limit applies, verdict holds it */
	enum mrlg_verdict verdict;
};

/* The status word of row r: its verdict, or "" when no limit applies. */
const char *table2_status(const struct table2_row *r);

#define TABLE2_MAX 32

/* How close the valve's ΔPmax at Qmax must come to the target of steps F-I,
 * and the final valve's worst-case peak force to the preliminary one's. */
#define REVIEW_TOLERANCE MRLG_TARGET_TOLERANCE

/* Fill rows (at least TABLE2_MAX) with Table 2 of f's valve; returns the count. */
size_t table2_rows(const struct mrlg_flow *f, struct table2_row *rows);

/* Pango markup as plain text: tags dropped, &amp; &lt; &gt; decoded. */
void markup_plain(const char *in, char *out, size_t size);
/* A shown unit as plain text: "1" -> "-", "ohm" -> "Ω". */
void unit_plain(const char *unit, char *out, size_t size);
/* A unit as Pango markup: "cm3" -> "cm<sup>3</sup>", "ohm" -> "Ω", "1" -> "-". */
void unit_markup(const char *unit, char *out, size_t size);

/* Table 1's value of key k as flow f used it (a placeholder such as soft.L
 * -1 gives the value the flow took instead), split into a number (or text,
 * reals to 6 digits) and its unit. */
void table1_value(const struct mrlg_flow *f, const struct mrlg_key *k, char *value,
    size_t vsize, char *unit, size_t usize);

/* Where key i's value came from: "line 12", "default" or "--set"; for a
 * placeholder, "from impact.L (line 91: -1 N)". */
void table1_source(const struct mrlg_flow *f, size_t i, char *buf, size_t size);

#endif
