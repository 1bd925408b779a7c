/* Internal: MikkTSpace-compatible tangents per triangle corner (mikk_tangents.c, our own code). */
#ifndef BV_MIKKTSPACE_H
#define BV_MIKKTSPACE_H

#include "bumpview.h"

typedef struct bvi_mikk_input {
    const float *positions; /* xyz per vertex */
    const float *normals;   /* xyz per vertex */
    const float *uvs;       /* the normal texture's coordinates per vertex, glTF's convention */
    uint32_t vertex_count;
    const uint32_t *indices; /* 3 per triangle */
    uint32_t index_count;
    int threads; /* 0: one per core; 1: the calling thread only */
} bvi_mikk_input;

/* The stages of bvi_mikktspace_corners, timed for benchmarks (bvi_mikk_stats.phase_ms). */
typedef enum bvi_mikk_phase {
    BVI_MIKK_WELD,        /* hashing vertices, merging equal ones */
    BVI_MIKK_TRIANGLES,   /* per-triangle tangent, bitangent, orientation */
    BVI_MIKK_STARS,       /* each welded vertex's list of corners */
    BVI_MIKK_GROUPS,      /* around each vertex: neighbours, groups and their tangents */
    BVI_MIKK_WITH_ANY,    /* the vertices next to triangles without UV direction, in order */
    BVI_MIKK_DEGENERATE,  /* degenerate triangles' corners */
    BVI_MIKK_PHASE_COUNT
} bvi_mikk_phase;

extern const char *const bvi_mikk_phase_names[BVI_MIKK_PHASE_COUNT];

typedef struct bvi_mikk_stats {
    uint32_t degenerate_triangles; /* two corners alike, or non-finite data */
    uint32_t fallback_corners;     /* no tangent defined: a perpendicular to the normal instead */
    uint32_t groups;
    double phase_ms[BVI_MIKK_PHASE_COUNT]; /* wall time of each stage */
} bvi_mikk_stats;

/* Writes 4 floats per corner (index_count x 4): the unit tangent and glTF's w (+1 or -1).
 * `corner_defined`, when not NULL, receives 1 per corner that got a MikkTSpace tangent and 0 per
 * corner that got the fallback. */
bv_result bvi_mikktspace_corners(const bvi_mikk_input *input, float *corner_tangents,
                                 uint8_t *corner_defined, bvi_mikk_stats *stats);

/* A buffer for 4 floats per corner, for bvi_mikktspace_corners: where large, aligned to and
 * advised for transparent huge pages, since faulting in fresh ordinary pages can cost more than
 * generating the tangents. Free it with free(). */
float *bvi_mikk_corner_buffer(size_t corners);

#endif
