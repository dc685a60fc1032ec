/* casefile.c - saving a case through the engine's atomic output, so that a
 * crash or a full disk never leaves half a case file, editing the values in
 * place in the text the case was read from. */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "error.h"
#include "material.h"
#include "tui.h"

#define CASE_TEXT_MAX (1 << 20)	/* a case file is small; more is not one */

/* The text the case was read from: the file it came from, or the built-in
 * case's; NULL (heap otherwise) when there is none to edit. */
static char *
case_text(const struct mrlg_case *c, size_t *len)
{
	const char *b;
	char *text = NULL;
	struct stat st;
	FILE *fp;
	long n;
	int fd;

	if (strcmp(c->file, MRLG_CASE_BUILTIN_FILE) == 0) {
		if ((b = mrlg_builtin_file("i23-nose.ini", len)) == NULL ||
		    (text = malloc(*len + 1)) == NULL)
			return NULL;
		memcpy(text, b, *len);
		text[*len] = '\0';
		return text;
	}
	/* A regular file only: a FIFO put in its place would stall the save. */
	if ((fd = open(c->file, O_RDONLY | O_NONBLOCK | O_CLOEXEC)) < 0)
		return NULL;
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || (fp = fdopen(fd, "rb")) == NULL) {
		close(fd);
		return NULL;
	}
	if (fseek(fp, 0, SEEK_END) == 0 && (n = ftell(fp)) >= 0 && n <= CASE_TEXT_MAX &&
	    fseek(fp, 0, SEEK_SET) == 0 && (text = malloc((size_t)n + 1)) != NULL) {
		*len = fread(text, 1, (size_t)n, fp);
		text[*len] = '\0';
	}
	fclose(fp);
	return text;
}

int
tui_case_print(const struct mrlg_case *c, FILE *fp, const char *header)
{
	char *text;
	size_t len = 0;
	int rc;

	if (header != NULL)
		fputs(header, fp);
	/* A save keeps the file's comments and layout; a recovery file (with
	 * its header) is written whole. */
	if (header == NULL && (text = case_text(c, &len)) != NULL) {
		rc = mrlg_case_write_over(c, text, len, fp, NULL);
		free(text);
	} else {
		rc = mrlg_case_write(c, fp, NULL);
	}
	if (fflush(fp) != 0 || ferror(fp))
		rc = -1;
	return rc;
}

int
tui_case_save(const struct mrlg_case *c, const char *path, const char *header, char **cause)
{
	struct mrlg_atomic_out a;
	FILE *fp;
	int rc;

	if (mrlg_atomic_begin(&a, path, cause) != 0)
		return -1;
	if ((fp = fopen(a.tmp, "w")) == NULL) {
		mrlg_error(cause, "%s: %s", a.tmp, strerror(errno));
		mrlg_atomic_abort(&a);
		return -1;
	}
	rc = tui_case_print(c, fp, header);
	if (fclose(fp) != 0)
		rc = -1;
	if (rc != 0) {
		mrlg_atomic_abort(&a);
		return mrlg_error(cause, "%s: write error", path);
	}
	return mrlg_atomic_commit(&a, cause);
}
