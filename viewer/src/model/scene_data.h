/* Internal: the plain C scene that loaders produce and the renderer consumes.
 * Everything here is owned by the bvi_scene_data and freed by bvi_scene_data_free. The C++ glue
 * fills and reads these structs too; no C++ type ever appears in them. */
#ifndef BV_SCENE_DATA_H
#define BV_SCENE_DATA_H

#include "bumpview.h"
#include "image_data.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum bvi_wrap {
    BVI_WRAP_REPEAT = 0,
    BVI_WRAP_CLAMP_TO_EDGE,
    BVI_WRAP_MIRRORED_REPEAT,
} bvi_wrap;

/* KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv. */
typedef struct bvi_texture_transform {
    bool present;
    float offset[2];
    float rotation; /* radians, counter-clockwise in UV space */
    float scale[2];
} bvi_texture_transform;

/* A material's use of an image: -1 in `image` means no texture. Filters are glTF's (= OpenGL's)
 * enum values, 0 where the sampler leaves them to the viewer. */
typedef struct bvi_texture_ref {
    int image;
    int texcoord;
    bvi_wrap wrap_s, wrap_t;
    int mag_filter, min_filter;
    bvi_texture_transform transform;
} bvi_texture_ref;

typedef enum bvi_alpha_mode {
    BVI_ALPHA_OPAQUE = 0,
    BVI_ALPHA_MASK,
    BVI_ALPHA_BLEND,
} bvi_alpha_mode;

typedef struct bvi_material {
    float base_color_factor[4]; /* linear */
    bvi_texture_ref base_color_texture; /* sRGB */
    float metallic_factor, roughness_factor;
    bvi_texture_ref metallic_roughness_texture; /* linear: G roughness, B metallic */
    bvi_texture_ref normal_texture;     /* linear, tangent space, RGB = (n + 1) / 2 */
    float normal_scale;
    bvi_texture_ref occlusion_texture;  /* linear, R */
    float occlusion_strength;
    bvi_texture_ref emissive_texture;   /* sRGB */
    float emissive_factor[3];
    float emissive_strength;            /* KHR_materials_emissive_strength, 1 by default */
    bvi_alpha_mode alpha_mode;
    float alpha_cutoff;
    bool double_sided;
    bool unlit;                         /* KHR_materials_unlit */

    /* The light-path layers (third_party_glue/gltf_layers_lightpath.cpp), each at its
     * extension's defaults unless the file gives it. */
    /* KHR_materials_transmission: the share of light that passes through the surface. */
    float transmission_factor;               /* 0 */
    bvi_texture_ref transmission_texture;    /* linear, R */
    /* KHR_materials_volume: thickness 0 is thin-walled; attenuation_distance INFINITY: none. */
    float thickness_factor;                  /* 0, in the mesh's own units */
    bvi_texture_ref thickness_texture;       /* linear, G */
    float attenuation_distance;              /* INFINITY */
    float attenuation_color[3];              /* linear, 1 */
    /* KHR_materials_dispersion: 20 / Abbe number; 0 is none. */
    float dispersion;
    /* KHR_materials_iridescence: a thin film of thickness mix(min, max, texture G) in nm. */
    float iridescence_factor;                /* 0 */
    bvi_texture_ref iridescence_texture;     /* linear, R */
    float iridescence_ior;                   /* 1.3 */
    float iridescence_thickness_min;         /* 100 */
    float iridescence_thickness_max;         /* 400 */
    bvi_texture_ref iridescence_thickness_texture; /* linear, G */
    /* KHR_materials_anisotropy: rotation in radians, counter-clockwise from the tangent. */
    float anisotropy_strength;               /* 0 */
    float anisotropy_rotation;               /* 0 */
    bvi_texture_ref anisotropy_texture;      /* linear: RG direction in [-1, 1], B strength */
    /* KHR_materials_ior: the dielectric F0 = ((ior - 1) / (ior + 1))^2. */
    bool has_ior;
    float ior;                                  /* 1.5 by default (F0 = 0.04) */
    /* KHR_materials_specular: the dielectric lobe's strength and F0 colour. */
    bool has_specular;
    float specular_factor;                      /* 1 by default */
    bvi_texture_ref specular_texture;           /* linear, A */
    float specular_color_factor[3];             /* linear, 1 by default */
    bvi_texture_ref specular_color_texture;     /* sRGB, RGB */
    /* KHR_materials_clearcoat: a GGX layer (F0 0.04) over the base, with its own normal. */
    bool has_clearcoat;
    float clearcoat_factor;                     /* 0 by default */
    bvi_texture_ref clearcoat_texture;          /* linear, R */
    float clearcoat_roughness_factor;           /* 0 by default */
    bvi_texture_ref clearcoat_roughness_texture; /* linear, G */
    bvi_texture_ref clearcoat_normal_texture;   /* linear, tangent space as normal_texture */
    float clearcoat_normal_scale;               /* 1 by default */
    /* KHR_materials_sheen: a Charlie-distribution layer for cloth. */
    bool has_sheen;
    float sheen_color_factor[3];                /* linear, 0 by default */
    bvi_texture_ref sheen_color_texture;        /* sRGB, RGB */
    float sheen_roughness_factor;               /* 0 by default */
    bvi_texture_ref sheen_roughness_texture;    /* linear, A */
} bvi_material;

/* A morph target's deltas (glTF 3.7.2.2), xyz per vertex; NULL where the target has none. */
typedef struct bvi_morph_target {
    float *positions, *normals, *tangents;
} bvi_morph_target;

/* What a primitive's indices draw (glTF 3.7.2.1): strips, fans and loops are made lists by the
 * loader, so three kinds are left. */
typedef enum bvi_primitive_mode {
    BVI_MODE_TRIANGLES = 0,
    BVI_MODE_LINES,  /* two indices per one-pixel line (LINES, LINE_LOOP, LINE_STRIP) */
    BVI_MODE_POINTS, /* one index per one-pixel point */
} bvi_primitive_mode;

/* One triangle, line or point list (`mode`). Attribute arrays hold vertex_count entries; tangents may be NULL. */
typedef struct bvi_primitive {
    uint32_t vertex_count;
    float *positions; /* xyz */
    float *normals;   /* xyz */
    float *tangents;  /* xyzw, w = +1 or -1: bitangent = cross(normal, tangent.xyz) * w */
    bool tangents_generated; /* by us, not from the source: exporters leave them out */
    float *uv0;       /* uv, glTF convention: (0, 0) is the image's first (top-left) texel */
    float *uv1;
    float *colors;    /* rgba, linear (COLOR_0; vec3 sources get alpha 1) */
    uint32_t index_count;
    uint32_t *indices;
    bvi_primitive_mode mode;
    int material;
    float bounds_min[3], bounds_max[3]; /* object space */

    /* Skinning and morphing, laid out as a vertex shader reads them (pose/README.md):
     * `influence_count` joints and weights per vertex (4 per JOINTS_n/WEIGHTS_n set), joints
     * indexing the instancing node's skin. NULL and 0 when the file gives none. */
    uint32_t influence_count;
    uint16_t *joints;
    float *weights;
    uint32_t weights_normalized; /* vertices whose weights the loader normalized (inspect) */
    uint32_t target_count;
    bvi_morph_target *targets;
    /* The arrays as loaded (and completed by load/), kept by the first pose that moves the
     * vertices: positions, normals and tangents above then hold the posed ones. */
    float *rest_positions, *rest_normals, *rest_tangents;
    uint32_t revision; /* counts the poses that moved its vertices: the GPU half uploads again */
} bvi_primitive;

typedef struct bvi_draw {
    uint32_t primitive;
    float world[16]; /* column-major */
    int node;        /* the node that draws it (bvi_scene_data.nodes); -1: none (the sample) */
    /* EXT_mesh_gpu_instancing: one draw per instance, world = the node's world * instance. */
    bool instanced;
    float instance[16]; /* column-major */
    /* What the last pose gave this draw to deform its primitive with (pose/), owned by the draw,
     * so that the vertex shader can skin and morph the rest mesh: the skin's joint matrices (16
     * floats each) and the node's morph weights. 0 and NULL when the draw neither skins nor
     * morphs. */
    uint32_t joint_count, weight_count;
    float *joint_matrices, *morph_weights;
} bvi_draw;

/* A node as the file gives it (glTF 3.5), in the file's order, so that animations and skins
 * index it as the file does. The local transform is `matrix` when has_matrix, else T * R * S. */
typedef struct bvi_node {
    int parent; /* -1: a root */
    bool has_matrix;
    float matrix[16];
    float translation[3], rotation[4], scale[3]; /* rotation: unit quaternion xyzw */
    int mesh;   /* the file's mesh index, -1: none */
    int skin;   /* -1: none */
    bool reached; /* in the drawn scene's trees */
    /* Morph weights when no animation sets them: node.weights, else mesh.weights, else 0;
     * as many as the mesh's targets. */
    uint32_t weight_count;
    float *weights;
} bvi_node;

typedef struct bvi_skin {
    uint32_t joint_count;
    uint32_t *joints;     /* node indices */
    float *inverse_bind;  /* 16 per joint, column-major; identity when the file gives none */
    int skeleton;         /* -1: none (it does not change the result, glTF 3.8) */
} bvi_skin;

typedef enum bvi_animation_path {
    BVI_PATH_TRANSLATION = 0,
    BVI_PATH_ROTATION,
    BVI_PATH_SCALE,
    BVI_PATH_WEIGHTS,
} bvi_animation_path;

typedef enum bvi_interpolation {
    BVI_INTERPOLATION_LINEAR = 0,
    BVI_INTERPOLATION_STEP,
    BVI_INTERPOLATION_CUBICSPLINE,
} bvi_interpolation;

/* Key times (strictly increasing) and their values: `components` floats per value, and for
 * CUBICSPLINE three values per key (in-tangent, value, out-tangent), as glTF 3.11 lays them. */
typedef struct bvi_animation_sampler {
    uint32_t key_count;
    float *times;
    uint32_t components;
    float *values;
    bvi_interpolation interpolation;
} bvi_animation_sampler;

typedef struct bvi_animation_channel {
    uint32_t sampler;
    uint32_t node;
    bvi_animation_path path;
} bvi_animation_channel;

typedef struct bvi_animation {
    char *name; /* "" when the file gives none */
    uint32_t sampler_count, channel_count;
    bvi_animation_sampler *samplers;
    bvi_animation_channel *channels;
    float start, end; /* the first and last key over all samplers */
} bvi_animation;

typedef enum bvi_camera_type { BVI_CAMERA_PERSPECTIVE = 0, BVI_CAMERA_ORTHOGRAPHIC } bvi_camera_type;

/* A camera as placed in the drawn scene: it looks down -Z of its world matrix. */
typedef struct bvi_camera {
    bvi_camera_type type;
    float yfov, aspect_ratio;  /* perspective; aspect 0 when the file leaves it to the viewport */
    float xmag, ymag;          /* orthographic */
    float znear, zfar;         /* zfar 0: infinite */
    float world[16];
} bvi_camera;

typedef enum bvi_light_type {
    BVI_LIGHT_DIRECTIONAL = 0,
    BVI_LIGHT_POINT,
    BVI_LIGHT_SPOT,
} bvi_light_type;

/* A KHR_lights_punctual light as placed in the drawn scene: it points down -Z. */
typedef struct bvi_light {
    bvi_light_type type;
    float color[3];
    float intensity;
    float range; /* 0: infinite */
    float inner_cone_angle, outer_cone_angle;
    float world[16];
} bvi_light;

/* Sizes past which the loader refuses a file's animation data (limits that a real file stays
 * far under, so that a bad count cannot make us allocate or loop without end). */
#define BVI_MAX_JOINTS 65535u
#define BVI_MAX_MORPH_TARGETS 256u
#define BVI_MAX_INFLUENCE_SETS 8u

typedef struct bvi_scene_data {
    bvi_primitive *primitives;
    uint32_t primitive_count;
    bvi_material *materials;
    uint32_t material_count;
    bvi_image *images;
    uint32_t image_count;
    bvi_draw *draws;
    uint32_t draw_count;
    bvi_camera *cameras;
    uint32_t camera_count;
    bvi_light *lights;
    uint32_t light_count;
    /* What re-posing needs (pose/): every node of the file, its skins and animations. */
    bvi_node *nodes;
    uint32_t node_count;
    bvi_skin *skins;
    uint32_t skin_count;
    bvi_animation *animations;
    uint32_t animation_count;
    /* Set by render/ when it skins and morphs in the vertex shader: a pose then records each
     * draw's joint matrices and weights and the posed bounds, and leaves the vertices at rest
     * (vertices_stale) until something reads them (bvi_scene_data_deform_vertices). */
    bool deform_on_gpu;
    bool vertices_stale;
} bvi_scene_data;

void bvi_scene_data_free(bvi_scene_data *data);
/* Frees a primitive's arrays and zeroes it. */
void bvi_primitive_free(bvi_primitive *primitive);
/* Frees the scene's nodes, skins and animations and zeroes their counts. */
void bvi_scene_data_free_animation(bvi_scene_data *data);
/* After a pass that remade the vertices (flat normals, tangent splits): the skin influences and
 * morph deltas of new vertex i become those of old vertex source_of[i], for `count` vertices.
 * Call it before changing vertex_count. */
bv_result bvi_primitive_reindex_deform(bvi_primitive *primitive, const uint32_t *source_of, uint32_t count);
/* Recomputes a primitive's object-space bounds from its positions. */
void bvi_primitive_compute_bounds(bvi_primitive *primitive);
/* The default material of glTF (section 3.9.6): white, no textures. */
bvi_material bvi_material_default(void);

#ifdef __cplusplus
}
#endif

#endif
