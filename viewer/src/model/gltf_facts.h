/* Internal: what a glTF file holds beside the drawn scene, for bv_inspect_file. The loader fills
 * it only when asked (bvi_load_options.facts); the arrays and strings are malloc'd by the glue
 * and freed by bvi_gltf_facts_free. */
#ifndef BV_GLTF_FACTS_H
#define BV_GLTF_FACTS_H

#include "image_data.h"

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How many the file has, and how many of them the drawn scene reaches. */
typedef struct bvi_fact_count {
    uint64_t total, reached;
} bvi_fact_count;

typedef struct bvi_image_facts {
    char *name;            /* its URI, "bufferView N" or "data: URI" */
    const char *format;    /* "PNG" or "JPEG" by its bytes, "" when not decoded (static string) */
    uint64_t encoded_bytes;
    int scene_image;       /* its index in bvi_scene_data.images; -1: the drawn scene skips it */
    uint32_t color_tags;   /* bvi_color_tag bits (image_tags.h); decoded images only */
    uint32_t gamma_100000; /* PNG gAMA's value (100000 / gamma), with BVI_TAG_GAMMA */
    char *icc_name;        /* PNG iCCP's profile name, "" if none */
} bvi_image_facts;

typedef struct bvi_texture_facts {
    int image, sampler; /* -1 where the texture has none */
    bool reached;
} bvi_texture_facts;

typedef struct bvi_extension_facts {
    char *name;
    bool required, supported;
} bvi_extension_facts;

/* A primitive whose material a KHR_materials_variants variant sets (the file's indices). */
typedef struct bvi_variant_mapping {
    int mesh, primitive, material;
} bvi_variant_mapping;

/* A variant: its name and the primitives whose material it changes. */
typedef struct bvi_variant_facts {
    char *name;
    uint32_t primitive_count;
    bvi_variant_mapping *primitives;
} bvi_variant_facts;

/* Where a primitive of bvi_scene_data came from. */
typedef struct bvi_primitive_source {
    int mesh, primitive;
} bvi_primitive_source;

typedef struct bvi_gltf_facts {
    bool binary;
    char *version, *generator; /* asset.version and asset.generator, "" if absent */
    int scene;                 /* the scene drawn */
    struct {
        bvi_fact_count scenes, nodes, meshes, primitives, triangles, materials, textures, images;
    } counts;
    uint32_t samplers, accessors, animations, skins, cameras, lights;
    uint32_t morph_target_primitives; /* reached primitives with targets (not drawn) */
    uint32_t non_triangle_primitives; /* reached points and lines (not drawn) */
    bvi_image_facts *images;          /* every image of the file */
    uint32_t image_count;
    bvi_texture_facts *textures;      /* every texture of the file */
    uint32_t texture_count;
    bvi_extension_facts *extensions;  /* extensionsUsed, then any required ones not in it */
    uint32_t extension_count;
    bvi_primitive_source *primitive_sources; /* one per bvi_scene_data primitive */
    uint32_t primitive_source_count;
    int *material_sources;                   /* one per bvi_scene_data material: its file index */
    uint32_t material_source_count;
    bvi_variant_facts *variants;             /* KHR_materials_variants, in the file's order */
    uint32_t variant_count;
} bvi_gltf_facts;

void bvi_gltf_facts_free(bvi_gltf_facts *facts);

#ifdef __cplusplus
}
#endif

#endif
