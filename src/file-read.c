/* file-read.c - the whole of a small regular file, read without blocking.
 *
 * The file is opened O_NONBLOCK and judged by fstat on the open descriptor,
 * so a FIFO put in its place between a look and the open cannot stall the
 * caller, and what is judged is what is read. */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"
#include "file-read.h"

int
mrlg_file_read(const char *path, size_t max, const char *what, char **text, size_t *len,
    char **cause)
{
	struct stat st;
	ssize_t got;
	size_t have = 0;
	int fd;

	*text = NULL;
	if ((fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)) < 0)
		return mrlg_error(cause, "%s: %s", path, strerror(errno));
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		close(fd);
		return mrlg_error(cause, "%s: not a regular file", path);
	}
	if ((unsigned long long)st.st_size > max) {
		close(fd);
		return mrlg_error(cause, "%s: %lld bytes is too large for %s (at most %zu)", path,
		    (long long)st.st_size, what, max);
	}
	if ((*text = malloc((size_t)st.st_size + 1)) == NULL) {
		close(fd);
		return mrlg_error(cause, "%s: out of memory", path);
	}
	/* A file that grows meanwhile is read up to its size at the look. */
	while (have < (size_t)st.st_size &&
	    (got = read(fd, *text + have, (size_t)st.st_size - have)) != 0) {
		if (got < 0 && errno == EINTR)
			continue;
		if (got < 0) {
			mrlg_error(cause, "%s: %s", path, strerror(errno));
			close(fd);
			free(*text);
			*text = NULL;
			return -1;
		}
		have += (size_t)got;
	}
	close(fd);
	(*text)[have] = '\0';
	*len = have;
	return 0;
}
