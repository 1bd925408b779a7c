// Glue-internal (C++): what re-posing a scene needs from the file (glTF 3.7.2.2, 3.8, 3.11):
// each primitive's JOINTS_n / WEIGHTS_n and morph targets, and the file's nodes, skins and
// animations, read into the plain C scene (model/scene_data.h) with every index and count checked.
#ifndef BV_GLTF_ANIMATION_H
#define BV_GLTF_ANIMATION_H

#include "gltf_shared.h"
#include "model/scene_data.h"

#include <functional>
#include <string>
#include <vector>

// What the readers share with the loader: the file, the size limit per accessor, the accessors
// read (for the load report) and where warnings go.
struct bvi_animation_reader {
    const tinygltf::Model &model;
    uint64_t max_bytes;
    std::vector<bool> &accessor_used;
    std::function<void(const std::string &)> warn;
};

// A primitive's skin influences (every JOINTS_n / WEIGHTS_n set; weights that do not sum to one
// are normalized with a warning) and morph targets, into `out`, whose vertex_count is set.
bool bvi_read_primitive_deform(bvi_animation_reader &reader, const tinygltf::Primitive &source,
                               const std::string &where, bvi_primitive &out, bvi_problem &found);

// The file's nodes, skins and animations into `out`. `reached` marks the nodes of the drawn scene;
// `mesh_primitives` lists, per file mesh, the scene primitives converted from it (empty when
// not converted), against which joint indices and morph weight counts are checked.
bool bvi_read_animation_data(bvi_animation_reader &reader, const std::vector<bool> &reached,
                             const std::vector<std::vector<uint32_t>> &mesh_primitives,
                             const bvi_primitive *primitives, bvi_scene_data &out, bvi_problem &found);

#endif
