/* Internal: the nodes' local transforms and morph weights at a moment, and their world matrices
 * (glTF 2.0 sections 3.5.2, 3.5.3 and 3.11). */
#ifndef BV_NODE_POSE_H
#define BV_NODE_POSE_H

#include "model/scene_data.h"

typedef struct bvi_node_state {
    float translation[3], rotation[4], scale[3];
    bool animated;  /* a channel set its TRS: the TRS, not the matrix, is its local transform */
    float *weights; /* the node's weight_count morph weights (into bvi_node_pose.weight_pool) */
} bvi_node_state;

typedef struct bvi_node_pose {
    uint32_t node_count;
    bvi_node_state *nodes;
    float *weight_pool;
    float *world;      /* 16 per node, column-major */
    uint32_t *chain;   /* scratch for the walk */
    uint8_t *done;
} bvi_node_pose;

/* Every node as the file gives it: its static transform and default morph weights. */
bv_result bvi_node_pose_make(const bvi_scene_data *data, bvi_node_pose *out);
/* Sets what the animation's channels drive to their values at `time`. */
void bvi_node_pose_animate(bvi_node_pose *pose, const bvi_animation *animation, float time);
/* The world matrices from the local transforms, parents before children. */
void bvi_node_pose_world(bvi_node_pose *pose, const bvi_scene_data *data);
void bvi_node_pose_free(bvi_node_pose *pose);

/* glTF 3.5.3: T * R * S, column-major. */
void bvi_trs_matrix(const float t[3], const float q[4], const float s[3], float out[16]);

#endif
