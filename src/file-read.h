/* file-read.h - the whole of a small regular file, read without blocking. */
#ifndef MRLG_FILE_READ_H
#define MRLG_FILE_READ_H

#include <stddef.h>

/* Read the regular file path, of at most max bytes, into *text (heap,
 * NUL-terminated, *len bytes).  A FIFO, a device or a directory is refused
 * without waiting, a larger file unread; what names the kind of file in the
 * message ("a case file").  Returns 0, or -1 with *cause and *text NULL. */
int mrlg_file_read(const char *path, size_t max, const char *what, char **text, size_t *len,
    char **cause);

#endif
