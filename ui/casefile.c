/* casefile.c - saving a case through the engine's atomic output, so that a
 * crash or a full disk never leaves half a case file. */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "atomic.h"
#include "error.h"
#include "tui.h"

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
	if (header != NULL)
		fputs(header, fp);
	rc = mrlg_case_write(c, fp, NULL);
	if (fflush(fp) != 0 || ferror(fp))
		rc = -1;
	if (fclose(fp) != 0)
		rc = -1;
	if (rc != 0) {
		mrlg_atomic_abort(&a);
		return mrlg_error(cause, "%s: write error", path);
	}
	return mrlg_atomic_commit(&a, cause);
}
