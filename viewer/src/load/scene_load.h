/* Internal: a scene's CPU data as the loader gives it, before bv_scene_create adds what the
 * renderer needs (flat normals, MikkTSpace tangents, renormalized quantized tangents):
 * bv_inspect_file looks at what the file itself holds. */
#ifndef BV_SCENE_LOAD_H
#define BV_SCENE_LOAD_H

#include "bumpview.h"
#include "model/gltf_facts.h"
#include "model/scene_data.h"

/* The file of `desc` (or the built-in sample when its path is NULL, with `facts` untouched),
 * loaded as bv_scene_create loads it. With `facts`, they are filled too (files only), and only
 * the images used as normal maps are decoded: of the others only the size is read. */
bv_result bvi_scene_data_load(const bv_scene_desc *desc, bvi_scene_data *data,
                              bv_load_report *report, bvi_gltf_facts *facts);

#endif
