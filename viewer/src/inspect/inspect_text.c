/* bv_inspect_report for people: what `bumpview inspect` prints. */
#include "inspect_write.h"

/* Bytes in the largest binary unit that keeps the number at 1 or more. */
static const char *size_text(uint64_t bytes, char *buffer, size_t size)
{
    static const char *const units[] = {"B", "KiB", "MiB", "GiB"};
    double value = (double)bytes;
    int unit = 0;
    while (value >= 1024.0 && unit < 3) {
        value /= 1024.0;
        unit++;
    }
    snprintf(buffer, size, unit ? "%.1f %s" : "%.0f %s", value, units[unit]);
    return buffer;
}

static double percent(uint64_t part, uint64_t whole)
{
    return whole ? 100.0 * (double)part / (double)whole : 0.0;
}

static void text_counts(FILE *out, const bv_inspect_counts *c)
{
    struct {
        const char *name;
        const bv_inspect_count *count;
    } rows[] = {{"scenes", &c->scenes},       {"nodes", &c->nodes},         {"meshes", &c->meshes},
                {"primitives", &c->primitives}, {"triangles", &c->triangles}, {"materials", &c->materials},
                {"textures", &c->textures},   {"images", &c->images}};
    fprintf(out, "\n  %-12s %10s %10s %10s\n", "", "in file", "used", "skipped");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const bv_inspect_count *n = rows[i].count;
        fprintf(out, "  %-12s %10llu %10llu %10llu\n", rows[i].name, (unsigned long long)n->in_file,
                (unsigned long long)n->used, (unsigned long long)(n->in_file - n->used));
    }
    fprintf(out, "  %llu triangles drawn in %u draws; %u samplers, %u accessors, %u animations, %u skins, "
                 "%u cameras, %u lights\n",
            (unsigned long long)c->triangles_drawn, c->draws, c->samplers, c->accessors, c->animations,
            c->skins, c->cameras, c->lights);
}

static void text_image(FILE *out, const bv_inspect_image *image)
{
    char size[32];
    fprintf(out, "  images[%d] %s: %s file", image->index, image->name,
            size_text(image->file_bytes, size, sizeof size));
    if (!image->used) {
        fprintf(out, ", not used by the drawn scene (not decoded)\n");
        return;
    }
    fprintf(out, ", %s %dx%d, %d channel%s, used as", image->format, image->width, image->height,
            image->channels, image->channels == 1 ? "" : "s");
    for (uint32_t bit = 1; bit <= BV_IMAGE_USE_EMISSIVE; bit <<= 1) {
        if (image->uses & bit) {
            fprintf(out, " %s", bv_image_use_name((bv_image_use)bit));
        }
    }
    fprintf(out, "\n    GPU memory with mips:");
    if (image->color_gpu_bytes) {
        fprintf(out, " colour %s", size_text(image->color_gpu_bytes, size, sizeof size));
    }
    for (int f = 0; (image->uses & BV_IMAGE_USE_NORMAL) && f < BV_NORMAL_FORMAT_COUNT; f++) {
        if (f != BV_NORMAL_FORMAT_NONE) {
            fprintf(out, "%s %s %s", image->color_gpu_bytes || f > 0 ? "," : "",
                    bv_normal_format_name((bv_normal_format)f),
                    size_text(image->normal_gpu_bytes[f], size, sizeof size));
        }
    }
    fprintf(out, "\n");
}

static void text_mesh(FILE *out, const bv_inspect_primitive *p, float threshold_deg)
{
    fprintf(out, "  meshes[%d].primitives[%d]: material %d, drawn %u time%s, %u vertices, %u triangles%s\n",
            p->mesh, p->primitive, p->material, p->draws, p->draws == 1 ? "" : "s", p->vertices,
            p->triangles, p->normal_mapped ? ", normal-mapped" : "");
    fprintf(out, "    normals %s (%u zero, %u not unit); %u degenerate triangles\n",
            p->normals_supplied ? "supplied" : "missing: flat normals drawn", p->zero_normals,
            p->non_unit_normals, p->degenerate_triangles);
    if (!p->normal_mapped) {
        return;
    }
    fprintf(out, "    tangents %s\n", p->tangents_used      ? "supplied (drawn as given)"
                                      : p->tangents_supplied ? "supplied but ignored (no normals): MikkTSpace's drawn"
                                                             : "generated (MikkTSpace: the file has none)");
    if (!p->uvs_present) {
        fprintf(out, "    no texture coordinates for the normal map\n");
        return;
    }
    fprintf(out, "    UV islands %u (%u mirrored); %u triangles with no UV area\n", p->uv_islands,
            p->mirrored_uv_islands, p->zero_uv_area_triangles);
    if (p->tangents_used) {
        fprintf(out, "    against MikkTSpace: %u of %u corners over %g degrees (%.2f%%, up to %.1f), "
                     "%u with w flipped (%.2f%%); %u tangents not perpendicular to their normal\n",
                p->tangent_angle_corners, p->compared_corners, (double)threshold_deg,
                percent(p->tangent_angle_corners, p->compared_corners), (double)p->tangent_max_angle_deg,
                p->tangent_w_corners, percent(p->tangent_w_corners, p->compared_corners),
                p->non_perpendicular_tangents);
    }
}

/* The primitive's mesh measures, then its morph targets and skin influences. */
static void text_primitive(FILE *out, const bv_inspect_primitive *p, float threshold_deg)
{
    text_mesh(out, p, threshold_deg);
    if (p->morph_targets) {
        fprintf(out, "    morph targets: %u (POSITION deltas in %u, NORMAL in %u, TANGENT in %u); default weights",
                p->morph_targets, p->morph_position_targets, p->morph_normal_targets, p->morph_tangent_targets);
        for (uint32_t w = 0; w < p->default_weight_count; w++) {
            fprintf(out, "%s%g", w ? ", " : " ", (double)p->default_weights[w]);
        }
        fprintf(out, "%s\n", p->default_weight_count ? "" : ": none drawn");
    }
    if (p->influences) {
        fprintf(out, "    skin influences: %u slots per vertex, up to %u weighted; %u vertices' weights normalized\n",
                p->influences, p->max_influences, p->weights_normalized);
    }
}

/* "  1 \"Mango Velvet\": meshes[0].primitives[0] -> materials[2], ..." per variant. */
static void text_variants(FILE *out, const bv_inspect_report *r)
{
    if (r->variant_count) {
        fprintf(out, "\nvariants (--variant NAME|INDEX)\n");
    }
    for (uint32_t i = 0; i < r->variant_count; i++) {
        const bv_inspect_variant *v = &r->variants[i];
        fprintf(out, "  %u \"%s\": %u primitive%s", i, v->name, v->primitive_count, v->primitive_count == 1 ? "" : "s");
        for (uint32_t k = 0; k < v->primitive_count; k++) {
            const bv_inspect_variant_mapping *m = &v->primitives[k];
            fprintf(out, "%s meshes[%d].primitives[%d] -> materials[%d]", k ? "," : ":", m->mesh, m->primitive,
                    m->material);
        }
        fprintf(out, "\n");
    }
}

static void text_animations(FILE *out, const bv_inspect_report *r)
{
    if (r->animation_count) {
        fprintf(out, "\nanimations\n");
    }
    for (uint32_t i = 0; i < r->animation_count; i++) {
        const bv_inspect_animation *a = &r->animations[i];
        fprintf(out, "  animations[%u] \"%s\": %.3f to %.3f s (%.3f s); %u channels (translation %u, rotation %u, "
                     "scale %u, weights %u); %u samplers (LINEAR %u, STEP %u, CUBICSPLINE %u)\n",
                i, a->name, (double)a->start, (double)a->end, (double)(a->end - a->start), a->channels,
                a->translation, a->rotation, a->scale, a->weights, a->samplers, a->linear, a->step, a->cubic_spline);
    }
    if (r->skin_count) {
        fprintf(out, "\nskins\n");
    }
    for (uint32_t i = 0; i < r->skin_count; i++) {
        const bv_inspect_skin *s = &r->skins[i];
        fprintf(out, "  skins[%u]: %u joints (%u influence nothing), %u drawn primitives, up to %u influences "
                     "per vertex\n", i, s->joints, s->unused_joints, s->skinned_primitives, s->max_influences);
    }
}

static void text_normal_map(FILE *out, const bv_inspect_report *r, const bv_inspect_normal_map *m)
{
    fprintf(out, "  images[%d] %s: %dx%d, %d channel%s\n", m->image, r->images[m->image].name, m->width,
            m->height, m->channels, m->channels == 1 ? "" : "s");
    fprintf(out, "    texels below the horizon %llu (%.2f%%), far from unit length %llu (%.2f%%), "
                 "near grey %llu (%.2f%%)%s\n",
            (unsigned long long)m->below_horizon, percent(m->below_horizon, m->texels),
            (unsigned long long)m->far_from_unit, percent(m->far_from_unit, m->texels),
            (unsigned long long)m->near_grey, percent(m->near_grey, m->texels),
            m->height_map ? ": a height map?" : "");
    fprintf(out, "    colour space tag: %s\n", *m->color_tag ? m->color_tag : "none");
    if (m->height_map) {
        return;
    }
    const char *green = m->green == BV_GREEN_OPENGL    ? "+Y (OpenGL, glTF's convention)"
                        : m->green == BV_GREEN_DIRECTX ? "-Y (DirectX convention)"
                                                       : "undetermined";
    fprintf(out, "    green: %s; curl energy as stored %.3f, flipped %.3f, confidence %.2f\n", green,
            m->curl_as_stored, m->curl_flipped, m->green_confidence);
}

void bvi_inspect_write_text(FILE *out, const bv_inspect_report *r)
{
    fprintf(out, "%s: glTF %s%s, generator \"%s\"; scene %d drawn\n", r->path, r->version,
            r->binary ? " (binary)" : "", r->generator, r->scene);
    text_counts(out, &r->counts);
    fprintf(out, "\nimages\n");
    for (uint32_t i = 0; i < r->image_count; i++) {
        text_image(out, &r->images[i]);
    }
    fprintf(out, "\nprimitives\n");
    for (uint32_t i = 0; i < r->primitive_count; i++) {
        text_primitive(out, &r->primitives[i], r->tangent_threshold_deg);
    }
    text_animations(out, r);
    if (r->normal_map_count) {
        fprintf(out, "\nnormal maps\n");
    }
    for (uint32_t i = 0; i < r->normal_map_count; i++) {
        text_normal_map(out, r, &r->normal_maps[i]);
    }
    fprintf(out, "\nextensions%s\n", r->extension_count ? "" : ": none");
    for (uint32_t i = 0; i < r->extension_count; i++) {
        const bv_inspect_extension *e = &r->extensions[i];
        fprintf(out, "  %s%s: %s%s\n", e->name, e->required ? " (required)" : "",
                e->supported ? "supported" : "ignored: ", e->effect);
    }
    text_variants(out, r);
    if (r->load_message_count) {
        fprintf(out, "\nloader messages\n");
    }
    for (uint32_t i = 0; i < r->load_message_count; i++) {
        fprintf(out, "  %s\n", r->load_messages[i]);
    }
    fprintf(out, "\nfindings: %u warning%s, %u note%s\n", r->warning_count, r->warning_count == 1 ? "" : "s",
            r->note_count, r->note_count == 1 ? "" : "s");
    for (uint32_t i = 0; i < r->finding_count; i++) {
        const bv_finding *f = &r->findings[i];
        fprintf(out, "  %-7s %s: %s [%s]\n", f->severity == BV_FINDING_WARNING ? "warning" : "note",
                f->subject, f->message, bv_finding_code_name(f->code));
    }
}
