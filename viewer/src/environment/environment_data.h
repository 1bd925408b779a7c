/* Internal: what a bv_environment holds, as the renderer uploads it. Made on the CPU by
 * bv_environment_load (prefiltered, or read from the cache, or the embedded neutral studio).
 *
 * Cube faces are in OpenGL's order (+X, -X, +Y, -Y, +Z, -Z), each `edge` x `edge` texels of
 * half-float RGB, rows in memory order as glTexImage2D takes them: texel (s, t) of a face is the
 * direction the OpenGL specification's cube-map table gives for s = (i + 0.5) / edge,
 * t = (j + 0.5) / edge, i the column and j the row in memory. World directions are glTF's
 * (+Y up, +Z toward the default camera); the mapping from an equirectangular file to directions
 * is the Khronos Sample Viewer's, so that a file looks the same in both. */
#ifndef BV_ENVIRONMENT_DATA_H
#define BV_ENVIRONMENT_DATA_H

#include "bumpview.h"

#include <stdint.h>

#define BVI_ENVIRONMENT_MAX_LEVELS 12

/* A cube-map mip chain: level i is max(edge >> i, 1) texels on a side. */
typedef struct bvi_cube_chain {
    int edge, levels;
    uint16_t *level[BVI_ENVIRONMENT_MAX_LEVELS]; /* 6 * e * e * 3 halves each, faces in order */
} bvi_cube_chain;

struct bv_environment {
    /* GGX-prefiltered radiance: level i holds perceptual roughness i / (levels - 1) (level 0 is
     * the environment itself, roughness 0), by filtered importance sampling. */
    bvi_cube_chain specular;
    /* The same for the Charlie sheen distribution, sheen roughness i / (levels - 1). */
    bvi_cube_chain sheen;
    /* The irradiance as 9 real spherical-harmonic coefficients (RGB), already convolved with the
     * clamped cosine and divided by pi: the diffuse light a Lambertian surface of albedo 1 with
     * normal n reflects is sum_k sh[k] * Y_k(n), with Y_k in the order
     * Y00, Y1-1 (y), Y10 (z), Y11 (x), Y2-2 (xy), Y2-1 (yz), Y20 (3z^2 - 1), Y21 (xz),
     * Y22 (x^2 - y^2) and the usual constants 0.282095, 0.488603, 1.092548, 0.315392, 0.546274. */
    float sh[9][3];
    char *name; /* the file's path, or "neutral" */
    /* Unique in the process (never reused, unlike an address): contexts keep what they uploaded
     * under it. */
    uint64_t id;
    bv_environment_stats stats;
};

/* The split-sum lookup table (independent of any environment), made at build time and embedded:
 * `size` x `size` texels of half-float RGB, u = N.V (column, (i + 0.5) / size), v = perceptual
 * roughness (row j, (j + 0.5) / size): R and G the GGX scale and bias of F0 (Karis), B the Charlie
 * sheen's directional albedo (the Sample Viewer's LUT_Charlie). */
typedef struct bvi_brdf_lut {
    int size;
    const uint16_t *texels;
} bvi_brdf_lut;

const bvi_brdf_lut *bvi_brdf_lut_get(void);

#endif
