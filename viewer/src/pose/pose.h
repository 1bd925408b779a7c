/* Internal: a scene's CPU data posed at a moment (bv_scene_pose). */
#ifndef BV_POSE_H
#define BV_POSE_H

#include "model/scene_data.h"
#include "util/log.h"

/* Poses `data` (the file `name`, for messages): `desc` NULL is the scene as authored (static node
 * transforms, default morph weights, skins at their joints' static transforms), else the chosen
 * animations at desc->time. Draw world matrices follow the nodes; every skinned or morphed
 * primitive's vertices and bounds are recomputed from its rest arrays and its revision counted
 * up, so that its GPU copy is made again. */
bv_result bvi_scene_data_pose(bvi_scene_data *data, const char *name, const bv_pose_desc *desc,
                              const bvi_log_sink *log);

/* When the vertex shader deforms (bvi_scene_data.deform_on_gpu), a pose leaves the vertices at
 * rest: this moves them on the CPU by each draw's recorded joint matrices and weights, for what
 * reads them (export --bake-pose). Nothing to do when they are current. */
bv_result bvi_scene_data_deform_vertices(bvi_scene_data *data);

/* Whether the data has anything that a pose can move: animations, skins or morph targets. */
bool bvi_scene_data_poseable(const bvi_scene_data *data);

#endif
