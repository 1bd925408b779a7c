// The light-path layers' parameters, each extension read by its README's schema
// (github.com/KhronosGroup/glTF, extensions/2.0/Khronos/KHR_materials_*): defaults where a
// property is absent, an error naming the property where a value is outside its range.
#include "gltf_layers_lightpath.h"

#include <cmath>

namespace {

// One extension's object and where it is, for its reader.
struct layer {
    const tinygltf::Value &value;
    std::string where;
    const bvi_layer_reader &reader;
};

const tinygltf::Value *find(const tinygltf::Material &m, const char *name)
{
    auto found = m.extensions.find(name);
    return found == m.extensions.end() || !found->second.IsObject() ? nullptr : &found->second;
}

// A number property, or `fallback` when absent; NaN when present but not a number.
double number_of(const layer &l, const char *key, double fallback)
{
    if (!l.value.Has(key)) {
        return fallback;
    }
    const tinygltf::Value &v = l.value.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : NAN;
}

// A number in [low, high] (high may be INFINITY) into `out`.
bv_result read_number(const layer &l, const char *key, double low, double high, float &out)
{
    double value = number_of(l, key, double(out));
    if (!(value >= low && value <= high)) {
        std::string range = std::isinf(high) ? "at least " + std::to_string(low)
                                             : "in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
        return l.reader.invalid(l.where + "." + key, "must be a number " + range);
    }
    out = float(value);
    return BV_SUCCESS;
}

bv_result read_texture(const layer &l, const char *key, bvi_texture_ref &out)
{
    if (!l.value.Has(key)) {
        return BV_SUCCESS;
    }
    // Read as linear data, all of R, G and B kept: the layers read channels that the core's
    // uses (occlusion R, metallic-roughness G B) would drop.
    return l.reader.texture(l.where + "." + key, l.value.Get(key), BVI_USE_LINEAR | BVI_USE_RGB, out);
}

// KHR_materials_transmission: transmissionFactor in [0, 1], transmissionTexture (R).
bv_result read_transmission(const layer &l, bvi_material &out)
{
    bv_result result = read_number(l, "transmissionFactor", 0.0, 1.0, out.transmission_factor);
    return result != BV_SUCCESS ? result : read_texture(l, "transmissionTexture", out.transmission_texture);
}

// KHR_materials_volume: thicknessFactor >= 0, thicknessTexture (G), attenuationDistance > 0
// (absent: infinite), attenuationColor in [0, 1]^3.
bv_result read_volume(const layer &l, bvi_material &out)
{
    bv_result result = read_number(l, "thicknessFactor", 0.0, INFINITY, out.thickness_factor);
    if (result == BV_SUCCESS) {
        result = read_texture(l, "thicknessTexture", out.thickness_texture);
    }
    if (result == BV_SUCCESS && l.value.Has("attenuationDistance")) {
        double distance = number_of(l, "attenuationDistance", INFINITY);
        if (!(distance > 0.0)) {
            return l.reader.invalid(l.where + ".attenuationDistance", "must be a number above 0");
        }
        out.attenuation_distance = float(distance);
    }
    if (result == BV_SUCCESS && l.value.Has("attenuationColor")) {
        const tinygltf::Value &color = l.value.Get("attenuationColor");
        bool ok = color.IsArray() && color.ArrayLen() == 3;
        for (int c = 0; ok && c < 3; c++) {
            const tinygltf::Value &v = color.Get(c);
            double x = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : NAN;
            ok = x >= 0.0 && x <= 1.0;
            out.attenuation_color[c] = float(x);
        }
        if (!ok) {
            return l.reader.invalid(l.where + ".attenuationColor", "must be three numbers in [0, 1]");
        }
    }
    return result;
}

// KHR_materials_dispersion: dispersion (20 / Abbe number) >= 0.
bv_result read_dispersion(const layer &l, bvi_material &out)
{
    return read_number(l, "dispersion", 0.0, INFINITY, out.dispersion);
}

// KHR_materials_iridescence: iridescenceFactor in [0, 1] (texture R), iridescenceIor >= 1,
// thickness minimum and maximum >= 0 in nanometres (texture G picks between them).
bv_result read_iridescence(const layer &l, bvi_material &out)
{
    bv_result result = read_number(l, "iridescenceFactor", 0.0, 1.0, out.iridescence_factor);
    if (result == BV_SUCCESS) result = read_texture(l, "iridescenceTexture", out.iridescence_texture);
    if (result == BV_SUCCESS) result = read_number(l, "iridescenceIor", 1.0, INFINITY, out.iridescence_ior);
    if (result == BV_SUCCESS) {
        result = read_number(l, "iridescenceThicknessMinimum", 0.0, INFINITY, out.iridescence_thickness_min);
    }
    if (result == BV_SUCCESS) {
        result = read_number(l, "iridescenceThicknessMaximum", 0.0, INFINITY, out.iridescence_thickness_max);
    }
    if (result == BV_SUCCESS) {
        result = read_texture(l, "iridescenceThicknessTexture", out.iridescence_thickness_texture);
    }
    return result;
}

// KHR_materials_anisotropy: anisotropyStrength in [0, 1], anisotropyRotation in radians (any),
// anisotropyTexture (RG direction, B strength).
bv_result read_anisotropy(const layer &l, bvi_material &out)
{
    bv_result result = read_number(l, "anisotropyStrength", 0.0, 1.0, out.anisotropy_strength);
    if (result == BV_SUCCESS) {
        result = read_number(l, "anisotropyRotation", -INFINITY, INFINITY, out.anisotropy_rotation);
    }
    return result != BV_SUCCESS ? result : read_texture(l, "anisotropyTexture", out.anisotropy_texture);
}

} // namespace

bv_result bvi_read_lightpath_layers(const tinygltf::Material &m, const std::string &where,
                                    const bvi_layer_reader &reader, bvi_material &out)
{
    static const struct {
        const char *name;
        bv_result (*read)(const layer &, bvi_material &);
    } extensions[] = {
        {"KHR_materials_transmission", read_transmission},
        {"KHR_materials_volume", read_volume},
        {"KHR_materials_dispersion", read_dispersion},
        {"KHR_materials_iridescence", read_iridescence},
        {"KHR_materials_anisotropy", read_anisotropy},
    };
    for (const auto &extension : extensions) {
        const tinygltf::Value *value = find(m, extension.name);
        if (!value) {
            continue;
        }
        layer l{*value, where + ".extensions." + extension.name, reader};
        bv_result result = extension.read(l, out);
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    return BV_SUCCESS;
}
