/* The built-in sample scene: a brick panel and a bumpy sphere, normal-mapped from procedural
 * height fields, with no TANGENT attribute (so it exercises tangent generation). */
#ifndef BV_SAMPLE_SCENE_H
#define BV_SAMPLE_SCENE_H

#include "bumpview.h"
#include "model/scene_data.h"

bv_result bvi_sample_scene_build(bvi_scene_data *out);

#endif
