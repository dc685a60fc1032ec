/* export.c - e: the review PDF of the case as edited, written by
 * mrlg-report (mrlg-tui draws no PDF itself).  The case goes to mrlg-report
 * on its standard input, named as the file it was read from (so that the
 * cover names it and its data files resolve as here), mrlg-report runs in
 * the background with its messages in a log, and the loop polls for its
 * end while the session goes on.  The case and the log are unnamed files
 * (O_TMPFILE, or a mkstemp name removed at once): there is no name to plant
 * a link at, and nothing to leave behind when the session ends on a
 * signal.  A session that ends so stops its export first (export_stop). */
#include <config.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "tui.h"

/* How long a session that ends waits for its export to stop after the
 * first signal, and after the second, s. */
#define EXPORT_STOP_WAIT 1.0
#define EXPORT_KILL_WAIT 5.0

/* The PDF's name: the case file's with .pdf, or mrlg-review.pdf. */
static void
output_name(const struct tui *t, char *out, size_t size)
{
	const char *dot;
	size_t len;

	if (t->path[0] == '\0') {
		snprintf(out, size, "mrlg-review.pdf");
		return;
	}
	dot = strrchr(t->path, '.');
	len = dot != NULL && strchr(dot, '/') == NULL ? (size_t)(dot - t->path) : strlen(t->path);
	snprintf(out, size, "%.*s.pdf", (int)len, t->path);
}

/* A new file of our own with no name, in $TMPDIR or /tmp; -1 and errno. */
static int
unnamed_file(void)
{
	const char *tmp = getenv("TMPDIR");
	const char *dir = tmp != NULL && tmp[0] == '/' ? tmp : "/tmp";
	char path[TUI_PATH_MAX];
	int fd;

#ifdef O_TMPFILE
	if ((fd = open(dir, O_TMPFILE | O_RDWR | O_CLOEXEC, 0600)) >= 0)
		return fd;
#endif
	if ((size_t)snprintf(path, sizeof path, "%s/mrlg-tui-XXXXXX", dir) >= sizeof path) {
		errno = ENAMETOOLONG;
		return -1;
	}
	if ((fd = mkostemp(path, O_CLOEXEC)) < 0)
		return -1;
	unlink(path);
	return fd;
}

/* The case as it would be saved, into the unnamed file fd, read back from
 * its start.  0, or -1 with errno. */
static int
write_case(const struct tui *t, int fd)
{
	int dup_fd = dup(fd), rc;
	FILE *fp = dup_fd >= 0 ? fdopen(dup_fd, "w") : NULL;

	if (fp == NULL) {
		if (dup_fd >= 0)
			close(dup_fd);
		return -1;
	}
	rc = tui_case_print(&t->c, fp, NULL);
	if (fclose(fp) != 0)
		rc = -1;
	if (rc == 0 && lseek(fd, 0, SEEK_SET) != 0)
		rc = -1;
	return rc;
}

int
export_start(struct tui *t)
{
	int case_fd = -1, log_fd = -1;
	pid_t pid;

	if (t->export_pid != 0) {
		tui_message(t, 0, "an export is running already");
		return TUI_REDRAW;
	}
	output_name(t, t->export_out, sizeof t->export_out);
	if ((case_fd = unnamed_file()) < 0 || (log_fd = unnamed_file()) < 0) {
		tui_message(t, 1, "export: cannot create a temporary file: %s", strerror(errno));
		goto fail;
	}
	if (write_case(t, case_fd) != 0) {
		tui_message(t, 1, "export: cannot write the case: %s",
		    errno ? strerror(errno) : "write error");
		goto fail;
	}
	if ((pid = fork()) < 0) {
		tui_message(t, 1, "export: %s", strerror(errno));
		goto fail;
	}
	if (pid == 0) {
		/* The child: the case on stdin, messages to the log, no terminal. */
		dup2(case_fd, STDIN_FILENO);
		dup2(log_fd, STDOUT_FILENO);
		dup2(log_fd, STDERR_FILENO);
		execlp(t->report_prog, t->report_prog, "--quiet", "-o", t->export_out,
		    "--stdin-name", t->c.file, "-", (char *)NULL);
		fprintf(stderr, "%s: %s\n", t->report_prog, strerror(errno));
		_exit(127);
	}
	close(case_fd);
	t->export_pid = (int)pid;
	t->export_log = log_fd;
	tui_message(t, 0, "exporting %s ...", t->export_out);
	return TUI_REDRAW;
fail:
	if (case_fd >= 0)
		close(case_fd);
	if (log_fd >= 0)
		close(log_fd);
	return TUI_REDRAW;
}

/* The last line of the log, for the status line. */
static void
last_line(int log_fd, char *out, size_t size)
{
	char line[TUI_LINE_MAX];
	int fd = dup(log_fd);
	FILE *fp = fd >= 0 && lseek(fd, 0, SEEK_SET) == 0 ? fdopen(fd, "r") : NULL;

	out[0] = '\0';
	if (fp == NULL) {
		if (fd >= 0)
			close(fd);
		return;
	}
	while (fgets(line, sizeof line, fp) != NULL)
		if (line[0] != '\n')
			snprintf(out, size, "%s", line);
	fclose(fp);
	out[strcspn(out, "\n")] = '\0';
}

int
export_poll(struct tui *t)
{
	char why[TUI_LINE_MAX];
	int status;
	pid_t got = waitpid((pid_t)t->export_pid, &status, WNOHANG);

	if (got == 0 || (got < 0 && errno == EINTR))
		return 0;
	t->export_pid = 0;
	if (got > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
		tui_message(t, 0, "exported %s", t->export_out);
	} else {
		last_line(t->export_log, why, sizeof why);
		tui_message(t, 1, "export failed: %s", why[0] ? why : "mrlg-report did not finish");
	}
	close(t->export_log);
	return TUI_REDRAW;
}

/* Wait up to s seconds for the export to end; 1 if it has. */
static int
export_wait(struct tui *t, double s)
{
	const struct timespec tick = { 0, 20000000 };
	double waited;

	for (waited = 0.0; waited < s; waited += 0.02) {
		if (waitpid((pid_t)t->export_pid, NULL, WNOHANG) != 0)
			return 1;
		nanosleep(&tick, NULL);
	}
	return 0;
}

int
export_stop(struct tui *t)
{
	if (t->export_pid == 0)
		return 0;
	/* mrlg-report stops at its next output on the first signal and at
	 * once on the second, its temporary files removed either way. */
	kill((pid_t)t->export_pid, SIGHUP);
	if (!export_wait(t, EXPORT_STOP_WAIT)) {
		kill((pid_t)t->export_pid, SIGHUP);
		if (!export_wait(t, EXPORT_KILL_WAIT)) {
			kill((pid_t)t->export_pid, SIGKILL);
			waitpid((pid_t)t->export_pid, NULL, 0);
		}
	}
	t->export_pid = 0;
	close(t->export_log);
	return 1;
}
