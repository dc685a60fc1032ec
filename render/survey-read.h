/* survey-read.h - reading mrlg-survey's CSV output back, row by row, for
 * --stats and --merge: the header's columns and units, every row checked
 * (field count, numbers, status) with the file and line of a bad one. */
#ifndef MRLG_SURVEY_READ_H
#define MRLG_SURVEY_READ_H

#include <stdint.h>
#include <stdio.h>

#define SURVEY_READ_COLS 64

struct survey_csv {
	const char *path;
	FILE *fp;
	long line;		/* of the row last read */
	long data_at;		/* file offset of the first row */
	char *header;		/* the header line, without its line end */
	int ncols;		/* numeric columns between index and status */
	char name[SURVEY_READ_COLS][64];	/* their names */
	char unit[SURVEY_READ_COLS][32];	/* and units */
	char *buf;
	size_t cap;
};

/* Open a survey output and read its header.  Returns 0, or -1 with *cause. */
int survey_csv_open(struct survey_csv *f, const char *path, char **cause);

/* Go back to the first row; -1 with *cause on failure. */
int survey_csv_rewind(struct survey_csv *f, char **cause);

/* Read the next row: its index, ncols values and status.  Returns 1, 0 at
 * the end, or -1 with *cause "file:line: reason". */
int survey_csv_next(struct survey_csv *f, uint64_t *index, double *v, int *status,
    char **cause);

/* The raw text of the row last read, with its line end. */
const char *survey_csv_text(const struct survey_csv *f);

void survey_csv_close(struct survey_csv *f);

#endif
