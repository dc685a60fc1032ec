/* survey-stats.h - mrlg-survey --stats and --merge over shard outputs. */
#ifndef MRLG_SURVEY_STATS_H
#define MRLG_SURVEY_STATS_H

#include <stdio.h>

struct stats_opts {
	const char *limit;	/* "COLUMN=VALUE" for the exceedance, or NULL */
	const char *histogram;	/* histogram CSV to write, or NULL */
	int bins;		/* its bins per column */
};

/* Print the statistics of the survey outputs files[0..n-1] (one survey,
 * same header) to out as key<TAB>value<TAB>unit lines.  Returns 0, or -1
 * with *cause (a bad file, line or limit); nothing is written then. */
int survey_stats(const char *const *files, int n, const struct stats_opts *o, FILE *out,
    char **cause);

/* Write files[0..n-1] to out as one survey output: the header once, the
 * rows in index order, refusing different headers, gaps and overlaps. */
int survey_merge(const char *const *files, int n, FILE *out, char **cause);

#endif
