/* Internal: a view's image-based lighting, set up once per bv_render: the environment's textures
 * bound, its rotation, intensity and irradiance ready for each program's uniforms, and the sky
 * drawn behind the scene. */
#ifndef BV_VIEW_LIGHTING_H
#define BV_VIEW_LIGHTING_H

#include "gpu/context.h"

typedef struct bvi_view_lighting {
    const bv_environment *environment; /* NULL: the uniform ambient */
    float rotation[9];                 /* world direction -> the environment's, column-major */
    float intensity;
    float sh[9][3];                    /* the environment's, times the intensity */
    float specular_lod, sheen_lod;     /* each chain's levels - 1 */
} bvi_view_lighting;

/* Binds the lookup table (PBR) and the environment's chains for the view's draws. */
bv_result bvi_view_lighting_begin(bv_context *context, const bv_view_desc *desc,
                                  bvi_view_lighting *out);
/* The environment's uniforms of a program with the ENVIRONMENT feature. */
void bvi_view_lighting_set_uniforms(const bvi_program *program, const bvi_view_lighting *lighting);
/* The environment behind the scene (desc->sky), into the bound framebuffer, before the draws. */
bv_result bvi_view_lighting_draw_sky(bv_context *context, const bvi_view_lighting *lighting,
                                     const bv_view_desc *desc, const float view_projection[16]);

#endif
