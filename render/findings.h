/* findings.h - the requirements of a design review, each met or not, with
 * the numbers that decide it: the findings page, --check and the XLSX. */
#ifndef MRLG_FINDINGS_H
#define MRLG_FINDINGS_H

#include <stddef.h>

#include "run.h"

struct finding {
	char what[160];		/* the requirement, Pango markup */
	char numbers[320];	/* what was found, Pango markup */
	int met;
	int advisory;		/* 1: reported, but --check does not fail on it */
};

/* The verdict as shown: "met", "NOT MET" or "advisory". */
const char *finding_verdict(const struct finding *f);

#define FINDINGS_MAX 24

/* Fill out (FINDINGS_MAX entries) with the findings of r; returns the count. */
size_t findings_list(const struct report_run *r, struct finding *out);

/* 1 if every finding of r that is not advisory is met. */
int findings_all_met(const struct report_run *r);

#endif
