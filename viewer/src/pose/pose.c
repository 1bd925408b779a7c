#include "pose.h"

#include "deform.h"
#include "node_pose.h"
#include "skin.h"
#include "util/error.h"
#include "util/math3d.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

bool bvi_scene_data_poseable(const bvi_scene_data *data)
{
    if (data->animation_count || data->skin_count) {
        return true;
    }
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        if (data->primitives[i].target_count) {
            return true;
        }
    }
    return false;
}

/* "all" (or NULL, or ""): every animation (*out -1); a decimal index; else a name. */
static bv_result choose_animation(const bvi_scene_data *data, const char *name, const char *which, int *out)
{
    *out = -1;
    if (!which || !*which || strcmp(which, "all") == 0) {
        return BV_SUCCESS;
    }
    bool digits = true;
    for (const char *c = which; *c; c++) {
        digits = digits && isdigit((unsigned char)*c);
    }
    if (digits) {
        long index = strtol(which, NULL, 10);
        if (index >= 0 && index < (long)data->animation_count) {
            *out = (int)index;
            return BV_SUCCESS;
        }
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: animation %s does not exist (the file has %u)", name,
                        which, data->animation_count);
    }
    for (uint32_t a = 0; a < data->animation_count; a++) {
        if (strcmp(data->animations[a].name, which) == 0) {
            *out = (int)a;
            return BV_SUCCESS;
        }
    }
    return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: no animation is named \"%s\" (the file has %u%s)", name, which,
                    data->animation_count, data->animation_count ? "; `bumpview inspect` lists them" : "");
}

static uint32_t max_joint_count(const bvi_scene_data *data)
{
    uint32_t most = 1;
    for (uint32_t s = 0; s < data->skin_count; s++) {
        most = data->skins[s].joint_count > most ? data->skins[s].joint_count : most;
    }
    return most;
}

typedef struct pose_pass {
    bvi_scene_data *data;
    const char *name;
    const bvi_log_sink *log;
    bvi_node_pose nodes;
    float *joint_matrices;
    uint8_t *posed; /* per primitive */
} pose_pass;

/* Keeps `count` floats of `values` in *kept (grown as needed); NULL values: none kept. */
static bool keep_floats(float **kept, uint32_t *kept_count, const float *values, uint32_t count)
{
    if (!values) {
        *kept_count = 0;
        return true;
    }
    if (*kept_count < count || !*kept) {
        float *grown = realloc(*kept, (size_t)count * sizeof(float));
        if (!grown) {
            return false;
        }
        *kept = grown;
    }
    memcpy(*kept, values, (size_t)count * sizeof(float));
    *kept_count = count;
    return true;
}

/* The primitive moved by the draw's recorded joint matrices and weights: its vertices on the
 * CPU, or only its bounds when the vertex shader deforms it (bvi_scene_data.deform_on_gpu). */
static bv_result deform_primitive(bvi_scene_data *data, const bvi_draw *draw)
{
    bvi_primitive *p = &data->primitives[draw->primitive];
    bvi_deform deform = {.morph_weights = draw->weight_count ? draw->morph_weights : NULL,
                         .joint_matrices = draw->joint_count ? draw->joint_matrices : NULL};
    if (data->deform_on_gpu) {
        bvi_primitive_posed_bounds(p, &deform);
        data->vertices_stale = true;
        return BV_SUCCESS;
    }
    bv_result result = bvi_primitive_keep_rest(p);
    if (result == BV_SUCCESS) {
        bvi_primitive_deform(p, &deform);
    }
    return result;
}

/* One draw: its world matrix, and when the node skins or morphs its primitive the joint
 * matrices and weights, kept in the draw, and the primitive deformed by them. */
static bv_result pose_draw(pose_pass *pass, bvi_draw *draw)
{
    bvi_scene_data *data = pass->data;
    if (draw->node < 0 || (uint32_t)draw->node >= data->node_count) {
        return BV_SUCCESS;
    }
    const bvi_node *node = &data->nodes[draw->node];
    const float *world = &pass->nodes.world[16 * draw->node];
    memcpy(draw->world, world, 16 * sizeof(float)); /* as authored too: a NULL pose undoes a timed one */
    if (draw->instanced) { /* EXT_mesh_gpu_instancing: the instance's transform, then the node's */
        bvi_mat4_multiply(world, draw->instance, draw->world);
    }
    bvi_primitive *p = &data->primitives[draw->primitive];
    bool skinned = node->skin >= 0 && p->influence_count;
    bool morphed = p->target_count && node->weight_count == p->target_count;
    draw->joint_count = draw->weight_count = 0;
    if (!skinned && !morphed) {
        return BV_SUCCESS;
    }
    uint32_t joints = skinned ? data->skins[node->skin].joint_count : 0;
    if (skinned && !bvi_skin_joint_matrices(&data->skins[node->skin], pass->nodes.world, (uint32_t)draw->node,
                                            pass->joint_matrices)) {
        float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        memcpy(draw->world, identity, sizeof identity); /* the vertices are in world space */
    }
    if (!keep_floats(&draw->joint_matrices, &draw->joint_count, skinned ? pass->joint_matrices : NULL, 16 * joints) ||
        !keep_floats(&draw->morph_weights, &draw->weight_count,
                     morphed ? pass->nodes.nodes[draw->node].weights : NULL, p->target_count)) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: posing: out of memory", pass->name);
    }
    draw->joint_count /= 16;
    if (pass->posed[draw->primitive]++) {
        if (pass->posed[draw->primitive] == 2 && !data->deform_on_gpu) {
            bvi_log(pass->log, BV_LOG_WARNING, "%s: mesh %d is skinned or morphed on several nodes; primitive %u is "
                    "drawn in the pose of the first", pass->name, node->mesh, draw->primitive);
        }
        pass->posed[draw->primitive] = 2;
        return BV_SUCCESS;
    }
    return deform_primitive(data, draw);
}

bv_result bvi_scene_data_deform_vertices(bvi_scene_data *data)
{
    if (!data->vertices_stale) {
        return BV_SUCCESS;
    }
    uint8_t *posed = calloc(data->primitive_count ? data->primitive_count : 1, 1);
    if (!posed) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "posing: out of memory");
    }
    bool on_gpu = data->deform_on_gpu;
    data->deform_on_gpu = false;
    bv_result result = BV_SUCCESS;
    for (uint32_t i = 0; i < data->draw_count && result == BV_SUCCESS; i++) {
        const bvi_draw *draw = &data->draws[i];
        if ((draw->joint_count || draw->weight_count) && !posed[draw->primitive]++) {
            result = deform_primitive(data, draw);
        }
    }
    data->deform_on_gpu = on_gpu;
    data->vertices_stale = result != BV_SUCCESS;
    free(posed);
    return result;
}

static void animate(pose_pass *pass, int chosen, float time)
{
    for (uint32_t a = 0; a < pass->data->animation_count; a++) {
        if (chosen < 0 || (uint32_t)chosen == a) {
            bvi_node_pose_animate(&pass->nodes, &pass->data->animations[a], time);
        }
    }
}

bv_result bvi_scene_data_pose(bvi_scene_data *data, const char *name, const bv_pose_desc *desc,
                              const bvi_log_sink *log)
{
    int chosen = -1;
    bv_result result = desc ? choose_animation(data, name, desc->animation, &chosen) : BV_SUCCESS;
    if (result != BV_SUCCESS || data->node_count == 0 || !bvi_scene_data_poseable(data)) {
        return result; /* nothing moves: the draws keep the loader's matrices */
    }
    pose_pass pass = {.data = data, .name = name, .log = log};
    result = bvi_node_pose_make(data, &pass.nodes);
    if (result != BV_SUCCESS) {
        return result;
    }
    pass.joint_matrices = malloc((size_t)max_joint_count(data) * 16 * sizeof(float));
    pass.posed = calloc(data->primitive_count ? data->primitive_count : 1, 1);
    if (!pass.joint_matrices || !pass.posed) {
        result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: posing: out of memory", name);
    }
    if (result == BV_SUCCESS && desc) {
        animate(&pass, chosen, desc->time);
    }
    if (result == BV_SUCCESS) {
        bvi_node_pose_world(&pass.nodes, data);
    }
    for (uint32_t i = 0; i < data->draw_count && result == BV_SUCCESS; i++) {
        result = pose_draw(&pass, &data->draws[i]);
    }
    free(pass.joint_matrices);
    free(pass.posed);
    bvi_node_pose_free(&pass.nodes);
    return result;
}
