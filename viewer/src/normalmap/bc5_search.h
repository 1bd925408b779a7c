/* Internal to bc5.c and bc5_avx2.c: the BC4 endpoint search, compiled once per instruction set
 * (plain C, SSE2, AVX2). Every decision rests on exact integer errors, so that every build chooses
 * the same endpoints and codes for every block, bit for bit (formats.bc5_paths_match).
 *
 * Palettes, per the Khronos Data Format Specification 1.3, "RGTC Compressed Texture Image Formats",
 * BC4 unsigned (table "Block decoding for BC4"), with RED_0 = e0 / 255 and RED_1 = e1 / 255:
 *   e0 >  e1 (8-value mode): code 0 = e0, 1 = e1, code i in 2..7 = ((8 - i) e0 + (i - 1) e1) / 7;
 *   e0 <= e1 (6-value mode): code 0 = e0, 1 = e1, code i in 2..5 = ((6 - i) e0 + (i - 1) e1) / 5,
 *                            code 6 = 0.0, code 7 = 1.0.
 * Entries are exact fractions, not rounded to 8 bits. To measure error in integers, the search
 * works on values scaled by the mode's denominator N (7 or 5), where every palette entry is an
 * integer: lo + k (hi - lo) / N becomes N lo + k d with d = hi - lo, k = 0..N ("step" k). Squared
 * errors of the two modes are compared at the common scale 35 (x 25 for the 8-value mode, x 49
 * for the 6-value mode).
 *
 * The search, on the block's values sorted (the error does not depend on their order):
 * - Seeds, assignments of a step to every value: those of palettes, min/max and min/max less one
 *   or two values at either end (outliers), each value on its nearest step (each of those pairs
 *   measured as it is); and those of a uniform quantizer of [min, max] into u = 3..6 steps, whose
 *   palette, stretched beyond the values, can put evenly spaced values (gradients, clusters) on
 *   its entries. The seed of least real least-squares error is kept.
 * - For values spanning 20 or more, a local search over that assignment: twice, the best of a set
 *   of moves (a run of equal values, or all values from one on, one step up or down), judged by
 *   the real least-squares error of the new assignment.
 * - For a fixed assignment, the squared error is a quadratic in (lo, d), minimised exactly over
 *   the integers in closed form: for each d next to the real optimum, the nearest integer lo, for
 *   every shift of the assignment along the palette (values on steps 2..5 instead of 0..3: the
 *   same real palette, other integer endpoints, so entries that fall between integers). That
 *   pair is measured.
 * - The best pair measured, moved to the best of its eight neighbours if one is better.
 * The 6-value mode is searched alike (uniform seeds, no local search) for values of at most 6
 * distinct levels, and with its explicit 0 and 255 taking outliers where they could pay. Errors
 * are exact integers, 16 values at once in SIMD registers. */
#ifndef BV_BC5_SEARCH_H
#define BV_BC5_SEARCH_H

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#if defined(__AVX2__) && !defined(BV_BC5_SCALAR)
#include <immintrin.h>
#define BC5_AVX2 1
#define BC5_SIMD 1
#elif defined(__SSE2__) && !defined(BV_BC5_SCALAR)
#include <emmintrin.h>
#define BC5_SSE2 1
#define BC5_SIMD 1
#endif

#define LEVELS_8 7 /* the 8-value mode's palette spans 7 steps */
#define LEVELS_6 5 /* the 6-value mode's interpolated part spans 5 steps */
#define SCALE_8_TO_35 25u
#define SCALE_6_TO_35 49u

typedef enum bc4_mode { MODE_8, MODE_6 } bc4_mode;

/* An endpoint pair of one mode, lo <= hi, and its squared error at scale 35. */
typedef struct bc4_fit {
    bc4_mode mode;
    int32_t lo, hi;
    uint32_t error;
} bc4_fit;

/* 16 values and their multiples, prepared once per block; 16 bits suffice for every intermediate
 * of the error (|x| <= 7 * 255, 2|x| <= 3570, thresholds <= 13 * 255). */
typedef struct scaled_values {
    int16_t value[16];
    int16_t by7[16];
    int16_t by5[16];
    int16_t to_max5[16]; /* 5 * (255 - value): the distance to the 6-value mode's 1.0 */
} scaled_values;

/* The sums of a fixed assignment of steps k to the values V (scaled by the mode's N), over the
 * values on interpolated entries (n of them; in the 6-value mode, the others take 0 or 255 at the
 * squared error `fixed`); kmin and kmax the lowest and highest step used. */
typedef struct moments {
    int32_t n, sk, skk, sv, skv, kmin, kmax;
    int64_t svv, fixed;
} moments;

static void scale_values(const uint8_t values[16], scaled_values *s)
{
#if defined(BC5_AVX2)
    __m256i v = _mm256_cvtepu8_epi16(_mm_loadu_si128((const __m128i *)values));
    _mm256_storeu_si256((__m256i *)s->value, v);
    _mm256_storeu_si256((__m256i *)s->by7, _mm256_mullo_epi16(v, _mm256_set1_epi16(LEVELS_8)));
    _mm256_storeu_si256((__m256i *)s->by5, _mm256_mullo_epi16(v, _mm256_set1_epi16(LEVELS_6)));
    _mm256_storeu_si256((__m256i *)s->to_max5,
                        _mm256_mullo_epi16(_mm256_sub_epi16(_mm256_set1_epi16(255), v), _mm256_set1_epi16(LEVELS_6)));
#elif defined(BC5_SSE2)
    __m128i bytes = _mm_loadu_si128((const __m128i *)values), zero = _mm_setzero_si128();
    __m128i halves[2] = {_mm_unpacklo_epi8(bytes, zero), _mm_unpackhi_epi8(bytes, zero)};
    for (int h = 0; h < 2; h++) {
        __m128i v = halves[h];
        _mm_storeu_si128((__m128i *)&s->value[8 * h], v);
        _mm_storeu_si128((__m128i *)&s->by7[8 * h], _mm_mullo_epi16(v, _mm_set1_epi16(LEVELS_8)));
        _mm_storeu_si128((__m128i *)&s->by5[8 * h], _mm_mullo_epi16(v, _mm_set1_epi16(LEVELS_6)));
        _mm_storeu_si128((__m128i *)&s->to_max5[8 * h],
                         _mm_mullo_epi16(_mm_sub_epi16(_mm_set1_epi16(255), v), _mm_set1_epi16(LEVELS_6)));
    }
#else
    for (int i = 0; i < 16; i++) {
        s->value[i] = values[i];
        s->by7[i] = (int16_t)(LEVELS_8 * values[i]);
        s->by5[i] = (int16_t)(LEVELS_6 * values[i]);
        s->to_max5[i] = (int16_t)(LEVELS_6 * (255 - values[i]));
    }
#endif
}

/* The nearest of the steps 0..levels of d to the scaled offset x (value minus lo, both scaled):
 * the number of midpoints (2j - 1) d / 2, j = 1..levels, that x lies above. Offsets outside the
 * range count none or all of them, so no clamping is needed; a value on a midpoint takes the lower
 * step, as near as the upper. The SIMD functions count the same way. */
static inline int32_t nearest_step(int32_t x, int32_t d, int32_t levels)
{
    int32_t k = 0;
    for (int32_t j = 1; j <= levels; j++) {
        k += 2 * x > (2 * j - 1) * d;
    }
    return k;
}

/* In the 6-value mode, whether a value at distance e (scale 5) from its nearest interpolated entry
 * takes that entry (ties do), else -1 for the explicit 0 or -2 for 255 (0 on a tie). */
static inline int32_t entry_6(int32_t k, int32_t e, int32_t to_zero, int32_t to_max)
{
    return e <= to_zero && e <= to_max ? k : to_zero <= to_max ? -1 : -2;
}

/* ---- exact errors and assignments, 16 values at once ---------------------------------------------- */

/* The eight neighbouring pairs of a pair (lo, hi), as offsets of lo and hi. */
static const int8_t NEIGHBOURS[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {-1, -1}, {1, 1}, {-1, 1}, {1, -1}};

#ifdef BC5_SIMD

/* A vector of 16 int16 lanes and one of 8 int32 lanes: one AVX2 register, or two SSE2 ones. */
#ifdef BC5_AVX2
typedef __m256i vec16;
typedef __m256i vec32;
static inline vec16 v_load(const int16_t *p) { return _mm256_loadu_si256((const __m256i *)p); }
static inline void v_store(int16_t *p, vec16 a) { _mm256_storeu_si256((__m256i *)p, a); }
static inline vec16 v_set1(int32_t x) { return _mm256_set1_epi16((int16_t)x); }
static inline vec16 v_zero(void) { return _mm256_setzero_si256(); }
static inline vec16 v_add(vec16 a, vec16 b) { return _mm256_add_epi16(a, b); }
static inline vec16 v_sub(vec16 a, vec16 b) { return _mm256_sub_epi16(a, b); }
static inline vec16 v_mul(vec16 a, vec16 b) { return _mm256_mullo_epi16(a, b); }
static inline vec16 v_gt(vec16 a, vec16 b) { return _mm256_cmpgt_epi16(a, b); }
static inline vec16 v_and(vec16 a, vec16 b) { return _mm256_and_si256(a, b); }
static inline vec16 v_andnot(vec16 a, vec16 b) { return _mm256_andnot_si256(a, b); }
static inline vec16 v_or(vec16 a, vec16 b) { return _mm256_or_si256(a, b); }
static inline vec16 v_min(vec16 a, vec16 b) { return _mm256_min_epi16(a, b); }
static inline vec16 v_abs(vec16 a) { return _mm256_abs_epi16(a); }
static inline vec32 v_madd(vec16 a, vec16 b) { return _mm256_madd_epi16(a, b); }
/* The sums of the lanes of a, b, c and d. */
static inline void v_sum4(vec32 a, vec32 b, vec32 c, vec32 d, int32_t out[4])
{
    __m256i t = _mm256_hadd_epi32(_mm256_hadd_epi32(a, b), _mm256_hadd_epi32(c, d));
    __m128i u = _mm_add_epi32(_mm256_castsi256_si128(t), _mm256_extracti128_si256(t, 1));
    _mm_storeu_si128((__m128i *)out, u);
}
static inline int32_t v_sum(vec32 a)
{
    __m128i u = _mm_add_epi32(_mm256_castsi256_si128(a), _mm256_extracti128_si256(a, 1));
    u = _mm_add_epi32(u, _mm_shuffle_epi32(u, 0x4E));
    u = _mm_add_epi32(u, _mm_shuffle_epi32(u, 0xB1));
    return _mm_cvtsi128_si32(u);
}
#else
typedef struct vec16 {
    __m128i a, b;
} vec16;
typedef vec16 vec32;
static inline vec16 v_load(const int16_t *p)
{
    return (vec16){_mm_loadu_si128((const __m128i *)p), _mm_loadu_si128((const __m128i *)(p + 8))};
}
static inline void v_store(int16_t *p, vec16 x)
{
    _mm_storeu_si128((__m128i *)p, x.a);
    _mm_storeu_si128((__m128i *)(p + 8), x.b);
}
static inline vec16 v_set1(int32_t x)
{
    __m128i v = _mm_set1_epi16((int16_t)x);
    return (vec16){v, v};
}
static inline vec16 v_zero(void) { return (vec16){_mm_setzero_si128(), _mm_setzero_si128()}; }
static inline vec16 v_add(vec16 x, vec16 y) { return (vec16){_mm_add_epi16(x.a, y.a), _mm_add_epi16(x.b, y.b)}; }
static inline vec16 v_sub(vec16 x, vec16 y) { return (vec16){_mm_sub_epi16(x.a, y.a), _mm_sub_epi16(x.b, y.b)}; }
static inline vec16 v_mul(vec16 x, vec16 y) { return (vec16){_mm_mullo_epi16(x.a, y.a), _mm_mullo_epi16(x.b, y.b)}; }
static inline vec16 v_gt(vec16 x, vec16 y) { return (vec16){_mm_cmpgt_epi16(x.a, y.a), _mm_cmpgt_epi16(x.b, y.b)}; }
static inline vec16 v_and(vec16 x, vec16 y) { return (vec16){_mm_and_si128(x.a, y.a), _mm_and_si128(x.b, y.b)}; }
static inline vec16 v_andnot(vec16 x, vec16 y)
{
    return (vec16){_mm_andnot_si128(x.a, y.a), _mm_andnot_si128(x.b, y.b)};
}
static inline vec16 v_or(vec16 x, vec16 y) { return (vec16){_mm_or_si128(x.a, y.a), _mm_or_si128(x.b, y.b)}; }
static inline vec16 v_min(vec16 x, vec16 y) { return (vec16){_mm_min_epi16(x.a, y.a), _mm_min_epi16(x.b, y.b)}; }
static inline vec16 v_abs(vec16 x)
{
    __m128i z = _mm_setzero_si128();
    return (vec16){_mm_max_epi16(x.a, _mm_sub_epi16(z, x.a)), _mm_max_epi16(x.b, _mm_sub_epi16(z, x.b))};
}
static inline vec32 v_madd(vec16 x, vec16 y) { return (vec32){_mm_madd_epi16(x.a, y.a), _mm_madd_epi16(x.b, y.b)}; }
/* Transposes four vectors of 4 lanes into lane sums (SSE2 has no horizontal add). */
static inline void v_sum4(vec32 a, vec32 b, vec32 c, vec32 d, int32_t out[4])
{
    __m128i p = _mm_add_epi32(a.a, a.b), q = _mm_add_epi32(b.a, b.b);
    __m128i r = _mm_add_epi32(c.a, c.b), s = _mm_add_epi32(d.a, d.b);
    __m128i pq = _mm_add_epi32(_mm_unpacklo_epi32(p, q), _mm_unpackhi_epi32(p, q)); /* p0+p2 q0+q2 p1+p3 q1+q3 */
    __m128i rs = _mm_add_epi32(_mm_unpacklo_epi32(r, s), _mm_unpackhi_epi32(r, s));
    __m128i u = _mm_add_epi32(_mm_unpacklo_epi64(pq, rs), _mm_unpackhi_epi64(pq, rs));
    _mm_storeu_si128((__m128i *)out, u);
}
static inline int32_t v_sum(vec32 x)
{
    __m128i u = _mm_add_epi32(x.a, x.b);
    u = _mm_add_epi32(u, _mm_shuffle_epi32(u, 0x4E));
    u = _mm_add_epi32(u, _mm_shuffle_epi32(u, 0xB1));
    return _mm_cvtsi128_si32(u);
}
#endif

/* Steps 0..levels of d nearest to the scaled offsets x (see nearest_step): the count of the
 * midpoints (2j + 1) d, j < levels, below 2x (a true compare is -1), written out. */
static inline vec16 steps_of(vec16 x, vec16 d, int levels)
{
    vec16 twice = v_add(x, x), d2 = v_add(d, d), d4 = v_add(d2, d2);
    vec16 m1 = v_add(d, d2), m2 = v_add(d, d4), m3 = v_add(m1, d4), m4 = v_add(m2, d4);
    vec16 k = v_add(v_add(v_gt(twice, d), v_gt(twice, m1)), v_add(v_gt(twice, m2), v_gt(twice, m3)));
    k = v_add(k, v_gt(twice, m4));
    if (levels == LEVELS_8) {
        k = v_add(k, v_add(v_gt(twice, v_add(m3, d4)), v_gt(twice, v_add(m4, d4))));
    }
    return v_sub(v_zero(), k);
}

/* 8-value mode with e1 = lo < e0 = hi: the squared error at scale 7. */
static uint32_t error_8(const scaled_values *s, int32_t lo, int32_t hi)
{
    vec16 d = v_set1(hi - lo), x = v_sub(v_load(s->by7), v_set1(LEVELS_8 * lo));
    vec16 e = v_sub(x, v_mul(steps_of(x, d, LEVELS_8), d));
    return (uint32_t)v_sum(v_madd(e, e));
}

/* The errors (scale 7) of the eight neighbouring pairs of (lo, hi), in the order of
 * NEIGHBOURS, sharing their offsets and their sums (pairs out of range measured all the same). */
static void neighbour_errors_8(const scaled_values *s, int32_t lo, int32_t hi, uint32_t out[8])
{
    vec16 v = v_load(s->by7), x[3];
    for (int i = 0; i < 3; i++) {
        x[i] = v_sub(v, v_set1(LEVELS_8 * (lo + i - 1)));
    }
    vec32 sq[8];
    for (int i = 0; i < 8; i++) {
        vec16 d = v_set1(hi + NEIGHBOURS[i][1] - lo - NEIGHBOURS[i][0]), xi = x[NEIGHBOURS[i][0] + 1];
        vec16 e = v_sub(xi, v_mul(steps_of(xi, d, LEVELS_8), d));
        sq[i] = v_madd(e, e);
    }
    v_sum4(sq[0], sq[1], sq[2], sq[3], (int32_t *)out);
    v_sum4(sq[4], sq[5], sq[6], sq[7], (int32_t *)out + 4);
}

/* The error (scale 7) and, of each value's nearest step, the moments and the steps themselves. */
static uint32_t assign_8(const scaled_values *s, int32_t lo, int32_t hi, moments *m, int16_t steps[16])
{
    vec16 d = v_set1(hi - lo), v = v_load(s->by7), x = v_sub(v, v_set1(LEVELS_8 * lo));
    vec16 k = steps_of(x, d, LEVELS_8);
    vec16 e = v_sub(x, v_mul(k, d));
    int32_t sums[4];
    v_sum4(v_madd(e, e), v_madd(k, k), v_madd(k, v), v_madd(k, v_set1(1)), sums);
    v_store(steps, k);
    m->skk = sums[1], m->skv = sums[2], m->sk = sums[3];
    m->kmin = steps[0], m->kmax = steps[15]; /* the values are sorted, their steps too */
    return (uint32_t)sums[0];
}

/* The uniform quantizer of [lo, lo + range] into u steps (u <= 7): the moments of its steps with
 * the values V. */
static void assign_uniform(const scaled_values *s, const int16_t *scaled, int32_t lo, int32_t range, int32_t u,
                           moments *m, int16_t steps[16])
{
    vec16 v = v_load(scaled), x = v_mul(v_sub(v_load(s->value), v_set1(lo)), v_set1(u));
    vec16 k = steps_of(x, v_set1(range), LEVELS_8); /* x <= u range: at most u midpoints below */
    v_store(steps, k);
    int32_t sums[4];
    v_sum4(v_madd(k, k), v_madd(k, v), v_madd(k, v_set1(1)), v_madd(k, k), sums);
    m->skk = sums[0], m->skv = sums[1], m->sk = sums[2];
    m->kmin = 0, m->kmax = u;
}

/* The per-value error of the 6-value mode with e0 = lo <= e1 = hi (scale 5), the interpolated
 * steps, and which values take an interpolated entry (all bits set). */
static inline vec16 entries_6(const scaled_values *s, int32_t lo, int32_t hi, vec16 *k_out, vec16 *inner)
{
    vec16 d = v_set1(hi - lo), v = v_load(s->by5), x = v_sub(v, v_set1(LEVELS_6 * lo));
    vec16 k = steps_of(x, d, LEVELS_6);
    vec16 e = v_abs(v_sub(x, v_mul(k, d)));
    vec16 to_zero = v, to_max = v_load(s->to_max5);
    *k_out = k;
    *inner = v_andnot(v_or(v_gt(e, to_zero), v_gt(e, to_max)), v_set1(-1));
    return v_min(e, v_min(to_zero, to_max));
}

static uint32_t error_6(const scaled_values *s, int32_t lo, int32_t hi)
{
    vec16 k, inner, e = entries_6(s, lo, hi, &k, &inner);
    return (uint32_t)v_sum(v_madd(e, e));
}

static uint32_t assign_6(const scaled_values *s, int32_t lo, int32_t hi, moments *m, int16_t steps[16])
{
    vec16 k, inner, e = entries_6(s, lo, hi, &k, &inner);
    vec16 v = v_and(v_load(s->by5), inner), ki = v_and(k, inner), one = v_and(v_set1(1), inner);
    vec16 outer = v_andnot(inner, e);
    int32_t sums[4], more[4];
    v_sum4(v_madd(e, e), v_madd(ki, ki), v_madd(ki, v), v_madd(ki, one), sums);
    v_sum4(v_madd(one, one), v_madd(v, one), v_madd(v, v), v_madd(outer, outer), more);
    /* Steps as entry_6 gives them: -1 for the explicit 0, -2 for 255. */
    vec16 zero_nearer = v_gt(v_load(s->to_max5), v_sub(v_load(s->by5), v_set1(1))); /* to_zero <= to_max */
    vec16 explicit_entry = v_sub(v_and(zero_nearer, v_set1(1)), v_set1(2));
    v_store(steps, v_or(ki, v_andnot(inner, explicit_entry)));
    m->skk = sums[1], m->skv = sums[2], m->sk = sums[3];
    m->n = more[0], m->sv = more[1], m->svv = more[2], m->fixed = more[3];
    return (uint32_t)sums[0];
}

#else

static uint32_t error_8(const scaled_values *s, int32_t lo, int32_t hi)
{
    int32_t d = hi - lo, base = LEVELS_8 * lo;
    uint32_t total = 0;
    for (int i = 0; i < 16; i++) {
        int32_t x = s->by7[i] - base, e = x - nearest_step(x, d, LEVELS_8) * d;
        total += (uint32_t)(e * e);
    }
    return total;
}

static void neighbour_errors_8(const scaled_values *s, int32_t lo, int32_t hi, uint32_t out[8])
{
    for (int i = 0; i < 8; i++) {
        out[i] = error_8(s, lo + NEIGHBOURS[i][0], hi + NEIGHBOURS[i][1]);
    }
}

static uint32_t assign_8(const scaled_values *s, int32_t lo, int32_t hi, moments *m, int16_t steps[16])
{
    int32_t d = hi - lo, base = LEVELS_8 * lo;
    uint32_t total = 0;
    m->sk = m->skk = m->skv = 0;
    for (int i = 0; i < 16; i++) {
        int32_t x = s->by7[i] - base, k = nearest_step(x, d, LEVELS_8), e = x - k * d;
        total += (uint32_t)(e * e);
        m->sk += k, m->skk += k * k, m->skv += k * s->by7[i];
        steps[i] = (int16_t)k;
    }
    m->kmin = steps[0], m->kmax = steps[15];
    return total;
}

static void assign_uniform(const scaled_values *s, const int16_t *scaled, int32_t lo, int32_t range, int32_t u,
                           moments *m, int16_t steps[16])
{
    m->sk = m->skk = m->skv = 0;
    for (int i = 0; i < 16; i++) {
        int32_t k = nearest_step(u * (s->value[i] - lo), range, LEVELS_8);
        m->sk += k, m->skk += k * k, m->skv += k * scaled[i];
        steps[i] = (int16_t)k;
    }
    m->kmin = 0, m->kmax = u;
}

static uint32_t assign_6(const scaled_values *s, int32_t lo, int32_t hi, moments *m, int16_t steps[16])
{
    int32_t d = hi - lo, base = LEVELS_6 * lo;
    uint32_t total = 0;
    *m = (moments){0};
    for (int i = 0; i < 16; i++) {
        int32_t v = s->by5[i], x = v - base, k = nearest_step(x, d, LEVELS_6), e = x - k * d;
        e = e < 0 ? -e : e;
        int32_t entry = entry_6(k, e, v, s->to_max5[i]);
        if (entry >= 0) {
            m->n++, m->sk += k, m->skk += k * k, m->sv += v, m->skv += k * v, m->svv += v * v;
        } else {
            e = entry == -1 ? v : s->to_max5[i];
            m->fixed += e * e;
        }
        total += (uint32_t)(e * e);
        steps[i] = (int16_t)entry;
    }
    return total;
}

static uint32_t error_6(const scaled_values *s, int32_t lo, int32_t hi)
{
    moments m;
    int16_t steps[16];
    return assign_6(s, lo, hi, &m, steps);
}

#endif

/* ---- the closed-form fit of an assignment --------------------------------------------------------- */

/* floor(a / b) for b > 0. */
static inline int32_t floor_div(int32_t a, int32_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/* With the steps k of the assignment fixed, the integer pair of least squared error
 * E(lo, d) = sum (V - N lo - k d)^2 over the n assigned values, d >= min_d, 0 <= lo <= lo + d <= 255,
 * and every shift o of the steps that keeps them in 0..N. Returns n E (+ n fixed, the error of
 * values on the explicit 0 and 255), or INT64_MAX where all values share one step.
 *
 * For a fixed d, E is a parabola in lo with its vertex at lo* = (sv - (sk + n o) d) / (N n), so
 * with r = N n lo - N n lo*, n E = A(d) + r^2, where A(d) = n sum (V - k d)^2 - (sv - sk d)^2
 * = alpha - 2 beta d + det d^2 does not depend on the shift (the fit is translation invariant):
 * only the rounding of lo does. The best d for A is next to the real optimum d* = beta / det, with
 * beta = n skv - sk sv, det = n skk - sk^2, alpha = n (svv + fixed) - sv^2. Magnitudes: n <= 16,
 * k <= 7, V <= 1785, so every sum but svv, alpha and A fits 32 bits. Inlined with constant n and
 * N for the 8-value mode. */
static inline int64_t fit_pair(const moments *m, int32_t n, int32_t levels, int32_t min_d, int64_t alpha,
                               int32_t *lo_out, int32_t *hi_out)
{
    int32_t det = n * m->skk - m->sk * m->sk;
    if (n == 0 || det <= 0) {
        return INT64_MAX;
    }
    int32_t beta = n * m->skv - m->sk * m->sv;
    int32_t d_star = floor_div(beta, det);
    int32_t first = d_star < min_d ? min_d : d_star > 255 ? 255 : d_star;
    int32_t last = d_star + 1 < min_d ? min_d : d_star + 1 > 255 ? 255 : d_star + 1;
    int64_t best = INT64_MAX;
    int32_t best_pair = 0, unit = levels * n, twice_unit = 2 * unit, shifts = levels - m->kmax + m->kmin;
    for (int32_t d = first; d <= last; d++) {
        int64_t a = alpha + (int64_t)d * (det * d - 2 * beta);
        /* N n lo* at the lowest shift o = -kmin, then n d less per shift; lo is its rounding, kept
         * as a quotient and remainder of 2 N n lo* + N n by 2 N n. */
        int32_t per_shift = n * d, target = m->sv - m->sk * d + m->kmin * per_shift;
        int32_t twice = 2 * target + unit;
        int32_t q = floor_div(twice, twice_unit), rem = twice - q * twice_unit;
        int32_t q_step = 2 * per_shift / twice_unit, rem_step = 2 * per_shift - q_step * twice_unit;
        for (int32_t o = 0; o <= shifts; o++) {
            int32_t lo = q < 0 ? 0 : q > 255 - d ? 255 - d : q;
            int32_t r = unit * lo - target;
            int64_t e = a + (int64_t)r * r;
            bool better = e < best;
            best = better ? e : best;
            best_pair = better ? lo | (lo + d) << 8 : best_pair;
            target -= per_shift;
            q -= q_step, rem -= rem_step;
            int32_t borrow = rem < 0;
            rem += borrow * twice_unit, q -= borrow;
        }
    }
    *lo_out = best_pair & 255, *hi_out = best_pair >> 8;
    return best;
}

/* ---- the search ----------------------------------------------------------------------------------- */

#define GROUP_ROUNDS 2      /* moves of the local search over assignments */
#define MOVES_FROM_RANGE 20 /* the local search for values spanning 20 or more (below, it gains little) */
#define DISTINCT_FOR_6 6 /* the 6-value mode without its 0 and 255 is searched for at most 6 distinct values */

/* A block's search state: its values sorted, and their sums. */
typedef struct search {
    scaled_values s;
    uint8_t sorted[16];
    int32_t sv7, sv5;      /* sums of by7 and by5 */
    int64_t svv7, svv5;    /* sums of their squares */
    int64_t alpha_8;       /* 16 svv7 - sv7^2 (see fit_pair) */
    int32_t tail_v[17];    /* sums of by7 from each index to the end */
    int8_t bounds[16];     /* the indices i where sorted[i] > sorted[i - 1] */
    int bound_count;
} search;

/* Assignments of all 16 values are compared by their real least-squares error, which (the values
 * fixed) is a constant less c^2 / (16 t), with c = 16 skv - sk sv and t = 16 skk - sk^2: the larger
 * c^2 / t the better; c <= 0 (a palette the wrong way round) or t = 0 (one step) are of no use.
 * c^2 <= 1.1e13 and t <= 12544, so the cross products fit 64 bits. */
static inline bool spread_better(int64_t c2, int32_t t, int64_t best_c2, int32_t best_t)
{
    return c2 * best_t > best_c2 * t;
}

/* The best assignment among the seeds so far (its c^2 and t; c2 = 0: none). */
typedef struct seed {
    int64_t c2;
    int32_t t;
    moments m;
    int16_t steps[16];
} seed;

static inline void seed_offer(seed *best, int32_t sv, const moments *m, const int16_t steps[16])
{
    int32_t t = 16 * m->skk - m->sk * m->sk, c = 16 * m->skv - m->sk * sv;
    int64_t c2 = (int64_t)c * c;
    if (c > 0 && t > 0 && spread_better(c2, t, best->c2, best->t)) {
        best->c2 = c2, best->t = t, best->m = *m;
        memcpy(best->steps, steps, sizeof best->steps);
    }
}

/* The local search over assignments of the 8-value mode, from the steps k of the sorted values
 * (moments m), in place. Each round makes the best of these moves, judged by the real error: for
 * each bound i (sorted[i] > sorted[i - 1]), the values from i on one step up (where the steps span
 * less than 7); and where the step changes at i, the values from i on one step down, the run of
 * equal values below i one step up, or the run from i one step down. A move of cnt values with
 * sum V and steps summing to K, by dir = +-1, changes c by dir (16 V - cnt sv) and t by
 * dir (32 K - 2 sk cnt) + cnt (16 - cnt). */
static void move_steps(const search *b, int16_t k[16], moments *m)
{
    int32_t sk = m->sk, skk = m->skk, skv = m->skv, sv = b->sv7;
    for (int round = 0; round < GROUP_ROUNDS; round++) {
        int32_t tail_k[17];
        tail_k[16] = 0;
        for (int i = 15; i >= 0; i--) {
            tail_k[i] = tail_k[i + 1] + k[i];
        }
        int32_t t = 16 * skk - sk * sk, c = 16 * skv - sk * sv;
        int64_t best_c2 = c > 0 && t > 0 ? (int64_t)c * c : 0;
        int32_t best_t = t > 0 ? t : 1, best_move = -1; /* first | last << 4 | (dir + 1) << 8 */
#define BC5_TRY(f_, l_, dir_)                                                                              \
    do {                                                                                                   \
        int32_t k_ = tail_k[f_] - tail_k[(l_) + 1], cnt_ = (l_) - (f_) + 1;                                \
        int32_t t_ = t + (dir_) * (32 * k_ - 2 * sk * cnt_) + cnt_ * (16 - cnt_);                          \
        int32_t c_ = c + (dir_) * (16 * (b->tail_v[f_] - b->tail_v[(l_) + 1]) - cnt_ * sv);                \
        int64_t c2_ = (int64_t)c_ * c_;                                                                    \
        if ((c_ > 0) & (t_ > 0) & spread_better(c2_, t_, best_c2, best_t)) {                               \
            best_c2 = c2_, best_t = t_, best_move = (f_) | (l_) << 4 | ((dir_) + 1) << 8;                  \
        }                                                                                                  \
    } while (0)
        /* The bounds where the step changes, with the bounds either side (compacted without
         * branches: the step's changes follow the data). */
        int8_t at[16], below[16], above[16];
        int changes = 0;
        for (int j = 0; j < b->bound_count; j++) {
            int i = b->bounds[j];
            at[changes] = (int8_t)i;
            below[changes] = (int8_t)(j > 0 ? b->bounds[j - 1] : 0);
            above[changes] = (int8_t)(j + 1 < b->bound_count ? b->bounds[j + 1] : 16);
            changes += k[i] > k[i - 1];
        }
        if (k[15] - k[0] < LEVELS_8) {
            for (int j = 0; j < b->bound_count; j++) {
                BC5_TRY(b->bounds[j], 15, 1);
            }
        }
        for (int j = 0; j < changes; j++) {
            int i = at[j];
            BC5_TRY(i, 15, -1);
            BC5_TRY(below[j], i - 1, 1);
            BC5_TRY(i, above[j] - 1, -1);
        }
#undef BC5_TRY
        if (best_move < 0) {
            break;
        }
        int f = best_move & 15, l = best_move >> 4 & 15, dir = (best_move >> 8) - 1;
        int32_t cnt = l - f + 1;
        sk += dir * cnt, skk += dir * 2 * (tail_k[f] - tail_k[l + 1]) + cnt;
        skv += dir * (b->tail_v[f] - b->tail_v[l + 1]);
        for (int i = f; i <= l; i++) {
            k[i] = (int16_t)(k[i] + dir);
        }
    }
    m->sk = sk, m->skk = skk, m->skv = skv, m->kmin = k[0], m->kmax = k[15];
}

/* The best of the eight neighbouring pairs where one is better (the first of equals). */
static void descend(const search *b, bc4_fit *best)
{
    if (best->error == 0) {
        return;
    }
    int32_t lo = best->lo, hi = best->hi;
    if (best->mode == MODE_8) {
        uint32_t errors[8], best_error = best->error;
        neighbour_errors_8(&b->s, lo, hi, errors);
        /* The pairs out of range: lo - 1 below 0, hi + 1 above 255, or lo and hi meeting. */
        bool low = lo > 0, high = hi < 255, apart = hi - lo > 1, far = hi - lo > 2;
        bool valid[8] = {low, apart, apart, high, low, high, low && high, far};
        int pick = -1;
        for (int i = 0; i < 8; i++) {
            uint32_t e = errors[i] * SCALE_8_TO_35;
            bool better = valid[i] & (e < best_error);
            best_error = better ? e : best_error;
            pick = better ? i : pick;
        }
        if (pick >= 0) {
            best->lo = lo + NEIGHBOURS[pick][0], best->hi = hi + NEIGHBOURS[pick][1], best->error = best_error;
        }
        return;
    }
    for (int i = 0; i < 8; i++) {
        int32_t l = lo + NEIGHBOURS[i][0], h = hi + NEIGHBOURS[i][1];
        if (l >= 0 && h <= 255 && l <= h) {
            uint32_t e = error_6(&b->s, l, h) * SCALE_6_TO_35;
            if (e < best->error) {
                best->lo = l, best->hi = h, best->error = e;
            }
        }
    }
}

/* The 8-value mode, for values spanning more than 7: the seeds, the best of them by real error
 * moved and fitted, the best pair found descended. */
static bc4_fit search_8(const search *b)
{
    const uint8_t *v = b->sorted;
    seed best_seed = {.c2 = 0, .t = 1};
    moments m = {.n = 16, .sv = b->sv7, .svv = b->svv7};
    int16_t steps[16];
    /* Min/max on steps 0 and u of stretched palettes, coarse lattices first: of assignments of
     * equal real error the first is kept, and the wider palette has the finer integer endpoints
     * (relative to its steps). */
    for (int32_t u = 3; u < LEVELS_8; u++) {
        assign_uniform(&b->s, b->s.by7, v[0], v[15] - v[0], u, &m, steps);
        seed_offer(&best_seed, b->sv7, &m, steps);
    }
    /* Min/max and min/max less one or two outliers, each pair measured itself. */
    static const int8_t ends[6][2] = {{0, 15}, {1, 15}, {0, 14}, {1, 14}, {2, 15}, {0, 13}};
    bc4_fit best = {MODE_8, v[0], v[15], UINT32_MAX};
    int32_t last_lo = -1, last_hi = -1;
    for (int p = 0; p < 6; p++) {
        int32_t lo = v[ends[p][0]], hi = v[ends[p][1]];
        if (lo < hi && (lo != last_lo || hi != last_hi)) {
            uint32_t e = assign_8(&b->s, lo, hi, &m, steps) * SCALE_8_TO_35;
            if (e < best.error) {
                best = (bc4_fit){MODE_8, lo, hi, e};
            }
            seed_offer(&best_seed, b->sv7, &m, steps);
            last_lo = lo, last_hi = hi;
        }
    }
    if (best_seed.c2 > 0 && best.error > 0) {
        if (v[15] - v[0] >= MOVES_FROM_RANGE) {
            move_steps(b, best_seed.steps, &best_seed.m);
        }
        int32_t lo, hi;
        if (fit_pair(&best_seed.m, 16, LEVELS_8, 1, b->alpha_8, &lo, &hi) != INT64_MAX) {
            uint32_t e = error_8(&b->s, lo, hi) * SCALE_8_TO_35;
            if (e < best.error) {
                best = (bc4_fit){MODE_8, lo, hi, e};
            }
        }
    }
    descend(b, &best);
    return best;
}

/* The 6-value mode without its explicit entries, for values of few distinct levels (its palette's
 * entries fall between integers otherwise than the 8-value mode's): the uniform seeds u = 3..5
 * (all values interpolated), the best fitted and measured, and descended where it comes within
 * 25% of best_8, the 8-value mode's error. */
static bc4_fit search_6(const search *b, uint32_t best_8)
{
    const uint8_t *v = b->sorted;
    seed best_seed = {.c2 = 0, .t = 1};
    moments m = {.n = 16, .sv = b->sv5, .svv = b->svv5};
    int16_t steps[16];
    for (int32_t u = 3; u <= LEVELS_6; u++) {
        assign_uniform(&b->s, b->s.by5, v[0], v[15] - v[0], u, &m, steps);
        seed_offer(&best_seed, b->sv5, &m, steps);
    }
    bc4_fit best = {MODE_6, v[0], v[15], UINT32_MAX};
    int32_t lo, hi;
    if (best_seed.c2 > 0 &&
        fit_pair(&best_seed.m, 16, LEVELS_6, 0, 16 * b->svv5 - (int64_t)b->sv5 * b->sv5, &lo, &hi) != INT64_MAX) {
        best = (bc4_fit){MODE_6, lo, hi, error_6(&b->s, lo, hi) * SCALE_6_TO_35};
        if ((uint64_t)best.error * 4 < (uint64_t)best_8 * 5) {
            descend(b, &best); /* only where the 6-value pair is near the 8-value one already */
        }
    }
    return best;
}

#define OUTLIERS_TRIED 3 /* values at either end left to 0 and 255 */

/* The 6-value mode with up to 3 values at either end on the explicit 0 and 255: the best of those
 * pairs, fitted to its assignment, descended. */
static bc4_fit search_6_outliers(const search *b)
{
    const uint8_t *v = b->sorted;
    bc4_fit best = {MODE_6, v[0], v[15], UINT32_MAX};
    for (int low = 0; low <= OUTLIERS_TRIED; low++) {
        for (int high = 0; high <= OUTLIERS_TRIED; high++) {
            uint32_t e = error_6(&b->s, v[low], v[15 - high]) * SCALE_6_TO_35;
            if (e < best.error) {
                best = (bc4_fit){MODE_6, v[low], v[15 - high], e};
            }
        }
    }
    moments m;
    int16_t steps[16];
    assign_6(&b->s, best.lo, best.hi, &m, steps);
    m.kmin = LEVELS_6, m.kmax = 0;
    for (int i = 0; i < 16; i++) {
        if (steps[i] >= 0) {
            m.kmin = steps[i] < m.kmin ? steps[i] : m.kmin;
            m.kmax = steps[i] > m.kmax ? steps[i] : m.kmax;
        }
    }
    int32_t lo, hi;
    if (fit_pair(&m, m.n, LEVELS_6, 0, m.n * (m.svv + m.fixed) - (int64_t)m.sv * m.sv, &lo, &hi) != INT64_MAX) {
        uint32_t e = error_6(&b->s, lo, hi) * SCALE_6_TO_35;
        if (e < best.error) {
            best = (bc4_fit){MODE_6, lo, hi, e};
        }
    }
    descend(b, &best);
    return best;
}

/* The 6-value mode can beat the 8-value one through its explicit 0 or 255: a value v given 0
 * costs (35 v)^2 at scale 35. */
static bool explicit_ends_may_help(int32_t lo, int32_t hi, uint32_t error)
{
    uint64_t to_zero = (uint64_t)(35 * lo) * (uint64_t)(35 * lo);
    uint64_t to_max = (uint64_t)(35 * (255 - hi)) * (uint64_t)(35 * (255 - hi));
    return to_zero < error || to_max < error;
}

/* The values in increasing order. */
static void sort_values(const uint8_t values[16], uint8_t sorted[16])
{
#ifdef BC5_SIMD
    /* Each value's rank: the values below it, and the equal ones before it. Signed compares on
     * values less 128 order them as unsigned. */
    __m128i bias = _mm_set1_epi8((char)0x80), v = _mm_xor_si128(_mm_loadu_si128((const __m128i *)values), bias);
    __m128i index = _mm_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    __m128i rank = _mm_setzero_si128(), j = _mm_setzero_si128(), one = _mm_set1_epi8(1);
    for (int i = 0; i < 16; i++, j = _mm_add_epi8(j, one)) {
        __m128i other = _mm_set1_epi8((char)(values[i] ^ 0x80));
        __m128i above = _mm_cmpgt_epi8(v, other);
        __m128i after = _mm_and_si128(_mm_cmpeq_epi8(v, other), _mm_cmpgt_epi8(index, j));
        rank = _mm_sub_epi8(rank, _mm_or_si128(above, after));
    }
    uint8_t ranks[16];
    _mm_storeu_si128((__m128i *)ranks, rank);
    for (int i = 0; i < 16; i++) {
        sorted[ranks[i]] = values[i];
    }
#else
    for (int i = 0; i < 16; i++) {
        int j = i;
        for (; j > 0 && sorted[j - 1] > values[i]; j--) {
            sorted[j] = sorted[j - 1];
        }
        sorted[j] = values[i];
    }
#endif
}

/* The best pair of either mode for values spanning more than 7. */
static bc4_fit search_block(const uint8_t values[16])
{
    search b;
    sort_values(values, b.sorted);
    scale_values(b.sorted, &b.s);
    /* Sums of the values and of their squares, then of their multiples. */
    int32_t sum = 0, squares = 0;
    b.tail_v[16] = 0;
    for (int i = 15; i >= 0; i--) {
        int32_t v = b.sorted[i];
        sum += v, squares += v * v;
        b.tail_v[i] = LEVELS_8 * sum;
    }
    b.sv7 = LEVELS_8 * sum, b.sv5 = LEVELS_6 * sum;
    b.svv7 = LEVELS_8 * LEVELS_8 * (int64_t)squares, b.svv5 = LEVELS_6 * LEVELS_6 * (int64_t)squares;
    b.alpha_8 = 16 * b.svv7 - (int64_t)b.sv7 * b.sv7;
    b.bound_count = 0;
    for (int i = 1; i < 16; i++) {
        b.bounds[b.bound_count] = (int8_t)i; /* kept where it differs from the value before */
        b.bound_count += b.sorted[i] != b.sorted[i - 1];
    }
    bc4_fit best = search_8(&b);
    if (best.error > 0 && b.bound_count < DISTINCT_FOR_6) {
        bc4_fit six = search_6(&b, best.error);
        best = six.error < best.error ? six : best;
    }
    if (best.error > 0 && explicit_ends_may_help(b.sorted[0], b.sorted[15], best.error)) {
        bc4_fit six = search_6_outliers(&b);
        best = six.error < best.error ? six : best;
    }
    return best;
}

/* ---- writing a block ------------------------------------------------------------------------------ */

/* Eight 3-bit codes, one per byte of x (byte 0 first), as 24 bits (code 0 lowest): pairs, then
 * fours, then eights side by side. */
static inline uint64_t pack_eight(uint64_t x)
{
    x = (x | x >> 5) & 0x003F003F003F003Full;
    x = (x | x >> 10) & 0x00000FFF00000FFFull;
    return (x | x >> 20) & 0xFFFFFFull;
}

/* Little-endian loads and stores of 8 bytes (one instruction where the byte order allows). */
static inline uint64_t load_eight(const uint8_t *p)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    uint64_t x;
    memcpy(&x, p, 8);
    return x;
#else
    uint64_t x = 0;
    for (int i = 7; i >= 0; i--) {
        x = x << 8 | p[i];
    }
    return x;
#endif
}

static inline void store_eight(uint8_t *p, uint64_t x)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    memcpy(p, &x, 8);
#else
    for (int i = 0; i < 8; i++, x >>= 8) {
        p[i] = (uint8_t)x;
    }
#endif
}

/* The block: e0, e1, then the 16 codes of 3 bits, texel 0 lowest. */
static inline void pack_block(uint8_t e0, uint8_t e1, const uint8_t codes[16], uint8_t out[8])
{
    uint64_t bits = pack_eight(load_eight(codes)) | pack_eight(load_eight(codes + 8)) << 24;
    store_eight(out, (uint64_t)e0 | (uint64_t)e1 << 8 | bits << 16);
}

/* The 8-value mode's code of each step k from lo (e0 = hi, e1 = lo): code 1 at k = 0, code 0 at
 * k = 7, else 8 - k; that is (8 - k) mod 8 with 0 and 1 swapped at k = 0 and 7. */
static void codes_of_steps_8(const uint8_t steps[16], uint8_t codes[16])
{
#ifdef BC5_SIMD
    __m128i k = _mm_loadu_si128((const __m128i *)steps), seven = _mm_set1_epi8(7);
    __m128i code = _mm_and_si128(_mm_sub_epi8(_mm_set1_epi8(8), k), seven);
    __m128i ends = _mm_or_si128(_mm_cmpeq_epi8(k, _mm_setzero_si128()), _mm_cmpeq_epi8(k, seven));
    _mm_storeu_si128((__m128i *)codes, _mm_xor_si128(code, _mm_and_si128(ends, _mm_set1_epi8(1))));
#else
    static const uint8_t code_of_step[8] = {1, 7, 6, 5, 4, 3, 2, 0};
    for (int i = 0; i < 16; i++) {
        codes[i] = code_of_step[steps[i]];
    }
#endif
}

/* The block of a fit, each value on its nearest entry as the search measured it. */
static void write_fit(const uint8_t values[16], const bc4_fit *fit, uint8_t out[8])
{
    scaled_values s;
    scale_values(values, &s);
    int16_t steps[16];
    moments m;
    uint8_t codes[16];
    if (fit->mode == MODE_8) {
        uint8_t step_bytes[16];
        assign_8(&s, fit->lo, fit->hi, &m, steps);
        for (int i = 0; i < 16; i++) {
            step_bytes[i] = (uint8_t)steps[i];
        }
        codes_of_steps_8(step_bytes, codes);
        pack_block((uint8_t)fit->hi, (uint8_t)fit->lo, codes, out);
        return;
    }
    /* e0 = lo, e1 = hi: step k is code 0 at k = 0, code 1 at k = 5, else code k + 1; the explicit
     * 0 is code 6 and 255 code 7. */
    static const uint8_t code_of_entry[8] = {7, 6, 0, 2, 3, 4, 5, 1}; /* indexed by step + 2 */
    assign_6(&s, fit->lo, fit->hi, &m, steps);
    for (int i = 0; i < 16; i++) {
        codes[i] = code_of_entry[steps[i] + 2];
    }
    pack_block((uint8_t)fit->lo, (uint8_t)fit->hi, codes, out);
}

static void min_max(const uint8_t values[16], int32_t *lo, int32_t *hi)
{
#ifdef BC5_SIMD
    __m128i v = _mm_loadu_si128((const __m128i *)values), l = v, h = v;
    l = _mm_min_epu8(l, _mm_srli_si128(l, 8)), h = _mm_max_epu8(h, _mm_srli_si128(h, 8));
    l = _mm_min_epu8(l, _mm_srli_si128(l, 4)), h = _mm_max_epu8(h, _mm_srli_si128(h, 4));
    l = _mm_min_epu8(l, _mm_srli_si128(l, 2)), h = _mm_max_epu8(h, _mm_srli_si128(h, 2));
    l = _mm_min_epu8(l, _mm_srli_si128(l, 1)), h = _mm_max_epu8(h, _mm_srli_si128(h, 1));
    *lo = _mm_cvtsi128_si32(l) & 0xFF, *hi = _mm_cvtsi128_si32(h) & 0xFF;
#else
    int32_t l = values[0], h = values[0];
    for (int i = 1; i < 16; i++) {
        l = values[i] < l ? values[i] : l;
        h = values[i] > h ? values[i] : h;
    }
    *lo = l, *hi = h;
#endif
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

/* One BC4 block: the whole encoder of one path. */
static void encode_bc4_block(const uint8_t values[16], uint8_t out[8])
{
    int32_t lo, hi;
    min_max(values, &lo, &hi);
    if (lo == hi) {
        /* A constant block is exact in the 6-value mode with both endpoints on the value. */
        static const uint8_t zero_codes[16] = {0};
        pack_block((uint8_t)lo, (uint8_t)lo, zero_codes, out);
        return;
    }
    if (lo == 0 && hi == 255 && only_extremes(values)) {
        /* Only 0 and 255: the 6-value mode's explicit entries, codes 6 and 7 (e0 = 0 <= e1 = 255). */
        uint8_t codes[16];
        for (int i = 0; i < 16; i++) {
            codes[i] = values[i] ? 7 : 6;
        }
        pack_block(0, 255, codes, out);
        return;
    }
    if (hi - lo <= LEVELS_8) {
        /* At most 8 consecutive integers: a palette of unit steps holds them all, each value on
         * step v - l (e0 = l + 7, e1 = l). */
        int32_t l = lo + LEVELS_8 <= 255 ? lo : 255 - LEVELS_8;
        uint8_t steps[16], codes[16];
        for (int i = 0; i < 16; i++) {
            steps[i] = (uint8_t)(values[i] - l);
        }
        codes_of_steps_8(steps, codes);
        pack_block((uint8_t)(l + LEVELS_8), (uint8_t)l, codes, out);
        return;
    }
    bc4_fit best = search_block(values);
    write_fit(values, &best, out);
}

#endif
