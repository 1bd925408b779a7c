/* Internal: glTF 3.7.2.1: "When normals are not specified, client implementations MUST calculate
 * flat normals and the provided tangents (if present) MUST be ignored." */
#ifndef BV_FLAT_NORMALS_H
#define BV_FLAT_NORMALS_H

#include "bumpview.h"
#include "model/scene_data.h"

/* Gives every triangle its own three vertices with the face normal, and drops any tangents. */
bv_result bvi_flat_normals_generate(bvi_primitive *primitive);

#endif
