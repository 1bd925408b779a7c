/* Internal: an equirectangular panorama prefiltered into what a bv_environment holds (the GGX
 * and Charlie cube chains, the irradiance's spherical harmonics), by filtered importance
 * sampling (Krivanek and Colbert, GPU Gems 3 chapter 20). Deterministic: the same panorama and
 * edge give the same halves on any number of threads. */
#ifndef BV_PREFILTER_H
#define BV_PREFILTER_H

#include "environment_data.h"
#include "panorama.h"

/* Bumped whenever the prefilter's output changes, so that cache entries of older builds are
 * never used (environment_cache.c keys on it). */
#define BVI_PREFILTER_VERSION 1

/* Specular edges accepted (powers of two). */
#define BVI_SPECULAR_EDGE_MIN 16
#define BVI_SPECULAR_EDGE_MAX 2048

/* The chains' shapes for a specular edge: the GGX chain goes down to 8 texels, the sheen chain
 * starts at a quarter of the edge (at least 16: its lobes are broad) and goes down to 8. */
void bvi_prefilter_shape(int specular_edge, int *specular_levels, int *sheen_edge, int *sheen_levels);

/* Fills out->specular, out->sheen and out->sh (the chains allocated here). */
bv_result bvi_environment_prefilter(const bvi_panorama *panorama, int specular_edge,
                                    bv_environment *out);

#endif
