// KHR_materials_variants (gltf_variants.h): the root lists the variants by name; each primitive's
// extension object maps some of them to a material. A variant a primitive's mappings do not
// name leaves it its default material.
#include "gltf_variants.h"

#include "gltf_shared.h"

#include <cstdlib>
#include <cstring>
#include <new>

namespace {

const char *const extension = "KHR_materials_variants";

// The extension's mappings array of a primitive, or nullptr.
const tinygltf::Value *mappings_of(const tinygltf::Primitive &primitive)
{
    auto found = primitive.extensions.find(extension);
    if (found == primitive.extensions.end() || !found->second.Has("mappings")) {
        return nullptr;
    }
    const tinygltf::Value &mappings = found->second.Get("mappings");
    return mappings.IsArray() ? &mappings : nullptr;
}

bool names_variant(const tinygltf::Value &mapping, int variant)
{
    if (!mapping.Has("variants") || !mapping.Get("variants").IsArray()) {
        return false;
    }
    const tinygltf::Value &variants = mapping.Get("variants");
    for (size_t i = 0; i < variants.ArrayLen(); i++) {
        const tinygltf::Value &v = variants.Get(int(i));
        if ((v.IsInt() || v.IsNumber()) && v.GetNumberAsInt() == variant) {
            return true;
        }
    }
    return false;
}

char *copy_string(const std::string &text)
{
    char *copy = static_cast<char *>(std::malloc(text.size() + 1));
    if (!copy) {
        throw std::bad_alloc();
    }
    std::memcpy(copy, text.c_str(), text.size() + 1);
    return copy;
}

} // namespace

std::vector<std::string> bvi_variant_names(const tinygltf::Model &model)
{
    std::vector<std::string> names;
    auto found = model.extensions.find(extension);
    if (found == model.extensions.end() || !found->second.Has("variants") ||
        !found->second.Get("variants").IsArray()) {
        return names;
    }
    const tinygltf::Value &variants = found->second.Get("variants");
    for (size_t i = 0; i < variants.ArrayLen(); i++) {
        const tinygltf::Value &v = variants.Get(int(i));
        bool named = v.Has("name") && v.Get("name").IsString();
        names.push_back(named ? v.Get("name").Get<std::string>() : std::string());
    }
    return names;
}

int bvi_variant_find(const std::vector<std::string> &names, const std::string &wanted)
{
    for (size_t i = 0; i < names.size(); i++) {
        if (names[i] == wanted) {
            return int(i);
        }
    }
    if (wanted.empty() || wanted.size() > 9 || wanted.find_first_not_of("0123456789") != std::string::npos) {
        return -1;
    }
    size_t index = size_t(std::strtoul(wanted.c_str(), nullptr, 10));
    return index < names.size() ? int(index) : -1;
}

int bvi_variant_material(const tinygltf::Primitive &primitive, int variant)
{
    const tinygltf::Value *mappings = mappings_of(primitive);
    for (size_t m = 0; mappings && m < mappings->ArrayLen(); m++) {
        const tinygltf::Value &mapping = mappings->Get(int(m));
        if (names_variant(mapping, variant) && mapping.Has("material")) {
            return mapping.Get("material").GetNumberAsInt();
        }
    }
    return -1;
}

void bvi_collect_variant_facts(const tinygltf::Model &model, bvi_gltf_facts &out)
{
    std::vector<std::string> names = bvi_variant_names(model);
    if (names.empty()) {
        return;
    }
    out.variants = static_cast<bvi_variant_facts *>(std::calloc(names.size(), sizeof(bvi_variant_facts)));
    if (!out.variants) {
        throw std::bad_alloc();
    }
    out.variant_count = uint32_t(names.size());
    for (size_t v = 0; v < names.size(); v++) {
        bvi_variant_facts &facts = out.variants[v];
        facts.name = copy_string(bvi_printable(names[v]));
        std::vector<bvi_variant_mapping> found;
        for (size_t mesh = 0; mesh < model.meshes.size(); mesh++) {
            const std::vector<tinygltf::Primitive> &primitives = model.meshes[mesh].primitives;
            for (size_t p = 0; p < primitives.size(); p++) {
                int material = bvi_variant_material(primitives[p], int(v));
                if (material >= 0) {
                    found.push_back({int(mesh), int(p), material});
                }
            }
        }
        facts.primitives = static_cast<bvi_variant_mapping *>(std::calloc(found.size() + 1, sizeof(bvi_variant_mapping)));
        if (!facts.primitives) {
            throw std::bad_alloc();
        }
        std::memcpy(facts.primitives, found.data(), found.size() * sizeof(bvi_variant_mapping));
        facts.primitive_count = uint32_t(found.size());
    }
}
