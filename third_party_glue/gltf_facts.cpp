// The facts of a glTF file beside its drawn scene (gltf_facts.h), for bv_inspect_file.
#include "gltf_facts_collect.h"

#include "gltf_accessor.h"
#include "gltf_shared.h"
#include "gltf_variants.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {

char *copy_string(const std::string &text)
{
    char *copy = static_cast<char *>(std::malloc(text.size() + 1));
    if (!copy) {
        throw std::bad_alloc();
    }
    std::memcpy(copy, text.data(), text.size());
    copy[text.size()] = '\0';
    return copy;
}

template <typename T> T *new_array(size_t count)
{
    T *array = static_cast<T *>(std::calloc(count ? count : 1, sizeof(T)));
    if (!array) {
        throw std::bad_alloc();
    }
    return array;
}

// glTF 3.7.2.1: a list of n indices (or vertices) makes n / 3 triangles, a strip or fan n - 2;
// points and lines none.
uint64_t triangles_of(const tinygltf::Model &model, const tinygltf::Primitive &primitive)
{
    auto position = primitive.attributes.find("POSITION");
    size_t n = primitive.indices >= 0 ? bvi_accessor_count(model, primitive.indices)
               : position != primitive.attributes.end() ? bvi_accessor_count(model, position->second)
                                                        : 0;
    int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        return n / 3;
    }
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        return n > 2 ? n - 2 : 0;
    }
    return 0;
}

bool is_triangles(const tinygltf::Primitive &primitive)
{
    return primitive.mode < 0 || primitive.mode == TINYGLTF_MODE_TRIANGLES ||
           primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP || primitive.mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Its URI, else where its bytes are, with the image's name when it has one.
std::string image_name(const tinygltf::Image &image)
{
    if (image.bufferView < 0 && !image.as_is) {
        return bvi_printable(image.uri);
    }
    std::string where = image.as_is ? "data: URI" : "bufferView " + std::to_string(image.bufferView);
    return image.name.empty() ? where : bvi_printable(image.name) + " (" + where + ")";
}

void count_meshes(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out)
{
    out.counts.meshes.total = model.meshes.size();
    for (size_t m = 0; m < model.meshes.size(); m++) {
        bool reached = (*reach.meshes)[m];
        out.counts.meshes.reached += reached;
        for (const tinygltf::Primitive &primitive : model.meshes[m].primitives) {
            uint64_t triangles = triangles_of(model, primitive);
            out.counts.primitives.total++;
            out.counts.triangles.total += triangles;
            if (!reached) {
                continue;
            }
            out.morph_target_primitives += !primitive.targets.empty();
            out.non_triangle_primitives += !is_triangles(primitive);
        }
    }
    for (const bvi_primitive_source &source : *reach.primitive_sources) {
        out.counts.primitives.reached++;
        out.counts.triangles.reached +=
            triangles_of(model, model.meshes[size_t(source.mesh)].primitives[size_t(source.primitive)]);
    }
}

void list_images(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out)
{
    out.counts.images.total = model.images.size();
    out.image_count = uint32_t(model.images.size());
    out.images = new_array<bvi_image_facts>(model.images.size());
    for (size_t i = 0; i < model.images.size(); i++) {
        bvi_image_facts &facts = out.images[i];
        facts.scene_image = (*reach.image_map)[i];
        facts.name = copy_string(image_name(model.images[i]));
        facts.encoded_bytes = (*reach.image_bytes)[i];
        facts.format = "";
        facts.icc_name = copy_string("");
        if (facts.scene_image < 0) {
            continue;
        }
        out.counts.images.reached++;
        const bvi_image_tags &tags = (*reach.image_tags)[size_t(facts.scene_image)];
        facts.format = tags.format ? tags.format : "";
        facts.color_tags = tags.color_tags;
        facts.gamma_100000 = tags.gamma_100000;
        std::free(facts.icc_name);
        facts.icc_name = copy_string(bvi_printable(std::string(tags.icc_name)));
    }
}

void list_extensions(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out)
{
    std::vector<std::string> names = model.extensionsUsed;
    for (const std::string &name : model.extensionsRequired) {
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    out.extensions = new_array<bvi_extension_facts>(names.size());
    for (const std::string &name : names) {
        bvi_extension_facts &facts = out.extensions[out.extension_count++];
        facts.name = copy_string(bvi_printable(name));
        facts.required = std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), name) !=
                         model.extensionsRequired.end();
        facts.supported = reach.supported(name);
    }
}

void collect(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out)
{
    out.binary = reach.binary;
    out.scene = reach.scene;
    out.version = copy_string(bvi_printable(model.asset.version));
    out.generator = copy_string(bvi_printable(model.asset.generator));
    out.counts.scenes = {model.scenes.size(), 1};
    out.counts.nodes.total = model.nodes.size();
    for (bool reached : *reach.nodes) {
        out.counts.nodes.reached += reached;
    }
    count_meshes(model, reach, out);
    out.counts.materials.total = model.materials.size();
    for (int mapped : *reach.material_map) {
        out.counts.materials.reached += mapped >= 0;
    }
    out.texture_count = uint32_t(model.textures.size());
    out.textures = new_array<bvi_texture_facts>(model.textures.size());
    out.counts.textures.total = model.textures.size();
    for (size_t t = 0; t < model.textures.size(); t++) {
        bool reached = (*reach.textures)[t];
        out.textures[t] = {model.textures[t].source, model.textures[t].sampler, reached};
        out.counts.textures.reached += reached;
    }
    list_images(model, reach, out);
    out.samplers = uint32_t(model.samplers.size());
    out.accessors = uint32_t(model.accessors.size());
    out.animations = uint32_t(model.animations.size());
    out.skins = uint32_t(model.skins.size());
    out.cameras = uint32_t(model.cameras.size());
    out.lights = uint32_t(model.lights.size());
    list_extensions(model, reach, out);
    bvi_collect_variant_facts(model, out);
    const std::vector<bvi_primitive_source> &sources = *reach.primitive_sources;
    out.primitive_sources = new_array<bvi_primitive_source>(sources.size());
    std::copy(sources.begin(), sources.end(), out.primitive_sources);
    out.primitive_source_count = uint32_t(sources.size());
    size_t materials = 0;
    for (int mapped : *reach.material_map) {
        materials += mapped >= 0;
    }
    out.material_sources = new_array<int>(materials);
    out.material_source_count = uint32_t(materials);
    for (size_t m = 0; m < reach.material_map->size(); m++) {
        int mapped = (*reach.material_map)[m];
        if (mapped >= 0) {
            out.material_sources[mapped] = int(m);
        }
    }
}

} // namespace

void bvi_collect_facts(const tinygltf::Model &model, const bvi_reach &reach, bvi_gltf_facts &out)
{
    out = bvi_gltf_facts{};
    try {
        collect(model, reach, out);
    } catch (...) {
        bvi_gltf_facts_free(&out);
        throw;
    }
}

extern "C" void bvi_gltf_facts_free(bvi_gltf_facts *facts)
{
    for (uint32_t i = 0; facts->images && i < facts->image_count; i++) {
        std::free(facts->images[i].name);
        std::free(facts->images[i].icc_name);
    }
    for (uint32_t i = 0; facts->extensions && i < facts->extension_count; i++) {
        std::free(facts->extensions[i].name);
    }
    for (uint32_t i = 0; facts->variants && i < facts->variant_count; i++) {
        std::free(facts->variants[i].name);
        std::free(facts->variants[i].primitives);
    }
    std::free(facts->variants);
    std::free(facts->version);
    std::free(facts->generator);
    std::free(facts->images);
    std::free(facts->textures);
    std::free(facts->extensions);
    std::free(facts->primitive_sources);
    std::free(facts->material_sources);
    *facts = bvi_gltf_facts{};
}
