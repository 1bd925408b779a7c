/* Internal: shader variants. Each primitive's program is compiled from the embedded sources with
 * a #define per feature it uses, once per context, so nothing is paid for an unused feature. */
#ifndef BV_PROGRAMS_H
#define BV_PROGRAMS_H

#include "bumpview.h"
#include "gl.h"

#include <stdint.h>

typedef enum bvi_feature {
    BVI_FEATURE_NORMAL_MAP = 1u << 0,
    BVI_FEATURE_BASE_COLOR_TEXTURE = 1u << 1,
    BVI_FEATURE_DERIVATIVE_TBN = 1u << 2, /* tangent frame from screen-space derivatives */
    /* The normal map's storage (none of the three: RGB8); at most one is set. */
    BVI_FEATURE_NORMAL_RG = 1u << 3,    /* rg8, bc5, bc5-driver: z rebuilt */
    BVI_FEATURE_NORMAL_OCT = 1u << 4,   /* oct8 */
    BVI_FEATURE_NORMAL_FLOAT = 1u << 5, /* rgb16f */
    BVI_FEATURE_TOKSVIG = 1u << 6,      /* specular exponent scaled by Toksvig's factor */
} bvi_feature;

/* The storage feature bit of a normal format (0 for RGB8). */
uint32_t bvi_normal_format_feature(bv_normal_format format);

/* Texture units, fixed so that the renderer and every variant agree. */
enum { BVI_UNIT_BASE_COLOR = 0, BVI_UNIT_NORMAL = 1, BVI_UNIT_TOKSVIG = 2 };
/* Uploads bind (and unbind) through this unit, which no shader samples, so that making a texture
 * never disturbs the bindings of the draw being set up. */
enum { BVI_UNIT_UPLOAD = 3 };

/* Vertex attribute locations, as in shaders/bump.vert. */
enum { BVI_ATTRIBUTE_POSITION = 0, BVI_ATTRIBUTE_NORMAL, BVI_ATTRIBUTE_TANGENT, BVI_ATTRIBUTE_UV0 };

typedef struct bvi_program {
    uint32_t features; /* bvi_feature bits */
    GLuint program;
    GLint u_model, u_normal_matrix, u_view_projection;
    GLint u_light_direction, u_eye_position, u_light_color;
    GLint u_base_color, u_normal_scale, u_shininess, u_ambient;
} bvi_program;

/* The program for `features`, compiled and cached on first use. */
bv_result bvi_program_get(bv_context *context, uint32_t features, const bvi_program **out_program);
void bvi_programs_destroy(bv_context *context);

#endif
