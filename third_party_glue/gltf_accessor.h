// Glue-internal (C++): reading glTF accessors into our own arrays, with every range checked.
#ifndef BV_GLTF_ACCESSOR_H
#define BV_GLTF_ACCESSOR_H

#include "tinygltf_config.h"

#include <cstdint>
#include <string>
#include <vector>

// Reads accessor `index` as floats, `components` per element (its type must have that many, or
// one of `alternative_components` when that is not 0), converting normalized and plain integer
// components as glTF 3.11 and KHR_mesh_quantization say, with sparse values substituted.
// `element_components` receives the count the accessor really has. Output larger than
// `max_bytes` is refused. On failure `error` says what is wrong (the caller adds the JSON path).
bool bvi_read_float_accessor(const tinygltf::Model &model, int index, int components,
                             int alternative_components, uint64_t max_bytes,
                             std::vector<float> &out, int &element_components, std::string &error);

// Reads an index accessor (unsigned byte, short or int scalars) as 32-bit indices.
bool bvi_read_index_accessor(const tinygltf::Model &model, int index, uint64_t max_bytes,
                             std::vector<uint32_t> &out, std::string &error);

// The accessor's element count, or 0 when the index is out of range.
size_t bvi_accessor_count(const tinygltf::Model &model, int index);
// Bytes the accessor's elements take as stored (count x element size).
uint64_t bvi_accessor_stored_bytes(const tinygltf::Model &model, int index);

#endif
