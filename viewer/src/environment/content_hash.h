/* Internal: a 128-bit hash of bytes for the environment cache's keys and checksums: two 64-bit
 * lanes, each over every word with its own multipliers and rotations, each finished with
 * MurmurHash3's fmix64. Not cryptographic: it tells files and corrupted entries apart, it does
 * not stand up to someone forging a collision. About 2 GB/s here. */
#ifndef BV_CONTENT_HASH_H
#define BV_CONTENT_HASH_H

#include <stddef.h>
#include <stdint.h>

typedef struct bvi_hash128 {
    uint64_t a, b;
} bvi_hash128;

typedef struct bvi_hasher {
    uint64_t a, b, length;
    uint8_t tail[8];
    int tail_size;
} bvi_hasher;

void bvi_hasher_begin(bvi_hasher *hasher, uint64_t seed);
void bvi_hasher_add(bvi_hasher *hasher, const void *bytes, size_t size);
bvi_hash128 bvi_hasher_end(const bvi_hasher *hasher);

bvi_hash128 bvi_hash128_of(const void *bytes, size_t size, uint64_t seed);

#endif
