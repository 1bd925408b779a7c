// The checks run before tinygltf sees a file (see gltf_precheck.h): each says where in the file
// the problem is.
#include "gltf_precheck.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdio>
#include <cstring>

namespace {

using json = nlohmann::json;

uint32_t read_u32le(const unsigned char *p)
{
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::string hex_bytes(const unsigned char *p, size_t n)
{
    std::string out;
    for (size_t i = 0; i < n; i++) {
        char text[4];
        std::snprintf(text, sizeof text, i ? " %02x" : "%02x", p[i]);
        out += text;
    }
    return out;
}

// glTF 2.0 section 4.4: a 12-byte header (magic "glTF", version 2, the file's length), a JSON
// chunk, then optionally a BIN chunk; a chunk is an 8-byte header (length, type), then its data.
// Of the file (`size` bytes) only its first bvi_glb_head_size bytes are looked at (`bytes` may
// hold no more): the BIN chunk's data is checked by its length alone. On success `json_at`,
// `json_size` and `bin_size` (0: none) describe the chunks.
bool check_glb_layout(const std::vector<unsigned char> &bytes, uint64_t file_size, size_t &json_at,
                      size_t &json_size, uint64_t &bin_size, bvi_problem &out)
{
    const unsigned char *p = bytes.data();
    if (bytes.size() < bvi_glb_head_size(bytes, file_size)) { // the loader's mistake, never the file's
        return out.set("GLB header", "not read as far as its checks need");
    }
    size_t size = size_t(file_size);
    if (size < 12) {
        return out.set("GLB header", size == 0 ? "the file is empty"
                                               : "the file is " + std::to_string(size) +
                                                     " bytes, shorter than the 12-byte header");
    }
    if (std::memcmp(p, "glTF", 4) != 0) {
        return out.set("GLB header", "the magic is " + hex_bytes(p, 4) +
                                         ", not \"glTF\": not a binary glTF file");
    }
    uint32_t version = read_u32le(p + 4), length = read_u32le(p + 8);
    if (version != 2) {
        return out.set("GLB header", "version " + std::to_string(version) + " is not supported (only 2)");
    }
    if (length != size) {
        return out.set("GLB header", "the header gives the length as " + std::to_string(length) +
                                         " bytes, but the file has " + std::to_string(size) +
                                         (length > size ? ": it is truncated" : ""));
    }
    if (size < 20 || read_u32le(p + 16) != bvi_glb_chunk_json) {
        return out.set("GLB JSON chunk", size < 20 ? "missing: the file ends after the header"
                                                   : "missing: the first chunk is of type " +
                                                         hex_bytes(p + 16, 4) + ", not JSON");
    }
    uint32_t json_length = read_u32le(p + 12);
    if (json_length == 0 || json_length > size - 20) {
        return out.set("GLB JSON chunk", "its length " + std::to_string(json_length) +
                                             (json_length ? " runs past the end of the file" : " is zero"));
    }
    json_at = 20;
    json_size = json_length;
    bin_size = 0;
    size_t at = 20 + size_t(json_length);
    if (at == size) {
        return true;
    }
    if (size - at < 8) {
        return out.set("GLB BIN chunk", "its header is cut off after " + std::to_string(size - at) + " bytes");
    }
    uint32_t bin_length = read_u32le(p + at);
    if (read_u32le(p + at + 4) != bvi_glb_chunk_bin) {
        // tinygltf reads no other kind of second chunk.
        return out.set("GLB BIN chunk", "the second chunk is of type " + hex_bytes(p + at + 4, 4) + ", not BIN");
    }
    if (bin_length > size - at - 8) {
        return out.set("GLB BIN chunk", "its length " + std::to_string(bin_length) +
                                            " runs past the end of the file (" +
                                            std::to_string(size - at - 8) + " bytes left)");
    }
    if (bin_length == 0 || bin_length % 4 != 0) {
        return out.set("GLB BIN chunk", "its length " + std::to_string(bin_length) +
                                            " is not a positive multiple of 4");
    }
    bin_size = bin_length;
    return true;
}

// glTF 2.0 section 3.2: the JSON is UTF-8 (a UTF-8 byte order mark may be ignored: nlohmann
// skips it). A UTF-16 text would fail to parse with a message about its first byte.
bool check_json_text(const unsigned char *p, size_t n, bvi_problem &out)
{
    if (n == 0) {
        return out.set("", "the file is empty");
    }
    if (n >= 2 && ((p[0] == 0xFF && p[1] == 0xFE) || (p[0] == 0xFE && p[1] == 0xFF) || p[0] == 0 || p[1] == 0)) {
        return out.set("", "the JSON is UTF-16 text (it starts with " + hex_bytes(p, 2) +
                               "); glTF requires UTF-8");
    }
    return true;
}

// Deeper than any glTF needs; shallow enough for tinygltf's recursion on any thread's stack.
const int max_json_depth = 100;

struct too_deep {};

std::string describe(const json &value)
{
    switch (value.type()) {
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::null: return "null";
    default: return "the number " + value.dump();
    }
}

// nlohmann parses without recursing; tinygltf then converts extras and extensions recursively,
// one stack frame per level, so nesting is refused here, as it is parsed.
bool parse_json(const unsigned char *p, size_t n, json &doc, bvi_problem &out)
{
    auto refuse_deep = [](int depth, json::parse_event_t event, json &) {
        if (depth >= max_json_depth &&
            (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start)) {
            throw too_deep{};
        }
        return true;
    };
    try {
        doc = json::parse(p, p + n, refuse_deep);
    } catch (const too_deep &) {
        return out.set("", "the JSON nests deeper than " + std::to_string(max_json_depth) + " levels");
    } catch (const json::exception &error) { // a syntax error, or a number out of range
        std::string what = error.what(); // "[json.exception.parse_error.101] parse error at ..."
        what.erase(0, what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
        return out.set("", "invalid JSON: " + bvi_printable(what));
    }
    if (!doc.is_object()) {
        return out.set("", "the JSON is " + describe(doc) + ", not an object");
    }
    return true;
}

// Which bytes of a data: URI tinygltf decodes: base64 with one of these media types.
bool check_data_uri(const std::string &uri, const std::string &where, bool buffer, uint64_t byte_length,
                    bvi_problem &out)
{
    static const char *const media_types[] = {
        "application/octet-stream", "application/gltf-buffer", "image/png", "image/jpeg",
        "image/bmp", "image/gif", "text/plain",
    };
    size_t comma = uri.find(',');
    std::string header = uri.substr(5, comma == std::string::npos ? std::string::npos : comma - 5);
    const std::string base64 = ";base64";
    if (comma == std::string::npos || header.size() < base64.size() ||
        header.compare(header.size() - base64.size(), base64.size(), base64) != 0) {
        return out.set(where, "the data: URI is not base64 (it lacks \";base64,\")");
    }
    std::string media = header.substr(0, header.size() - base64.size());
    if (std::none_of(std::begin(media_types), std::end(media_types),
                     [&](const char *known) { return media == known; })) {
        return out.set(where, "the data: URI's media type \"" + bvi_printable(media) + "\" is not supported");
    }
    static const auto alphabet = [] {
        std::array<bool, 256> in{};
        for (const char *c = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"; *c; c++) {
            in[uint8_t(*c)] = true;
        }
        return in;
    }();
    size_t digits = 0, padding = 0;
    for (size_t i = comma + 1; i < uri.size(); i++) {
        unsigned char c = uint8_t(uri[i]);
        bool digit = alphabet[c];
        if ((digit && padding == 0) || (c == '=' && padding < 2)) {
            digits += digit;
            padding += c == '=';
            continue;
        }
        return out.set(where, "the data: URI is not valid base64 (byte " + std::to_string(i) + " is " +
                                  (c >= 0x20 && c < 0x7F ? "'" + std::string(1, char(c)) + "'" : hex_bytes(&c, 1)) + ")");
    }
    if (digits == 0) {
        return out.set(where, "the data: URI holds no bytes");
    }
    if (buffer && digits * 3 / 4 != byte_length) {
        return out.set(where, "the data: URI holds " + std::to_string(digits * 3 / 4) +
                                  " bytes, but byteLength is " + std::to_string(byte_length));
    }
    return true;
}

// Types of the properties tinygltf would drop or misread when wrong, and the references it
// follows itself before the loader could check them.
class json_checker {
public:
    json_checker(const json &root, bool binary, size_t bin_size, bvi_problem &out)
        : root_(root), binary_(binary), bin_size_(bin_size), out_(out)
    {
    }

    bool run()
    {
        static const char *const arrays[] = {
            "accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
            "meshes", "nodes", "samplers", "scenes", "skins", "textures",
        };
        for (const char *name : arrays) {
            if (!array(root_, name, "", json::value_t::object)) {
                return false;
            }
        }
        const json *asset = nullptr;
        return object(root_, "asset", "", asset, true) && string(*asset, "version", "asset", true) &&
               array(root_, "extensionsUsed", "", json::value_t::string) &&
               array(root_, "extensionsRequired", "", json::value_t::string) &&
               index(root_, "scene", "") && each("buffers", &json_checker::buffer) &&
               each("bufferViews", &json_checker::buffer_view) &&
               each("accessors", &json_checker::accessor) && each("images", &json_checker::image) &&
               each("textures", &json_checker::texture) && each("materials", &json_checker::material) &&
               each("nodes", &json_checker::node) && each("scenes", &json_checker::scene) &&
               each("meshes", &json_checker::mesh);
    }

private:
    const json &root_;
    bool binary_;
    size_t bin_size_;
    bvi_problem &out_;

    static std::string at(const std::string &where, const std::string &key)
    {
        return where.empty() ? key : where + "." + key;
    }

    // A top-level array, or an empty one where there is none (const operator[] must not miss).
    const json &element(const char *name) const
    {
        static const json none = json::array();
        auto it = root_.find(name);
        return it != root_.end() && it->is_array() ? *it : none;
    }

    size_t count(const char *name) const { return element(name).size(); }

    bool each(const char *name, bool (json_checker::*check)(const json &, const std::string &))
    {
        auto it = root_.find(name);
        for (size_t i = 0; it != root_.end() && i < it->size(); i++) {
            if (!(this->*check)((*it)[i], std::string(name) + "[" + std::to_string(i) + "]")) {
                return false;
            }
        }
        return true;
    }

    const json *member(const json &object, const char *key) const
    {
        auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    bool missing(const std::string &where, const char *key)
    {
        return out_.set(where, std::string("the required property \"") + key + "\" is missing");
    }

    bool array(const json &object, const char *key, const std::string &where, json::value_t element,
               bool required = false)
    {
        const json *value = member(object, key);
        if (!value) {
            return !required || missing(where, key);
        }
        if (!value->is_array()) {
            return out_.set(at(where, key), "must be an array, not " + describe(*value));
        }
        for (size_t i = 0; i < value->size(); i++) {
            if ((*value)[i].type() != element) {
                return out_.set(at(where, key) + "[" + std::to_string(i) + "]",
                                std::string("must be ") + (element == json::value_t::object ? "an object" : "a string") +
                                    ", not " + describe((*value)[i]));
            }
        }
        return true;
    }

    bool object(const json &parent, const char *key, const std::string &where, const json *&value,
                bool required = false)
    {
        value = member(parent, key);
        if (!value) {
            return !required || missing(where, key);
        }
        return value->is_object() || out_.set(at(where, key), "must be an object, not " + describe(*value));
    }

    bool string(const json &object, const char *key, const std::string &where, bool required = false)
    {
        const json *value = member(object, key);
        if (!value) {
            return !required || missing(where, key);
        }
        return value->is_string() || out_.set(at(where, key), "must be a string, not " + describe(*value));
    }

    bool number(const json &object, const char *key, const std::string &where, bool required = false,
                uint64_t *out = nullptr)
    {
        const json *value = member(object, key);
        if (!value) {
            return !required || missing(where, key);
        }
        if (!value->is_number_unsigned()) {
            return out_.set(at(where, key), "must be a non-negative integer, not " + describe(*value));
        }
        if (out) {
            *out = value->get<uint64_t>();
        }
        return true;
    }

    // An index into a top-level array: tinygltf keeps it in an int. With `target`, it must also
    // name an element of that array ("accessors" -> "accessor 9 does not exist").
    bool index(const json &object, const char *key, const std::string &where, bool required = false,
               const char *target = nullptr, size_t *out = nullptr)
    {
        const json *value = member(object, key);
        if (!value) {
            return !required || missing(where, key);
        }
        return index_value(*value, at(where, key), target, out);
    }

    bool index_value(const json &value, const std::string &where, const char *target, size_t *out = nullptr)
    {
        if (!value.is_number_unsigned()) {
            return out_.set(where, "must be an index (a non-negative integer), not " + describe(value));
        }
        uint64_t n = value.get<uint64_t>();
        if (n > uint64_t(INT_MAX)) {
            return out_.set(where, "index " + std::to_string(n) + " is too large");
        }
        if (target && n >= count(target)) {
            std::string name = target;
            name.pop_back(); // "accessors" -> "accessor"
            return out_.set(where, name + " " + std::to_string(n) + " does not exist");
        }
        if (out) {
            *out = size_t(n);
        }
        return true;
    }

    bool index_array(const json &object, const char *key, const std::string &where)
    {
        const json *value = member(object, key);
        if (value && !value->is_array()) {
            return out_.set(at(where, key), "must be an array, not " + describe(*value));
        }
        for (size_t i = 0; value && i < value->size(); i++) {
            if (!index_value((*value)[i], at(where, key) + "[" + std::to_string(i) + "]", nullptr)) {
                return false;
            }
        }
        return true;
    }

    bool buffer(const json &b, const std::string &where)
    {
        uint64_t length = 0;
        if (!number(b, "byteLength", where, true, &length) || !string(b, "uri", where)) {
            return false;
        }
        if (length == 0) {
            return out_.set(where + ".byteLength", "must be at least 1");
        }
        const json *uri = member(b, "uri");
        if (!uri) {
            // Only a GLB's BIN chunk can stand in for a URI.
            if (!binary_ || bin_size_ == 0) {
                return out_.set(where, binary_ ? "it has no uri, and the GLB has no BIN chunk" : "it has no uri");
            }
            if (length > bin_size_) {
                return out_.set(where + ".byteLength", std::to_string(length) + " is more than the GLB's BIN chunk of " +
                                                           std::to_string(bin_size_) + " bytes");
            }
            return true;
        }
        const std::string &text = uri->get_ref<const std::string &>();
        if (text.empty()) {
            return out_.set(where + ".uri", "is empty");
        }
        return text.compare(0, 5, "data:") != 0 || check_data_uri(text, where + ".uri", true, length, out_);
    }

    bool buffer_view(const json &v, const std::string &where)
    {
        uint64_t length = 0, stride = 0;
        if (!index(v, "buffer", where, true) || !number(v, "byteOffset", where) ||
            !number(v, "byteLength", where, true, &length) || !number(v, "byteStride", where, false, &stride)) {
            return false;
        }
        if (v.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4 != 0)) {
            return out_.set(where + ".byteStride", std::to_string(stride) + " is not a multiple of 4 from 4 to 252");
        }
        return length > 0 || out_.set(where + ".byteLength", "must be at least 1");
    }

    bool accessor(const json &a, const std::string &where)
    {
        static const char *const types[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
        const json *sparse = nullptr, *indices = nullptr, *values = nullptr;
        std::string s = where + ".sparse";
        uint64_t component_type = 0;
        if (!number(a, "componentType", where, true, &component_type) || !string(a, "type", where, true)) {
            return false;
        }
        if (bvi_component_size(component_type) == 0) {
            return out_.set(where + ".componentType", std::to_string(component_type) + " is not a glTF component type");
        }
        const std::string &type = a["type"].get_ref<const std::string &>();
        if (std::none_of(std::begin(types), std::end(types), [&](const char *known) { return type == known; })) {
            return out_.set(where + ".type", "\"" + bvi_printable(type) + "\" is not an accessor type");
        }
        return index(a, "bufferView", where) && number(a, "byteOffset", where) &&
               number(a, "count", where, true) && object(a, "sparse", where, sparse) &&
               (!sparse ||
                (number(*sparse, "count", s, true) && object(*sparse, "indices", s, indices, true) &&
                 object(*sparse, "values", s, values, true) &&
                 index(*indices, "bufferView", s + ".indices", true) &&
                 number(*indices, "byteOffset", s + ".indices") &&
                 number(*indices, "componentType", s + ".indices", true) &&
                 index(*values, "bufferView", s + ".values", true) &&
                 number(*values, "byteOffset", s + ".values")));
    }

    bool image(const json &i, const std::string &where)
    {
        // tinygltf follows an image's bufferView into its buffer as it parses.
        size_t view = 0;
        if (!index(i, "bufferView", where, false, "bufferViews", &view) || !string(i, "uri", where) ||
            (i.contains("bufferView") && !view_inside_buffer(view, where + ".bufferView"))) {
            return false;
        }
        const json *uri = member(i, "uri");
        if (uri && uri->get_ref<const std::string &>().compare(0, 5, "data:") == 0) {
            return check_data_uri(uri->get_ref<const std::string &>(), where + ".uri", false, 0, out_);
        }
        return true;
    }

    bool texture(const json &t, const std::string &where)
    {
        return index(t, "sampler", where) && index(t, "source", where);
    }

    bool texture_info(const json &parent, const char *key, const std::string &where)
    {
        const json *info = nullptr;
        return object(parent, key, where, info) &&
               (!info || (index(*info, "index", at(where, key), true) && number(*info, "texCoord", at(where, key))));
    }

    bool material(const json &m, const std::string &where)
    {
        const json *pbr = nullptr;
        std::string p = where + ".pbrMetallicRoughness";
        return object(m, "pbrMetallicRoughness", where, pbr) &&
               (!pbr || (texture_info(*pbr, "baseColorTexture", p) && texture_info(*pbr, "metallicRoughnessTexture", p))) &&
               texture_info(m, "normalTexture", where) && texture_info(m, "occlusionTexture", where) &&
               texture_info(m, "emissiveTexture", where);
    }

    bool node(const json &n, const std::string &where)
    {
        return index(n, "camera", where) && index(n, "mesh", where) && index(n, "skin", where) &&
               index_array(n, "children", where);
    }

    bool scene(const json &s, const std::string &where) { return index_array(s, "nodes", where); }

    bool mesh(const json &m, const std::string &where)
    {
        if (!array(m, "primitives", where, json::value_t::object, true)) {
            return false;
        }
        const json &primitives = m["primitives"];
        for (size_t i = 0; i < primitives.size(); i++) {
            if (!primitive(primitives[i], where + ".primitives[" + std::to_string(i) + "]")) {
                return false;
            }
        }
        return true;
    }

    bool attribute_map(const json &map, const std::string &where)
    {
        for (auto it = map.begin(); it != map.end(); ++it) {
            if (!index_value(it.value(), where + "." + it.key(), nullptr)) {
                return false;
            }
        }
        return true;
    }

    bool primitive(const json &p, const std::string &where)
    {
        const json *attributes = nullptr, *extensions = nullptr, *draco = nullptr;
        if (!object(p, "attributes", where, attributes, true) || !attribute_map(*attributes, where + ".attributes") ||
            !index(p, "material", where) || !number(p, "mode", where) ||
            !array(p, "targets", where, json::value_t::object) || !object(p, "extensions", where, extensions)) {
            return false;
        }
        for (size_t t = 0; p.contains("targets") && t < p["targets"].size(); t++) {
            if (!attribute_map(p["targets"][t], where + ".targets[" + std::to_string(t) + "]")) {
                return false;
            }
        }
        if (extensions && !object(*extensions, "KHR_draco_mesh_compression", where + ".extensions", draco)) {
            return false;
        }
        // tinygltf follows the indices into their bufferView (a Draco primitive's indices are
        // hidden from it: see bvi_hide_draco in gltf_draco.h).
        size_t indices = 0;
        if (!index(p, "indices", where, false, "accessors", &indices)) {
            return false;
        }
        if (p.contains("indices") && !draco) {
            const json &accessor = element("accessors")[indices];
            std::string name = "accessor " + std::to_string(indices);
            if (!accessor.contains("bufferView")) {
                return out_.set(where + ".indices", name + " has no bufferView");
            }
            size_t view = accessor["bufferView"].get<size_t>();
            if (view >= count("bufferViews")) {
                return out_.set(where + ".indices", name + ": bufferView " + std::to_string(view) + " does not exist");
            }
        }
        return !draco || draco_extension(p, *draco, where + ".extensions.KHR_draco_mesh_compression");
    }

    // Buffers and bufferViews are checked (in that order) before anything refers to them.
    bool view_inside_buffer(size_t view_index, const std::string &where)
    {
        const json &view = element("bufferViews")[view_index];
        std::string name = "bufferViews[" + std::to_string(view_index) + "]";
        size_t buffer = view["buffer"].get<size_t>();
        if (buffer >= count("buffers")) {
            return out_.set(where, name + ".buffer " + std::to_string(buffer) + " does not exist");
        }
        uint64_t offset = view.value("byteOffset", uint64_t(0)), length = view["byteLength"].get<uint64_t>();
        uint64_t buffer_length = element("buffers")[buffer]["byteLength"].get<uint64_t>();
        if (offset > buffer_length || length > buffer_length - offset) {
            return out_.set(where, name + " (offset " + std::to_string(offset) + ", length " +
                                       std::to_string(length) + ") overruns its buffer of " +
                                       std::to_string(buffer_length) + " bytes");
        }
        return true;
    }

    // The numbers that decode_draco_primitive follows (see gltf_draco.cpp).
    bool draco_extension(const json &p, const json &draco, const std::string &where)
    {
        size_t view_index = 0;
        const json *attributes = nullptr;
        if (!index(draco, "bufferView", where, true, "bufferViews", &view_index) ||
            !object(draco, "attributes", where, attributes, true)) {
            return false;
        }
        if (!view_inside_buffer(view_index, where + ".bufferView")) {
            return false;
        }
        const json &accessors = element("accessors");
        const json &mapped = p["attributes"];
        for (auto it = attributes->begin(); it != attributes->end(); ++it) {
            if (!index_value(it.value(), where + ".attributes." + it.key(), nullptr)) {
                return false;
            }
            if (!mapped.contains(it.key())) {
                continue;
            }
            std::string name = where + ".attributes." + it.key();
            size_t accessor = mapped[it.key()].get<size_t>();
            if (accessor >= accessors.size()) {
                return out_.set(name, "accessor " + std::to_string(accessor) + " does not exist");
            }
        }
        if (p.contains("indices")) {
            uint64_t type = accessors[p["indices"].get<size_t>()]["componentType"].get<uint64_t>();
            if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
                return out_.set(where, "the indices accessor's componentType " + std::to_string(type) +
                                           " is not an unsigned byte, short or int");
            }
        }
        return true;
    }
};

} // namespace

uint64_t bvi_glb_head_size(const std::vector<unsigned char> &first, uint64_t file_size)
{
    if (first.size() < 20 || file_size < 20) {
        return first.size();
    }
    uint64_t json_end = 20 + uint64_t(read_u32le(first.data() + 12));
    return json_end > file_size ? first.size() : std::min(file_size, json_end + 8);
}

bool bvi_precheck_gltf(const std::vector<unsigned char> &bytes, uint64_t file_size, bool binary,
                       nlohmann::json &doc, size_t &json_size, uint64_t &bin_size, bvi_problem &out)
{
    size_t json_at = 0;
    json_size = bytes.size();
    bin_size = 0;
    return (!binary || check_glb_layout(bytes, file_size, json_at, json_size, bin_size, out)) &&
           check_json_text(bytes.data() + json_at, json_size, out) &&
           parse_json(bytes.data() + json_at, json_size, doc, out) &&
           json_checker(doc, binary, bin_size, out).run();
}
