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
 * glTF's handedness is the reference's negated: glTF's v runs down the image, the reference's up. */
#include "mikk_tangents.h"

#include "error.h"
#include "parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum {
    FLAG_DEGENERATE = 1u << 0,
    FLAG_ORIENT_PRESERVING = 1u << 1, /* positive UV area */
    FLAG_GROUP_WITH_ANY = 1u << 2,    /* no UV direction: takes the orientation of a group */
};

/* ---- float vectors, as the reference computes them ------------------------------------------- */

typedef struct vec3 {
    float x, y, z;
} vec3;

static vec3 vec3_load(const float *p)
{
    return (vec3){p[0], p[1], p[2]};
}

static vec3 vec3_sub(vec3 a, vec3 b)
{
    return (vec3){a.x - b.x, a.y - b.y, a.z - b.z};
}

static vec3 vec3_add(vec3 a, vec3 b)
{
    return (vec3){a.x + b.x, a.y + b.y, a.z + b.z};
}

static vec3 vec3_scale(float s, vec3 v)
{
    return (vec3){s * v.x, s * v.y, s * v.z};
}

static float vec3_dot(vec3 a, vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* The reference's NotZero: |x| > FLT_MIN, so that denormal-sized values count as zero. */
static bool not_zero(double x)
{
    return fabs(x) > 1.17549435e-38;
}

static bool vec3_not_zero(vec3 v)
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
static vec3 vec3_normalize(vec3 v)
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
static vec3 vec3_project(vec3 v, vec3 n)
{
    return vec3_normalize(vec3_sub(v, vec3_scale(vec3_dot(n, v), n)));
}

typedef struct triangle_info {
    vec3 os, ot; /* unit tangent and bitangent, signed by orientation */
    int32_t neighbor[3]; /* across edge i (corner i to corner i + 1), -1 when none */
    int32_t group[3];    /* the group of corner i, -1 when none */
    uint8_t flags;
} triangle_info;

typedef struct group {
    uint32_t vertex;   /* the welded vertex the group is around */
    uint32_t first;    /* its members in `group_members` */
    uint32_t count;
    bool orient_preserving;
} group;

typedef struct tspace {
    vec3 os;
    bool orient_preserving;
    bool defined;
} tspace;

typedef struct mikk {
    const bvi_mikk_input *in;
    uint32_t triangle_count;
    uint32_t *welded;       /* 3 per triangle: the representative vertex of each corner */
    triangle_info *info;
    uint32_t *incident_start; /* vertex -> its first entry in incident (vertex_count + 1) */
    uint32_t *incident;       /* triangle * 3 + corner, by welded vertex */
    group *groups;
    uint32_t group_count;
    uint32_t *group_members;  /* triangle * 3 + corner, contiguous per group */
    uint32_t member_count;
    uint32_t group_capacity;
    uint32_t *stack;          /* the flood fill's, as deep as the busiest vertex needs */
    uint8_t *finite;          /* per vertex: all its attributes finite */
    float *out;               /* the caller's 4 floats per corner */
    uint8_t *defined;         /* per corner: got a MikkTSpace tangent */
    int threads;              /* for the stages that split over threads */
} mikk;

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

static bool vertex_is_finite(const bvi_mikk_input *in, uint32_t v)
{
    for (int k = 0; k < 3; k++) {
        if (!isfinite(in->positions[3 * v + k]) || !isfinite(in->normals[3 * v + k])) {
            return false;
        }
    }
    return isfinite(in->uvs[2 * v]) && isfinite(in->uvs[2 * v + 1]);
}

/* representative[v]: the first vertex whose position, normal and uv equal v's. */
static bool weld_vertices(const bvi_mikk_input *in, uint32_t *representative, uint8_t *finite)
{
    uint32_t capacity = 1;
    while (capacity < 2 * in->vertex_count + 1) {
        capacity <<= 1;
    }
    uint32_t *slots = malloc((size_t)capacity * sizeof *slots);
    if (!slots) {
        return false;
    }
    memset(slots, 0xff, (size_t)capacity * sizeof *slots);
    for (uint32_t v = 0; v < in->vertex_count; v++) {
        representative[v] = v;
        finite[v] = vertex_is_finite(in, v);
        if (!finite[v]) {
            continue; /* NaN equals nothing, not even itself */
        }
        uint32_t key[8];
        vertex_key(in, v, key);
        uint32_t hash = 2166136261u;
        for (int k = 0; k < 8; k++) {
            hash = (hash ^ key[k]) * 16777619u;
        }
        for (uint32_t slot = hash & (capacity - 1);; slot = (slot + 1) & (capacity - 1)) {
            if (slots[slot] == UINT32_MAX) {
                slots[slot] = v;
                break;
            }
            uint32_t other[8];
            vertex_key(in, slots[slot], other);
            if (memcmp(key, other, sizeof key) == 0) {
                representative[v] = slots[slot];
                break;
            }
        }
    }
    free(slots);
    return true;
}

/* ---- 2, 3. triangles ----------------------------------------------------------------------------- */

static void init_triangle(mikk *m, uint32_t t)
{
    const bvi_mikk_input *in = m->in;
    triangle_info *info = &m->info[t];
    const uint32_t *w = &m->welded[3 * t];
    *info = (triangle_info){.neighbor = {-1, -1, -1}, .group = {-1, -1, -1},
                            .flags = FLAG_GROUP_WITH_ANY};
    bool finite = m->finite[w[0]] && m->finite[w[1]] && m->finite[w[2]];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || !finite) {
        info->flags |= FLAG_DEGENERATE;
        return;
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
        info->flags |= FLAG_ORIENT_PRESERVING;
    }
    if (!not_zero(signed_area)) {
        return;
    }
    float sign = (info->flags & FLAG_ORIENT_PRESERVING) ? 1.0f : -1.0f;
    info->os = vec3_scale(sign, vec3_normalize(os));
    info->ot = vec3_scale(sign, vec3_normalize(ot));
    /* |os| / area in double: the magnitudes only decide whether the triangle has a direction. */
    double area = fabs((double)signed_area);
    double mag_s = sqrt((double)os.x * os.x + (double)os.y * os.y + (double)os.z * os.z) / area;
    double mag_t = sqrt((double)ot.x * ot.x + (double)ot.y * ot.y + (double)ot.z * ot.z) / area;
    if (not_zero(mag_s) && not_zero(mag_t) && isfinite(mag_s) && isfinite(mag_t)) {
        info->flags &= (uint8_t)~FLAG_GROUP_WITH_ANY;
    }
}

static void init_triangle_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    for (uint32_t t = begin; t < end; t++) {
        init_triangle(user, t);
    }
}

/* ---- 4. neighbours ----------------------------------------------------------------------------------- */

static bool build_incidence(mikk *m)
{
    uint32_t n = m->in->vertex_count;
    m->incident_start = calloc((size_t)n + 1, sizeof *m->incident_start);
    m->incident = malloc((size_t)m->triangle_count * 3 * sizeof *m->incident + 1);
    if (!m->incident_start || !m->incident) {
        return false;
    }
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        if (!(m->info[t].flags & FLAG_DEGENERATE)) {
            for (int c = 0; c < 3; c++) {
                m->incident_start[m->welded[3 * t + c] + 1]++;
            }
        }
    }
    for (uint32_t v = 0; v < n; v++) {
        m->incident_start[v + 1] += m->incident_start[v];
    }
    uint32_t *fill = malloc((size_t)n * sizeof *fill + 1);
    if (!fill) {
        return false;
    }
    memcpy(fill, m->incident_start, (size_t)n * sizeof *fill);
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        if (!(m->info[t].flags & FLAG_DEGENERATE)) {
            for (uint32_t c = 0; c < 3; c++) {
                m->incident[fill[m->welded[3 * t + c]]++] = 3 * t + c;
            }
        }
    }
    free(fill);
    return true;
}

/* Pairs each edge with the first free opposite edge (b -> a for a -> b) of another triangle. */
static void find_neighbors(mikk *m)
{
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        triangle_info *info = &m->info[t];
        if (info->flags & FLAG_DEGENERATE) {
            continue;
        }
        for (int e = 0; e < 3; e++) {
            if (info->neighbor[e] >= 0) {
                continue;
            }
            uint32_t a = m->welded[3 * t + e], b = m->welded[3 * t + (e + 1) % 3];
            for (uint32_t k = m->incident_start[b]; k < m->incident_start[b + 1]; k++) {
                uint32_t other = m->incident[k] / 3, corner = m->incident[k] % 3;
                /* corner is b in `other`; its edge b -> next must end at a */
                if (other == t || m->welded[3 * other + (corner + 1) % 3] != a ||
                    m->info[other].neighbor[corner] >= 0) {
                    continue;
                }
                info->neighbor[e] = (int32_t)other;
                m->info[other].neighbor[corner] = (int32_t)t;
                break;
            }
        }
    }
}

/* Writes a tangent space into corner k's output (glTF's w is the reference's sign negated). */
static void store_corner(mikk *m, uint32_t k, const tspace *ts)
{
    float *out = &m->out[4 * (size_t)k];
    out[0] = ts->os.x, out[1] = ts->os.y, out[2] = ts->os.z;
    out[3] = ts->orient_preserving ? -1.0f : 1.0f;
    m->defined[k] = ts->defined;
}

/* ---- 5. groups ------------------------------------------------------------------------------------------ */

static int corner_of(const mikk *m, uint32_t t, uint32_t vertex)
{
    const uint32_t *w = &m->welded[3 * t];
    return w[0] == vertex ? 0 : w[1] == vertex ? 1 : w[2] == vertex ? 2 : -1;
}

/* The reference's recursive assignment, as an explicit stack visited in the same order (the
 * left neighbour's whole subtree before the right one), since the orientation a
 * group-with-any triangle takes depends on which group reaches it first. */
static void flood_group(mikk *m, uint32_t g, uint32_t start_triangle, int start_corner)
{
    group *grp = &m->groups[g];
    uint32_t top = 0;
    triangle_info *start = &m->info[start_triangle];
    start->group[start_corner] = (int32_t)g;
    m->group_members[m->member_count++] = 3 * start_triangle + (uint32_t)start_corner;
    int32_t left = start->neighbor[start_corner], right = start->neighbor[(start_corner + 2) % 3];
    if (right >= 0) m->stack[top++] = (uint32_t)right;
    if (left >= 0) m->stack[top++] = (uint32_t)left;
    while (top > 0) {
        uint32_t t = m->stack[--top];
        triangle_info *info = &m->info[t];
        int c = corner_of(m, t, grp->vertex);
        if (c < 0 || info->group[c] >= 0) {
            continue;
        }
        if ((info->flags & FLAG_GROUP_WITH_ANY) && info->group[0] < 0 && info->group[1] < 0 &&
            info->group[2] < 0) {
            info->flags = (uint8_t)((info->flags & ~FLAG_ORIENT_PRESERVING) |
                                    (grp->orient_preserving ? FLAG_ORIENT_PRESERVING : 0));
        }
        if (((info->flags & FLAG_ORIENT_PRESERVING) != 0) != grp->orient_preserving) {
            continue;
        }
        info->group[c] = (int32_t)g;
        m->group_members[m->member_count++] = 3 * t + (uint32_t)c;
        left = info->neighbor[c];
        right = info->neighbor[(c + 2) % 3];
        if (right >= 0) m->stack[top++] = (uint32_t)right;
        if (left >= 0) m->stack[top++] = (uint32_t)left;
    }
    grp->count = m->member_count - grp->first;
}

static bool build_groups(mikk *m)
{
    uint32_t busiest = 0;
    for (uint32_t v = 0; v < m->in->vertex_count; v++) {
        uint32_t degree = m->incident_start[v + 1] - m->incident_start[v];
        busiest = degree > busiest ? degree : busiest;
    }
    /* Every triangle a fill adds pushes at most two neighbours. */
    m->stack = malloc(((size_t)busiest * 2 + 4) * sizeof *m->stack);
    if (!m->stack) {
        return false;
    }
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        triangle_info *info = &m->info[t];
        if (info->flags & (FLAG_DEGENERATE | FLAG_GROUP_WITH_ANY)) {
            continue;
        }
        for (int c = 0; c < 3; c++) {
            if (info->group[c] >= 0) {
                continue;
            }
            if (m->group_count == m->group_capacity) {
                uint32_t capacity = m->group_capacity ? 2 * m->group_capacity : 1024;
                group *grown = realloc(m->groups, (size_t)capacity * sizeof *grown);
                if (!grown) {
                    return false;
                }
                m->groups = grown;
                m->group_capacity = capacity;
            }
            uint32_t g = m->group_count++;
            m->groups[g] = (group){.vertex = m->welded[3 * t + c],
                                   .first = m->member_count,
                                   .orient_preserving = (info->flags & FLAG_ORIENT_PRESERVING) != 0};
            flood_group(m, g, t, c);
        }
    }
    return true;
}

/* ---- 6. a group's tangent ----------------------------------------------------------------------------- */

/* A group member's tangent and bitangent projected at the group's vertex. */
typedef struct projected {
    vec3 os, ot;
} projected;

/* The angle-weighted sum of the members' projected tangents (p[i], of members[i]) over those
 * that have a UV direction, at the group's vertex. `subset`, when not NULL, lists which members
 * take part (count of them), else all `count` do. */
static tspace eval_tspace(const mikk *m, const uint32_t *members, const projected *p,
                          const uint32_t *subset, uint32_t count, vec3 n, bool orient)
{
    const float *positions = m->in->positions;
    vec3 sum = {0.0f, 0.0f, 0.0f};
    for (uint32_t s = 0; s < count; s++) {
        uint32_t i = subset ? subset[s] : s;
        uint32_t t = members[i] / 3, c = members[i] % 3;
        if (m->info[t].flags & FLAG_GROUP_WITH_ANY) {
            continue;
        }
        vec3 p0 = vec3_load(&positions[3 * m->welded[3 * t + (c + 2) % 3]]);
        vec3 p1 = vec3_load(&positions[3 * m->welded[3 * t + c]]);
        vec3 p2 = vec3_load(&positions[3 * m->welded[3 * t + (c + 1) % 3]]);
        vec3 v1 = vec3_project(vec3_sub(p0, p1), n), v2 = vec3_project(vec3_sub(p2, p1), n);
        float cosine = fmaxf(-1.0f, fminf(1.0f, vec3_dot(v1, v2)));
        float angle = acosf(cosine);
        sum = vec3_add(sum, vec3_scale(angle, p[i].os));
    }
    tspace result = {.orient_preserving = orient};
    result.defined = vec3_not_zero(sum);
    result.os = vec3_normalize(sum);
    return result;
}

/* With the reference's default threshold (180 degrees), two members split only when their
 * projected tangents or bitangents point exactly opposite and neither groups with any. */
static bool members_compatible(const mikk *m, const uint32_t *members, const projected *p,
                               uint32_t a, uint32_t b)
{
    uint32_t ta = members[a] / 3, tb = members[b] / 3;
    if (ta == tb || ((m->info[ta].flags | m->info[tb].flags) & FLAG_GROUP_WITH_ANY)) {
        return true;
    }
    return vec3_dot(p[a].os, p[b].os) > -1.0f && vec3_dot(p[a].ot, p[b].ot) > -1.0f;
}

static bool group_is_one_subgroup(const mikk *m, const group *g, const projected *p)
{
    const uint32_t *members = &m->group_members[g->first];
    for (uint32_t i = 0; i < g->count; i++) {
        for (uint32_t j = i + 1; j < g->count; j++) {
            if (!members_compatible(m, members, p, i, j)) {
                return false;
            }
        }
    }
    return true;
}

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

/* The rare case of opposite tangents in one group: each member's subgroup is the set of members
 * compatible with it. Members with equal sets get equal tangents, so each is evaluated alone. */
static void eval_subgroups(mikk *m, const group *g, vec3 n, const projected *p, uint32_t *scratch)
{
    const uint32_t *members = &m->group_members[g->first];
    for (uint32_t i = 0; i < g->count; i++) {
        uint32_t count = 0;
        for (uint32_t j = 0; j < g->count; j++) {
            if (members_compatible(m, members, p, i, j)) {
                scratch[count++] = j;
            }
        }
        tspace ts = eval_tspace(m, members, p, scratch, count, n, g->orient_preserving);
        store_corner(m, members[i], &ts);
    }
}

typedef struct eval_work {
    mikk *m;
    uint32_t largest; /* members of the largest group */
    bool failed;
} eval_work;

/* Groups [begin, end): each writes only its own members' corners, so slices run in parallel. */
static void eval_group_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    eval_work *work = user;
    mikk *m = work->m;
    uint32_t *scratch = malloc((size_t)work->largest * sizeof *scratch + 1);
    projected *p = malloc((size_t)work->largest * sizeof *p + 1);
    if (!scratch || !p) {
        free(scratch);
        free(p);
        work->failed = true;
        return;
    }
    for (uint32_t gi = begin; gi < end; gi++) {
        const group *g = &m->groups[gi];
        const uint32_t *members = &m->group_members[g->first];
        vec3 n;
        if (!vertex_normal(m, g->vertex, &n)) {
            continue; /* a zero normal: no tangent plane; the corners get the fallback */
        }
        /* Bitangents matter only to split subgroups, which takes two members. */
        for (uint32_t i = 0; i < g->count; i++) {
            const triangle_info *info = &m->info[members[i] / 3];
            p[i].os = vec3_project(info->os, n);
            p[i].ot = g->count > 1 ? vec3_project(info->ot, n) : info->ot;
        }
        if (g->count > 1 && !group_is_one_subgroup(m, g, p)) {
            eval_subgroups(m, g, n, p, scratch);
            continue;
        }
        tspace ts = eval_tspace(m, members, p, NULL, g->count, n, g->orient_preserving);
        for (uint32_t i = 0; i < g->count; i++) {
            store_corner(m, members[i], &ts);
        }
    }
    free(scratch);
    free(p);
}

static bool eval_groups(mikk *m)
{
    eval_work work = {.m = m};
    for (uint32_t gi = 0; gi < m->group_count; gi++) {
        work.largest = m->groups[gi].count > work.largest ? m->groups[gi].count : work.largest;
    }
    bvi_parallel_for(m->group_count, m->threads, eval_group_range, &work);
    return !work.failed;
}

/* ---- 7. degenerate triangles -------------------------------------------------------------------------- */

static bool copy_to_degenerate(mikk *m)
{
    uint32_t n = m->in->vertex_count;
    uint32_t *first_good = malloc((size_t)n * sizeof *first_good + 1);
    if (!first_good) {
        return false;
    }
    memset(first_good, 0xff, (size_t)n * sizeof *first_good);
    for (uint32_t k = 0; k < 3 * m->triangle_count; k++) {
        if (!(m->info[k / 3].flags & FLAG_DEGENERATE) && first_good[m->welded[k]] == UINT32_MAX) {
            first_good[m->welded[k]] = k;
        }
    }
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        if (!(m->info[t].flags & FLAG_DEGENERATE)) {
            continue;
        }
        for (uint32_t c = 0; c < 3; c++) {
            uint32_t source = first_good[m->welded[3 * t + c]];
            if (source != UINT32_MAX) {
                memcpy(&m->out[4 * (size_t)(3 * t + c)], &m->out[4 * (size_t)source], 4 * sizeof(float));
                m->defined[3 * t + c] = m->defined[source];
            }
        }
    }
    free(first_good);
    return true;
}

/* ---- output ------------------------------------------------------------------------------------------------ */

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

/* Corners without a tangent get the fallback, with w = +1. */
static void fill_undefined(mikk *m, uint32_t *fallbacks)
{
    for (uint32_t k = 0; k < 3 * m->triangle_count; k++) {
        if (!m->defined[k]) {
            vec3 t = fallback_tangent(&m->in->normals[3 * m->in->indices[k]]);
            float *out = &m->out[4 * (size_t)k];
            out[0] = t.x, out[1] = t.y, out[2] = t.z, out[3] = 1.0f;
            (*fallbacks)++;
        }
    }
}

static void free_mikk(mikk *m)
{
    free(m->welded);
    free(m->info);
    free(m->incident_start);
    free(m->incident);
    free(m->groups);
    free(m->group_members);
    free(m->stack);
    free(m->finite);
}

bv_result bvi_mikktspace_corners(const bvi_mikk_input *in, float *corner_tangents,
                                 uint8_t *corner_defined, bvi_mikk_stats *stats)
{
    mikk m = {.in = in, .triangle_count = in->index_count / 3, .out = corner_tangents};
    /* Threads pay off only where starting them is small against the work. */
    m.threads = m.triangle_count < 20000 ? 1 : in->threads;
    *stats = (bvi_mikk_stats){0};
    size_t corners = (size_t)m.triangle_count * 3;
    uint8_t *own_defined = corner_defined ? NULL : malloc(corners + 1);
    m.defined = corner_defined ? corner_defined : own_defined;
    uint32_t *representative = malloc((size_t)in->vertex_count * sizeof *representative + 1);
    m.finite = malloc((size_t)in->vertex_count + 1);
    m.welded = malloc(corners * sizeof *m.welded + 1);
    m.info = malloc((size_t)m.triangle_count * sizeof *m.info + 1);
    m.group_members = malloc(corners * sizeof *m.group_members + 1);
    bool ok = m.defined && representative && m.finite && m.welded && m.info && m.group_members &&
              weld_vertices(in, representative, m.finite);
    if (ok) {
        memset(m.defined, 0, corners);
        for (size_t k = 0; k < corners; k++) {
            m.welded[k] = representative[in->indices[k]];
        }
        bvi_parallel_for(m.triangle_count, m.threads, init_triangle_range, &m);
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            stats->degenerate_triangles += (m.info[t].flags & FLAG_DEGENERATE) != 0;
        }
        ok = build_incidence(&m);
    }
    free(representative);
    if (ok) {
        find_neighbors(&m);
        ok = build_groups(&m) && eval_groups(&m) && copy_to_degenerate(&m);
    }
    if (ok) {
        fill_undefined(&m, &stats->fallback_corners);
        stats->groups = m.group_count;
    }
    free_mikk(&m);
    free(own_defined);
    return ok ? BV_SUCCESS : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
}
