/* meta.h - what identifies a review: case, file, date, version and a hash of
 * the inputs as used, shown on the PDF cover and in the XLSX properties. */
#ifndef MRLG_META_H
#define MRLG_META_H

#include <time.h>

#include "case.h"

/* The name of a case read from standard input without --stdin-name; its
 * outputs in a directory are named mrlg-review. */
#define META_STDIN_FILE "(standard input)"

struct report_meta {
	char name[MRLG_TEXT_MAX];	/* the case's name, or its file's stem */
	char file[MRLG_TEXT_MAX];	/* the case file, or "(built-in)" */
	char stem[MRLG_TEXT_MAX];	/* output file stem: the case file's name without .ini */
	char version[32];		/* mrlg version */
	char date[32];			/* YYYY-MM-DD of the run (or SOURCE_DATE_EPOCH) */
	time_t created;			/* document time: SOURCE_DATE_EPOCH, else fixed */
	char hash[72];			/* SHA-256 of the inputs as used, hex */
	char overrides[1024];		/* the --set values, "valve.h=0.6mm, ...", or "" */
};

/* Fill m for case c, run with the given --set texts.  Returns 0, or -1 with
 * *cause if a data file the case uses cannot be read for the hash. */
int meta_fill(struct report_meta *m, const struct mrlg_case *c, const char *const *sets,
    int n_sets, char **cause);

#endif
