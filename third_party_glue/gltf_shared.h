// Glue-internal (C++): the few helpers that more than one glue file needs: the checks before
// tinygltf (gltf_precheck), the Draco decoding (gltf_draco), the accessor reader and the loader.
#ifndef BV_GLTF_SHARED_H
#define BV_GLTF_SHARED_H

#include "tinygltf_config.h"

#include <cstdint>
#include <string>
#include <utility>

// Where in the file a problem is (a JSON path such as "meshes[0].primitives[1]", a part of a GLB
// such as "GLB header", or empty for the whole file) and what it is.
struct bvi_problem {
    std::string where, what;

    bool set(std::string at, std::string text)
    {
        where = std::move(at);
        what = std::move(text);
        return false;
    }
};

// glTF 2.0 section 4.4.3: the chunk types of a GLB.
const uint32_t bvi_glb_chunk_json = 0x4E4F534A, bvi_glb_chunk_bin = 0x004E4942;

// Messages go to a terminal on one line: control bytes and bytes of broken UTF-8 become '?'.
inline std::string bvi_printable(std::string text)
{
    for (char &c : text) {
        if (uint8_t(c) < 0x20 || uint8_t(c) >= 0x80) {
            c = '?';
        }
    }
    return text;
}

// glTF 2.0 section 3.6.2.2: the size of a component type, 0 for any other number (tinygltf
// also takes INT and DOUBLE; glTF does not).
inline int bvi_component_size(uint64_t type)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

#endif
