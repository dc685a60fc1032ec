/* survey-read.c - the reader of mrlg-survey's CSV files. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "error.h"
#include "survey-read.h"
#include "survey.h"

/* Split "name [unit]" into its parts; -1 if it has no unit. */
static int
split_column(const char *text, size_t len, char *name, size_t nsize, char *unit, size_t usize)
{
	const char *open = memchr(text, '[', len);
	size_t nlen;

	if (open == NULL || len < 3 || text[len - 1] != ']' || open == text || open[-1] != ' ')
		return -1;
	nlen = (size_t)(open - 1 - text);
	if (nlen >= nsize || (size_t)(text + len - 1 - open - 1) >= usize)
		return -1;
	memcpy(name, text, nlen);
	name[nlen] = '\0';
	memcpy(unit, open + 1, (size_t)(text + len - 1 - open - 1));
	unit[text + len - 1 - open - 1] = '\0';
	return 0;
}

int
survey_csv_open(struct survey_csv *f, const char *path, char **cause)
{
	struct stat sb;
	const char *p, *comma;
	ssize_t len;

	memset(f, 0, sizeof *f);
	f->path = path;
	if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode))
		return mrlg_error(cause, "%s: not a regular file", path);
	if ((f->fp = fopen(path, "r")) == NULL)
		return mrlg_error(cause, "%s: %s", path, strerror(errno));
	len = getline(&f->buf, &f->cap, f->fp);
	if (len <= 0 || f->buf[len - 1] != '\n')
		goto bad;
	f->buf[len - 1] = '\0';
	if ((f->header = strdup(f->buf)) == NULL) {
		survey_csv_close(f);
		return mrlg_error(cause, "out of memory");
	}
	f->line = 1;
	f->data_at = ftell(f->fp);
	if (strncmp(f->header, "index,", 6) != 0)
		goto bad;
	for (p = f->header + 6;; p = comma + 1) {
		comma = strchr(p, ',');
		if (comma == NULL)
			break;
		if (f->ncols == SURVEY_READ_COLS || split_column(p, (size_t)(comma - p),
		    f->name[f->ncols], sizeof f->name[0], f->unit[f->ncols],
		    sizeof f->unit[0]) != 0)
			goto bad;
		f->ncols++;
	}
	if (strcmp(p, "status") != 0 || f->ncols == 0)
		goto bad;
	return 0;
bad:
	survey_csv_close(f);
	return mrlg_error(cause, "%s:1: not an mrlg-survey output (expected the header "
	    "\"index,KEY [UNIT],...,status\")", path);
}

int
survey_csv_rewind(struct survey_csv *f, char **cause)
{
	if (fseek(f->fp, f->data_at, SEEK_SET) != 0)
		return mrlg_error(cause, "%s: cannot read it again: %s", f->path, strerror(errno));
	f->line = 1;
	return 0;
}

int
survey_csv_next(struct survey_csv *f, uint64_t *index, double *v, int *status, char **cause)
{
	char *p, *end, *st;
	ssize_t len;
	int k;

	errno = 0;
	len = getline(&f->buf, &f->cap, f->fp);
	if (len < 0)
		return ferror(f->fp) ? mrlg_error(cause, "%s: %s", f->path, strerror(errno)) : 0;
	f->line++;
	if (f->buf[len - 1] != '\n')
		return mrlg_error(cause, "%s:%ld: a partial row (no line end): the run that wrote "
		    "it was killed; resume it with --start", f->path, f->line);
	p = f->buf;
	if (*p < '0' || *p > '9')
		goto bad;
	*index = strtoull(p, &end, 10);
	if (*end != ',')
		goto bad;
	for (k = 0; k < f->ncols; k++) {
		p = end + 1;
		v[k] = strtod(p, &end);
		if (end == p || *end != ',' || !isfinite(v[k]))
			goto bad;
	}
	st = end + 1;
	f->buf[len - 1] = '\0';
	*status = mrlg_survey_status_find(st);
	f->buf[len - 1] = '\n';
	if (*status < 0)
		goto bad;
	return 1;
bad:
	return mrlg_error(cause, "%s:%ld: not a row of this survey (expected an index, %d "
	    "numbers and a status)", f->path, f->line, f->ncols);
}

const char *
survey_csv_text(const struct survey_csv *f)
{
	return f->buf;
}

void
survey_csv_close(struct survey_csv *f)
{
	if (f->fp != NULL)
		fclose(f->fp);
	free(f->header);
	free(f->buf);
	memset(f, 0, sizeof *f);
}
