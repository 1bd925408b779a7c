/* bv_inspect_file: the file loaded as it is (no flat normals, no generated tangents), its facts
 * from the loader, each primitive and normal map measured, and the findings drawn from the
 * measures (inspect_findings.c). */
#include "bumpview.h"

#include "util/clock.h"
#include "util/error.h"
#include "model/gltf_facts.h"
#include "inspect_extensions.h"
#include "inspect_findings.h"
#include "inspect_animation.h"
#include "inspect_map.h"
#include "inspect_mesh.h"
#include "inspect_report.h"
#include "normalmap/normal_formats.h"
#include "util/parallel.h"
#include "load/scene_load.h"
#include "tangents/tangents.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEFAULT_TANGENT_THRESHOLD_DEG 10.0f
#define DEFAULT_GREEN_MIN_CONFIDENCE 0.25

typedef struct inspection {
    bvi_inspect_owner *owner;
    bvi_scene_data data;
    bvi_gltf_facts facts;
    int threads;
    float tangent_threshold_deg;
    double green_min_confidence;
} inspection;

static void collect_message(bv_log_level level, const char *message, void *user_data)
{
    (void)level;
    bvi_inspect_add_load_message(user_data, message);
}

static void count_all(inspection *in)
{
    const bvi_gltf_facts *f = &in->facts;
    bv_inspect_counts *c = &in->owner->report.counts;
    const bvi_fact_count *from[] = {&f->counts.scenes, &f->counts.nodes, &f->counts.meshes,
                                    &f->counts.primitives, &f->counts.triangles, &f->counts.materials,
                                    &f->counts.textures, &f->counts.images};
    bv_inspect_count *to[] = {&c->scenes, &c->nodes, &c->meshes, &c->primitives, &c->triangles,
                              &c->materials, &c->textures, &c->images};
    for (size_t i = 0; i < sizeof from / sizeof from[0]; i++) {
        *to[i] = (bv_inspect_count){from[i]->total, from[i]->reached};
    }
    c->draws = in->data.draw_count;
    for (uint32_t i = 0; i < in->data.draw_count; i++) {
        const bvi_primitive *p = &in->data.primitives[in->data.draws[i].primitive];
        c->triangles_drawn += p->mode == BVI_MODE_TRIANGLES ? p->index_count / 3 : 0; /* not lines, points */
    }
    c->samplers = f->samplers;
    c->accessors = f->accessors;
    c->animations = f->animations;
    c->skins = f->skins;
    c->cameras = f->cameras;
    c->lights = f->lights;
}

/* The bv_image_use bits of the scene image `image`, over the drawn scene's materials. */
static uint32_t uses_of(const bvi_scene_data *data, int image)
{
    uint32_t uses = 0;
    for (uint32_t i = 0; i < data->material_count; i++) {
        const bvi_material *m = &data->materials[i];
        uses |= (m->base_color_texture.image == image ? BV_IMAGE_USE_BASE_COLOR : 0u) |
                (m->metallic_roughness_texture.image == image ? BV_IMAGE_USE_METALLIC_ROUGHNESS : 0u) |
                (m->normal_texture.image == image ? BV_IMAGE_USE_NORMAL : 0u) |
                (m->occlusion_texture.image == image ? BV_IMAGE_USE_OCCLUSION : 0u) |
                (m->emissive_texture.image == image ? BV_IMAGE_USE_EMISSIVE : 0u);
    }
    return uses;
}

/* Bytes of a whole mip chain (GL's sizes: halving, rounded down, to 1x1): in `format` as a
 * normal map, or with `format` BV_NORMAL_FORMAT_NONE, `texel_bytes` per texel. */
static uint64_t chain_bytes(int width, int height, bv_normal_format format, int texel_bytes)
{
    uint64_t total = 0;
    for (;;) {
        total += format == BV_NORMAL_FORMAT_NONE
                     ? (uint64_t)width * (uint64_t)height * (uint64_t)texel_bytes
                     : bvi_normal_level_gpu_bytes(format, width, height);
        if (width == 1 && height == 1) {
            return total;
        }
        width = width > 1 ? width / 2 : 1;
        height = height > 1 ? height / 2 : 1;
    }
}

static void describe_image(inspection *in, uint32_t index, bv_inspect_image *out)
{
    const bvi_image_facts *f = &in->facts.images[index];
    *out = (bv_inspect_image){
        .index = (int)index,
        .name = bvi_inspect_printf(in->owner, "%s", f->name),
        .format = f->format,
        .used = f->scene_image >= 0,
        .file_bytes = f->encoded_bytes,
        .normal_map = -1,
    };
    for (uint32_t t = 0; t < in->facts.texture_count; t++) {
        out->textures += in->facts.textures[t].image == (int)index;
    }
    if (f->scene_image < 0) {
        return;
    }
    const bvi_image *image = &in->data.images[f->scene_image];
    out->width = image->width;
    out->height = image->height;
    out->channels = image->channels;
    out->uses = uses_of(&in->data, f->scene_image);
    /* The renderer makes one colour texture per colour space the materials sample it in. */
    int spaces = ((out->uses & (BV_IMAGE_USE_BASE_COLOR | BV_IMAGE_USE_EMISSIVE)) != 0) +
                 ((out->uses & (BV_IMAGE_USE_METALLIC_ROUGHNESS | BV_IMAGE_USE_OCCLUSION)) != 0);
    out->color_gpu_bytes = (uint64_t)spaces *
                           chain_bytes(image->width, image->height, BV_NORMAL_FORMAT_NONE, image->channels);
    for (int format = 0; (out->uses & BV_IMAGE_USE_NORMAL) && format < BV_NORMAL_FORMAT_COUNT; format++) {
        if (format != BV_NORMAL_FORMAT_NONE) {
            out->normal_gpu_bytes[format] = chain_bytes(image->width, image->height, (bv_normal_format)format, 0);
        }
    }
}

static const char *color_tag_words(inspection *in, const bvi_image_facts *f)
{
    char gamma[48] = "", icc[160] = "";
    if (f->color_tags & BVI_TAG_GAMMA) {
        snprintf(gamma, sizeof gamma, "gAMA %.5f", f->gamma_100000 / 100000.0);
    }
    if (f->color_tags & BVI_TAG_ICC) {
        if (*f->icc_name) {
            snprintf(icc, sizeof icc, "ICC profile '%s'", f->icc_name);
        } else {
            snprintf(icc, sizeof icc, "ICC profile");
        }
    }
    const char *srgb = (f->color_tags & BVI_TAG_SRGB) ? "sRGB chunk" : "";
    return bvi_inspect_printf(in->owner, "%s%s%s%s%s", srgb, *srgb && *gamma ? ", " : "", gamma,
                              (*srgb || *gamma) && *icc ? ", " : "", icc);
}

static bv_result inspect_images(inspection *in)
{
    bv_inspect_report *r = &in->owner->report;
    uint32_t count = in->facts.image_count;
    r->images = bvi_inspect_alloc(in->owner, count * sizeof *r->images);
    r->normal_maps = bvi_inspect_alloc(in->owner, count * sizeof *r->normal_maps);
    if (!r->images || !r->normal_maps) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting images: out of memory");
    }
    r->image_count = count;
    for (uint32_t i = 0; i < count; i++) {
        bv_inspect_image *image = &r->images[i];
        describe_image(in, i, image);
        if (!(image->uses & BV_IMAGE_USE_NORMAL)) {
            continue;
        }
        const bvi_image_facts *f = &in->facts.images[i];
        bv_inspect_normal_map *map = &r->normal_maps[r->normal_map_count];
        *map = (bv_inspect_normal_map){
            .image = (int)i,
            .color_tags = f->color_tags,
            .color_tag = color_tag_words(in, f),
        };
        bv_result result = bvi_inspect_normal_map(&in->data.images[f->scene_image], in->green_min_confidence,
                                                  in->threads, map);
        if (result != BV_SUCCESS) {
            return result;
        }
        image->normal_map = (int)r->normal_map_count++;
    }
    return BV_SUCCESS;
}

static bv_result inspect_primitives(inspection *in)
{
    bv_inspect_report *r = &in->owner->report;
    uint32_t count = in->data.primitive_count;
    r->primitives = bvi_inspect_alloc(in->owner, count * sizeof *r->primitives);
    if (!r->primitives) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting primitives: out of memory");
    }
    r->primitive_count = count;
    for (uint32_t i = 0; i < in->data.draw_count; i++) {
        r->primitives[in->data.draws[i].primitive].draws++;
    }
    for (uint32_t i = 0; i < count; i++) {
        const bvi_primitive *p = &in->data.primitives[i];
        bv_inspect_primitive *out = &r->primitives[i];
        out->mesh = in->facts.primitive_sources[i].mesh;
        out->primitive = in->facts.primitive_sources[i].primitive;
        out->material = p->material >= 0 ? in->facts.material_sources[p->material] : -1;
        const bvi_texture_ref *ref = p->material >= 0 ? &in->data.materials[p->material].normal_texture : NULL;
        bool normal_mapped = ref && ref->image >= 0;
        bool owned = false;
        float *uvs = normal_mapped ? bvi_tangent_uvs(p, ref, &owned) : NULL;
        if (normal_mapped && !uvs && (ref->texcoord == 1 ? p->uv1 : p->uv0)) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting primitives: out of memory");
        }
        bv_result result = bvi_inspect_mesh(p, normal_mapped, uvs, in->tangent_threshold_deg, in->threads, out);
        if (owned) {
            free(uvs);
        }
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    return BV_SUCCESS;
}

static void list_extensions(inspection *in)
{
    bv_inspect_report *r = &in->owner->report;
    r->extensions = bvi_inspect_alloc(in->owner, in->facts.extension_count * sizeof *r->extensions);
    for (uint32_t i = 0; r->extensions && i < in->facts.extension_count; i++) {
        const bvi_extension_facts *f = &in->facts.extensions[i];
        r->extensions[i] = (bv_inspect_extension){
            .name = bvi_inspect_printf(in->owner, "%s", f->name),
            .required = f->required,
            .supported = f->supported,
            .effect = f->supported ? "" : bvi_extension_effect(f->name),
        };
        r->extension_count++;
    }
}

/* KHR_materials_variants: what --variant can pick, and what each changes. */
static void list_variants(inspection *in)
{
    bv_inspect_report *r = &in->owner->report;
    r->variants = bvi_inspect_alloc(in->owner, in->facts.variant_count * sizeof *r->variants);
    for (uint32_t i = 0; r->variants && i < in->facts.variant_count; i++) {
        const bvi_variant_facts *f = &in->facts.variants[i];
        bv_inspect_variant *v = &r->variants[i];
        *v = (bv_inspect_variant){.name = bvi_inspect_printf(in->owner, "%s", f->name)};
        v->primitives = bvi_inspect_alloc(in->owner, f->primitive_count * sizeof *v->primitives);
        for (uint32_t k = 0; v->primitives && k < f->primitive_count; k++) {
            v->primitives[k] = (bv_inspect_variant_mapping){f->primitives[k].mesh, f->primitives[k].primitive,
                                                            f->primitives[k].material};
            v->primitive_count++;
        }
        r->variant_count++;
    }
}

static void describe_file(inspection *in, const char *path)
{
    bv_inspect_report *r = &in->owner->report;
    r->path = bvi_inspect_printf(in->owner, "%s", path);
    r->version = bvi_inspect_printf(in->owner, "%s", in->facts.version);
    r->generator = bvi_inspect_printf(in->owner, "%s", in->facts.generator);
    r->binary = in->facts.binary;
    r->scene = in->facts.scene;
    r->tangent_threshold_deg = in->tangent_threshold_deg;
    r->green_min_confidence = in->green_min_confidence;
}

static bv_result check_desc(const bv_inspect_desc *desc, bv_inspect_report **out)
{
    if (!desc || !out) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_inspect_file: NULL argument");
    }
    *out = NULL;
    if (!desc->scene.path || !*desc->scene.path) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_inspect_file: no file to inspect (scene.path)");
    }
    if (!(desc->tangent_threshold_deg >= 0.0f && desc->tangent_threshold_deg <= 180.0f) ||
        !(desc->green_min_confidence >= 0.0 && desc->green_min_confidence <= 1.0) || desc->threads < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "%s: tangent_threshold_deg %g (0 to 180), green_min_confidence %g (0 to 1) or "
                        "threads %d out of range", desc->scene.path, (double)desc->tangent_threshold_deg,
                        desc->green_min_confidence, desc->threads);
    }
    return BV_SUCCESS;
}

bv_result bv_inspect_file(const bv_inspect_desc *desc, bv_inspect_report **out_report)
{
    bv_result result = check_desc(desc, out_report);
    if (result != BV_SUCCESS) {
        return result;
    }
    double started = bvi_now_ms();
    inspection in = {
        .owner = bvi_inspect_owner_create(),
        .threads = desc->threads ? desc->threads : bvi_core_count(),
        .tangent_threshold_deg = desc->tangent_threshold_deg > 0.0f ? desc->tangent_threshold_deg
                                                                    : DEFAULT_TANGENT_THRESHOLD_DEG,
        .green_min_confidence = desc->green_min_confidence > 0.0 ? desc->green_min_confidence
                                                                 : DEFAULT_GREEN_MIN_CONFIDENCE,
    };
    if (!in.owner) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", desc->scene.path);
    }
    bv_scene_desc scene = desc->scene;
    scene.log = collect_message;
    scene.log_user_data = in.owner;
    result = bvi_scene_data_load(&scene, &in.data, &in.owner->report.load, &in.facts);
    if (result == BV_SUCCESS) {
        describe_file(&in, desc->scene.path);
        count_all(&in);
        list_extensions(&in);
        list_variants(&in);
        result = inspect_images(&in);
    }
    if (result == BV_SUCCESS) {
        result = inspect_primitives(&in);
    }
    if (result == BV_SUCCESS) {
        bvi_inspect_find(in.owner, &in.data);
        if (result == BV_SUCCESS) {
            result = bvi_inspect_animation_data(in.owner, &in.data);
        }
        bvi_inspect_sort_findings(in.owner);
        in.owner->report.inspect_ms = bvi_now_ms() - started;
    }
    if (result == BV_SUCCESS && in.owner->out_of_memory) {
        result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", desc->scene.path);
    }
    bvi_scene_data_free(&in.data);
    bvi_gltf_facts_free(&in.facts);
    if (result != BV_SUCCESS) {
        bvi_inspect_owner_free(in.owner);
        return result;
    }
    *out_report = &in.owner->report;
    return BV_SUCCESS;
}

void bv_inspect_report_free(bv_inspect_report *report)
{
    /* The report is the first member of its owner. */
    bvi_inspect_owner_free((bvi_inspect_owner *)report);
}
