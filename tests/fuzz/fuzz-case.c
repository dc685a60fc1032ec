/* fuzz-case.c - the libFuzzer targets: every input through one entry of
 * harness.c, which aborts on a broken promise so that libFuzzer keeps the
 * input.  The entry is chosen at build time (tests/fuzz/local.mk):
 * FUZZ_ENTRY=fuzz_one (the whole flow, the default), fuzz_case_only (the
 * reader, --set and the round trip), fuzz_curves (the curve readers),
 * fuzz_dist (a survey's distribution parser) or fuzz_measure (the
 * measured-data CSV reader). */
#include <config.h>

#include <stdint.h>
#include <stdlib.h>

#include "harness.h"

#ifndef FUZZ_ENTRY
#define FUZZ_ENTRY fuzz_one
#endif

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

	FUZZ_ENTRY(data, size, &res);
	return 0;
}
