/* MikkTSpace-compatible tangent generation, written from the algorithm's description (Morten S.
 * Mikkelsen, "Simulation of Wrinkled Surfaces Revisited", 2008, and the glTF 2.0 specification,
 * 3.7.2.1), reproducing the reference implementation's results:
 *
 *  1. corners are welded on exact position + normal + texture coordinate;
 *  2. a triangle with two welded corners alike is degenerate and takes no part until step 7;
 *  3. each other triangle gets its tangent and bitangent from the UV derivatives (the thesis'
 *     eq. 18 and 19), normalized and signed by its orientation (the sign of its UV area); a
 *     triangle whose UVs give no direction may join any group ("group with any");
 *  4. neighbours are the triangles across each edge, with the edge in the opposite direction;
 *  5. around every vertex, the corners of neighbouring triangles of the same orientation form
 *     a group (a flood fill over the neighbours around that vertex, left edge first);
 *  6. a group's tangent is the sum of its triangles' tangents projected onto the vertex normal,
 *     each weighted by the angle of the triangle at that corner, normalized; triangles whose
 *     projected tangents point exactly opposite form separate subgroups;
 *  7. a degenerate triangle's corner takes the tangent of the first good corner at the same
 *     welded vertex.
 *
 * Numerics: the reference works in float, and its roundings decide cases that matter (a sliver's
 * corner angle near 0, differences that cancel exactly), so every step is taken in float in the
 * same order as the reference, except that each vector is first scaled by a power of two to
 * unit size. That scaling is exact, so the results are the reference's bit for bit wherever the
 * reference neither underflows nor overflows, and stay defined where it would (coordinates from
 * 1e-30 to 1e30). Non-finite input only ever makes a triangle degenerate.
 * Corners left without a tangent get a fallback perpendicular to the normal and are counted.
 * glTF's handedness is the reference's negated: glTF's v runs down the image, the reference's up.
 *
 * Layout of the work, for speed: everything from step 4 on depends only on the corners around one
 * welded vertex (its "star"): the neighbours across its edges, its groups and their tangents.
 * So each star is handled on its own, from a list of the corners at every vertex, on all cores
 * (in chunks of vertices, which a core that is done early takes over from a slower one); the
 * lists come from a counting sort in the triangles' own slices, each core reading and writing
 * its own ranges. The only link between stars is the orientation a group-with-any triangle
 * takes from the first group that reaches it, so the stars next to such triangles are handled
 * afterwards, one group at a time in the reference's order. Nothing depends on the number of
 * threads. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS and MADV_HUGEPAGE, for the arena */
#endif
#include "mikk_tangents.h"

#include "util/error.h"
#include "util/parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

enum {
    FLAG_DEGENERATE = 1u << 0,
    FLAG_ORIENT_PRESERVING = 1u << 1, /* positive UV area */
    FLAG_GROUP_WITH_ANY = 1u << 2,    /* no UV direction: takes the orientation of a group */
    FLAG_ASSIGNED = 1u << 3,          /* a group-with-any triangle a group has reached */
};

#define NONE UINT32_MAX
#define MAX_WORKERS BVI_PARALLEL_MAX_THREADS

const char *const bvi_mikk_phase_names[BVI_MIKK_PHASE_COUNT] = {
    "weld", "triangles", "stars", "groups", "with-any", "degenerate",
};

/* ---- float vectors, as the reference computes them ------------------------------------------- */

typedef struct vec3 {
    float x, y, z;
} vec3;

static inline vec3 vec3_load(const float *p)
{
    return (vec3){p[0], p[1], p[2]};
}

static inline vec3 vec3_sub(vec3 a, vec3 b)
{
    return (vec3){a.x - b.x, a.y - b.y, a.z - b.z};
}

static inline vec3 vec3_add(vec3 a, vec3 b)
{
    return (vec3){a.x + b.x, a.y + b.y, a.z + b.z};
}

static inline vec3 vec3_scale(float s, vec3 v)
{
    return (vec3){s * v.x, s * v.y, s * v.z};
}

static inline float vec3_dot(vec3 a, vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* The reference's NotZero: |x| > FLT_MIN, so that denormal-sized values count as zero. */
static inline bool not_zero(double x)
{
    return fabs(x) > 1.17549435e-38;
}

static inline bool vec3_not_zero(vec3 v)
{
    return not_zero(v.x) || not_zero(v.y) || not_zero(v.z);
}

/* v times a power of two that brings its largest component to [0.5, 1): exact, and what keeps
 * lengths from underflowing or overflowing where the reference's would. */
static vec3 vec3_unit_scale(vec3 v)
{
    float largest = fmaxf(fabsf(v.x), fmaxf(fabsf(v.y), fabsf(v.z)));
    if (!(largest > 0.0f) || !isfinite(largest)) {
        return v;
    }
    int exponent = 0;
    frexpf(largest, &exponent);
    return (vec3){ldexpf(v.x, -exponent), ldexpf(v.y, -exponent), ldexpf(v.z, -exponent)};
}

/* The reference's Normalize (v times 1 / |v|); zero stays zero. Only where |v|^2 would leave
 * float's normal range is v scaled first, so everywhere else nothing differs, not even the cost. */
static inline vec3 vec3_normalize(vec3 v)
{
    if (!vec3_not_zero(v)) {
        return v;
    }
    float length_sq = vec3_dot(v, v);
    if (!(length_sq > 1e-30f && length_sq < 1e30f)) {
        v = vec3_unit_scale(v);
        length_sq = vec3_dot(v, v);
    }
    return vec3_scale(1.0f / sqrtf(length_sq), v);
}

/* v minus its component along n, normalized when not zero. */
static inline vec3 vec3_project(vec3 v, vec3 n)
{
    return vec3_normalize(vec3_sub(v, vec3_scale(vec3_dot(n, v), n)));
}


/* A triangle's unit tangent and bitangent, signed by its orientation. */
typedef struct frame {
    vec3 os, ot;
} frame;

struct star;

typedef struct mikk {
    const bvi_mikk_input *in;
    uint32_t triangle_count;
    int threads;              /* for bvi_parallel_for */
    uint32_t workers;         /* the slices it makes: one counter of each kind per slice */
    uint32_t slices;          /* the slices it makes of the triangles */
    const uint32_t *welded;   /* 3 per triangle: each corner's representative vertex */
    uint32_t *own_welded;     /* welded, where some vertices merged (else the input's indices) */
    uint8_t *finite;          /* per vertex: all its attributes finite */
    uint8_t *flags;           /* per triangle */
    frame *frames;            /* per triangle, unset for degenerate ones */
    uint32_t *star_start;     /* welded vertex -> its first entry in `star` (vertex_count + 1) */
    uint32_t *star;           /* the corners of non-degenerate triangles by welded vertex, ascending */
    uint32_t *star_count[MAX_WORKERS]; /* per triangle slice: its corners at each vertex, then
                                        * its cursor in the lists; [0] is star_start */
    struct star *scratch;     /* per worker, for its stars */
    uint32_t largest_star;
    uint8_t *star_with_any;   /* per vertex: its star has a group-with-any triangle, left for later */
    uint8_t *first_defined;   /* per vertex: the first corner of its star got a MikkTSpace tangent */
    float *out;               /* the caller's 4 floats per corner */
    uint8_t *defined;         /* the caller's, per corner: got a MikkTSpace tangent; or NULL */
    /* the weld's arrays, then the stars', in the same memory (`shared`) */
    uint32_t *hash, *representative;
    uint64_t *slots;
    uint32_t degenerate[MAX_WORKERS], with_any[MAX_WORKERS], groups[MAX_WORKERS];
    struct {
        _Alignas(64) uint32_t count; /* a line per worker: counted corner by corner, by all at once */
    } fallbacks[MAX_WORKERS];
    bool failed[MAX_WORKERS]; /* a slice could not get its scratch memory */
} mikk;

#ifndef BVI_MIKK_CLOCK
#define BVI_MIKK_CLOCK CLOCK_MONOTONIC /* a benchmark may build with CLOCK_PROCESS_CPUTIME_ID */
#endif

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(BVI_MIKK_CLOCK, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static uint32_t sum_of(const uint32_t *per_worker, uint32_t workers)
{
    uint32_t sum = 0;
    for (uint32_t w = 0; w < workers; w++) {
        sum += per_worker[w];
    }
    return sum;
}

static bool any_failed(const mikk *m)
{
    for (uint32_t w = 0; w < m->workers; w++) {
        if (m->failed[w]) {
            return true;
        }
    }
    return false;
}

static void prefetch(const void *address)
{
#if defined(__GNUC__)
    __builtin_prefetch(address);
#else
    (void)address;
#endif
}

/* Chunks of a loop over `count` items for bvi_parallel_chunks: about 32 per worker, so that a
 * core that is slower (busy with other work, or simply slower: the two virtual cores of the
 * machine this was measured on differ by up to 1.6x) does fewer; at least 1024 items, so that
 * taking one costs nothing against its work. */
static uint32_t chunk_of(uint32_t count, uint32_t workers)
{
    uint32_t chunk = count / (32 * workers);
    return chunk < 1024 ? 1024 : chunk;
}

/* ---- memory ------------------------------------------------------------------------------------ */

/* All large working arrays come from one block. On fresh memory every page costs a fault that
 * can cost more than the work done on it (tens of microseconds each on some virtual machines),
 * so large blocks are mapped with transparent huge pages where the system offers them: 512
 * times fewer faults. The block starts zeroed. */
typedef struct arena {
    char *next, *end;
    void *block;
    size_t mapped; /* bytes mapped, 0 when the block came from calloc */
} arena;

enum { ARENA_ALIGN = 64, HUGE_PAGE = 2u << 20, ARENA_MAP_AT_LEAST = 8u << 20 };

static size_t aligned_size(size_t bytes)
{
    return (bytes + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
}

static bool arena_open(arena *a, size_t bytes)
{
    *a = (arena){0};
#if defined(__linux__) && defined(MAP_ANONYMOUS)
    if (bytes >= ARENA_MAP_AT_LEAST) {
        size_t mapped = bytes + HUGE_PAGE;
        void *block = mmap(NULL, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (block != MAP_FAILED) {
            char *start = (char *)(((uintptr_t)block + HUGE_PAGE - 1) & ~(uintptr_t)(HUGE_PAGE - 1));
#if defined(MADV_HUGEPAGE)
            madvise(start, bytes, MADV_HUGEPAGE); /* a hint: without it, ordinary pages */
#endif
            *a = (arena){start, start + bytes, block, mapped};
            return true;
        }
    }
#endif
    a->block = calloc(bytes + ARENA_ALIGN, 1);
    if (!a->block) {
        return false;
    }
    a->next = (char *)(((uintptr_t)a->block + ARENA_ALIGN - 1) & ~(uintptr_t)(ARENA_ALIGN - 1));
    a->end = a->next + bytes;
    return true;
}

/* `bytes` (zeroed where not used before) from the arena; it was sized for all takes. */
static void *arena_take(arena *a, size_t bytes)
{
    void *start = a->next;
    a->next += aligned_size(bytes);
    return start;
}

static void arena_close(arena *a)
{
#if defined(__linux__) && defined(MAP_ANONYMOUS)
    if (a->mapped) {
        munmap(a->block, a->mapped);
        return;
    }
#endif
    free(a->block);
}

/* Freed pages go to the freeing CPU's own free lists, which serve its next page faults first;
 * pages that reach the common pool can be handed back to the host by free page reporting (as
 * on this kind of virtual machine), and faulting those in again costs about 2 ms per MiB instead
 * of 0.07. Had the calling thread freed the whole arena, the other workers' faults on the next
 * call would all have been of the costly kind. So the workers free it, in parts holding equal
 * numbers of the pages in use (cut at huge-page bounds), each keeping about as many at hand
 * as it will fault in next time. */
typedef struct arena_release {
    char *cut[MAX_WORKERS + 1];
} arena_release;

/* The cuts: equal shares of the resident pages (mincore), or of the addresses where that fails. */
static bool plan_release(const arena *a, uint32_t parts, arena_release *r)
{
#if defined(__linux__) && defined(MAP_ANONYMOUS) && defined(MADV_DONTNEED)
    enum { PAGE = 4096 };
    if (!a->mapped || parts < 2) {
        return false;
    }
    char *base = a->block;
    size_t pages = (a->mapped + PAGE - 1) / PAGE, resident = 0;
    unsigned char *in_core = malloc(pages);
    bool counted = in_core && mincore(base, a->mapped, in_core) == 0;
    for (size_t k = 0; counted && k < pages; k++) {
        resident += in_core[k] & 1;
    }
    counted = counted && resident > 0;
    r->cut[0] = base;
    r->cut[parts] = base + a->mapped;
    size_t seen = 0, k = 0;
    for (uint32_t part = 1; part < parts; part++) {
        size_t offset;
        if (counted) {
            for (size_t wanted = resident * part / parts; k < pages && seen < wanted; k++) {
                seen += in_core[k] & 1;
            }
            offset = k * PAGE;
        } else {
            offset = a->mapped / parts * part;
        }
        /* at a huge page's start: none of them is split */
        char *cut = (char *)(((uintptr_t)(base + offset)) & ~(uintptr_t)(HUGE_PAGE - 1));
        r->cut[part] = cut < r->cut[part - 1] ? r->cut[part - 1] : cut;
    }
    free(in_core);
    return true;
#else
    (void)a, (void)parts, (void)r;
    return false;
#endif
}

static void release_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const arena_release *r = user;
    for (uint32_t part = begin; part < end; part++) {
#if defined(__linux__) && defined(MADV_DONTNEED)
        if (r->cut[part] < r->cut[part + 1]) {
            madvise(r->cut[part], (size_t)(r->cut[part + 1] - r->cut[part]), MADV_DONTNEED);
        }
#endif
    }
}

float *bvi_mikk_corner_buffer(size_t corners)
{
    size_t bytes = corners * 4 * sizeof(float) + 16;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= ARENA_MAP_AT_LEAST) {
        void *buffer = NULL;
        if (posix_memalign(&buffer, HUGE_PAGE, bytes) == 0) {
            madvise(buffer, bytes & ~(size_t)(HUGE_PAGE - 1), MADV_HUGEPAGE); /* a hint */
            return buffer;
        }
    }
#endif
    return malloc(bytes);
}

/* ---- 1. welding ------------------------------------------------------------------------------- */

static uint32_t canonical_bits(float value)
{
    value += 0.0f; /* -0 becomes +0: the reference compares with ==, where they are equal */
    uint32_t bits;
    memcpy(&bits, &value, sizeof bits);
    return bits;
}

static void vertex_key(const bvi_mikk_input *in, uint32_t v, uint32_t key[8])
{
    for (int k = 0; k < 3; k++) {
        key[k] = canonical_bits(in->positions[3 * v + k]);
        key[3 + k] = canonical_bits(in->normals[3 * v + k]);
    }
    key[6] = canonical_bits(in->uvs[2 * v + 0]);
    key[7] = canonical_bits(in->uvs[2 * v + 1]);
}

static bool same_key(const bvi_mikk_input *in, uint32_t a, uint32_t b)
{
    uint32_t key_a[8], key_b[8];
    vertex_key(in, a, key_a);
    vertex_key(in, b, key_b);
    return memcmp(key_a, key_b, sizeof key_a) == 0;
}

/* Independent multiplies (short dependency chains) and a final avalanche, so that the low bits
 * (the slot) and the high bits (the part) both depend on every word. */
static uint32_t key_hash(const uint32_t key[8])
{
    uint64_t a = ((uint64_t)key[0] << 32 | key[1]) * 0x9e3779b97f4a7c15u;
    uint64_t b = ((uint64_t)key[2] << 32 | key[3]) * 0xc2b2ae3d27d4eb4fu;
    uint64_t c = ((uint64_t)key[4] << 32 | key[5]) * 0x165667b19e3779f9u;
    uint64_t d = ((uint64_t)key[6] << 32 | key[7]) * 0xd6e8feb86659fd93u;
    uint64_t h = a ^ (b << 21 | b >> 43) ^ (c << 42 | c >> 22) ^ (d << 11 | d >> 53);
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdu;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53u;
    h ^= h >> 33;
    return (uint32_t)h;
}

static bool vertex_is_finite(const bvi_mikk_input *in, uint32_t v)
{
    for (int k = 0; k < 3; k++) {
        if (!isfinite(in->positions[3 * v + k]) || !isfinite(in->normals[3 * v + k])) {
            return false;
        }
    }
    return isfinite(in->uvs[2 * v]) && isfinite(in->uvs[2 * v + 1]);
}

/* The vertices are split by the high bits of their hash into parts, one hash table each, so
 * that the parts weld in parallel; within a part vertices go in by index, so a vertex's
 * representative is the first one equal to it whatever the number of parts. */
typedef struct weld_tables {
    const bvi_mikk_input *in;
    uint32_t parts;
    uint32_t *hash;           /* per vertex (0 for non-finite ones, which are never welded) */
    uint8_t *finite;
    uint32_t *representative;
    uint32_t part_vertices[MAX_WORKERS][MAX_WORKERS]; /* [worker][part] */
    uint64_t *slots;          /* hash << 32 | (vertex + 1), 0 when empty */
    size_t slot_first[MAX_WORKERS];
    uint32_t slot_mask[MAX_WORKERS];
    uint32_t merged[MAX_WORKERS];
} weld_tables;

static uint32_t part_of(uint32_t hash, uint32_t parts)
{
    return (uint32_t)(((uint64_t)hash * parts) >> 32);
}

static void hash_vertex_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    weld_tables *w = user;
    const bvi_mikk_input *in = w->in;
    uint32_t *hash = w->hash, *representative = w->representative, parts = w->parts;
    uint8_t *finite = w->finite;
    uint32_t in_part[MAX_WORKERS] = {0}; /* counted here, not in w: no line shared between cores */
    for (uint32_t v = begin; v < end; v++) {
        representative[v] = v;
        bool usable = vertex_is_finite(in, v); /* NaN equals nothing, not even itself */
        uint32_t h = 0;
        if (usable) {
            uint32_t key[8];
            vertex_key(in, v, key);
            h = key_hash(key);
            in_part[part_of(h, parts)]++;
        }
        finite[v] = usable;
        hash[v] = h;
    }
    for (uint32_t part = 0; part < parts; part++) {
        w->part_vertices[worker][part] += in_part[part];
    }
}

/* The part's vertices go into its table in ascending order. They are picked out of each block
 * of vertices first, without a branch (which, with several parts, would guess wrong half the
 * time), so that the table's slots can be prefetched ahead of the inserts. */
enum { WELD_BLOCK = 512, WELD_AHEAD = 16 };

static void weld_part(weld_tables *w, uint32_t part)
{
    uint64_t *slots = w->slots + w->slot_first[part];
    uint32_t mask = w->slot_mask[part], merged = 0, n = w->in->vertex_count, parts = w->parts;
    const uint32_t *hash = w->hash;
    const uint8_t *finite = w->finite;
    uint32_t *representative = w->representative;
    uint32_t mine[WELD_BLOCK];
    for (uint32_t block = 0; block < n; block += WELD_BLOCK) {
        uint32_t end = n - block < WELD_BLOCK ? n : block + WELD_BLOCK, count = 0;
        for (uint32_t v = block; v < end; v++) {
            mine[count] = v;
            count += finite[v] & (part_of(hash[v], parts) == part);
        }
        for (uint32_t i = 0; i < count && i < WELD_AHEAD; i++) {
            prefetch(&slots[hash[mine[i]] & mask]); /* the table is far larger than the caches */
        }
        for (uint32_t i = 0; i < count; i++) {
            if (i + WELD_AHEAD < count) {
                prefetch(&slots[hash[mine[i + WELD_AHEAD]] & mask]);
            }
            uint32_t v = mine[i], h = hash[v];
            uint64_t entry = (uint64_t)h << 32 | (v + 1);
            for (uint32_t slot = h & mask;; slot = (slot + 1) & mask) {
                uint64_t held = slots[slot];
                if (held == 0) {
                    slots[slot] = entry;
                    break;
                }
                uint32_t other = (uint32_t)held - 1;
                if ((uint32_t)(held >> 32) == h && same_key(w->in, other, v)) {
                    representative[v] = other;
                    merged++;
                    break;
                }
            }
        }
    }
    w->merged[part] = merged;
}

static void weld_part_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    for (uint32_t part = begin; part < end; part++) {
        weld_part(user, part);
    }
}

/* The slots all parts' tables may need: each at most half full, a power of two of at least 16. */
static size_t slot_bound(uint32_t vertices, uint32_t parts)
{
    return 4 * (size_t)vertices + 18 * (size_t)parts;
}

/* representative[v]: the first vertex whose position, normal and uv equal v's. Returns the
 * number of vertices merged into an earlier one. */
static uint32_t weld_vertices(mikk *m)
{
    const bvi_mikk_input *in = m->in;
    weld_tables w = {.in = in, .parts = m->workers, .finite = m->finite,
                     .representative = m->representative, .hash = m->hash, .slots = m->slots};
    bvi_parallel_chunks(in->vertex_count, chunk_of(in->vertex_count, m->workers), m->threads,
                        hash_vertex_range, &w);
    size_t slot_count = 0;
    for (uint32_t part = 0; part < w.parts; part++) {
        uint32_t vertices = 0;
        for (uint32_t worker = 0; worker < m->workers; worker++) {
            vertices += w.part_vertices[worker][part];
        }
        uint32_t capacity = 16; /* at most half full: short probe sequences (see slot_bound) */
        while (capacity < 2 * (uint64_t)vertices + 1) {
            capacity <<= 1;
        }
        w.slot_first[part] = slot_count;
        w.slot_mask[part] = capacity - 1;
        slot_count += capacity;
    }
    (void)slot_count; /* within slot_bound, and zero: the arena's memory is fresh */
    bvi_parallel_for(w.parts, (int)w.parts, weld_part_range, &w);
    return sum_of(w.merged, w.parts);
}

typedef struct weld_corners {
    const uint32_t *representative, *indices;
    uint32_t *welded;
} weld_corners;

static void weld_corner_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const weld_corners *w = user;
    for (uint32_t k = begin; k < end; k++) {
        w->welded[k] = w->representative[w->indices[k]];
    }
}

/* m->welded: the input's indices themselves where no vertex merged (the common case of an
 * indexed mesh), else each corner's representative in m->own_welded. */
static void weld_mesh(mikk *m)
{
    m->welded = m->in->indices;
    if (weld_vertices(m) > 0) {
        weld_corners w = {m->representative, m->in->indices, m->own_welded};
        bvi_parallel_for(m->triangle_count * 3, m->threads, weld_corner_range, &w);
        m->welded = m->own_welded;
    }
}

/* ---- 2, 3. triangles ----------------------------------------------------------------------------- */

/* The triangle's flags; its frame where it is not degenerate. */
static uint8_t init_triangle(const mikk *m, uint32_t t, frame *f)
{
    const bvi_mikk_input *in = m->in;
    const uint32_t *w = &m->welded[3 * t];
    uint8_t flags = FLAG_GROUP_WITH_ANY;
    bool finite = m->finite[w[0]] && m->finite[w[1]] && m->finite[w[2]];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || !finite) {
        return flags | FLAG_DEGENERATE;
    }
    vec3 p1 = vec3_load(&in->positions[3 * w[0]]), p2 = vec3_load(&in->positions[3 * w[1]]),
         p3 = vec3_load(&in->positions[3 * w[2]]);
    const float *t1 = &in->uvs[2 * w[0]], *t2 = &in->uvs[2 * w[1]], *t3 = &in->uvs[2 * w[2]];
    float t21x = t2[0] - t1[0], t21y = t2[1] - t1[1];
    float t31x = t3[0] - t1[0], t31y = t3[1] - t1[1];
    vec3 d1 = vec3_sub(p2, p1), d2 = vec3_sub(p3, p1);
    vec3 os = vec3_sub(vec3_scale(t31y, d1), vec3_scale(t21y, d2));  /* eq. 18 */
    vec3 ot = vec3_add(vec3_scale(-t31x, d1), vec3_scale(t21x, d2)); /* eq. 19 */
    float signed_area = t21x * t31y - t21y * t31x;
    if (signed_area > 0.0f) {
        flags |= FLAG_ORIENT_PRESERVING;
    }
    *f = (frame){{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}};
    if (!not_zero(signed_area)) {
        return flags;
    }
    float sign = (flags & FLAG_ORIENT_PRESERVING) ? 1.0f : -1.0f;
    f->os = vec3_scale(sign, vec3_normalize(os));
    f->ot = vec3_scale(sign, vec3_normalize(ot));
    /* |os| / area in double: the magnitudes only decide whether the triangle has a direction. */
    double area = fabs((double)signed_area);
    double mag_s = sqrt((double)os.x * os.x + (double)os.y * os.y + (double)os.z * os.z) / area;
    double mag_t = sqrt((double)ot.x * ot.x + (double)ot.y * ot.y + (double)ot.z * ot.z) / area;
    if (not_zero(mag_s) && not_zero(mag_t) && isfinite(mag_s) && isfinite(mag_t)) {
        flags &= (uint8_t)~FLAG_GROUP_WITH_ANY;
    }
    return flags;
}

/* The triangles in bvi_parallel_for's slices, one slice per worker; slice p also counts its
 * corners at every welded vertex, in star_count[p], for the star lists. */
static void init_triangle_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    mikk *m = user;
    uint32_t *count = m->star_count[worker];
    memset(count, 0, (size_t)m->in->vertex_count * sizeof *count);
    uint32_t degenerate = 0, with_any = 0;
    for (uint32_t t = begin; t < end; t++) {
        uint8_t flags = init_triangle(m, t, &m->frames[t]);
        m->flags[t] = flags;
        if (flags & FLAG_DEGENERATE) {
            degenerate++;
            continue;
        }
        with_any += (flags & FLAG_GROUP_WITH_ANY) != 0;
        const uint32_t *w = &m->welded[3 * t];
        count[w[0]]++, count[w[1]]++, count[w[2]]++;
    }
    m->degenerate[worker] = degenerate;
    m->with_any[worker] = with_any;
}

/* ---- the corners around each vertex ------------------------------------------------------------- */

/* A counting sort of the corners by welded vertex, in the triangle slices of
 * init_triangle_range: v's list holds slice 0's corners at v, then slice 1's, and so on, each
 * slice's ascending, so the whole list is ascending, as the reference visits the corners. Each
 * slice fills its own part of every list, from its end down, with star_count[p][v] as its
 * cursor; star_count[0] is star_start, which so ends at each list's first entry. */
typedef struct star_lists {
    mikk *m;
    uint32_t slices;          /* the triangle slices */
    uint32_t total[MAX_WORKERS], largest[MAX_WORKERS]; /* per vertex slice */
    uint32_t base[MAX_WORKERS];
} star_lists;

static void sum_star_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    star_lists *s = user;
    uint32_t *const *count = s->m->star_count;
    uint32_t total = 0, largest = 0;
    for (uint32_t v = begin; v < end; v++) {
        uint32_t entries = 0;
        for (uint32_t p = 0; p < s->slices; p++) {
            entries += count[p][v];
        }
        total += entries;
        largest = entries > largest ? entries : largest;
    }
    s->total[worker] = total;
    s->largest[worker] = largest;
}

/* count[p][v] becomes the end of slice p's entries in v's list. */
static void cursor_star_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    star_lists *s = user;
    uint32_t *const *count = s->m->star_count;
    uint32_t running = s->base[worker];
    for (uint32_t v = begin; v < end; v++) {
        for (uint32_t p = 0; p < s->slices; p++) {
            running += count[p][v];
            count[p][v] = running;
        }
    }
}

static void fill_star_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    mikk *m = user;
    uint32_t *cursor = m->star_count[worker], *star = m->star;
    const uint32_t *welded = m->welded;
    for (uint32_t t = end; t-- > begin;) {
        if (m->flags[t] & FLAG_DEGENERATE) {
            continue;
        }
        for (uint32_t c = 3; c-- > 0;) {
            star[--cursor[welded[3 * t + c]]] = 3 * t + c;
        }
    }
}

static void build_stars(mikk *m)
{
    uint32_t n = m->in->vertex_count;
    star_lists s = {.m = m, .slices = m->slices};
    uint32_t vertex_slices = (uint32_t)bvi_thread_count(m->threads);
    vertex_slices = vertex_slices < n ? vertex_slices : 1;
    bvi_parallel_for(n, (int)vertex_slices, sum_star_range, &s);
    uint32_t total = 0;
    for (uint32_t slice = 0; slice < vertex_slices; slice++) {
        s.base[slice] = total;
        total += s.total[slice];
        m->largest_star = s.largest[slice] > m->largest_star ? s.largest[slice] : m->largest_star;
    }
    bvi_parallel_for(n, (int)vertex_slices, cursor_star_range, &s);
    m->star_start[n] = total;
    bvi_parallel_for(m->triangle_count, m->threads, fill_star_range, m);
}

/* ---- 4. a star: the corners at one vertex and the neighbours between them ------------------------ */

/* Scratch for one vertex's corners, indexed by their position in its (ascending) list. */
typedef struct star {
    uint32_t vertex, count;
    uint32_t *corner;        /* triangle * 3 + corner */
    uint32_t *next, *prev;   /* the welded vertices after and before it in its triangle */
    uint32_t *left;          /* the corner across the edge to `next` (NONE: none) */
    uint32_t *right;         /* the corner across the edge from `prev` */
    uint8_t *grouped;
    uint8_t *flags;          /* its triangle's, as gathered (only a group-with-any triangle's
                              * orientation changes afterwards, in m->flags) */
    /* Projected on the normal and normalized, as x, y and z arrays (so that four at a time are
     * plain loads): at [0, count) the edge to `next`, at [count, 2 count) the triangle's tangent,
     * at [2 count, 3 count) its bitangent. */
    float *x, *y, *z;
    float *angle;            /* the triangle's angle at the vertex, in the normal's plane */
    uint32_t *members, *subset, *stack;
    uint64_t *keys;          /* for sorting the edges of large stars */
    vec3 normal;
    bool normal_usable;
    void *block;             /* all of the above */
} star;

static void free_star(star *s)
{
    free(s->block);
}

/* Carves the next `count` elements of `size` bytes from *cursor. */
static void *carve(char **cursor, size_t count, size_t size)
{
    void *start = *cursor;
    *cursor += count * size;
    return start;
}

/* One block: the per-corner arrays for `entries` corners and the scratch of a group (members,
 * subsets, the fill's stack, sort keys) for `largest`, widest elements first so that every
 * array stays aligned. */
static bool alloc_star(star *s, size_t entries, size_t largest)
{
    size_t n = entries + 1, g = largest + 1, stack = 2 * g + 4; /* a corner a fill adds pushes two */
    size_t bytes = 2 * g * sizeof(uint64_t) + n * 10 * sizeof(float) +
                   (5 * n + 2 * g + stack) * sizeof(uint32_t) + 2 * n;
    *s = (star){.block = malloc(bytes)};
    if (!s->block) {
        return false;
    }
    char *cursor = s->block;
    s->keys = carve(&cursor, 2 * g, sizeof(uint64_t));
    s->x = carve(&cursor, 3 * n, sizeof(float));
    s->y = carve(&cursor, 3 * n, sizeof(float));
    s->z = carve(&cursor, 3 * n, sizeof(float));
    s->angle = carve(&cursor, n, sizeof(float));
    uint32_t **arrays[] = {&s->corner, &s->next, &s->prev, &s->left, &s->right};
    for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++) {
        *arrays[a] = carve(&cursor, n, sizeof(uint32_t));
    }
    s->members = carve(&cursor, g, sizeof(uint32_t));
    s->subset = carve(&cursor, g, sizeof(uint32_t));
    s->stack = carve(&cursor, stack, sizeof(uint32_t));
    s->grouped = carve(&cursor, n, 1);
    s->flags = carve(&cursor, n, 1);
    return true;
}

/* Vector j of the star's x, y, z arrays. */
static inline vec3 star_vector(const star *s, size_t j)
{
    return (vec3){s->x[j], s->y[j], s->z[j]};
}

static inline void set_star_vector(star *s, size_t j, vec3 v)
{
    s->x[j] = v.x, s->y[j] = v.y, s->z[j] = v.z;
}

/* Corner i's edge to its next vertex, its triangle's tangent and bitangent, all projected. */
static inline vec3 edge_of(const star *s, uint32_t i)
{
    return star_vector(s, i);
}

static inline vec3 tangent_of(const star *s, uint32_t i)
{
    return star_vector(s, (size_t)s->count + i);
}

static inline vec3 bitangent_of(const star *s, uint32_t i)
{
    return star_vector(s, 2 * (size_t)s->count + i);
}

/* Vertex v's star, with its per-corner arrays at `offset` in `store`'s and `scratch`'s scratch. */
static star star_in_store(const mikk *m, const star *store, const star *scratch, uint32_t v, size_t offset)
{
    star s = *scratch;
    s.vertex = v;
    s.count = m->star_start[v + 1] - m->star_start[v];
    s.x = store->x + 3 * offset, s.y = store->y + 3 * offset, s.z = store->z + 3 * offset;
    s.corner = store->corner + offset, s.next = store->next + offset, s.prev = store->prev + offset;
    s.left = store->left + offset, s.right = store->right + offset;
    s.grouped = store->grouped + offset;
    s.flags = store->flags + offset;
    s.angle = store->angle + offset;
    return s;
}

/* Gathers v's corners; returns whether any of their triangles groups with any. */
static bool gather_star(const mikk *m, uint32_t v, star *s)
{
    uint32_t first = m->star_start[v];
    s->vertex = v;
    s->count = m->star_start[v + 1] - first;
    uint8_t with_any = 0;
    for (uint32_t i = 0; i < s->count; i++) {
        uint32_t k = m->star[first + i], t = k / 3, c = k - 3 * t;
        const uint32_t *w = &m->welded[3 * t];
        s->corner[i] = k;
        s->next[i] = w[c == 2 ? 0 : c + 1];
        s->prev[i] = w[c == 0 ? 2 : c - 1];
        s->flags[i] = m->flags[t];
        with_any |= s->flags[i];
    }
    return (with_any & FLAG_GROUP_WITH_ANY) != 0;
}

static uint32_t lowest_bit(uint32_t mask)
{
#if defined(__GNUC__)
    return (uint32_t)__builtin_ctz(mask);
#else
    uint32_t bit = 0;
    while (!(mask >> bit & 1)) {
        bit++;
    }
    return bit;
#endif
}

/* The first j < n with key[j] == value and paired[j] == NONE, or NONE; four at a time where
 * SSE2 is there. */
static uint32_t first_unpaired(const uint32_t *key, const uint32_t *paired, uint32_t n, uint32_t value)
{
    uint32_t j = 0;
#if defined(__SSE2__)
    const __m128i wanted = _mm_set1_epi32((int)value), none = _mm_set1_epi32(-1);
    for (; j + 4 <= n; j += 4) {
        __m128i keys = _mm_loadu_si128((const __m128i *)(const void *)(key + j));
        __m128i pairs = _mm_loadu_si128((const __m128i *)(const void *)(paired + j));
        __m128i hit = _mm_and_si128(_mm_cmpeq_epi32(keys, wanted), _mm_cmpeq_epi32(pairs, none));
        int mask = _mm_movemask_ps(_mm_castsi128_ps(hit));
        if (mask) {
            return j + lowest_bit((uint32_t)mask);
        }
    }
#endif
    for (; j < n; j++) {
        if (key[j] == value && paired[j] == NONE) {
            return j;
        }
    }
    return NONE;
}

/* The reference pairs each edge a -> b, in corner order, with the first still unpaired edge
 * b -> a (in corner order) of another triangle. Both edges of a pair touch this vertex, and
 * only the edges between the same two vertices compete, so the star alone decides its pairs,
 * the same way as both its neighbours' stars do: corner i's edge to next[i] pairs with the
 * edge from prev[j] = next[i] of some j, and its edge from prev[i] with the edge to next[j]. */
static void link_small_star(star *s)
{
    uint32_t n = s->count;
    for (uint32_t i = 0; i < n; i++) {
        s->left[i] = s->right[i] = NONE;
    }
    for (uint32_t i = 0; i < n; i++) {
        if (s->left[i] == NONE) {
            uint32_t j = first_unpaired(s->prev, s->right, n, s->next[i]);
            if (j != NONE) {
                s->left[i] = j, s->right[j] = i;
            }
        }
        if (s->right[i] == NONE) {
            uint32_t j = first_unpaired(s->next, s->left, n, s->prev[i]);
            if (j != NONE) {
                s->right[i] = j, s->left[j] = i;
            }
        }
    }
}

static int compare_keys(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

static int compare_corners(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

static bool edge_paired(const star *s, uint32_t i, uint32_t incoming)
{
    return (incoming ? s->right[i] : s->left[i]) != NONE;
}

/* The same pairing for stars too large for the quadratic search (fans, non-manifold hubs): the
 * edges sorted by far vertex, then by corner, each run paired in that order. */
static void link_large_star(star *s)
{
    uint32_t n = s->count, edges = 2 * n;
    for (uint32_t i = 0; i < n; i++) {
        s->left[i] = s->right[i] = NONE;
        s->keys[2 * i] = (uint64_t)s->next[i] << 32 | (uint64_t)i << 1;
        s->keys[2 * i + 1] = (uint64_t)s->prev[i] << 32 | (uint64_t)i << 1 | 1;
    }
    qsort(s->keys, edges, sizeof *s->keys, compare_keys);
    for (uint32_t run = 0; run < edges;) {
        uint32_t end = run;
        while (end < edges && s->keys[end] >> 32 == s->keys[run] >> 32) {
            end++;
        }
        /* the first edge of each direction that may still be unpaired: pairs only ever form */
        uint32_t cursor[2] = {run, run};
        for (uint32_t e = run; e < end; e++) {
            uint32_t i = (uint32_t)(s->keys[e] >> 1) & 0x7fffffffu, incoming = s->keys[e] & 1;
            if (edge_paired(s, i, incoming)) {
                continue;
            }
            uint32_t want = incoming ^ 1, *c = &cursor[want];
            while (*c < end && ((s->keys[*c] & 1) != want ||
                                edge_paired(s, (uint32_t)(s->keys[*c] >> 1) & 0x7fffffffu, want))) {
                (*c)++;
            }
            if (*c < end) {
                uint32_t j = (uint32_t)(s->keys[*c] >> 1) & 0x7fffffffu;
                if (incoming) {
                    s->right[i] = j, s->left[j] = i;
                } else {
                    s->left[i] = j, s->right[j] = i;
                }
            }
        }
        run = end;
    }
}

static void link_star(star *s)
{
    if (s->count <= 32) {
        link_small_star(s);
    } else {
        link_large_star(s);
    }
}

/* ---- 5. groups ------------------------------------------------------------------------------------------ */

/* A group of orientation `orient` reaches group-with-any triangle t: the first to do so gives
 * it its orientation. Returns the triangle's flags. */
static uint8_t reach_with_any(mikk *m, uint32_t t, bool orient)
{
    uint8_t *flags = &m->flags[t];
    if (!(*flags & FLAG_ASSIGNED)) {
        *flags = (uint8_t)((*flags & ~FLAG_ORIENT_PRESERVING) | FLAG_ASSIGNED |
                           (orient ? FLAG_ORIENT_PRESERVING : 0));
    }
    return *flags;
}

/* The reference's recursive assignment, as an explicit stack visited in the same order (the
 * left neighbour's whole subtree before the right one), since the orientation a
 * group-with-any triangle takes depends on which group reaches it first. Writes the members
 * (star positions, in the order visited) and returns their count. */
static uint32_t flood_group(mikk *m, star *s, uint32_t start, bool orient)
{
    uint32_t count = 0, top = 0;
    uint8_t *grouped = s->grouped;
    grouped[start] = 1;
    s->members[count++] = start;
    if (s->right[start] != NONE) s->stack[top++] = s->right[start];
    if (s->left[start] != NONE) s->stack[top++] = s->left[start];
    while (top > 0) {
        uint32_t i = s->stack[--top];
        if (grouped[i]) {
            continue;
        }
        uint8_t flags = s->flags[i];
        if (flags & FLAG_GROUP_WITH_ANY) {
            flags = reach_with_any(m, s->corner[i] / 3, orient);
        }
        if (((flags & FLAG_ORIENT_PRESERVING) != 0) != orient) {
            continue;
        }
        grouped[i] = 1;
        s->members[count++] = i;
        if (s->right[i] != NONE) s->stack[top++] = s->right[i];
        if (s->left[i] != NONE) s->stack[top++] = s->left[i];
    }
    return count;
}

/* ---- 6. a group's tangent ----------------------------------------------------------------------------- */

/* The normal as given, not renormalized: the reference projects onto it as it is, and normals
 * stored a few 1e-5 off unit length would otherwise turn tangents by about 1e-3 degrees. Only a
 * normal far from unit length (which the reference would turn into garbage) is normalized. */
static bool vertex_normal(const mikk *m, uint32_t v, vec3 *n)
{
    *n = vec3_load(&m->in->normals[3 * v]);
    double length_sq = (double)n->x * n->x + (double)n->y * n->y + (double)n->z * n->z;
    if (!not_zero(length_sq) || !isfinite(length_sq)) {
        return false;
    }
    if (length_sq < 0.25 || length_sq > 4.0) {
        *n = vec3_normalize(*n);
    }
    return true;
}

#if defined(__SSE2__)
/* (x, y, z)[l] = vec3_project((x, y, z)[l], n) for four vectors at once, rounding each lane
 * exactly as the scalar code does (products, sums, square root and quotient are all correctly
 * rounded, taken in the same order); a lane that needs the scalar code's special cases (a zero
 * vector, a length that would underflow or overflow) takes the scalar code. */
static void project_four(float *x, float *y, float *z, vec3 n)
{
    const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
    const __m128 sign = _mm_set1_ps(-0.0f), smallest = _mm_set1_ps(1.17549435e-38f);
    const __m128 low = _mm_set1_ps(1e-30f), high = _mm_set1_ps(1e30f), one = _mm_set1_ps(1.0f);
    __m128 vx = _mm_loadu_ps(x), vy = _mm_loadu_ps(y), vz = _mm_loadu_ps(z);
    __m128 d = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, vx), _mm_mul_ps(ny, vy)), _mm_mul_ps(nz, vz));
    vx = _mm_sub_ps(vx, _mm_mul_ps(d, nx));
    vy = _mm_sub_ps(vy, _mm_mul_ps(d, ny));
    vz = _mm_sub_ps(vz, _mm_mul_ps(d, nz));
    __m128 length_sq = _mm_add_ps(_mm_add_ps(_mm_mul_ps(vx, vx), _mm_mul_ps(vy, vy)), _mm_mul_ps(vz, vz));
    __m128 nonzero = _mm_or_ps(_mm_or_ps(_mm_cmpge_ps(_mm_andnot_ps(sign, vx), smallest),
                                         _mm_cmpge_ps(_mm_andnot_ps(sign, vy), smallest)),
                               _mm_cmpge_ps(_mm_andnot_ps(sign, vz), smallest));
    __m128 plain = _mm_and_ps(nonzero, _mm_and_ps(_mm_cmpgt_ps(length_sq, low),
                                                  _mm_cmplt_ps(length_sq, high)));
    __m128 scale = _mm_div_ps(one, _mm_sqrt_ps(length_sq));
    int lanes = _mm_movemask_ps(plain);
    if (lanes != 0xf) {
        float ux[4], uy[4], uz[4];
        _mm_storeu_ps(ux, vx);
        _mm_storeu_ps(uy, vy);
        _mm_storeu_ps(uz, vz);
        _mm_storeu_ps(x, _mm_mul_ps(scale, vx));
        _mm_storeu_ps(y, _mm_mul_ps(scale, vy));
        _mm_storeu_ps(z, _mm_mul_ps(scale, vz));
        for (int l = 0; l < 4; l++) {
            if (!(lanes >> l & 1)) {
                vec3 r = vec3_normalize((vec3){ux[l], uy[l], uz[l]});
                x[l] = r.x, y[l] = r.y, z[l] = r.z;
            }
        }
        return;
    }
    _mm_storeu_ps(x, _mm_mul_ps(scale, vx));
    _mm_storeu_ps(y, _mm_mul_ps(scale, vy));
    _mm_storeu_ps(z, _mm_mul_ps(scale, vz));
}
#endif

/* (x, y, z)[i] = vec3_project((x, y, z)[i], n) for i < count, four at a time where SSE2 is. */
static void project_all(float *x, float *y, float *z, uint32_t count, vec3 n)
{
    uint32_t i = 0;
#if defined(__SSE2__)
    for (; i + 4 <= count; i += 4) {
        project_four(x + i, y + i, z + i, n);
    }
    if (i < count) { /* the last few, padded with copies of the last one */
        float px[4], py[4], pz[4];
        for (uint32_t l = 0; l < 4; l++) {
            uint32_t j = i + l < count ? i + l : count - 1;
            px[l] = x[j], py[l] = y[j], pz[l] = z[j];
        }
        project_four(px, py, pz, n);
        for (uint32_t l = 0; i + l < count; l++) {
            x[i + l] = px[l], y[i + l] = py[l], z[i + l] = pz[l];
        }
        i = count;
    }
#endif
    for (; i < count; i++) {
        vec3 r = vec3_project((vec3){x[i], y[i], z[i]}, n);
        x[i] = r.x, y[i] = r.y, z[i] = r.z;
    }
}

/* fmaxf(-1, fminf(1, c)), NaN going to 1 as there, without the library calls. */
static float clamp_cosine(float c)
{
    c = c < 1.0f ? c : 1.0f;
    return c > -1.0f ? c : -1.0f;
}

/* What does not depend on the groups: each corner's angle and projected tangent and bitangent
 * (the bitangent matters only in groups of two or more, but is cheaper in batches). The edge
 * between two neighbouring corners is projected once, for both (the same floats, so the same
 * result as projecting it for each). */
static void prepare_star(const mikk *m, star *s)
{
    s->normal_usable = vertex_normal(m, s->vertex, &s->normal);
    if (!s->normal_usable) {
        return; /* a zero normal: no tangent plane; the corners get the fallback */
    }
    const float *positions = m->in->positions;
    vec3 n = s->normal, p1 = vec3_load(&positions[3 * s->vertex]);
    uint32_t count = s->count;
    for (uint32_t i = 0; i < count; i++) {
        const frame *f = &m->frames[s->corner[i] / 3];
        set_star_vector(s, i, vec3_sub(vec3_load(&positions[3 * s->next[i]]), p1));
        set_star_vector(s, count + i, f->os);
        set_star_vector(s, 2 * (size_t)count + i, f->ot);
    }
    project_all(s->x, s->y, s->z, 3 * count, n);
    for (uint32_t i = 0; i < count; i++) {
        if ((s->flags[i] & FLAG_GROUP_WITH_ANY)) {
            continue; /* takes no part in sums */
        }
        vec3 v1 = s->right[i] != NONE
                      ? edge_of(s, s->right[i])
                      : vec3_project(vec3_sub(vec3_load(&positions[3 * s->prev[i]]), p1), n);
        s->angle[i] = acosf(clamp_cosine(vec3_dot(v1, edge_of(s, i))));
    }
}

typedef struct tspace {
    vec3 os;
    bool orient_preserving;
    bool defined;
} tspace;

/* The angle-weighted sum of the projected tangents of `list` (star positions) that have a UV
 * direction, in the list's order, as the reference adds them. */
static tspace sum_tspace(const star *s, const uint32_t *list, uint32_t count, bool orient)
{
    vec3 sum = {0.0f, 0.0f, 0.0f};
    for (uint32_t k = 0; k < count; k++) {
        uint32_t i = list[k];
        if (!(s->flags[i] & FLAG_GROUP_WITH_ANY)) {
            sum = vec3_add(sum, vec3_scale(s->angle[i], tangent_of(s, i)));
        }
    }
    tspace result = {.orient_preserving = orient};
    result.defined = vec3_not_zero(sum);
    result.os = vec3_normalize(sum);
    return result;
}

/* With the reference's default threshold (180 degrees), two members split only when their
 * projected tangents or bitangents point exactly opposite and neither groups with any. */
static bool members_compatible(const star *s, uint32_t a, uint32_t b)
{
    if (a == b || ((s->flags[a] | s->flags[b]) & FLAG_GROUP_WITH_ANY)) {
        return true;
    }
    return vec3_dot(tangent_of(s, a), tangent_of(s, b)) > -1.0f &&
           vec3_dot(bitangent_of(s, a), bitangent_of(s, b)) > -1.0f;
}

/* A sufficient condition for group_is_one_subgroup, linear instead of quadratic: all tangents
 * within 84 degrees of one member's, and all bitangents of its bitangent. Then no two can point
 * opposite: for unit vectors a, b with a.h >= d and b.h >= d, a.b >= 2 d^2 - 1 = -0.98 (d = 0.1),
 * far from the -1 that splits, whatever the roundings (about 1e-7); a zero or non-finite vector
 * fails the test and leaves the question to the full one. */
static bool group_is_coherent(const star *s, uint32_t count)
{
    uint32_t k = 0;
    while (k < count && (s->flags[s->members[k]] & FLAG_GROUP_WITH_ANY)) {
        k++;
    }
    if (k == count) {
        return true;
    }
    uint32_t h = s->members[k];
    vec3 th = tangent_of(s, h), bh = bitangent_of(s, h);
    for (; k < count; k++) {
        uint32_t i = s->members[k];
        if (!(s->flags[i] & FLAG_GROUP_WITH_ANY) &&
            !(vec3_dot(th, tangent_of(s, i)) >= 0.1f && vec3_dot(bh, bitangent_of(s, i)) >= 0.1f)) {
            return false;
        }
    }
    return true;
}

static bool group_is_one_subgroup(const star *s, uint32_t count)
{
    if (group_is_coherent(s, count)) {
        return true;
    }
    for (uint32_t i = 0; i < count; i++) {
        for (uint32_t j = i + 1; j < count; j++) {
            if (!members_compatible(s, s->members[i], s->members[j])) {
                return false;
            }
        }
    }
    return true;
}

/* A unit vector perpendicular to n (or to +Z when n is unusable), for corners without a tangent. */
static vec3 fallback_tangent(const float *normal)
{
    vec3 n = vec3_normalize(vec3_load(normal));
    if (!vec3_not_zero(n) || !isfinite(n.x + n.y + n.z)) {
        n = (vec3){0.0f, 0.0f, 1.0f};
    }
    vec3 axis = fabsf(n.x) < 0.9f ? (vec3){1.0f, 0.0f, 0.0f} : (vec3){0.0f, 1.0f, 0.0f};
    return vec3_project(axis, n);
}

/* A corner without a tangent: the fallback, perpendicular to its own vertex's normal, w = +1. */
static void store_fallback(mikk *m, uint32_t k, int worker)
{
    vec3 t = fallback_tangent(&m->in->normals[3 * m->in->indices[k]]);
    float *out = &m->out[4 * (size_t)k];
    out[0] = t.x, out[1] = t.y, out[2] = t.z, out[3] = 1.0f;
    if (m->defined) {
        m->defined[k] = 0;
    }
    m->fallbacks[worker].count++;
}

/* Writes a tangent space into the output of the star's corner i (glTF's w is the reference's
 * sign negated), or the fallback where it has none. */
static void store_corner(mikk *m, const star *s, uint32_t i, const tspace *ts, int worker)
{
    uint32_t k = s->corner[i];
    if (i == 0) {
        m->first_defined[s->vertex] = ts->defined; /* what degenerate triangles there copy */
    }
    if (!ts->defined) {
        store_fallback(m, k, worker);
        return;
    }
    float *out = &m->out[4 * (size_t)k];
    out[0] = ts->os.x, out[1] = ts->os.y, out[2] = ts->os.z;
    out[3] = ts->orient_preserving ? -1.0f : 1.0f;
    if (m->defined) {
        m->defined[k] = 1;
    }
}

/* The rare case of opposite tangents in one group: each member's subgroup is the set of members
 * compatible with it. Members with equal sets get equal tangents, so each is evaluated alone. */
static void eval_subgroups(mikk *m, star *s, uint32_t count, bool orient, int worker)
{
    for (uint32_t a = 0; a < count; a++) {
        uint32_t in_subgroup = 0;
        for (uint32_t b = 0; b < count; b++) {
            if (members_compatible(s, s->members[a], s->members[b])) {
                s->subset[in_subgroup++] = s->members[b];
            }
        }
        tspace ts = sum_tspace(s, s->subset, in_subgroup, orient);
        store_corner(m, s, s->members[a], &ts, worker);
    }
}

/* The tangent of the group in s->members, written to its corners. */
static void eval_group(mikk *m, star *s, uint32_t count, bool orient, int worker)
{
    if (!s->normal_usable) {
        tspace none = {.defined = false};
        for (uint32_t k = 0; k < count; k++) {
            store_corner(m, s, s->members[k], &none, worker);
        }
        return;
    }
    /* Bitangents matter only to split subgroups, which takes two members. */
    if (count > 1) {
        if (!group_is_one_subgroup(s, count)) {
            eval_subgroups(m, s, count, orient, worker);
            return;
        }
    }
    tspace ts = sum_tspace(s, s->members, count, orient);
    for (uint32_t k = 0; k < count; k++) {
        store_corner(m, s, s->members[k], &ts, worker);
    }
}

static bool orient_of(const mikk *m, uint32_t corner)
{
    return (m->flags[corner / 3] & FLAG_ORIENT_PRESERVING) != 0;
}

/* The stars without group-with-any triangles, [begin, end) of the vertices: their groups, in
 * the order of their first corners, and the groups' tangents. */
static void star_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    mikk *m = user;
    if (!m->scratch[worker].block && !alloc_star(&m->scratch[worker], m->largest_star, m->largest_star)) {
        m->failed[worker] = true;
    }
    if (m->failed[worker]) {
        return;
    }
    /* A copy on this thread's stack: the star's fields change at every vertex, and the workers'
     * scratch structs lie side by side, sharing cache lines. */
    star local = m->scratch[worker], *s = &local;
    uint32_t groups = 0;
    for (uint32_t v = begin; v < end; v++) {
        if (m->star_start[v] == m->star_start[v + 1]) {
            continue;
        }
        if (gather_star(m, v, s)) {
            m->star_with_any[v] = 1;
            continue;
        }
        link_star(s);
        prepare_star(m, s);
        memset(s->grouped, 0, s->count);
        for (uint32_t i = 0; i < s->count; i++) {
            if (!s->grouped[i]) {
                bool orient = (s->flags[i] & FLAG_ORIENT_PRESERVING) != 0;
                uint32_t count = flood_group(m, s, i, orient);
                eval_group(m, s, count, orient, worker);
                groups++;
            }
        }
    }
    m->groups[worker] += groups;
}

/* The corners at the stars left for later, where a group may start: those of triangles with a
 * UV direction, ascending, which is the order the reference starts its groups in. */
static uint32_t *with_any_starts(const mikk *m, uint32_t *count)
{
    uint32_t n = 0;
    for (uint32_t v = 0; v < m->in->vertex_count; v++) {
        if (m->star_with_any[v]) {
            n += m->star_start[v + 1] - m->star_start[v];
        }
    }
    uint32_t *starts = malloc((size_t)n * sizeof *starts + 1);
    if (!starts) {
        return NULL;
    }
    n = 0;
    for (uint32_t v = 0; v < m->in->vertex_count; v++) {
        if (m->star_with_any[v]) {
            for (uint32_t e = m->star_start[v]; e < m->star_start[v + 1]; e++) {
                if (!(m->flags[m->star[e] / 3] & FLAG_GROUP_WITH_ANY)) {
                    starts[n++] = m->star[e];
                }
            }
        }
    }
    qsort(starts, n, sizeof *starts, compare_corners);
    *count = n;
    return starts;
}

/* Corner k's position in its vertex's (ascending) list. */
static uint32_t star_position(const mikk *m, uint32_t v, uint32_t k)
{
    uint32_t low = m->star_start[v], high = m->star_start[v + 1];
    while (high - low > 1) {
        uint32_t middle = low + (high - low) / 2;
        if (m->star[middle] <= k) {
            low = middle;
        } else {
            high = middle;
        }
    }
    return low - m->star_start[v];
}

/* The stars next to group-with-any triangles, one group at a time in the reference's order, so
 * that each such triangle takes the orientation of the first group that reaches it. Their
 * neighbours, angles and projected tangents do not change from group to group: each star is
 * prepared once, into `store` at offset[v]. */
static bool eval_with_any_stars(mikk *m)
{
    uint32_t n = m->in->vertex_count, start_count = 0;
    uint32_t *offset = malloc((size_t)n * sizeof *offset + 1);
    uint32_t *starts = with_any_starts(m, &start_count);
    size_t entries = 0;
    for (uint32_t v = 0; offset && v < n; v++) {
        if (m->star_with_any[v]) {
            offset[v] = (uint32_t)entries;
            entries += m->star_start[v + 1] - m->star_start[v];
        }
    }
    star store = {0}, scratch = {0};
    bool ok = offset && starts && alloc_star(&store, entries, 0) &&
              alloc_star(&scratch, 0, m->largest_star);
    for (uint32_t v = 0; ok && v < n; v++) {
        if (m->star_with_any[v]) {
            star s = star_in_store(m, &store, &scratch, v, offset[v]);
            gather_star(m, v, &s);
            link_star(&s);
            prepare_star(m, &s);
            memset(s.grouped, 0, s.count);
        }
    }
    for (uint32_t g = 0; ok && g < start_count; g++) {
        uint32_t k = starts[g], v = m->welded[k];
        star s = star_in_store(m, &store, &scratch, v, offset[v]);
        uint32_t i = star_position(m, v, k);
        if (s.grouped[i]) {
            continue;
        }
        s.normal_usable = vertex_normal(m, v, &s.normal);
        bool orient = orient_of(m, k);
        uint32_t count = flood_group(m, &s, i, orient);
        eval_group(m, &s, count, orient, 0);
        m->groups[0]++;
    }
    for (uint32_t v = 0; ok && v < n; v++) {
        if (!m->star_with_any[v]) {
            continue;
        }
        star s = star_in_store(m, &store, &scratch, v, offset[v]);
        tspace none = {.defined = false};
        for (uint32_t i = 0; i < m->star_start[v + 1] - m->star_start[v]; i++) {
            if (!s.grouped[i]) {
                store_corner(m, &s, i, &none, 0); /* a group-with-any corner no group reached */
            }
        }
    }
    free_star(&store);
    free_star(&scratch);
    free(starts);
    free(offset);
    return ok;
}

/* ---- 7. degenerate triangles -------------------------------------------------------------------------- */

/* A degenerate triangle's corner takes the tangent of the first good corner at its vertex (the
 * first of the vertex's list), or the fallback where that has none. */
static void degenerate_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    mikk *m = user;
    for (uint32_t t = begin; t < end; t++) {
        if (!(m->flags[t] & FLAG_DEGENERATE)) {
            continue;
        }
        for (uint32_t k = 3 * t; k < 3 * t + 3; k++) {
            uint32_t v = m->welded[k], first = m->star_start[v];
            if (first < m->star_start[v + 1] && m->first_defined[v]) {
                memcpy(&m->out[4 * (size_t)k], &m->out[4 * (size_t)m->star[first]], 4 * sizeof(float));
                if (m->defined) {
                    m->defined[k] = 1;
                }
            } else {
                store_fallback(m, k, worker);
            }
        }
    }
}

/* ---- output ------------------------------------------------------------------------------------------------ */

static void end_phase(bvi_mikk_stats *stats, bvi_mikk_phase phase, double *clock)
{
    double now = now_ms();
    stats->phase_ms[phase] = now - *clock;
    *clock = now;
}

/* Carves the working arrays out of one arena; the weld's arrays share their memory with the
 * stars', which are built after them, so that fewer fresh pages are touched. */
static bool alloc_mikk(mikk *m, arena *a)
{
    size_t n = m->in->vertex_count, t = m->triangle_count;
    size_t weld_bytes = 2 * aligned_size(n * sizeof(uint32_t)) +
                        aligned_size(slot_bound(m->in->vertex_count, m->workers) * sizeof(uint64_t));
    size_t star_bytes = aligned_size((n + 1) * sizeof(uint32_t)) + aligned_size(3 * t * sizeof(uint32_t)) +
                        (m->slices - 1) * aligned_size(n * sizeof(uint32_t));
    size_t shared = weld_bytes > star_bytes ? weld_bytes : star_bytes;
    size_t bytes = aligned_size(shared) + 3 * aligned_size(n) + aligned_size(t) +
                   aligned_size(t * sizeof(frame)) + aligned_size(3 * t * sizeof(uint32_t));
    if (!arena_open(a, bytes)) {
        return false;
    }
    char *common = arena_take(a, shared);
    m->hash = (uint32_t *)(void *)common;
    m->representative = (uint32_t *)(void *)(common + aligned_size(n * sizeof(uint32_t)));
    m->slots = (uint64_t *)(void *)(common + 2 * aligned_size(n * sizeof(uint32_t)));
    m->star_start = (uint32_t *)(void *)common;
    m->star = (uint32_t *)(void *)(common + aligned_size((n + 1) * sizeof(uint32_t)));
    m->star_count[0] = m->star_start;
    char *counts = (char *)m->star + aligned_size(3 * t * sizeof(uint32_t));
    for (uint32_t p = 1; p < m->slices; p++) {
        m->star_count[p] = (uint32_t *)(void *)(counts + (p - 1) * aligned_size(n * sizeof(uint32_t)));
    }
    m->finite = arena_take(a, n);
    m->star_with_any = arena_take(a, n);
    m->first_defined = arena_take(a, n);
    m->flags = arena_take(a, t);
    m->frames = arena_take(a, t * sizeof(frame));
    m->own_welded = arena_take(a, 3 * t * sizeof(uint32_t)); /* touched only where vertices merge */
    return true;
}

bv_result bvi_mikktspace_corners(const bvi_mikk_input *in, float *corner_tangents,
                                 uint8_t *corner_defined, bvi_mikk_stats *stats)
{
    mikk m = {.in = in, .triangle_count = in->index_count / 3, .out = corner_tangents,
              .defined = corner_defined};
    /* Threads pay off only where starting them is small against the work. */
    m.threads = m.triangle_count < 20000 ? 1 : in->threads;
    m.workers = (uint32_t)bvi_thread_count(m.threads);
    m.slices = m.workers < m.triangle_count ? m.workers : m.triangle_count;
    *stats = (bvi_mikk_stats){0};
    if (m.triangle_count == 0) {
        return BV_SUCCESS;
    }
    double clock = now_ms();
    arena a;
    m.scratch = calloc(m.workers, sizeof *m.scratch);
    if (!m.scratch || !alloc_mikk(&m, &a)) {
        free(m.scratch);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    weld_mesh(&m);
    end_phase(stats, BVI_MIKK_WELD, &clock);
    bvi_parallel_for(m.triangle_count, m.threads, init_triangle_range, &m);
    end_phase(stats, BVI_MIKK_TRIANGLES, &clock);
    build_stars(&m);
    end_phase(stats, BVI_MIKK_STARS, &clock);
    bvi_parallel_chunks(m.in->vertex_count, chunk_of(m.in->vertex_count, m.workers), m.threads,
                        star_range, &m);
    for (uint32_t w = 0; w < m.workers; w++) {
        free_star(&m.scratch[w]);
    }
    free(m.scratch);
    bool ok = !any_failed(&m);
    end_phase(stats, BVI_MIKK_GROUPS, &clock);
    if (ok && sum_of(m.with_any, m.workers) > 0) {
        ok = eval_with_any_stars(&m);
    }
    end_phase(stats, BVI_MIKK_WITH_ANY, &clock);
    if (ok) {
        bvi_parallel_chunks(m.triangle_count, chunk_of(m.triangle_count, m.workers), m.threads,
                            degenerate_range, &m);
        end_phase(stats, BVI_MIKK_DEGENERATE, &clock);
        stats->degenerate_triangles = sum_of(m.degenerate, m.workers);
        for (uint32_t w = 0; w < m.workers; w++) {
            stats->fallback_corners += m.fallbacks[w].count;
        }
        stats->groups = sum_of(m.groups, m.workers);
    }
    arena_release r;
    if (plan_release(&a, m.workers, &r)) {
        bvi_parallel_for(m.workers, m.threads, release_range, &r);
    }
    arena_close(&a);
    return ok ? BV_SUCCESS : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
}
