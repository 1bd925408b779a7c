/* Internal: the GLSL sources of shaders/, embedded at build time (scripts/embed_shaders.cmake)
 * so that the binary runs from any directory. Each lacks its #version line, which the context
 * prepends with the feature #defines. */
#ifndef BV_SHADER_SOURCES_H
#define BV_SHADER_SOURCES_H

extern const char bvi_shader_bump_vert[];
extern const char bvi_shader_bump_frag[];
/* The normal-map decode shared by bump.frag and the decode check, compiled after a
 * NORMAL_FORMAT_* #define (none for RGB8). */
extern const char bvi_shader_normal_decode_glsl[];
/* The decode check (normal_gpu_check.c). */
extern const char bvi_shader_normal_check_vert[];
extern const char bvi_shader_normal_check_frag[];
/* The MSAA resolve on llvmpipe (target_resolve.c), which draws normal_check.vert's triangle. */
extern const char bvi_shader_resolve_frag[];
extern const char bvi_shader_pbr_glsl[];
extern const char bvi_shader_surface_frame_glsl[];
/* Image-based lighting and the tone maps (bump.frag and the sky). */
extern const char bvi_shader_ibl_glsl[];
extern const char bvi_shader_tone_map_glsl[];
/* The environment drawn behind the scene (render/sky.c). */
extern const char bvi_shader_sky_vert[];
extern const char bvi_shader_sky_frag[];
/* The light-path layers, each under its feature's #define. */
extern const char bvi_shader_layers_lightpath_glsl[];
/* The coat layers (ior, specular, clearcoat, sheen), each inside its MATERIAL_* #ifdef. */
extern const char bvi_shader_layers_coat_glsl[];

#endif
