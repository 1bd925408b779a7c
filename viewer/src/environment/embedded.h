/* Internal: what viewer/bake/environment_bake.c makes at build time and the build compiles into
 * the core (generated/environment_embedded.c): the neutral studio, prefiltered, and the
 * split-sum lookup table. */
#ifndef BV_EMBEDDED_H
#define BV_EMBEDDED_H

#include "environment_data.h"

/* The neutral studio's specular edge, and its panorama's width before prefiltering. */
#define BVI_NEUTRAL_SPECULAR_EDGE 128
#define BVI_NEUTRAL_PANORAMA_WIDTH 512

typedef struct bvi_embedded_environment {
    int specular_edge, specular_levels, sheen_edge, sheen_levels;
    const uint16_t *specular[BVI_ENVIRONMENT_MAX_LEVELS];
    const uint16_t *sheen[BVI_ENVIRONMENT_MAX_LEVELS];
    float sh[9][3];
} bvi_embedded_environment;

extern const bvi_embedded_environment bvi_embedded_neutral;
extern const bvi_brdf_lut bvi_embedded_brdf_lut;

#endif
