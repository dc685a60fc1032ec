/* rng.c - SplitMix64 as a counter-based generator (see rng.h). */
#include <config.h>

#include "rng.h"

#define GOLDEN 0x9e3779b97f4a7c15u	/* SplitMix64's increment, 2^64 / φ */

uint64_t
mrlg_rng_mix(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

uint64_t
mrlg_rng_stream(uint64_t seed, const char *name)
{
	uint64_t h = 0xcbf29ce484222325u;	/* FNV-1a 64 offset basis */

	for (; *name != '\0'; name++)
		h = (h ^ (unsigned char)*name) * 0x100000001b3u;
	return mrlg_rng_mix(mrlg_rng_mix(seed + GOLDEN) ^ h);
}

uint64_t
mrlg_rng_at(uint64_t key, uint64_t i)
{
	/* The state after i + 1 increments; unsigned arithmetic wraps mod 2^64. */
	return mrlg_rng_mix(key + (i + 1) * GOLDEN);
}

double
mrlg_rng_u01(uint64_t x)
{
	return ((double)(x >> 12) + 0.5) * 0x1p-52;
}
