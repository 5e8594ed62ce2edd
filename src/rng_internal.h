/* The library's pseudorandom stream: xoshiro256** seeded by splitmix64 (Blackman and
 * Vigna, "Scrambled linear pseudorandom number generators", ACM TOMS 47(4), 2021).
 * The state is the caller's (no global state). */
#ifndef GFST_RNG_INTERNAL_H
#define GFST_RNG_INTERNAL_H

#include <stdint.h>

static inline uint64_t gfst_rng_rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

/* The four state words from a seed (splitmix64). */
static inline void gfst_rng_seed(uint64_t s[4], uint64_t seed)
{
    for (int i = 0; i < 4; i++) {
        seed += 0x9e3779b97f4a7c15ULL;
        uint64_t r = seed;
        r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
        r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
        s[i] = r ^ (r >> 31);
    }
}

static inline uint64_t gfst_rng_next(uint64_t s[4])
{
    uint64_t r = gfst_rng_rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = gfst_rng_rotl(s[3], 45);
    return r;
}

#endif
