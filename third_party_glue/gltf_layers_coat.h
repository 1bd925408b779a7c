// Glue-internal (C++): the coat layers of a material (KHR_materials_ior, _specular, _clearcoat,
// _sheen) read from a tinygltf material into bvi_material's blocks for them. One function per
// extension; the loader calls bvi_gltf_read_coat_layers once per material it converts.
#ifndef BV_GLTF_LAYERS_COAT_H
#define BV_GLTF_LAYERS_COAT_H

#include "bumpview.h"
#include "model/scene_data.h"
#include "tinygltf_config.h"

#include <cstdint>
#include <functional>
#include <string>

// The loader's own texture reader (texture and sampler checks, KHR_texture_transform, the image's
// uses), so that a layer's textures are converted exactly as the core material's are:
// (where, texture index, texCoord, the textureInfo's extensions, bvi_image_use bits, out).
using bvi_coat_texture_reader = std::function<bv_result(
    const std::string &, int, int, const tinygltf::ExtensionMap &, uint32_t, bvi_texture_ref &)>;

// Reads each coat extension the material has; `where` is "materials[i]" for messages.
bv_result bvi_gltf_read_coat_layers(const tinygltf::Material &material, const std::string &where,
                                    const bvi_coat_texture_reader &read_texture, bvi_material &out);

// bumpview export: the coat extensions of a material written back (each one the material has,
// with every value, defaults included), textures through the writer's own `add_texture`, each
// extension named through `use_extension`.
using bvi_coat_texture_writer = std::function<void(const bvi_texture_ref &, tinygltf::TextureInfo &)>;
void bvi_gltf_write_coat_layers(const bvi_material &material, const bvi_coat_texture_writer &add_texture,
                                const std::function<void(const char *)> &use_extension,
                                tinygltf::Material &out);

#endif
