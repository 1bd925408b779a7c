#include "content_hash.h"

#include <string.h>

#define K1 0x9E3779B185EBCA87ull
#define K2 0xC2B2AE3D27D4EB4Full
#define K3 0x165667B19E3779F9ull
#define K4 0x85EBCA77C2B2AE63ull

static uint64_t rotl(uint64_t x, int r)
{
    return (x << r) | (x >> (64 - r));
}

static uint64_t fmix64(uint64_t k)
{
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ull;
    k ^= k >> 33;
    return k;
}

static void mix_word(bvi_hasher *h, uint64_t w)
{
    h->a = rotl(h->a ^ (w * K1), 31) * K2;
    h->b = rotl(h->b + (w * K3), 27) * K4 + 0x52dce729u;
}

void bvi_hasher_begin(bvi_hasher *hasher, uint64_t seed)
{
    hasher->a = seed ^ 0x243F6A8885A308D3ull;
    hasher->b = ~seed ^ 0x13198A2E03707344ull;
    hasher->length = 0;
    hasher->tail_size = 0;
}

void bvi_hasher_add(bvi_hasher *hasher, const void *bytes, size_t size)
{
    const uint8_t *p = bytes;
    hasher->length += size;
    while (hasher->tail_size > 0 && hasher->tail_size < 8 && size > 0) {
        hasher->tail[hasher->tail_size++] = *p++;
        size--;
    }
    if (hasher->tail_size == 8) {
        uint64_t w;
        memcpy(&w, hasher->tail, 8);
        mix_word(hasher, w);
        hasher->tail_size = 0;
    }
    for (; size >= 8; p += 8, size -= 8) {
        uint64_t w;
        memcpy(&w, p, 8);
        mix_word(hasher, w);
    }
    memcpy(hasher->tail, p, size);
    hasher->tail_size = (int)size;
}

bvi_hash128 bvi_hasher_end(const bvi_hasher *hasher)
{
    bvi_hasher h = *hasher;
    uint64_t w = 0;
    memcpy(&w, h.tail, (size_t)h.tail_size);
    mix_word(&h, w ^ ((uint64_t)h.tail_size << 56));
    uint64_t a = fmix64(h.a ^ h.length), b = fmix64(h.b ^ rotl(h.length, 17));
    bvi_hash128 out = {a ^ fmix64(b + K3), b ^ fmix64(a + K1)};
    return out;
}

bvi_hash128 bvi_hash128_of(const void *bytes, size_t size, uint64_t seed)
{
    bvi_hasher h;
    bvi_hasher_begin(&h, seed);
    bvi_hasher_add(&h, bytes, size);
    return bvi_hasher_end(&h);
}
