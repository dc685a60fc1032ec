/* fuzz-case.c - the libFuzzer target: every input through harness.c, which
 * aborts on a broken promise so that libFuzzer keeps the input. */
#include <config.h>

#include <stdint.h>
#include <stdlib.h>

#include "harness.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void
cleanup(void)
{
	fuzz_cleanup();
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fuzz_abort_on_fault = 1;
	if (fuzz_init() != 0)
		abort();
	atexit(cleanup);
	return 0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct fuzz_result res;

	fuzz_one(data, size, &res);
	return 0;
}
