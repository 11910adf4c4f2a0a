/* Private: the generator's pseudo-random numbers. splitmix64 seeds xoshiro256** (Blackman &
 * Vigna, https://prng.di.unimi.it/); both are fixed algorithms, so a seed gives the same
 * stream on every platform. Each stream is a caller-owned struct: no global state, so
 * concurrent generators never share anything. */
#ifndef SW_OFFLINE_RNG_H
#define SW_OFFLINE_RNG_H

#include <math.h>
#include <stdint.h>

typedef struct sw__rng {
    uint64_t s[4];
} sw__rng;

/* One splitmix64 step: advances *state and returns a well-mixed 64-bit value. Also used to
 * hash several keys (seed, person, ...) into one stream seed. */
static inline uint64_t sw__splitmix64(uint64_t *state) {
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Mixes a key into a running hash (order-dependent), for deriving independent streams. */
static inline uint64_t sw__rng_mix(uint64_t hash, uint64_t key) {
    uint64_t st = hash ^ (key * 0xD1B54A32D192ED03ull);
    return sw__splitmix64(&st);
}

/* Seeds a stream; any seed (also 0) gives a valid, non-zero state. */
static inline void sw__rng_seed(sw__rng *rng, uint64_t seed) {
    uint64_t st = seed;
    for (int i = 0; i < 4; i++) rng->s[i] = sw__splitmix64(&st);
}

static inline uint64_t sw__rng_rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

/* xoshiro256**: the next 64 random bits. */
static inline uint64_t sw__rng_next(sw__rng *rng) {
    uint64_t *s = rng->s;
    uint64_t result = sw__rng_rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = sw__rng_rotl(s[3], 45);
    return result;
}

/* Uniform in [0, 1), 53 bits. */
static inline double sw__rng_unit(sw__rng *rng) {
    return (double)(sw__rng_next(rng) >> 11) * (1.0 / 9007199254740992.0);
}

/* Uniform in [lo, hi). */
static inline double sw__rng_range(sw__rng *rng, double lo, double hi) {
    return lo + (hi - lo) * sw__rng_unit(rng);
}

/* Standard normal, clipped to [-3, 3] so that no draw produces an absurd gait. Box-Muller
 * with one value per call: simple and stateless beyond the stream. */
static inline double sw__rng_normal(sw__rng *rng) {
    double u1 = sw__rng_unit(rng), u2 = sw__rng_unit(rng);
    double z = sqrt(-2.0 * log(1.0 - u1)) * cos(6.283185307179586 * u2);
    return z < -3.0 ? -3.0 : (z > 3.0 ? 3.0 : z);
}

#endif
