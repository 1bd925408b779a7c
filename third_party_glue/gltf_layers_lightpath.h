// Glue-internal (C++): the light-path material layers (transmission, volume, dispersion,
// iridescence, anisotropy) read from a material's extensions into bvi_material.
#ifndef BV_GLTF_LAYERS_LIGHTPATH_H
#define BV_GLTF_LAYERS_LIGHTPATH_H

#include "bumpview.h"
#include "model/scene_data.h"
#include "tinygltf_config.h"

#include <cstdint>
#include <functional>
#include <string>

// What the layers borrow from the loader: its textureInfo reader (index, texCoord and
// KHR_texture_transform, so that a layer's texture is reached, shared and decoded as the core
// material's are) and its error for a value the extension's schema does not allow.
struct bvi_layer_reader {
    std::function<bv_result(const std::string &where, const tinygltf::Value &info, uint32_t use,
                            bvi_texture_ref &out)>
        texture;
    std::function<bv_result(const std::string &where, const std::string &what)> invalid;
};

// Every light-path extension of material `m` (JSON path `where`) into `out`, which holds the
// defaults already; BV_ERROR_INVALID_FILE (through reader.invalid) for an out-of-range value.
bv_result bvi_read_lightpath_layers(const tinygltf::Material &m, const std::string &where,
                                    const bvi_layer_reader &reader, bvi_material &out);

#endif
