/* Internal: tangent generation for normal-mapped primitives that have no TANGENT attribute. */
#ifndef BV_TANGENTS_H
#define BV_TANGENTS_H

#include "bumpview.h"
#include "scene_data.h"

/* Fills primitive->tangents (xyzw per vertex) from positions, normals and uv0. */
bv_result bvi_tangents_generate(bvi_primitive *primitive);

#endif
