/* rng.h - a counter-based random generator: draw i of a stream depends only
 * on (key, i), so any subset of a survey's samples can be drawn anywhere, in
 * any order, on any number of threads or machines.
 *
 * The generator is SplitMix64 (Steele, Lea, Flood 2014; Vigna's
 * splitmix64.c): mrlg_rng_at(key, i) is exactly the (i+1)-th output of
 * SplitMix64 whose state starts at key, computed in O(1) without the i
 * outputs before it.  A stream's key is mrlg_rng_stream(seed, name): the
 * seed and the FNV-1a hash of a name (the varied key, "impact.Vsink") mixed
 * by SplitMix64's finaliser, so the draws of one varied key do not change
 * when other keys are added, removed or reordered. */
#ifndef MRLG_RNG_H
#define MRLG_RNG_H

#include <stdint.h>

/* SplitMix64's finaliser (the output function applied to a state). */
uint64_t mrlg_rng_mix(uint64_t z);

/* The key of the stream called name under seed. */
uint64_t mrlg_rng_stream(uint64_t seed, const char *name);

/* Draw i of the stream keyed key: SplitMix64 started at state key, output i. */
uint64_t mrlg_rng_at(uint64_t key, uint64_t i);

/* A 64-bit draw as a double in the open interval (0, 1): its top 52 bits,
 * centred in their cell (from 2^-53 to 1 - 2^-53, each exact), so never 0
 * or 1 (safe for an inverse normal CDF). */
double mrlg_rng_u01(uint64_t x);

#endif
