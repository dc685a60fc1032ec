/* replay.c - make check's replay of the fuzz corpus: every file of
 * tests/fuzz/corpus/ and tests/fuzz/crashes/ through the whole-flow harness,
 * and of tests/fuzz/corpus-curves/, corpus-dist/ and corpus-measure/ through
 * the curve readers', the distribution parser's and the measured-data
 * reader's harnesses, one TAP line each, saying whether the case was accepted and the design flow
 * ran, or the first message.  A crash fails the test by itself; a broken
 * promise (NaN, a refusal without a message...) is a "not ok". */
#include <config.h>

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "harness.h"

#define REPLAY_MAX_BYTES (16 << 20)

static int
only_files(const struct dirent *e)
{
	return e->d_name[0] != '.';
}

static int
read_all(const char *path, uint8_t **data, size_t *size)
{
	struct stat st;
	FILE *fp;

	if ((fp = fopen(path, "rb")) == NULL)
		return -1;
	if (fstat(fileno(fp), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > REPLAY_MAX_BYTES) {
		fclose(fp);
		errno = EINVAL;
		return -1;
	}
	/* One byte more than the file, so that malloc(0) is never asked. */
	if ((*data = malloc((size_t)st.st_size + 1)) == NULL) {
		fclose(fp);
		return -1;
	}
	*size = fread(*data, 1, (size_t)st.st_size, fp);
	fclose(fp);
	return 0;
}

/* A message on one TAP line: no line ends, control bytes or '#'. */
static void
tap_safe(char *s)
{
	for (; *s != '\0'; s++)
		if ((unsigned char)*s < 0x20 || *s == 0x7f || *s == '#')
			*s = '?';
}

/* Replay every file of one directory through run; returns how many there were. */
static int
replay_dir(const char *top, const char *sub,
    void (*run)(const uint8_t *, size_t, struct fuzz_result *))
{
	struct dirent **names;
	struct fuzz_result res;
	char dir[4096], path[8192];
	uint8_t *data;
	size_t size;
	int n, i;

	snprintf(dir, sizeof dir, "%s/tests/fuzz/%s", top, sub);
	if ((n = scandir(dir, &names, only_files, alphasort)) < 0) {
		check_report(0, "%s: %s", dir, strerror(errno));
		return 0;
	}
	for (i = 0; i < n; i++) {
		snprintf(path, sizeof path, "%s/%s", dir, names[i]->d_name);
		if (read_all(path, &data, &size) != 0) {
			check_report(0, "%s/%s: cannot read: %s", sub, names[i]->d_name,
			    strerror(errno));
		} else {
			run(data, size, &res);
			tap_safe(res.what);
			if (res.faults)
				check_report(0, "%s/%s: %s", sub, names[i]->d_name, res.what);
			else if (res.ran)
				check_report(1, "%s/%s: ran, all results finite", sub,
				    names[i]->d_name);
			else
				check_report(1, "%s/%s: %s: %s", sub, names[i]->d_name,
				    res.accepted ? "accepted, flow refused" : "refused", res.what);
			free(data);
		}
		free(names[i]);
	}
	free(names);
	return n;
}

int
main(void)
{
	const char *top = getenv("top_srcdir");
	int n;

	if (top == NULL || *top == '\0')
		top = ".";
	if (fuzz_init() != 0)
		return 99;
	n = replay_dir(top, "corpus", fuzz_one);
	n += replay_dir(top, "crashes", fuzz_one);
	n += replay_dir(top, "corpus-curves", fuzz_curves);
	n += replay_dir(top, "corpus-dist", fuzz_dist);
	n += replay_dir(top, "corpus-measure", fuzz_measure);
	check_true(n > 0, "the corpus is not empty");
	fuzz_cleanup();
	return check_done();
}
