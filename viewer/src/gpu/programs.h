/* Internal: shader variants. Each primitive's program is compiled from the embedded sources with
 * a #define per feature it uses, once per context, so nothing is paid for an unused feature. */
#ifndef BV_PROGRAMS_H
#define BV_PROGRAMS_H

#include "bumpview.h"
#include "gl.h"
#include "util/log.h"

#include <stdint.h>

typedef enum bvi_feature {
    BVI_FEATURE_NORMAL_MAP = 1u << 0,
    BVI_FEATURE_BASE_COLOR_TEXTURE = 1u << 1,
    BVI_FEATURE_DERIVATIVE_TBN = 1u << 2, /* tangent frame from screen-space derivatives */
    /* The normal map's storage (none of the three: RGB8); at most one is set. */
    BVI_FEATURE_NORMAL_RG = 1u << 3,    /* rg8, bc5, bc5-driver: z rebuilt */
    BVI_FEATURE_NORMAL_OCT = 1u << 4,   /* oct8 */
    BVI_FEATURE_NORMAL_FLOAT = 1u << 5, /* rgb16f */
    BVI_FEATURE_TOKSVIG = 1u << 6,      /* specular exponent (roughness) from Toksvig's factor */
    BVI_FEATURE_METALLIC_ROUGHNESS_TEXTURE = 1u << 7,
    BVI_FEATURE_OCCLUSION_TEXTURE = 1u << 8,
    BVI_FEATURE_EMISSIVE_TEXTURE = 1u << 9,
    BVI_FEATURE_VERTEX_COLOR = 1u << 10,
    BVI_FEATURE_UV1 = 1u << 11,               /* some texture reads TEXCOORD_1 */
    BVI_FEATURE_TEXTURE_TRANSFORM = 1u << 12, /* some texture has KHR_texture_transform */
    BVI_FEATURE_ALPHA_MASK = 1u << 13,
    BVI_FEATURE_ALPHA_BLEND = 1u << 14,
    BVI_FEATURE_UNLIT = 1u << 15,             /* KHR_materials_unlit */
    BVI_FEATURE_DOUBLE_SIDED = 1u << 16,
    BVI_FEATURE_SHADING_PBR = 1u << 17,       /* else the lecture's Blinn-Phong */
} bvi_feature;

/* Bits above 31, as 64-bit constants. Blocks: 23-26 lighting (environment, sky, AgX), 27-37 the
 * coat layers (ior, specular, clearcoat, sheen), 38-47 the light-path layers (transmission,
 * volume, dispersion, iridescence, anisotropy), 48-51 the debug view. */
#define BVI_FEATURE_BIT(n) ((uint64_t)1 << (n))
/* PBR's tone map other than PBR Neutral (at most one is set). */
#define BVI_FEATURE_TONE_MAP_ACES BVI_FEATURE_BIT(21)
#define BVI_FEATURE_TONE_MAP_NONE BVI_FEATURE_BIT(22)
#define BVI_FEATURE_TONE_MAP_AGX BVI_FEATURE_BIT(23)
#define BVI_FEATURE_ENVIRONMENT BVI_FEATURE_BIT(24) /* image-based lighting */
/* The light-path layers (render/layer_uniforms_lightpath.c): each layer's bit, then its textures'. */
#define BVI_FEATURE_TRANSMISSION BVI_FEATURE_BIT(38)
#define BVI_FEATURE_VOLUME BVI_FEATURE_BIT(39)
#define BVI_FEATURE_DISPERSION BVI_FEATURE_BIT(40)
#define BVI_FEATURE_IRIDESCENCE BVI_FEATURE_BIT(41)
#define BVI_FEATURE_ANISOTROPY BVI_FEATURE_BIT(42)
#define BVI_FEATURE_TRANSMISSION_TEXTURE BVI_FEATURE_BIT(43)
#define BVI_FEATURE_THICKNESS_TEXTURE BVI_FEATURE_BIT(44)
#define BVI_FEATURE_IRIDESCENCE_TEXTURE BVI_FEATURE_BIT(45)
#define BVI_FEATURE_IRIDESCENCE_THICKNESS_TEXTURE BVI_FEATURE_BIT(46)
#define BVI_FEATURE_ANISOTROPY_TEXTURE BVI_FEATURE_BIT(47)
/* The opaque scene drawn for transmissive surfaces to refract (render/transmission_pass.c):
 * linear radiance, neither exposed nor tone mapped. Above the view's bits: 38-47 are full. */
#define BVI_FEATURE_LINEAR_OUTPUT BVI_FEATURE_BIT(52)
/* The coat layers (27-37): each layer's bit, and one per texture it samples (only with it). */
#define BVI_FEATURE_IOR BVI_FEATURE_BIT(27)       /* KHR_materials_ior */
#define BVI_FEATURE_SPECULAR BVI_FEATURE_BIT(28)  /* KHR_materials_specular */
#define BVI_FEATURE_SPECULAR_TEXTURE BVI_FEATURE_BIT(29)
#define BVI_FEATURE_SPECULAR_COLOR_TEXTURE BVI_FEATURE_BIT(30)
#define BVI_FEATURE_CLEARCOAT BVI_FEATURE_BIT(31) /* KHR_materials_clearcoat */
#define BVI_FEATURE_CLEARCOAT_TEXTURE BVI_FEATURE_BIT(32)
#define BVI_FEATURE_CLEARCOAT_ROUGHNESS_TEXTURE BVI_FEATURE_BIT(33)
#define BVI_FEATURE_CLEARCOAT_NORMAL_MAP BVI_FEATURE_BIT(34) /* through the normal-map path */
#define BVI_FEATURE_SHEEN BVI_FEATURE_BIT(35)     /* KHR_materials_sheen */
#define BVI_FEATURE_SHEEN_COLOR_TEXTURE BVI_FEATURE_BIT(36)
#define BVI_FEATURE_SHEEN_ROUGHNESS_TEXTURE BVI_FEATURE_BIT(37)
/* Skinning and morphing in the vertex shader (render/scene_gpu.c, shaders/bump.vert): only a
 * draw that skins or morphs its primitive compiles them. */
#define BVI_FEATURE_SKIN BVI_FEATURE_BIT(53)
#define BVI_FEATURE_MORPH BVI_FEATURE_BIT(54)
/* The debug view (bv_debug_view). */
#define BVI_FEATURE_VIEW_SHIFT 48
#define BVI_FEATURE_VIEW_MASK ((uint64_t)15 << BVI_FEATURE_VIEW_SHIFT)

/* The storage feature bit of a normal format (0 for RGB8). */
uint32_t bvi_normal_format_feature(bv_normal_format format);

/* Texture units, fixed so that the renderer and every variant agree (OpenGL 4.5 guarantees 16
 * per stage; llvmpipe and desktop drivers have 32). */
enum {
    BVI_UNIT_BASE_COLOR = 0,
    BVI_UNIT_NORMAL,
    BVI_UNIT_TOKSVIG,
    BVI_UNIT_METALLIC_ROUGHNESS,
    BVI_UNIT_OCCLUSION,
    BVI_UNIT_EMISSIVE,
    BVI_UNIT_REFERENCE_NORMAL, /* the error view's rgb16f reference */
    /* Image-based lighting. */
    BVI_UNIT_ENVIRONMENT_SPECULAR = 7, /* GGX-prefiltered cube chain */
    BVI_UNIT_ENVIRONMENT_SHEEN = 8,    /* Charlie-prefiltered cube chain */
    BVI_UNIT_BRDF_LUT = 9,
    /* The coat layers (ior, specular, clearcoat, sheen). */
    BVI_UNIT_SPECULAR = 10,
    BVI_UNIT_SPECULAR_COLOR = 11,
    BVI_UNIT_CLEARCOAT = 12,
    BVI_UNIT_CLEARCOAT_ROUGHNESS = 13,
    BVI_UNIT_CLEARCOAT_NORMAL = 14,
    BVI_UNIT_SHEEN_COLOR = 15,
    BVI_UNIT_SHEEN_ROUGHNESS = 16,
    /* The light-path layers (transmission, volume, iridescence, anisotropy). */
    BVI_UNIT_TRANSMISSION = 17,
    BVI_UNIT_THICKNESS = 18,
    BVI_UNIT_IRIDESCENCE = 19,
    BVI_UNIT_IRIDESCENCE_THICKNESS = 20,
    BVI_UNIT_ANISOTROPY = 21,
    BVI_UNIT_TRANSMISSION_FRAMEBUFFER = 22, /* the opaque scene behind, for refraction */
    /* Uploads bind (and unbind) through this unit, which no shader samples, so that making a
     * texture never disturbs the bindings of the draw being set up. */
    BVI_UNIT_UPLOAD = 23,
    /* The vertex stage's buffer textures: joint matrices and morph-target deltas. */
    BVI_UNIT_JOINTS = 24,
    BVI_UNIT_MORPH_TARGETS = 25,
};

/* Vertex attribute locations, as in shaders/bump.vert. */
enum {
    BVI_ATTRIBUTE_POSITION = 0,
    BVI_ATTRIBUTE_NORMAL,
    BVI_ATTRIBUTE_TANGENT,
    BVI_ATTRIBUTE_UV0,
    BVI_ATTRIBUTE_UV1,
    BVI_ATTRIBUTE_COLOR,
    BVI_ATTRIBUTE_JOINTS0, /* JOINTS_n as unsigned integers, WEIGHTS_n as floats, 4 each */
    BVI_ATTRIBUTE_JOINTS1,
    BVI_ATTRIBUTE_WEIGHTS0,
    BVI_ATTRIBUTE_WEIGHTS1,
};

/* What the vertex shader deforms: joint influences per vertex (two JOINTS_n/WEIGHTS_n sets) and
 * morph targets per draw (weights in a uniform array). More, and the scene is posed on the CPU. */
#define BVI_GPU_MAX_INFLUENCES 8
#define BVI_GPU_MAX_MORPH_TARGETS 64

#define BVI_MAX_LIGHTS 8

typedef struct bvi_program {
    uint64_t features; /* bvi_feature bits and the view */
    GLuint program;
    GLint u_model, u_normal_matrix, u_view_projection, u_eye_position;
    GLint u_base_color, u_metallic, u_roughness, u_normal_scale, u_occlusion_strength;
    GLint u_emissive, u_alpha_cutoff, u_shininess, u_ambient, u_error_scale, u_green_sign;
    GLint u_exposure;
    GLint u_uv_set, u_uv_transform;
    GLint u_light_count, u_light_type, u_light_position, u_light_direction, u_light_radiance;
    GLint u_light_range, u_light_cone;
    GLint u_environment_specular_lod, u_environment_sheen_lod, u_environment_sh;
    GLint u_environment_intensity, u_environment_rotation;
    /* The light-path layers (render/layer_uniforms_lightpath.c). */
    GLint u_transmission_factor, u_transmission_levels, u_thickness_factor, u_attenuation_color;
    GLint u_attenuation_distance, u_dispersion, u_iridescence_factor, u_iridescence_ior;
    GLint u_iridescence_thickness, u_anisotropy_strength, u_anisotropy_rotation;
    /* The coat layers (render/layer_uniforms_coat.c). */
    GLint u_ior, u_specular_factor, u_specular_color_factor, u_clearcoat_factor;
    GLint u_clearcoat_roughness, u_clearcoat_normal_scale, u_sheen_color, u_sheen_roughness;
    /* Skinning and morphing (BVI_FEATURE_SKIN, BVI_FEATURE_MORPH). */
    GLint u_morph_weights, u_morph_target_count, u_morph_vertex_count;
} bvi_program;

/* One shader stage from its source parts (the #version line first), or 0 with the log in
 * bv_last_error; and two stages linked into a program (0 on failure, the shaders kept). */
GLuint bvi_shader_compile(GLenum stage, const char *const *parts, GLsizei count, const char *name);
GLuint bvi_program_link(GLuint vertex, GLuint fragment);
/* Both stages compiled and linked, the shaders deleted; BV_ERROR_GL with the log on failure. */
bv_result bvi_program_build(const char *const *vertex_parts, GLsizei vertex_count,
                            const char *const *fragment_parts, GLsizei fragment_count,
                            const char *name, GLuint *out_program);
/* The #define that selects a format's decode in shaders/normal_decode.glsl ("" for RGB8). */
const char *bvi_normal_format_define(bv_normal_format format);

#define BVI_MAX_PROGRAMS 256

/* The programs built in one context (gpu/context.h keeps one per context). */
typedef struct bvi_program_cache {
    const char *glsl_version_line; /* the context's (bvi_gl_caps) */
    bvi_log_sink log;              /* --verbose names each variant built */
    bvi_program programs[BVI_MAX_PROGRAMS];
    int program_count;
    /* The MSAA resolve's program for resolve_samples samples (render/target_resolve.c), built on
     * the first resolve that needs it, and the empty vertex array it draws with. */
    GLuint resolve_program, resolve_vertex_array;
    int resolve_samples;
} bvi_program_cache;

/* The program for `features`, compiled and cached on first use. */
bv_result bvi_program_get(bvi_program_cache *cache, uint64_t features,
                          const bvi_program **out_program);
/* Deletes every program of the cache; its context must be current. */
void bvi_program_cache_release(bvi_program_cache *cache);

#endif
