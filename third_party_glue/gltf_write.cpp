// Binary glTF out through tinygltf: the drawn scene as we hold it, each primitive a mesh, each
// draw a node with its world matrix, images embedded as PNG. Tangents we generated are written
// only when asked for (export), so that the built-in sample's file keeps saying it has none.
#include "glue.h"
#include "gltf_layers_coat.h"
#include "image/image_codec.h"
#include "tinygltf_config.h"

#include "write_output.h"

#include <algorithm>
#include <fstream>
#include <string>

namespace {

class glb_builder {
public:
    glb_builder(const bvi_scene_data &data, bool generated_tangents)
        : data_(data), generated_tangents_(generated_tangents)
    {
        model_.asset.version = "2.0";
        model_.asset.generator = "bumpview " BV_VERSION_STRING;
        model_.buffers.emplace_back();
    }

    bool build(std::string &error)
    {
        for (uint32_t i = 0; i < data_.image_count; i++) {
            if (!add_image(data_.images[i], error)) {
                return false;
            }
        }
        for (uint32_t i = 0; i < data_.material_count; i++) {
            add_material(data_.materials[i]);
        }
        for (uint32_t i = 0; i < data_.primitive_count; i++) {
            add_mesh(data_.primitives[i]);
        }
        tinygltf::Scene scene;
        for (uint32_t i = 0; i < data_.draw_count; i++) {
            scene.nodes.push_back(add_node(data_.draws[i]));
        }
        model_.scenes.push_back(scene);
        model_.defaultScene = 0;
        return true;
    }

    tinygltf::Model &model() { return model_; }

private:
    std::vector<unsigned char> &bytes() { return model_.buffers[0].data; }

    int add_buffer_view(const void *data, size_t size, int target)
    {
        while (bytes().size() % 4 != 0) { // accessors need 4-byte aligned offsets
            bytes().push_back(0);
        }
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = bytes().size();
        view.byteLength = size;
        view.target = target;
        const unsigned char *begin = static_cast<const unsigned char *>(data);
        bytes().insert(bytes().end(), begin, begin + size);
        model_.bufferViews.push_back(view);
        return int(model_.bufferViews.size() - 1);
    }

    int add_accessor(const void *data, size_t count, int type, int components, int component_type,
                     int target)
    {
        size_t element = 4 * size_t(components); // float and uint32 components alike
        tinygltf::Accessor accessor;
        accessor.bufferView = add_buffer_view(data, count * element, target);
        accessor.componentType = component_type;
        accessor.count = count;
        accessor.type = type;
        model_.accessors.push_back(accessor);
        return int(model_.accessors.size() - 1);
    }

    bool add_image(const bvi_image &image, std::string &error)
    {
        std::vector<unsigned char> png;
        auto append = [](void *user, const uint8_t *bytes, size_t size) {
            auto &out = *static_cast<std::vector<unsigned char> *>(user);
            out.insert(out.end(), bytes, bytes + size);
            return true;
        };
        if (bvi_png_encode(image.width, image.height, image.channels, image.pixels, append, &png) !=
            BV_SUCCESS) {
            error = bv_last_error();
            return false;
        }
        tinygltf::Image out;
        out.mimeType = "image/png";
        out.bufferView = add_buffer_view(png.data(), png.size(), 0);
        model_.images.push_back(out);
        return true;
    }

    static int gl_wrap(bvi_wrap wrap)
    {
        switch (wrap) {
        case BVI_WRAP_CLAMP_TO_EDGE: return TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        case BVI_WRAP_MIRRORED_REPEAT: return TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT;
        case BVI_WRAP_REPEAT: break;
        }
        return TINYGLTF_TEXTURE_WRAP_REPEAT;
    }

    void use_extension(const char *name)
    {
        if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), name) ==
            model_.extensionsUsed.end()) {
            model_.extensionsUsed.push_back(name);
        }
    }

    static tinygltf::Value number_array(const float *values, int count)
    {
        tinygltf::Value::Array array;
        for (int i = 0; i < count; i++) {
            array.emplace_back(double(values[i]));
        }
        return tinygltf::Value(array);
    }

    // Fills a texture reference (index, texCoord and KHR_texture_transform) of any textureInfo.
    template <typename Info> void add_texture(const bvi_texture_ref &ref, Info &info)
    {
        tinygltf::Sampler sampler;
        sampler.minFilter = ref.min_filter ? ref.min_filter : -1;
        sampler.magFilter = ref.mag_filter ? ref.mag_filter : -1;
        sampler.wrapS = gl_wrap(ref.wrap_s);
        sampler.wrapT = gl_wrap(ref.wrap_t);
        model_.samplers.push_back(sampler);
        tinygltf::Texture texture;
        texture.source = ref.image;
        texture.sampler = int(model_.samplers.size() - 1);
        model_.textures.push_back(texture);
        info.index = int(model_.textures.size() - 1);
        info.texCoord = ref.texcoord;
        if (ref.transform.present) {
            tinygltf::Value::Object transform;
            transform["offset"] = number_array(ref.transform.offset, 2);
            transform["rotation"] = tinygltf::Value(double(ref.transform.rotation));
            transform["scale"] = number_array(ref.transform.scale, 2);
            info.extensions["KHR_texture_transform"] = tinygltf::Value(transform);
            use_extension("KHR_texture_transform");
        }
    }

    void add_material(const bvi_material &material)
    {
        tinygltf::Material out;
        auto &pbr = out.pbrMetallicRoughness;
        pbr.baseColorFactor.assign(material.base_color_factor, material.base_color_factor + 4);
        pbr.metallicFactor = material.metallic_factor;
        pbr.roughnessFactor = material.roughness_factor;
        if (material.base_color_texture.image >= 0) {
            add_texture(material.base_color_texture, pbr.baseColorTexture);
        }
        if (material.metallic_roughness_texture.image >= 0) {
            add_texture(material.metallic_roughness_texture, pbr.metallicRoughnessTexture);
        }
        if (material.normal_texture.image >= 0) {
            add_texture(material.normal_texture, out.normalTexture);
            out.normalTexture.scale = material.normal_scale;
        }
        if (material.occlusion_texture.image >= 0) {
            add_texture(material.occlusion_texture, out.occlusionTexture);
            out.occlusionTexture.strength = material.occlusion_strength;
        }
        if (material.emissive_texture.image >= 0) {
            add_texture(material.emissive_texture, out.emissiveTexture);
        }
        out.emissiveFactor.assign(material.emissive_factor, material.emissive_factor + 3);
        if (material.emissive_strength != 1.0f) {
            tinygltf::Value::Object strength;
            strength["emissiveStrength"] = tinygltf::Value(double(material.emissive_strength));
            out.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
            use_extension("KHR_materials_emissive_strength");
        }
        if (material.unlit) {
            out.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
            use_extension("KHR_materials_unlit");
        }
        bvi_gltf_write_coat_layers(material, [this](const bvi_texture_ref &ref, tinygltf::TextureInfo &info) { add_texture(ref, info); },
                                   [this](const char *name) { use_extension(name); }, out);
        static const char *const alpha_modes[] = {"OPAQUE", "MASK", "BLEND"};
        out.alphaMode = alpha_modes[material.alpha_mode];
        out.alphaCutoff = material.alpha_cutoff;
        out.doubleSided = material.double_sided;
        model_.materials.push_back(out);
    }

    void add_mesh(const bvi_primitive &p)
    {
        tinygltf::Primitive out;
        out.mode = p.mode == BVI_MODE_POINTS  ? TINYGLTF_MODE_POINTS
                   : p.mode == BVI_MODE_LINES ? TINYGLTF_MODE_LINE
                                              : TINYGLTF_MODE_TRIANGLES;
        out.material = p.material;
        const int array = TINYGLTF_TARGET_ARRAY_BUFFER;
        const int f = TINYGLTF_COMPONENT_TYPE_FLOAT;
        int position = add_accessor(p.positions, p.vertex_count, TINYGLTF_TYPE_VEC3, 3, f, array);
        // glTF 3.7.2.1: POSITION accessors must carry min and max.
        model_.accessors[position].minValues.assign(p.bounds_min, p.bounds_min + 3);
        model_.accessors[position].maxValues.assign(p.bounds_max, p.bounds_max + 3);
        out.attributes["POSITION"] = position;
        if (p.normals) {
            out.attributes["NORMAL"] = add_accessor(p.normals, p.vertex_count, TINYGLTF_TYPE_VEC3, 3, f, array);
        }
        if (p.tangents && (generated_tangents_ || !p.tangents_generated)) {
            out.attributes["TANGENT"] = add_accessor(p.tangents, p.vertex_count, TINYGLTF_TYPE_VEC4, 4, f, array);
        }
        if (p.uv0) {
            out.attributes["TEXCOORD_0"] = add_accessor(p.uv0, p.vertex_count, TINYGLTF_TYPE_VEC2, 2, f, array);
        }
        if (p.uv1) {
            out.attributes["TEXCOORD_1"] = add_accessor(p.uv1, p.vertex_count, TINYGLTF_TYPE_VEC2, 2, f, array);
        }
        if (p.colors) {
            out.attributes["COLOR_0"] = add_accessor(p.colors, p.vertex_count, TINYGLTF_TYPE_VEC4, 4, f, array);
        }
        out.indices = add_accessor(p.indices, p.index_count, TINYGLTF_TYPE_SCALAR, 1,
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                   TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        tinygltf::Mesh mesh;
        mesh.primitives.push_back(out);
        model_.meshes.push_back(mesh);
    }

    int add_node(const bvi_draw &draw)
    {
        tinygltf::Node node;
        node.mesh = int(draw.primitive);
        static const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        if (!std::equal(draw.world, draw.world + 16, identity)) {
            node.matrix.assign(draw.world, draw.world + 16);
        }
        model_.nodes.push_back(node);
        return int(model_.nodes.size() - 1);
    }

    const bvi_scene_data &data_;
    bool generated_tangents_;
    tinygltf::Model model_;
};

bv_result write_glb(const bvi_scene_data *data, bool generated_tangents, const char *path,
                    const char *temp_path)
{
    glb_builder builder(*data, generated_tangents);
    std::string error;
    if (!builder.build(error)) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot encode an image: %s", path, error.c_str());
    }
    std::ofstream stream(temp_path, std::ios::binary | std::ios::trunc);
    tinygltf::TinyGLTF writer;
    if (!stream || !writer.WriteGltfSceneToStream(&builder.model(), stream, false, true) ||
        !stream.flush()) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write the binary glTF", path);
    }
    return BV_SUCCESS;
}

} // namespace

extern "C" bv_result bvi_glue_write_glb(const bvi_scene_data *data, bool generated_tangents,
                                        const char *path)
{
    return bvi_write_output(path, [&](const char *temp_path) {
        return write_glb(data, generated_tangents, path, temp_path);
    });
}
