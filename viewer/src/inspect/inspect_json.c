/* bv_inspect_report as one JSON object (docs/commands.md, "Inspecting an asset", lists its fields). */
#include "inspect_write.h"

#include "util/json_write.h"

static void json_count(FILE *out, const char *name, const bv_inspect_count *c, bool last)
{
    fprintf(out, "    \"%s\": {\"in_file\": %llu, \"used\": %llu, \"skipped\": %llu}%s\n", name,
            (unsigned long long)c->in_file, (unsigned long long)c->used,
            (unsigned long long)(c->in_file - c->used), last ? "" : ",");
}

static void json_counts(FILE *out, const bv_inspect_counts *c)
{
    fprintf(out, "  \"counts\": {\n");
    json_count(out, "scenes", &c->scenes, false);
    json_count(out, "nodes", &c->nodes, false);
    json_count(out, "meshes", &c->meshes, false);
    json_count(out, "primitives", &c->primitives, false);
    json_count(out, "triangles", &c->triangles, false);
    json_count(out, "materials", &c->materials, false);
    json_count(out, "textures", &c->textures, false);
    json_count(out, "images", &c->images, false);
    fprintf(out, "    \"draws\": %u, \"triangles_drawn\": %llu, \"samplers\": %u, \"accessors\": %u, "
                 "\"animations\": %u, \"skins\": %u, \"cameras\": %u, \"lights\": %u\n  },\n",
            c->draws, (unsigned long long)c->triangles_drawn, c->samplers, c->accessors, c->animations,
            c->skins, c->cameras, c->lights);
}

static void json_load(FILE *out, const bv_load_report *l)
{
    fprintf(out, "  \"load\": {\"parse_ms\": %.3f, \"convert_ms\": %.3f, \"image_decode_ms\": %.3f, "
                 "\"image_threads\": %d, \"decoded_image_bytes\": %llu, \"skipped_image_bytes\": %llu, "
                 "\"buffer_bytes_read\": %llu, \"buffer_bytes_skipped\": %llu, \"warnings\": %u},\n",
            l->parse_ms, l->convert_ms, l->image_decode_ms, l->image_threads,
            (unsigned long long)l->images.loaded_bytes, (unsigned long long)l->images.skipped_bytes,
            (unsigned long long)l->buffers.loaded_bytes, (unsigned long long)l->buffers.skipped_bytes,
            l->warnings);
}

static void json_image(FILE *out, const bv_inspect_image *image)
{
    fprintf(out, "    {\"index\": %d, \"name\": ", image->index);
    bvi_json_string(out, image->name);
    fprintf(out, ", \"format\": ");
    bvi_json_string(out, image->format);
    fprintf(out, ", \"used\": %s, \"uses\": [", bvi_json_bool(image->used));
    const char *separator = "";
    for (uint32_t bit = 1; bit <= BV_IMAGE_USE_EMISSIVE; bit <<= 1) {
        if (image->uses & bit) {
            fprintf(out, "%s\"%s\"", separator, bv_image_use_name((bv_image_use)bit));
            separator = ", ";
        }
    }
    fprintf(out, "], \"textures\": %u, \"width\": %d, \"height\": %d, \"channels\": %d, "
                 "\"file_bytes\": %llu, \"color_gpu_bytes\": %llu, \"normal_gpu_bytes\": ",
            image->textures, image->width, image->height, image->channels,
            (unsigned long long)image->file_bytes, (unsigned long long)image->color_gpu_bytes);
    if (!(image->uses & BV_IMAGE_USE_NORMAL)) {
        fprintf(out, "null");
    } else {
        separator = "{";
        for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
            if (f != BV_NORMAL_FORMAT_NONE) {
                fprintf(out, "%s\"%s\": %llu", separator, bv_normal_format_name((bv_normal_format)f),
                        (unsigned long long)image->normal_gpu_bytes[f]);
                separator = ", ";
            }
        }
        fprintf(out, "}");
    }
    fprintf(out, ", \"normal_map\": %d}", image->normal_map);
}

static void json_primitive(FILE *out, const bv_inspect_primitive *p)
{
    fprintf(out, "    {\"mesh\": %d, \"primitive\": %d, \"material\": %d, \"draws\": %u, \"vertices\": %u, "
                 "\"triangles\": %u, \"normal_mapped\": %s, \"normals_supplied\": %s, "
                 "\"tangents_supplied\": %s, \"tangents\": \"%s\", \"uvs_present\": %s,\n"
                 "     \"degenerate_triangles\": %u, \"zero_uv_area_triangles\": %u, \"uv_islands\": %u, "
                 "\"mirrored_uv_islands\": %u, \"zero_normals\": %u, \"non_unit_normals\": %u, "
                 "\"non_perpendicular_tangents\": %u,\n"
                 "     \"compared_corners\": %u, \"tangent_angle_corners\": %u, \"tangent_w_corners\": %u, "
                 "\"tangent_max_angle_deg\": %.4f,\n",
            p->mesh, p->primitive, p->material, p->draws, p->vertices, p->triangles,
            bvi_json_bool(p->normal_mapped), bvi_json_bool(p->normals_supplied),
            bvi_json_bool(p->tangents_supplied), p->tangents_used ? "supplied" : "generated",
            bvi_json_bool(p->uvs_present), p->degenerate_triangles, p->zero_uv_area_triangles,
            p->uv_islands, p->mirrored_uv_islands, p->zero_normals, p->non_unit_normals,
            p->non_perpendicular_tangents, p->compared_corners, p->tangent_angle_corners,
            p->tangent_w_corners, (double)p->tangent_max_angle_deg);
    fprintf(out, "     \"morph_targets\": %u, \"morph_position_targets\": %u, \"morph_normal_targets\": %u, "
                 "\"morph_tangent_targets\": %u, \"default_weights\": [",
            p->morph_targets, p->morph_position_targets, p->morph_normal_targets, p->morph_tangent_targets);
    for (uint32_t w = 0; w < p->default_weight_count; w++) {
        fprintf(out, "%s%g", w ? ", " : "", (double)p->default_weights[w]);
    }
    fprintf(out, "], \"influences\": %u, \"max_influences\": %u, \"weights_normalized\": %u}", p->influences,
            p->max_influences, p->weights_normalized);
}

static void json_animation(FILE *out, const bv_inspect_animation *a)
{
    fprintf(out, "    {\"name\": ");
    bvi_json_string(out, a->name);
    fprintf(out, ", \"channels\": %u, \"samplers\": %u, \"translation\": %u, \"rotation\": %u, \"scale\": %u, "
                 "\"weights\": %u, \"linear\": %u, \"step\": %u, \"cubic_spline\": %u, \"start\": %g, \"end\": %g}",
            a->channels, a->samplers, a->translation, a->rotation, a->scale, a->weights, a->linear, a->step,
            a->cubic_spline, (double)a->start, (double)a->end);
}

static void json_skin(FILE *out, const bv_inspect_skin *s)
{
    fprintf(out, "    {\"joints\": %u, \"skinned_primitives\": %u, \"unused_joints\": %u, \"max_influences\": %u}",
            s->joints, s->skinned_primitives, s->unused_joints, s->max_influences);
}

static void json_normal_map(FILE *out, const bv_inspect_normal_map *m)
{
    fprintf(out, "    {\"image\": %d, \"width\": %d, \"height\": %d, \"channels\": %d, \"texels\": %llu, "
                 "\"below_horizon\": %llu, \"far_from_unit\": %llu, \"unit_as_unsigned_z\": %llu, "
                 "\"grey\": %s, \"near_grey\": %llu, \"height_map\": %s, \"color_tag\": ",
            m->image, m->width, m->height, m->channels, (unsigned long long)m->texels,
            (unsigned long long)m->below_horizon, (unsigned long long)m->far_from_unit,
            (unsigned long long)m->unit_as_unsigned_z,
            bvi_json_bool(m->grey), (unsigned long long)m->near_grey, bvi_json_bool(m->height_map));
    bvi_json_string(out, m->color_tag);
    fprintf(out, ",\n     \"green\": \"%s\", \"curl_as_stored\": %.6f, \"curl_flipped\": %.6f, "
                 "\"green_confidence\": %.6f}",
            bv_green_convention_name(m->green), m->curl_as_stored, m->curl_flipped, m->green_confidence);
}

static void json_extension(FILE *out, const bv_inspect_extension *e)
{
    fprintf(out, "    {\"name\": ");
    bvi_json_string(out, e->name);
    fprintf(out, ", \"required\": %s, \"supported\": %s, \"effect\": ", bvi_json_bool(e->required),
            bvi_json_bool(e->supported));
    bvi_json_string(out, e->effect);
    fprintf(out, "}");
}

static void json_variant(FILE *out, const bv_inspect_variant *v)
{
    fprintf(out, "    {\"name\": ");
    bvi_json_string(out, v->name);
    fprintf(out, ", \"primitives\": [");
    for (uint32_t k = 0; k < v->primitive_count; k++) {
        const bv_inspect_variant_mapping *m = &v->primitives[k];
        fprintf(out, "%s{\"mesh\": %d, \"primitive\": %d, \"material\": %d}", k ? ", " : "", m->mesh,
                m->primitive, m->material);
    }
    fprintf(out, "]}");
}

static void json_finding(FILE *out, const bv_finding *f)
{
    fprintf(out, "    {\"severity\": \"%s\", \"code\": \"%s\", \"subject\": ",
            f->severity == BV_FINDING_WARNING ? "warning" : "note", bv_finding_code_name(f->code));
    bvi_json_string(out, f->subject);
    fprintf(out, ", \"message\": ");
    bvi_json_string(out, f->message);
    fprintf(out, "}");
}

/* A list: `name`, then each element written by `write`, comma-separated. */
#define JSON_LIST(out, name, array, count, write)                                                    \
    do {                                                                                             \
        fprintf(out, "  \"%s\": [%s", name, (count) ? "\n" : "");                                    \
        for (uint32_t i_ = 0; i_ < (count); i_++) {                                                  \
            write(out, &(array)[i_]);                                                                \
            fprintf(out, "%s\n", i_ + 1 < (count) ? "," : "");                                       \
        }                                                                                            \
        fprintf(out, "%s],\n", (count) ? "  " : "");                                                 \
    } while (0)

void bvi_inspect_write_json(FILE *out, const bv_inspect_report *r)
{
    fprintf(out, "{\n  \"path\": ");
    bvi_json_string(out, r->path);
    fprintf(out, ",\n  \"version\": ");
    bvi_json_string(out, r->version);
    fprintf(out, ", \"generator\": ");
    bvi_json_string(out, r->generator);
    fprintf(out, ", \"binary\": %s, \"scene\": %d,\n", bvi_json_bool(r->binary), r->scene);
    json_counts(out, &r->counts);
    json_load(out, &r->load);
    JSON_LIST(out, "images", r->images, r->image_count, json_image);
    JSON_LIST(out, "primitives", r->primitives, r->primitive_count, json_primitive);
    JSON_LIST(out, "normal_maps", r->normal_maps, r->normal_map_count, json_normal_map);
    JSON_LIST(out, "animations", r->animations, r->animation_count, json_animation);
    JSON_LIST(out, "skins", r->skins, r->skin_count, json_skin);
    JSON_LIST(out, "extensions", r->extensions, r->extension_count, json_extension);
    JSON_LIST(out, "variants", r->variants, r->variant_count, json_variant);
    JSON_LIST(out, "findings", r->findings, r->finding_count, json_finding);
    fprintf(out, "  \"load_messages\": [");
    for (uint32_t i = 0; i < r->load_message_count; i++) {
        fprintf(out, "%s", i ? ", " : "");
        bvi_json_string(out, r->load_messages[i]);
    }
    fprintf(out, "],\n  \"warnings\": %u, \"notes\": %u,\n", r->warning_count, r->note_count);
    fprintf(out, "  \"thresholds\": {\"tangent_deg\": %g, \"green_min_confidence\": %g, "
                 "\"warning_share\": %g},\n",
            (double)r->tangent_threshold_deg, r->green_min_confidence, BVI_WARNING_SHARE);
    fprintf(out, "  \"inspect_ms\": %.3f\n}\n", r->inspect_ms);
}
