/* BC5 (RGTC2) encoding: each channel is a BC4 block of two 8-bit endpoints and sixteen 3-bit codes.
 *
 * Palettes, per the Khronos Data Format Specification 1.3, "RGTC Compressed Texture Image Formats",
 * BC4 unsigned (table "Block decoding for BC4"), with RED_0 = e0 / 255 and RED_1 = e1 / 255:
 *   e0 >  e1 (8-value mode): code 0 = e0, 1 = e1, code i in 2..7 = ((8 - i) e0 + (i - 1) e1) / 7;
 *   e0 <= e1 (6-value mode): code 0 = e0, 1 = e1, code i in 2..5 = ((6 - i) e0 + (i - 1) e1) / 5,
 *                            code 6 = 0.0, code 7 = 1.0.
 * Entries are exact fractions, not rounded to 8 bits. To measure error in integers, the encoder
 * works on values scaled by the mode's denominator (7 or 5), where every palette entry is an
 * integer: lo + k (hi - lo) / N becomes N lo + k d with d = hi - lo, k = 0..N. Squared errors of
 * the two modes are compared at the common scale 35 (x 25 for the 8-value mode, x 49 for the
 * 6-value mode).
 *
 * The encoder searches the 8-value mode first: the 25 pairs within 2 of min/max (where most optima
 * lie), refined (least squares with the assignments fixed, then a descent over neighbouring
 * pairs), against the "stretched" pairs whose palette spans the values with fewer than 7 steps
 * (evenly spaced values, as in gradients, then fall on its entries), refined alike. The 6-value
 * mode is searched alike only when its explicit 0 or 255 could pay. Errors are exact integers, 16
 * values at once in SSE2 registers where there are any. */
#include "bc5.h"

#include "parallel.h"

#include <stdbool.h>
#include <string.h>

#if defined(__SSE2__) && !defined(BV_BC5_SCALAR)
#include <emmintrin.h>
#define BC5_SSE2 1
#endif

#define LEVELS_8 7 /* the 8-value mode's palette spans 7 steps */
#define LEVELS_6 5 /* the 6-value mode's interpolated part spans 5 steps */
#define SCALE_8_TO_35 25u
#define SCALE_6_TO_35 49u

/* ---- the error of one endpoint pair ------------------------------------------------------------- */

/* The block's values scaled by each mode's denominator, prepared once per block; 16 bits suffice
 * for every intermediate of the error (|x| <= 7 * 255, 2|x| <= 3570, thresholds <= 13 * 255). */
typedef struct scaled_values {
    int16_t by7[16];
    int16_t by5[16];
    int16_t to_max5[16]; /* 5 * (255 - value): the distance to the 6-value mode's 1.0 */
} scaled_values;

static void scale_values(const uint8_t values[16], scaled_values *s)
{
    for (int i = 0; i < 16; i++) {
        s->by7[i] = (int16_t)(LEVELS_8 * values[i]);
        s->by5[i] = (int16_t)(LEVELS_6 * values[i]);
        s->to_max5[i] = (int16_t)(LEVELS_6 * (255 - values[i]));
    }
}

/* The nearest of the steps 0..levels of d to the scaled offset x (value minus lo, both scaled):
 * the number of midpoints (2j - 1) d / 2, j = 1..levels, that x lies above. Offsets outside the
 * range count none or all of them, so no clamping is needed; a value on a midpoint takes the lower
 * step, as near as the upper. The SIMD error functions count the same way. */
static inline int32_t nearest_step(int32_t x, int32_t d, int32_t levels)
{
    int32_t k = 0;
    for (int32_t j = 1; j <= levels; j++) {
        k += 2 * x > (2 * j - 1) * d;
    }
    return k;
}

#ifdef BC5_SSE2

static inline uint32_t horizontal_sum(__m128i sum)
{
    sum = _mm_add_epi32(sum, _mm_shuffle_epi32(sum, 0x4E));
    sum = _mm_add_epi32(sum, _mm_shuffle_epi32(sum, 0xB1));
    return (uint32_t)_mm_cvtsi128_si32(sum);
}

/* The midpoints (2j + 1) d, j = 0..6, each in every lane. */
typedef struct midpoints {
    __m128i m[LEVELS_8];
} midpoints;

static inline midpoints midpoints_of(int32_t d, int levels)
{
    midpoints p;
    __m128i one = _mm_set1_epi16((int16_t)d), two = _mm_add_epi16(one, one), four = _mm_add_epi16(two, two);
    p.m[0] = one;
    p.m[1] = _mm_add_epi16(one, two);
    p.m[2] = _mm_add_epi16(one, four);
    p.m[3] = _mm_add_epi16(p.m[1], four);
    p.m[4] = _mm_add_epi16(p.m[2], four);
    if (levels == LEVELS_8) {
        p.m[5] = _mm_add_epi16(p.m[3], four);
        p.m[6] = _mm_add_epi16(p.m[4], four);
    }
    return p;
}

/* Steps 0..levels of d nearest to the scaled offsets x (see nearest_step): a true compare is -1. */
static inline __m128i steps_of(__m128i x, const midpoints *p, int levels)
{
    __m128i twice = _mm_add_epi16(x, x);
    __m128i k = _mm_sub_epi16(_mm_setzero_si128(), _mm_cmpgt_epi16(twice, p->m[0]));
    k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[1]));
    k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[2]));
    k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[3]));
    k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[4]));
    if (levels == LEVELS_8) {
        k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[5]));
        k = _mm_sub_epi16(k, _mm_cmpgt_epi16(twice, p->m[6]));
    }
    return k;
}

/* 8-value mode with e1 = lo < e0 = hi: squared error at scale 7, 8 values a register; with
 * `steps`, the nearest steps too. */
static inline uint32_t error_8_steps(const scaled_values *s, int32_t lo, int32_t hi, int16_t *steps)
{
    __m128i base = _mm_set1_epi16((int16_t)(LEVELS_8 * lo)), d = _mm_set1_epi16((int16_t)(hi - lo));
    midpoints p = midpoints_of(hi - lo, LEVELS_8);
    __m128i x0 = _mm_sub_epi16(_mm_loadu_si128((const __m128i *)&s->by7[0]), base);
    __m128i x1 = _mm_sub_epi16(_mm_loadu_si128((const __m128i *)&s->by7[8]), base);
    __m128i k0 = steps_of(x0, &p, LEVELS_8), k1 = steps_of(x1, &p, LEVELS_8);
    __m128i e0 = _mm_sub_epi16(x0, _mm_mullo_epi16(k0, d)), e1 = _mm_sub_epi16(x1, _mm_mullo_epi16(k1, d));
    if (steps) {
        _mm_storeu_si128((__m128i *)&steps[0], k0);
        _mm_storeu_si128((__m128i *)&steps[8], k1);
    }
    return horizontal_sum(_mm_add_epi32(_mm_madd_epi16(e0, e0), _mm_madd_epi16(e1, e1)));
}

static uint32_t error_8(const scaled_values *s, int32_t lo, int32_t hi) { return error_8_steps(s, lo, hi, NULL); }

/* 6-value mode with e0 = lo <= e1 = hi: squared error at scale 5, 0 and 255 in the palette. */
static inline __m128i error_6_half(const scaled_values *s, int half, __m128i base, __m128i d, const midpoints *p)
{
    __m128i v = _mm_loadu_si128((const __m128i *)&s->by5[half]);
    __m128i x = _mm_sub_epi16(v, base);
    __m128i e = _mm_sub_epi16(x, _mm_mullo_epi16(steps_of(x, p, LEVELS_6), d));
    e = _mm_max_epi16(e, _mm_sub_epi16(_mm_setzero_si128(), e));
    e = _mm_min_epi16(e, _mm_min_epi16(v, _mm_loadu_si128((const __m128i *)&s->to_max5[half])));
    return _mm_madd_epi16(e, e);
}

static uint32_t error_6(const scaled_values *s, int32_t lo, int32_t hi)
{
    __m128i base = _mm_set1_epi16((int16_t)(LEVELS_6 * lo)), d = _mm_set1_epi16((int16_t)(hi - lo));
    midpoints p = midpoints_of(hi - lo, LEVELS_6);
    return horizontal_sum(_mm_add_epi32(error_6_half(s, 0, base, d, &p), error_6_half(s, 8, base, d, &p)));
}

#else

static uint32_t error_8_steps(const scaled_values *s, int32_t lo, int32_t hi, int16_t *steps)
{
    int32_t d = hi - lo, base = LEVELS_8 * lo;
    uint32_t total = 0;
    for (int i = 0; i < 16; i++) {
        int32_t x = s->by7[i] - base, k = nearest_step(x, d, LEVELS_8), e = x - k * d;
        total += (uint32_t)(e * e);
        if (steps) {
            steps[i] = (int16_t)k;
        }
    }
    return total;
}

static uint32_t error_8(const scaled_values *s, int32_t lo, int32_t hi) { return error_8_steps(s, lo, hi, NULL); }

static uint32_t error_6(const scaled_values *s, int32_t lo, int32_t hi)
{
    int32_t d = hi - lo, base = LEVELS_6 * lo;
    uint32_t total = 0;
    for (int i = 0; i < 16; i++) {
        int32_t x = s->by5[i] - base;
        int32_t e = x - nearest_step(x, d, LEVELS_6) * d;
        e = e < 0 ? -e : e;
        e = e < s->by5[i] ? e : s->by5[i];
        e = e < s->to_max5[i] ? e : s->to_max5[i];
        total += (uint32_t)(e * e);
    }
    return total;
}

#endif

/* ---- writing a block ---------------------------------------------------------------------------- */

typedef enum bc4_mode { MODE_8, MODE_6 } bc4_mode;

/* An endpoint pair of one mode, lo <= hi, and its squared error at scale 35. */
typedef struct bc4_fit {
    bc4_mode mode;
    int32_t lo, hi;
    uint32_t error;
} bc4_fit;

static void pack_block(uint8_t e0, uint8_t e1, const uint8_t codes[16], uint8_t out[8])
{
    uint64_t bits = 0;
    for (int i = 0; i < 16; i++) {
        bits |= (uint64_t)codes[i] << (3 * i);
    }
    out[0] = e0;
    out[1] = e1;
    for (int b = 0; b < 6; b++) {
        out[2 + b] = (uint8_t)(bits >> (8 * b));
    }
}

/* The nearest steps of the 8-value mode, as error_8 chooses them. */
static void steps_8(const scaled_values *s, int32_t lo, int32_t hi, int16_t steps[16])
{
    error_8_steps(s, lo, hi, steps);
}

/* In the 6-value mode, the nearest entry of each value as error_6 chooses it: a step 0..5 from
 * lo, or -1 for the explicit 0, -2 for the explicit 255. */
static void steps_6(const scaled_values *s, int32_t lo, int32_t hi, int16_t steps[16])
{
    int32_t d = hi - lo, base = LEVELS_6 * lo;
    for (int i = 0; i < 16; i++) {
        int32_t x = s->by5[i] - base, k = nearest_step(x, d, LEVELS_6), e = x - k * d;
        e = e < 0 ? -e : e;
        steps[i] = (int16_t)(e <= s->by5[i] && e <= s->to_max5[i] ? k : s->by5[i] <= s->to_max5[i] ? -1 : -2);
    }
}

static void write_fit(const scaled_values *s, const bc4_fit *fit, uint8_t out[8])
{
    int16_t steps[16];
    uint8_t codes[16];
    if (fit->mode == MODE_8) {
        /* e0 = hi, e1 = lo: step k from lo is code 1 at k = 0, code 0 at k = 7, else code 8 - k. */
        static const uint8_t code_of_step[8] = {1, 7, 6, 5, 4, 3, 2, 0};
        steps_8(s, fit->lo, fit->hi, steps);
        for (int i = 0; i < 16; i++) {
            codes[i] = code_of_step[steps[i]];
        }
        pack_block((uint8_t)fit->hi, (uint8_t)fit->lo, codes, out);
        return;
    }
    /* e0 = lo, e1 = hi: step k is code 0 at k = 0, code 1 at k = 5, else code k + 1; the explicit
     * 0 is code 6 and 255 code 7. */
    static const uint8_t code_of_entry[8] = {7, 6, 0, 2, 3, 4, 5, 1}; /* indexed by step + 2 */
    steps_6(s, fit->lo, fit->hi, steps);
    for (int i = 0; i < 16; i++) {
        codes[i] = code_of_entry[steps[i] + 2];
    }
    pack_block((uint8_t)fit->lo, (uint8_t)fit->hi, codes, out);
}

/* ---- the search --------------------------------------------------------------------------------- */

static inline int32_t clamp_255(int32_t v) { return v < 0 ? 0 : v > 255 ? 255 : v; }

/* Scale-35 error of a pair; UINT32_MAX for a pair the mode cannot encode (the 8-value mode needs
 * e0 > e1, so lo < hi). */
static inline uint32_t fit_error(const scaled_values *s, bc4_mode mode, int32_t lo, int32_t hi)
{
    if (lo < 0 || hi > 255 || lo > hi || (mode == MODE_8 && lo == hi)) {
        return UINT32_MAX;
    }
    return mode == MODE_8 ? error_8(s, lo, hi) * SCALE_8_TO_35 : error_6(s, lo, hi) * SCALE_6_TO_35;
}

static bool try_pair(const scaled_values *s, bc4_fit *best, int32_t lo, int32_t hi)
{
    uint32_t e = fit_error(s, best->mode, lo, hi);
    if (e < best->error) {
        best->lo = lo, best->hi = hi, best->error = e;
        return true;
    }
    return false;
}

/* With each value's nearest step fixed, the real endpoints of least squared error, rounded: the
 * normal equations of sum (V - (N - k) lo - k hi)^2 over the values V scaled by N; false when all
 * values share one step. Values that the 6-value mode's 0 or 255 takes are left out. */
static bool least_squares(const scaled_values *s, const bc4_fit *fit, int32_t *lo, int32_t *hi)
{
    int16_t steps[16];
    const int16_t *scaled = fit->mode == MODE_8 ? s->by7 : s->by5;
    int64_t levels = fit->mode == MODE_8 ? LEVELS_8 : LEVELS_6;
    if (fit->mode == MODE_8) {
        steps_8(s, fit->lo, fit->hi, steps);
    } else {
        steps_6(s, fit->lo, fit->hi, steps);
    }
    int64_t n = 0, sum_k = 0, sum_kk = 0, sum_v = 0, sum_kv = 0;
    for (int i = 0; i < 16; i++) {
        if (steps[i] >= 0) {
            n++, sum_k += steps[i], sum_kk += steps[i] * steps[i];
            sum_v += scaled[i], sum_kv += steps[i] * scaled[i];
        }
    }
    /* With a = N - k: saa = n N^2 - 2 N sum_k + sum_kk, sab = N sum_k - sum_kk, sbb = sum_kk. */
    int64_t saa = n * levels * levels - 2 * levels * sum_k + sum_kk, sab = levels * sum_k - sum_kk, sbb = sum_kk;
    int64_t sav = levels * sum_v - sum_kv, sbv = sum_kv;
    int64_t det = saa * sbb - sab * sab;
    if (det <= 0) {
        return false;
    }
    double l = (double)(sav * sbb - sbv * sab) / (double)det;
    double h = (double)(sbv * saa - sav * sab) / (double)det;
    *lo = clamp_255((int32_t)(l + (l < 0 ? -0.5 : 0.5)));
    *hi = clamp_255((int32_t)(h + (h < 0 ? -0.5 : 0.5)));
    return true;
}

#define LEAST_SQUARES_ROUNDS 2
#define DESCENT_STEPS 2

/* Least squares rounds from the best pair while they improve, then a descent to the best of the
 * eight neighbouring pairs while one is better. */
static void refine(const scaled_values *s, bc4_fit *best)
{
    for (int round = 0; round < LEAST_SQUARES_ROUNDS && best->error > 0; round++) {
        int32_t lo, hi;
        if (!least_squares(s, best, &lo, &hi) || (lo == best->lo && hi == best->hi) || !try_pair(s, best, lo, hi)) {
            break;
        }
    }
    for (int step = 0; step < DESCENT_STEPS && best->error > 0; step++) {
        int32_t lo = best->lo, hi = best->hi;
        bool moved = false;
        for (int dl = -1; dl <= 1; dl++) {
            for (int dh = -1; dh <= 1; dh++) {
                if (dl || dh) {
                    moved |= try_pair(s, best, lo + dl, hi + dh);
                }
            }
        }
        if (!moved) {
            break;
        }
    }
}

static void min_max(const uint8_t values[16], int32_t *lo, int32_t *hi)
{
    int32_t l = values[0], h = values[0];
    for (int i = 1; i < 16; i++) {
        l = values[i] < l ? values[i] : l;
        h = values[i] > h ? values[i] : h;
    }
    *lo = l, *hi = h;
}

/* Pairs for values in [lo, hi] that fill only `used` of a mode's `levels` steps: the palette
 * stretched beyond them so that evenly spaced values (gradients) can fall on its entries. */
static void try_stretched(const scaled_values *s, bc4_fit *best, int32_t lo, int32_t hi, int32_t levels)
{
    int32_t range = hi - lo;
    for (int32_t used = levels - 1; used >= 2 && best->error > 0; used--) {
        int32_t span = (levels * range + used / 2) / used;
        if (span > 255) {
            break;
        }
        /* From lo, the min on an entry; where that passes 255, down from hi, the max on one. */
        int32_t l = lo + span <= 255 ? lo : hi - span >= 0 ? hi - span : 0;
        try_pair(s, best, l, l + span);
    }
}

#define WINDOW 2 /* the pairs within 2 of min/max hold most optima (of 8-value blocks) */

/* The 8-value mode: the best of the pairs around min/max, refined, against the best of the
 * stretched pairs, refined. */
static bc4_fit search_8(const scaled_values *s, int32_t lo, int32_t hi)
{
    bc4_fit best = {MODE_8, lo, hi, fit_error(s, MODE_8, lo, hi)};
    if (best.error == 0) {
        return best;
    }
    if (hi - lo <= LEVELS_8) {
        /* At most 8 consecutive integers: a palette of unit steps holds them all. */
        int32_t l = lo + LEVELS_8 <= 255 ? lo : 255 - LEVELS_8;
        return (bc4_fit){MODE_8, l, l + LEVELS_8, 0};
    }
    for (int dl = -WINDOW; dl <= WINDOW; dl++) {
        for (int dh = -WINDOW; dh <= WINDOW; dh++) {
            if (dl || dh) {
                try_pair(s, &best, lo + dl, hi + dh);
            }
        }
    }
    refine(s, &best);
    bc4_fit stretched = {MODE_8, lo, hi, UINT32_MAX};
    try_stretched(s, &stretched, lo, hi, LEVELS_8);
    if (best.error > 0 && stretched.error < UINT32_MAX) {
        refine(s, &stretched);
    }
    return stretched.error < best.error ? stretched : best;
}

#define OUTLIERS_TRIED 3 /* values at either end left to 0 and 255 */

static void sort_values(const uint8_t values[16], uint8_t sorted[16])
{
    for (int i = 0; i < 16; i++) {
        int j = i;
        for (; j > 0 && sorted[j - 1] > values[i]; j--) {
            sorted[j] = sorted[j - 1];
        }
        sorted[j] = values[i];
    }
}

/* The 6-value mode: the interpolated range over the values less up to 3 at either end (those the
 * explicit 0 and 255 may take), and the stretched pairs of the whole range; the best refined. */
static bc4_fit search_6(const uint8_t values[16], const scaled_values *s)
{
    uint8_t sorted[16];
    sort_values(values, sorted);
    bc4_fit best = {MODE_6, sorted[0], sorted[15], fit_error(s, MODE_6, sorted[0], sorted[15])};
    try_stretched(s, &best, sorted[0], sorted[15], LEVELS_6);
    for (int low = 0; low <= OUTLIERS_TRIED; low++) {
        for (int high = 0; high <= OUTLIERS_TRIED; high++) {
            try_pair(s, &best, sorted[low], sorted[15 - high]);
        }
    }
    refine(s, &best);
    return best;
}

/* The 6-value mode can beat the 8-value one only through its explicit 0 or 255 (a 6-value
 * palette that uses neither is, but for rounding, part of an 8-value one): a value v given 0 costs
 * (35 v)^2 at scale 35. */
static bool explicit_ends_may_help(int32_t lo, int32_t hi, uint32_t error)
{
    uint64_t to_zero = (uint64_t)(35 * lo) * (uint64_t)(35 * lo);
    uint64_t to_max = (uint64_t)(35 * (255 - hi)) * (uint64_t)(35 * (255 - hi));
    return to_zero < error || to_max < error;
}

static bool only_extremes(const uint8_t values[16])
{
    for (int i = 0; i < 16; i++) {
        if (values[i] != 0 && values[i] != 255) {
            return false;
        }
    }
    return true;
}

void bvi_bc4_encode_block(const uint8_t values[16], uint8_t out[8])
{
    int32_t lo, hi;
    min_max(values, &lo, &hi);
    if (lo == hi) {
        /* A constant block is exact in the 6-value mode with both endpoints on the value. */
        static const uint8_t zero_codes[16] = {0};
        pack_block((uint8_t)lo, (uint8_t)lo, zero_codes, out);
        return;
    }
    if (only_extremes(values)) {
        /* Only 0 and 255: the 6-value mode's explicit entries, codes 6 and 7 (e0 = 0 <= e1 = 255). */
        uint8_t codes[16];
        for (int i = 0; i < 16; i++) {
            codes[i] = values[i] ? 7 : 6;
        }
        pack_block(0, 255, codes, out);
        return;
    }
    scaled_values s;
    scale_values(values, &s);
    bc4_fit best = search_8(&s, lo, hi);
    if (best.error > 0 && explicit_ends_may_help(lo, hi, best.error)) {
        bc4_fit six = search_6(values, &s);
        best = six.error < best.error ? six : best;
    }
    write_fit(&s, &best, out);
}

void bvi_bc4_encode_block_minmax(const uint8_t values[16], uint8_t out[8])
{
    int32_t lo, hi;
    min_max(values, &lo, &hi);
    scaled_values s;
    scale_values(values, &s);
    /* Like stb_dxt, e0 = max and e1 = min; a constant block then falls into the 6-value mode,
     * where code 0 (e0) is exact. */
    bc4_fit fit = {lo == hi ? MODE_6 : MODE_8, lo, hi, 0};
    write_fit(&s, &fit, out);
}

void bvi_bc4_encode_block_exhaustive(const uint8_t values[16], uint8_t out[8])
{
    scaled_values s;
    scale_values(values, &s);
    bc4_fit best = {MODE_8, 0, 0, UINT32_MAX};
    for (int32_t e0 = 0; e0 < 256 && best.error > 0; e0++) {
        for (int32_t e1 = 0; e1 < 256; e1++) {
            bool eight = e0 > e1;
            bc4_mode mode = eight ? MODE_8 : MODE_6;
            int32_t l = eight ? e1 : e0, h = eight ? e0 : e1;
            uint32_t e = fit_error(&s, mode, l, h);
            if (e < best.error) {
                best = (bc4_fit){mode, l, h, e};
            }
        }
    }
    write_fit(&s, &best, out);
}

/* ---- decoding ----------------------------------------------------------------------------------- */

void bvi_bc4_decode_block(const uint8_t block[8], float out[16])
{
    uint32_t e0 = block[0], e1 = block[1];
    /* Entries as the exact fractions of the table, then rounded once to float. */
    float palette[8];
    palette[0] = (float)(e0 / 255.0);
    palette[1] = (float)(e1 / 255.0);
    if (e0 > e1) {
        for (uint32_t i = 2; i < 8; i++) {
            palette[i] = (float)(((8 - i) * e0 + (i - 1) * e1) / (7.0 * 255.0));
        }
    } else {
        for (uint32_t i = 2; i < 6; i++) {
            palette[i] = (float)(((6 - i) * e0 + (i - 1) * e1) / (5.0 * 255.0));
        }
        palette[6] = 0.0f;
        palette[7] = 1.0f;
    }
    uint64_t bits = 0;
    for (int b = 0; b < 6; b++) {
        bits |= (uint64_t)block[2 + b] << (8 * b);
    }
    for (int i = 0; i < 16; i++) {
        out[i] = palette[(bits >> (3 * i)) & 7];
    }
}

/* ---- images ------------------------------------------------------------------------------------- */

typedef struct image_job {
    const uint8_t *pixels;
    uint32_t width, height, channels, blocks_across;
    uint8_t *blocks;
} image_job;

/* The two channels of the block at (bx, by), edges replicating the last row and column. */
static void gather_block(const image_job *job, uint32_t bx, uint32_t by, uint8_t red[16], uint8_t green[16])
{
    uint32_t green_channel = job->channels > 1 ? 1 : 0;
    for (uint32_t y = 0; y < 4; y++) {
        uint32_t sy = by * 4 + y < job->height ? by * 4 + y : job->height - 1;
        const uint8_t *row = job->pixels + (size_t)sy * job->width * job->channels;
        for (uint32_t x = 0; x < 4; x++) {
            uint32_t sx = bx * 4 + x < job->width ? bx * 4 + x : job->width - 1;
            const uint8_t *texel = row + (size_t)sx * job->channels;
            red[4 * y + x] = texel[0];
            green[4 * y + x] = texel[green_channel];
        }
    }
}

static void encode_blocks(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const image_job *job = user;
    for (uint32_t b = begin; b < end; b++) {
        uint8_t red[16], green[16];
        gather_block(job, b % job->blocks_across, b / job->blocks_across, red, green);
        bvi_bc4_encode_block(red, job->blocks + (size_t)b * 16);
        bvi_bc4_encode_block(green, job->blocks + (size_t)b * 16 + 8);
    }
}

void bvi_bc5_encode_image(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels,
                          uint8_t *blocks, int threads)
{
    if (width == 0 || height == 0 || channels == 0) {
        return;
    }
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    image_job job = {pixels, width, height, channels, across, blocks};
    bvi_parallel_for(across * down, threads, encode_blocks, &job);
}

void bvi_bc5_decode_image(const uint8_t *blocks, uint32_t width, uint32_t height, float *rg)
{
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    for (uint32_t by = 0; by < down; by++) {
        for (uint32_t bx = 0; bx < across; bx++) {
            const uint8_t *block = blocks + ((size_t)by * across + bx) * 16;
            float red[16], green[16];
            bvi_bc4_decode_block(block, red);
            bvi_bc4_decode_block(block + 8, green);
            for (uint32_t y = 0; y < 4 && by * 4 + y < height; y++) {
                for (uint32_t x = 0; x < 4 && bx * 4 + x < width; x++) {
                    float *texel = rg + ((size_t)(by * 4 + y) * width + bx * 4 + x) * 2;
                    texel[0] = red[4 * y + x];
                    texel[1] = green[4 * y + x];
                }
            }
        }
    }
}
