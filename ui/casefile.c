/* casefile.c - saving a case: written beside the target, then renamed over
 * it, so that a crash or a full disk never leaves half a case file. */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "tui.h"

int
tui_case_save(const struct mrlg_case *c, const char *path, const char *header, char **cause)
{
	char tmp[TUI_PATH_MAX + 16];
	FILE *fp;
	int rc;

	if (snprintf(tmp, sizeof tmp, "%s.tmp%ld", path, (long)getpid()) >= (int)sizeof tmp)
		return mrlg_error(cause, "%s: file name too long", path);
	if ((fp = fopen(tmp, "w")) == NULL)
		return mrlg_error(cause, "%s: %s", tmp, strerror(errno));
	if (header != NULL)
		fputs(header, fp);
	rc = mrlg_case_write(c, fp, NULL);
	if (fflush(fp) != 0 || ferror(fp) || fsync(fileno(fp)) != 0)
		rc = -1;
	if (fclose(fp) != 0)
		rc = -1;
	if (rc != 0) {
		unlink(tmp);
		return mrlg_error(cause, "%s: write error", path);
	}
	if (rename(tmp, path) != 0) {
		rc = errno;
		unlink(tmp);
		return mrlg_error(cause, "%s: %s", path, strerror(rc));
	}
	return 0;
}
