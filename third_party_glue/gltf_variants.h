// KHR_materials_variants: the file's variant names, and the material a variant gives a primitive
// (github.com/KhronosGroup/glTF, extensions/2.0/Khronos/KHR_materials_variants).
#ifndef BV_GLTF_VARIANTS_H
#define BV_GLTF_VARIANTS_H

#include "model/gltf_facts.h"
#include "tinygltf_config.h"

#include <string>
#include <vector>

// The root's variants[].name in order ("" for a variant without a name).
std::vector<std::string> bvi_variant_names(const tinygltf::Model &model);
// The variant `wanted` names, by name first, else as an index ("0"); -1 when it names none.
int bvi_variant_find(const std::vector<std::string> &names, const std::string &wanted);
// The material that variant `variant` maps the primitive to; -1 when no mapping names it (the
// primitive keeps its default material, as the extension says).
int bvi_variant_material(const tinygltf::Primitive &primitive, int variant);
// Every variant with the (mesh, primitive, material) mappings that name it, into `out`.
void bvi_collect_variant_facts(const tinygltf::Model &model, bvi_gltf_facts &out);

#endif
