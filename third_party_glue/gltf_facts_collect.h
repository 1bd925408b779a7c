// Glue-internal (C++): filling bvi_gltf_facts from the parsed model and what the loader reached.
#ifndef BV_GLTF_FACTS_COLLECT_H
#define BV_GLTF_FACTS_COLLECT_H

#include "model/gltf_facts.h"
#include "image_decode.h"
#include "tinygltf_config.h"

#include <cstdint>
#include <string>
#include <vector>

// The loader's record of the drawn scene's reach, by the file's indices.
struct bvi_reach {
    bool binary = false;
    int scene = 0;
    const std::vector<bool> *nodes, *meshes, *textures;
    const std::vector<int> *material_map, *image_map; // file index -> scene index, -1 unreached
    const std::vector<bvi_primitive_source> *primitive_sources;
    const std::vector<bvi_image_tags> *image_tags;    // per scene image
    const std::vector<uint64_t> *image_bytes;         // per file image: its encoded size
    bool (*supported)(const std::string &extension);
};

// Fills `out` (malloc'd strings and arrays, for bvi_gltf_facts_free); throws std::bad_alloc when
// memory runs out, having freed what it made.
void bvi_collect_facts(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out);

#endif
