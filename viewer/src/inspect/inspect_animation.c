#include "inspect_animation.h"

#include "util/error.h"

#include <stdlib.h>

static void list_animation(const bvi_animation *a, bvi_inspect_owner *owner, bv_inspect_animation *out)
{
    *out = (bv_inspect_animation){.name = bvi_inspect_printf(owner, "%s", a->name), .channels = a->channel_count,
                                  .start = a->start, .end = a->end};
    for (uint32_t c = 0; c < a->channel_count; c++) {
        bvi_animation_path path = a->channels[c].path;
        out->translation += path == BVI_PATH_TRANSLATION;
        out->rotation += path == BVI_PATH_ROTATION;
        out->scale += path == BVI_PATH_SCALE;
        out->weights += path == BVI_PATH_WEIGHTS;
    }
    for (uint32_t s = 0; s < a->sampler_count; s++) {
        const bvi_animation_sampler *sampler = &a->samplers[s];
        if (!sampler->key_count) {
            continue; /* no channel plays it */
        }
        out->samplers++;
        out->linear += sampler->interpolation == BVI_INTERPOLATION_LINEAR;
        out->step += sampler->interpolation == BVI_INTERPOLATION_STEP;
        out->cubic_spline += sampler->interpolation == BVI_INTERPOLATION_CUBICSPLINE;
    }
}

/* The most non-zero weights on one vertex, marking the joints that carry weight. */
static uint32_t influences_of(const bvi_primitive *p, bool *weighed, uint32_t joint_count)
{
    uint32_t most = 0;
    for (uint32_t v = 0; v < p->vertex_count; v++) {
        uint32_t here = 0;
        for (uint32_t k = 0; k < p->influence_count; k++) {
            size_t i = (size_t)v * p->influence_count + k;
            if (p->weights[i] > 0.0f) {
                here++;
                if (weighed && p->joints[i] < joint_count) {
                    weighed[p->joints[i]] = true;
                }
            }
        }
        most = here > most ? here : most;
    }
    return most;
}

static void morph_fields(const bvi_primitive *p, bv_inspect_primitive *out)
{
    out->morph_targets = p->target_count;
    for (uint32_t t = 0; t < p->target_count; t++) {
        out->morph_position_targets += p->targets[t].positions != NULL;
        out->morph_normal_targets += p->targets[t].normals != NULL;
        out->morph_tangent_targets += p->targets[t].tangents != NULL;
    }
    out->influences = p->influence_count;
    out->weights_normalized = p->weights_normalized;
    out->max_influences = p->influence_count ? influences_of(p, NULL, 0) : 0;
}

static void find_in_morphs(bvi_inspect_owner *owner, const bvi_scene_data *data, uint32_t i)
{
    const bv_inspect_primitive *r = &owner->report.primitives[i];
    const bvi_primitive *p = &data->primitives[i];
    const char *subject = bvi_inspect_printf(owner, "meshes[%d].primitives[%d]", r->mesh, r->primitive);
    if (r->weights_normalized) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_SKIN_WEIGHTS, subject,
                                "the skin weights of %u of %u vertices do not sum to one: drawn normalized",
                                r->weights_normalized, r->vertices);
    }
    /* A note: files do this on purpose where the motion hardly turns the surface. Without
     * NORMAL in the file the flat normals are the base mesh's either way. */
    if (r->normals_supplied && r->morph_position_targets > r->morph_normal_targets) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_MORPH_WITHOUT_NORMALS, subject,
                                "%u of %u morph targets move positions without NORMAL deltas: the base "
                                "normals are shaded on the moved surface", r->morph_position_targets -
                                r->morph_normal_targets, r->morph_targets);
    }
    bool normal_mapped = p->material >= 0 && data->materials[p->material].normal_texture.image >= 0;
    if (normal_mapped && r->morph_normal_targets > r->morph_tangent_targets) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_MORPH_WITHOUT_TANGENTS, subject,
                                "%u morph targets have NORMAL deltas but no TANGENT deltas: the tangents are "
                                "only turned to stay perpendicular, so the normal map's detail may twist",
                                r->morph_normal_targets - r->morph_tangent_targets);
    }
}

/* The default weights of the first node that draws each primitive (node.weights, else mesh). */
static void default_weights(bvi_inspect_owner *owner, const bvi_scene_data *data)
{
    for (uint32_t d = data->draw_count; d-- > 0;) {
        const bvi_draw *draw = &data->draws[d];
        if (draw->node < 0 || (uint32_t)draw->node >= data->node_count) {
            continue;
        }
        const bvi_node *node = &data->nodes[draw->node];
        bv_inspect_primitive *out = &owner->report.primitives[draw->primitive];
        out->default_weight_count = node->weight_count;
        out->default_weights = node->weights; /* copied below */
    }
    for (uint32_t i = 0; i < owner->report.primitive_count; i++) {
        bv_inspect_primitive *out = &owner->report.primitives[i];
        float *copy = out->default_weight_count ? bvi_inspect_alloc(owner, out->default_weight_count * sizeof(float)) : NULL;
        for (uint32_t w = 0; copy && w < out->default_weight_count; w++) {
            copy[w] = out->default_weights[w];
        }
        out->default_weights = copy;
        out->default_weight_count = copy ? out->default_weight_count : 0;
    }
}

static bv_result list_skin(bvi_inspect_owner *owner, const bvi_scene_data *data, uint32_t s)
{
    bv_inspect_skin *out = &owner->report.skins[s];
    const bvi_skin *skin = &data->skins[s];
    bool *weighed = calloc(skin->joint_count, sizeof(bool));
    if (!weighed) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting skins: out of memory");
    }
    out->joints = skin->joint_count;
    uint8_t *seen = calloc(data->primitive_count + 1, 1);
    for (uint32_t d = 0; seen && d < data->draw_count; d++) {
        const bvi_draw *draw = &data->draws[d];
        const bvi_primitive *p = &data->primitives[draw->primitive];
        if (draw->node < 0 || data->nodes[draw->node].skin != (int)s || !p->influence_count || seen[draw->primitive]) {
            continue;
        }
        seen[draw->primitive] = 1;
        out->skinned_primitives++;
        uint32_t most = influences_of(p, weighed, skin->joint_count);
        out->max_influences = most > out->max_influences ? most : out->max_influences;
    }
    for (uint32_t j = 0; j < skin->joint_count; j++) {
        out->unused_joints += !weighed[j];
    }
    free(weighed);
    free(seen);
    if (out->skinned_primitives && out->unused_joints) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_UNUSED_JOINTS, bvi_inspect_printf(owner, "skins[%u]", s),
                                "%u of %u joints influence no vertex (animated, they move nothing)",
                                out->unused_joints, out->joints);
    }
    return BV_SUCCESS;
}

bv_result bvi_inspect_animation_data(bvi_inspect_owner *owner, const bvi_scene_data *data)
{
    bv_inspect_report *r = &owner->report;
    r->animations = bvi_inspect_alloc(owner, (data->animation_count + 1) * sizeof *r->animations);
    r->skins = bvi_inspect_alloc(owner, (data->skin_count + 1) * sizeof *r->skins);
    if (!r->animations || !r->skins) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting animations: out of memory");
    }
    for (uint32_t a = 0; a < data->animation_count; a++) {
        list_animation(&data->animations[a], owner, &r->animations[a]);
    }
    r->animation_count = data->animation_count;
    for (uint32_t i = 0; i < r->primitive_count; i++) {
        morph_fields(&data->primitives[i], &r->primitives[i]);
        find_in_morphs(owner, data, i);
    }
    default_weights(owner, data);
    r->skin_count = data->skin_count;
    for (uint32_t s = 0; s < data->skin_count; s++) {
        bv_result result = list_skin(owner, data, s);
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    return BV_SUCCESS;
}
