// KHR_draco_mesh_compression, decoded here rather than by tinygltf (see gltf_draco.h).
#include "gltf_draco.h"

#include <draco/compression/decode.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <memory>

namespace {

using json = nlohmann::json;

const char *const draco_extension = "KHR_draco_mesh_compression";
const char *const draco_hidden = "BV_draco_hidden_from_tinygltf";

// Records and hides the Draco primitives of `doc` (already through the checks of gltf_precheck).
std::vector<bvi_draco_primitive> find_and_hide(json &doc)
{
    std::vector<bvi_draco_primitive> found;
    if (!doc.contains("meshes")) {
        return found;
    }
    json &meshes = doc["meshes"];
    for (size_t m = 0; m < meshes.size(); m++) {
        json &primitives = meshes[m]["primitives"];
        for (size_t p = 0; p < primitives.size(); p++) {
            json &primitive = primitives[p];
            if (!primitive.contains("extensions") || !primitive["extensions"].contains(draco_extension)) {
                continue;
            }
            json &extensions = primitive["extensions"];
            const json &draco = extensions[draco_extension];
            bvi_draco_primitive record{m, p, primitive.value("indices", -1), draco["bufferView"].get<size_t>(), {}};
            for (auto it = draco["attributes"].begin(); it != draco["attributes"].end(); ++it) {
                record.attributes.push_back({it.key(), it.value().get<uint32_t>()});
            }
            found.push_back(std::move(record));
            extensions[draco_hidden] = std::move(extensions[draco_extension]);
            extensions.erase(draco_extension);
            primitive.erase("indices");
        }
    }
    return found;
}

template <typename T>
bool draco_values(const draco::PointAttribute &attribute, uint32_t points, int components,
                  std::vector<unsigned char> &out)
{
    out.resize(size_t(points) * size_t(components) * sizeof(T));
    T value[4];
    for (uint32_t i = 0; i < points; i++) {
        if (!attribute.ConvertValue<T>(attribute.mapped_index(draco::PointIndex(i)), int8_t(components), value)) {
            return false;
        }
        std::memcpy(out.data() + size_t(i) * size_t(components) * sizeof(T), value, size_t(components) * sizeof(T));
    }
    return true;
}

// A Draco attribute as a tightly packed array of the accessor's component type.
bool draco_attribute_bytes(const draco::PointAttribute &attribute, uint32_t points, int components,
                           int component_type, std::vector<unsigned char> &out)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return draco_values<int8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return draco_values<uint8_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return draco_values<int16_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return draco_values<uint16_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return draco_values<uint32_t>(attribute, points, components, out);
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return draco_values<float>(attribute, points, components, out);
    default: return false;
    }
}

// The faces as indices of `size` bytes each (unsigned, little-endian as glTF stores them).
std::vector<unsigned char> draco_index_bytes(const draco::Mesh &mesh, int size)
{
    std::vector<unsigned char> out(size_t(mesh.num_faces()) * 3 * size_t(size));
    unsigned char *at = out.data();
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
        for (int corner = 0; corner < 3; corner++) {
            uint32_t index = mesh.face(f)[corner].value();
            for (int byte = 0; byte < size; byte++) {
                *at++ = uint8_t(index >> (8 * byte));
            }
        }
    }
    return out;
}

// Points `accessor` at `bytes`, appended as a buffer of its own with one bufferView.
void point_at(tinygltf::Model &model, tinygltf::Accessor &accessor, std::vector<unsigned char> bytes,
              size_t count)
{
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteLength = bytes.size();
    model.buffers.emplace_back();
    model.buffers.back().data = std::move(bytes);
    accessor.bufferView = int(model.bufferViews.size());
    accessor.byteOffset = 0;
    accessor.count = count;
    model.bufferViews.push_back(std::move(view));
}

// json_checker (gltf_precheck.cpp) has checked the numbers this follows: the bufferView inside its buffer, the
// accessors there, the indices' component type unsigned.
bool decode_draco_primitive(tinygltf::Model &model, const bvi_draco_primitive &record, bvi_problem &out)
{
    std::string where = "meshes[" + std::to_string(record.mesh) + "].primitives[" +
                        std::to_string(record.primitive) + "].extensions." + draco_extension;
    tinygltf::Primitive &primitive = model.meshes[record.mesh].primitives[record.primitive];
    primitive.indices = record.indices;
    const tinygltf::BufferView &view = model.bufferViews[record.view];
    const std::vector<unsigned char> &data = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        return out.set(where + ".bufferView", "bufferView " + std::to_string(record.view) + " overruns its buffer");
    }
    draco::DecoderBuffer input;
    input.Init(reinterpret_cast<const char *>(data.data() + view.byteOffset), view.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&input);
    if (!decoded.ok()) {
        return out.set(where, "the Draco data in bufferView " + std::to_string(record.view) +
                                  " cannot be decoded: " + bvi_printable(decoded.status().error_msg_string()));
    }
    std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (record.indices >= 0) {
        tinygltf::Accessor &accessor = model.accessors[size_t(record.indices)];
        int size = bvi_component_size(uint64_t(accessor.componentType));
        if (size < 4 && mesh->num_points() > (1u << (8 * size))) {
            return out.set(where, std::to_string(mesh->num_points()) + " points are more than accessor " +
                                      std::to_string(record.indices) + "'s " + std::to_string(8 * size) +
                                      "-bit indices can reach");
        }
        point_at(model, accessor, draco_index_bytes(*mesh, size), size_t(mesh->num_faces()) * 3);
    }
    for (const auto &[name, id] : record.attributes) {
        auto attribute = primitive.attributes.find(name);
        if (attribute == primitive.attributes.end()) {
            continue; // compressed, but not used by this primitive
        }
        std::string at = where + ".attributes." + name;
        const draco::PointAttribute *source = mesh->GetAttributeByUniqueId(id);
        if (!source) {
            return out.set(at, "the Draco data has no attribute with id " + std::to_string(id));
        }
        tinygltf::Accessor &accessor = model.accessors[size_t(attribute->second)];
        int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
        if (source->num_components() != components || components > 4) {
            return out.set(at, "the Draco attribute has " + std::to_string(source->num_components()) +
                                   " components, accessor " + std::to_string(attribute->second) +
                                   " has " + std::to_string(components));
        }
        std::vector<unsigned char> bytes;
        if (!draco_attribute_bytes(*source, mesh->num_points(), components, accessor.componentType, bytes)) {
            return out.set(at, "the Draco attribute cannot be converted to accessor " +
                                   std::to_string(attribute->second) + "'s component type");
        }
        point_at(model, accessor, std::move(bytes), mesh->num_points());
    }
    return true;
}

} // namespace

std::vector<bvi_draco_primitive> bvi_hide_draco(nlohmann::json &doc)
{
    return find_and_hide(doc);
}

bool bvi_decode_draco(tinygltf::Model &model, const std::vector<bvi_draco_primitive> &primitives,
                      bvi_problem &out)
{
    for (const bvi_draco_primitive &record : primitives) {
        if (!decode_draco_primitive(model, record, out)) {
            return false;
        }
    }
    return true;
}
