#include "node_pose.h"

#include "sampler.h"
#include "util/error.h"
#include "util/math3d.h"

#include <stdlib.h>
#include <string.h>

void bvi_trs_matrix(const float t[3], const float q[4], const float s[3], float out[16])
{
    float x = q[0], y = q[1], z = q[2], w = q[3];
    float r[9] = {
        1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
        2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
        2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y),
    };
    for (int c = 0; c < 3; c++) {
        for (int row = 0; row < 3; row++) {
            out[c * 4 + row] = r[c * 3 + row] * s[c];
        }
        out[c * 4 + 3] = 0.0f;
        out[12 + c] = t[c];
    }
    out[15] = 1.0f;
}

bv_result bvi_node_pose_make(const bvi_scene_data *data, bvi_node_pose *out)
{
    *out = (bvi_node_pose){.node_count = data->node_count};
    size_t weights = 0;
    for (uint32_t n = 0; n < data->node_count; n++) {
        weights += data->nodes[n].weight_count;
    }
    size_t count = data->node_count ? data->node_count : 1;
    out->nodes = calloc(count, sizeof *out->nodes);
    out->weight_pool = calloc(weights ? weights : 1, sizeof(float));
    out->world = calloc(count, 16 * sizeof(float));
    out->chain = calloc(count, sizeof(uint32_t));
    out->done = calloc(count, 1);
    if (!out->nodes || !out->weight_pool || !out->world || !out->chain || !out->done) {
        bvi_node_pose_free(out);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "posing: out of memory");
    }
    float *pool = out->weight_pool;
    for (uint32_t n = 0; n < data->node_count; n++) {
        const bvi_node *node = &data->nodes[n];
        bvi_node_state *state = &out->nodes[n];
        memcpy(state->translation, node->translation, sizeof state->translation);
        memcpy(state->rotation, node->rotation, sizeof state->rotation);
        memcpy(state->scale, node->scale, sizeof state->scale);
        state->weights = pool;
        if (node->weight_count) {
            memcpy(pool, node->weights, node->weight_count * sizeof(float));
        }
        pool += node->weight_count;
    }
    return BV_SUCCESS;
}

void bvi_node_pose_animate(bvi_node_pose *pose, const bvi_animation *animation, float time)
{
    for (uint32_t c = 0; c < animation->channel_count; c++) {
        const bvi_animation_channel *channel = &animation->channels[c];
        const bvi_animation_sampler *sampler = &animation->samplers[channel->sampler];
        bvi_node_state *state = &pose->nodes[channel->node];
        float *target = channel->path == BVI_PATH_TRANSLATION ? state->translation
                        : channel->path == BVI_PATH_ROTATION  ? state->rotation
                        : channel->path == BVI_PATH_SCALE     ? state->scale
                                                              : state->weights;
        bvi_sampler_evaluate(sampler, time, channel->path == BVI_PATH_ROTATION, target);
        state->animated |= channel->path != BVI_PATH_WEIGHTS;
    }
}

static void local_matrix(const bvi_node *node, const bvi_node_state *state, float out[16])
{
    if (node->has_matrix && !state->animated) {
        memcpy(out, node->matrix, 16 * sizeof(float));
    } else {
        bvi_trs_matrix(state->translation, state->rotation, state->scale, out);
    }
}

void bvi_node_pose_world(bvi_node_pose *pose, const bvi_scene_data *data)
{
    memset(pose->done, 0, pose->node_count);
    for (uint32_t start = 0; start < pose->node_count; start++) {
        /* Up to the first ancestor already done (the loader has ruled out cycles), then down. */
        uint32_t length = 0;
        for (int n = (int)start; n >= 0 && !pose->done[n]; n = data->nodes[n].parent) {
            pose->chain[length++] = (uint32_t)n;
        }
        while (length > 0) {
            uint32_t n = pose->chain[--length];
            float local[16];
            local_matrix(&data->nodes[n], &pose->nodes[n], local);
            int parent = data->nodes[n].parent;
            if (parent >= 0) {
                bvi_mat4_multiply(&pose->world[16 * parent], local, &pose->world[16 * n]);
            } else {
                memcpy(&pose->world[16 * n], local, sizeof local);
            }
            pose->done[n] = 1;
        }
    }
}

void bvi_node_pose_free(bvi_node_pose *pose)
{
    free(pose->nodes);
    free(pose->weight_pool);
    free(pose->world);
    free(pose->chain);
    free(pose->done);
    *pose = (bvi_node_pose){0};
}
