// Glue-internal (C++): KHR_draco_mesh_compression. tinygltf 2.7 decodes Draco itself, but
// dereferences the attribute of an id that the Draco data does not hold (NULL) and copies an
// attribute of more than 4 components into a 4-element array on the stack. So the extension is
// renamed in the JSON that tinygltf is given, and decoded here. tinygltf also insists that an
// indices accessor has a bufferView, which only its own decoding would have filled in: a Draco
// primitive's indices are taken out too, and restored after.
#ifndef BV_GLTF_DRACO_H
#define BV_GLTF_DRACO_H

#include "gltf_shared.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

struct bvi_draco_primitive {
    size_t mesh, primitive;
    int indices; // accessor, or -1
    size_t view;
    std::vector<std::pair<std::string, uint32_t>> attributes; // glTF name, Draco unique id
};

// Records and hides the Draco primitives of `doc` (already through bvi_precheck_gltf). When there
// are any, the file is to be rewritten with that JSON (bvi_rewrite_json), for tinygltf to parse
// instead.
std::vector<bvi_draco_primitive> bvi_hide_draco(nlohmann::json &doc);

// After tinygltf has parsed the rewritten file: each hidden primitive gets its indices back and
// its accessors pointed at the decoded data, appended to `model` as buffers and bufferViews of
// their own. On failure `out` says where and what is wrong.
bool bvi_decode_draco(tinygltf::Model &model, const std::vector<bvi_draco_primitive> &primitives,
                      bvi_problem &out);

#endif
