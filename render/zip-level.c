/* zip-level.c - zlib's deflateInit2_ with the level of zip_level_set (see
 * zip-level.h): every other argument, and the stream, are zlib's. */
#include <config.h>

#include <dlfcn.h>
#include <zlib.h>

#include "zip-level.h"

typedef int (*deflate_init2_fn)(z_streamp, int, int, int, int, int, const char *, int);

static int zip_level = Z_DEFAULT_COMPRESSION;

void
zip_level_set(int level)
{
	zip_level = level >= Z_NO_COMPRESSION && level <= Z_BEST_COMPRESSION ? level :
	    Z_DEFAULT_COMPRESSION;
}

int
deflateInit2_(z_streamp strm, int level, int method, int window_bits, int mem_level,
    int strategy, const char *version, int stream_size)
{
	static deflate_init2_fn next;

	if (next == NULL && (next = (deflate_init2_fn)dlsym(RTLD_NEXT, "deflateInit2_")) == NULL)
		return Z_VERSION_ERROR;
	if (zip_level != Z_DEFAULT_COMPRESSION)
		level = zip_level;
	return next(strm, level, method, window_bits, mem_level, strategy, version, stream_size);
}
