// Glue-internal (C++): the file that tinygltf parses, when the glue has changed its JSON (Draco
// hidden, see gltf_draco.h; buffers cut down to what the drawn scene needs, see gltf_ranges.h).
#ifndef BV_GLTF_REWRITE_H
#define BV_GLTF_REWRITE_H

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <vector>

// Rewrites `bytes` (the file: a GLB when `binary`, whose JSON chunk is `json_size` bytes, else the
// JSON text) with `doc` as its JSON; a GLB keeps whatever follows its JSON chunk.
void bvi_rewrite_json(const nlohmann::json &doc, bool binary, size_t json_size, std::vector<unsigned char> &bytes);

#endif
