// The coat layers' extension objects into bvi_material: KHR_materials_ior, KHR_materials_specular,
// KHR_materials_clearcoat and KHR_materials_sheen, each property with its spec default
// (bvi_material_default) where the file leaves it out. Textures go through the loader's reader.
#include "gltf_layers_coat.h"

namespace {

const tinygltf::Value *extension_of(const tinygltf::Material &material, const char *name)
{
    auto found = material.extensions.find(name);
    return found != material.extensions.end() && found->second.IsObject() ? &found->second : nullptr;
}

void read_number(const tinygltf::Value &object, const char *key, float &out)
{
    if (object.Has(key) && (object.Get(key).IsNumber() || object.Get(key).IsInt())) {
        out = float(object.Get(key).GetNumberAsDouble());
    }
}

void read_color(const tinygltf::Value &object, const char *key, float out[3])
{
    if (!object.Has(key) || !object.Get(key).IsArray() || object.Get(key).ArrayLen() != 3) {
        return;
    }
    for (int c = 0; c < 3; c++) {
        const tinygltf::Value &v = object.Get(key).Get(c);
        if (v.IsNumber() || v.IsInt()) {
            out[c] = float(v.GetNumberAsDouble());
        }
    }
}

// A textureInfo (or normalTextureInfo, whose scale goes to `scale`) given as a JSON value, as
// extensions hold them: tinygltf parses only the core material's into TextureInfo structs.
bv_result read_texture(const tinygltf::Value &object, const char *key, const std::string &where,
                       uint32_t use, const bvi_coat_texture_reader &reader, bvi_texture_ref &out,
                       float *scale = nullptr)
{
    if (!object.Has(key) || !object.Get(key).IsObject()) {
        return BV_SUCCESS;
    }
    const tinygltf::Value &info = object.Get(key);
    float index = -1.0f, texcoord = 0.0f;
    read_number(info, "index", index);
    read_number(info, "texCoord", texcoord);
    if (index < 0.0f) {
        return BV_SUCCESS; // the schema requires an index; without one there is no texture
    }
    if (scale) {
        read_number(info, "scale", *scale);
    }
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value &map = info.Get("extensions");
        for (const std::string &name : map.Keys()) {
            extensions[name] = map.Get(name);
        }
    }
    return reader(where + "." + key, int(index), int(texcoord), extensions, use, out);
}

// KHR_materials_ior, "Extending Materials": ior, default 1.5.
void read_ior(const tinygltf::Value &ext, bvi_material &out)
{
    out.has_ior = true;
    read_number(ext, "ior", out.ior);
}

// KHR_materials_specular: specularFactor (A of specularTexture), specularColorFactor (RGB of
// specularColorTexture, sRGB).
bv_result read_specular(const tinygltf::Value &ext, const std::string &where,
                        const bvi_coat_texture_reader &reader, bvi_material &out)
{
    out.has_specular = true;
    read_number(ext, "specularFactor", out.specular_factor);
    read_color(ext, "specularColorFactor", out.specular_color_factor);
    bv_result result = read_texture(ext, "specularTexture", where, BVI_USE_LINEAR | BVI_USE_ALPHA,
                                    reader, out.specular_texture);
    if (result == BV_SUCCESS) {
        result = read_texture(ext, "specularColorTexture", where, BVI_USE_SRGB, reader,
                              out.specular_color_texture);
    }
    return result;
}

// KHR_materials_clearcoat: clearcoatFactor (R), clearcoatRoughnessFactor (G), and
// clearcoatNormalTexture, a normal map like the material's own.
bv_result read_clearcoat(const tinygltf::Value &ext, const std::string &where,
                         const bvi_coat_texture_reader &reader, bvi_material &out)
{
    out.has_clearcoat = true;
    read_number(ext, "clearcoatFactor", out.clearcoat_factor);
    read_number(ext, "clearcoatRoughnessFactor", out.clearcoat_roughness_factor);
    bv_result result = read_texture(ext, "clearcoatTexture", where, BVI_USE_LINEAR, reader,
                                    out.clearcoat_texture);
    if (result == BV_SUCCESS) {
        result = read_texture(ext, "clearcoatRoughnessTexture", where, BVI_USE_LINEAR, reader,
                              out.clearcoat_roughness_texture);
    }
    if (result == BV_SUCCESS) {
        result = read_texture(ext, "clearcoatNormalTexture", where, BVI_USE_LINEAR | BVI_USE_NORMAL,
                              reader, out.clearcoat_normal_texture, &out.clearcoat_normal_scale);
    }
    return result;
}

// KHR_materials_sheen: sheenColorFactor (RGB of sheenColorTexture, sRGB) and
// sheenRoughnessFactor (A of sheenRoughnessTexture).
bv_result read_sheen(const tinygltf::Value &ext, const std::string &where,
                     const bvi_coat_texture_reader &reader, bvi_material &out)
{
    out.has_sheen = true;
    read_color(ext, "sheenColorFactor", out.sheen_color_factor);
    read_number(ext, "sheenRoughnessFactor", out.sheen_roughness_factor);
    bv_result result = read_texture(ext, "sheenColorTexture", where, BVI_USE_SRGB, reader,
                                    out.sheen_color_texture);
    if (result == BV_SUCCESS) {
        result = read_texture(ext, "sheenRoughnessTexture", where, BVI_USE_LINEAR | BVI_USE_ALPHA,
                              reader, out.sheen_roughness_texture);
    }
    return result;
}

} // namespace

bv_result bvi_gltf_read_coat_layers(const tinygltf::Material &material, const std::string &where,
                                    const bvi_coat_texture_reader &reader, bvi_material &out)
{
    const std::string at = where + ".extensions.";
    bv_result result = BV_SUCCESS;
    if (const tinygltf::Value *ext = extension_of(material, "KHR_materials_ior")) {
        read_ior(*ext, out);
    }
    if (const tinygltf::Value *ext = extension_of(material, "KHR_materials_specular")) {
        result = read_specular(*ext, at + "KHR_materials_specular", reader, out);
    }
    const tinygltf::Value *clearcoat = extension_of(material, "KHR_materials_clearcoat");
    if (result == BV_SUCCESS && clearcoat) {
        result = read_clearcoat(*clearcoat, at + "KHR_materials_clearcoat", reader, out);
    }
    const tinygltf::Value *sheen = extension_of(material, "KHR_materials_sheen");
    if (result == BV_SUCCESS && sheen) {
        result = read_sheen(*sheen, at + "KHR_materials_sheen", reader, out);
    }
    return result;
}

// ---- writing (bumpview export) ---------------------------------------------------------------

namespace {

tinygltf::Value color_value(const float c[3])
{
    return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(double(c[0])), tinygltf::Value(double(c[1])),
                                                  tinygltf::Value(double(c[2]))});
}

// A textureInfo as the JSON value that an extension holds (scale >= 0: a normalTextureInfo).
void put_texture(const bvi_texture_ref &ref, const char *key, const bvi_coat_texture_writer &add_texture,
                 tinygltf::Value::Object &ext, double scale = -1.0)
{
    if (ref.image < 0) {
        return;
    }
    tinygltf::TextureInfo info;
    add_texture(ref, info);
    tinygltf::Value::Object object;
    object["index"] = tinygltf::Value(info.index);
    object["texCoord"] = tinygltf::Value(info.texCoord);
    if (scale >= 0.0) {
        object["scale"] = tinygltf::Value(scale);
    }
    if (!info.extensions.empty()) {
        tinygltf::Value::Object extensions(info.extensions.begin(), info.extensions.end());
        object["extensions"] = tinygltf::Value(extensions);
    }
    ext[key] = tinygltf::Value(object);
}

tinygltf::Value::Object specular_object(const bvi_material &m, const bvi_coat_texture_writer &add_texture)
{
    tinygltf::Value::Object ext;
    ext["specularFactor"] = tinygltf::Value(double(m.specular_factor));
    ext["specularColorFactor"] = color_value(m.specular_color_factor);
    put_texture(m.specular_texture, "specularTexture", add_texture, ext);
    put_texture(m.specular_color_texture, "specularColorTexture", add_texture, ext);
    return ext;
}

tinygltf::Value::Object clearcoat_object(const bvi_material &m, const bvi_coat_texture_writer &add_texture)
{
    tinygltf::Value::Object ext;
    ext["clearcoatFactor"] = tinygltf::Value(double(m.clearcoat_factor));
    ext["clearcoatRoughnessFactor"] = tinygltf::Value(double(m.clearcoat_roughness_factor));
    put_texture(m.clearcoat_texture, "clearcoatTexture", add_texture, ext);
    put_texture(m.clearcoat_roughness_texture, "clearcoatRoughnessTexture", add_texture, ext);
    put_texture(m.clearcoat_normal_texture, "clearcoatNormalTexture", add_texture, ext,
                double(m.clearcoat_normal_scale));
    return ext;
}

tinygltf::Value::Object sheen_object(const bvi_material &m, const bvi_coat_texture_writer &add_texture)
{
    tinygltf::Value::Object ext;
    ext["sheenColorFactor"] = color_value(m.sheen_color_factor);
    ext["sheenRoughnessFactor"] = tinygltf::Value(double(m.sheen_roughness_factor));
    put_texture(m.sheen_color_texture, "sheenColorTexture", add_texture, ext);
    put_texture(m.sheen_roughness_texture, "sheenRoughnessTexture", add_texture, ext);
    return ext;
}

} // namespace

void bvi_gltf_write_coat_layers(const bvi_material &m, const bvi_coat_texture_writer &add_texture,
                                const std::function<void(const char *)> &use_extension,
                                tinygltf::Material &out)
{
    auto put = [&](const char *name, tinygltf::Value::Object object) {
        out.extensions[name] = tinygltf::Value(std::move(object));
        use_extension(name);
    };
    if (m.has_ior) {
        put("KHR_materials_ior", tinygltf::Value::Object{{"ior", tinygltf::Value(double(m.ior))}});
    }
    if (m.has_specular) {
        put("KHR_materials_specular", specular_object(m, add_texture));
    }
    if (m.has_clearcoat) {
        put("KHR_materials_clearcoat", clearcoat_object(m, add_texture));
    }
    if (m.has_sheen) {
        put("KHR_materials_sheen", sheen_object(m, add_texture));
    }
}
