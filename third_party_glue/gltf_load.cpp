// glTF in: the file is checked (gltf_precheck), tinygltf parses (with Draco decoded by gltf_draco),
// then one pass over the drawn scene's node trees converts what they reach into the plain C scene.
// Nothing they do not reach is converted or decoded.
#include "glue.h"
#include "c_array.h"
#include "gltf_accessor.h"
#include "gltf_animation.h"
#include "gltf_draco.h"
#include "gltf_facts_collect.h"
#include "gltf_fs.h"
#include "gltf_layers_lightpath.h"
#include "gltf_layers_coat.h"
#include "gltf_precheck.h"
#include "gltf_ranges.h"
#include "gltf_rewrite.h"
#include "gltf_variants.h"
#include "image_decode.h"
#include "tinygltf_config.h"

#include <nlohmann/json.hpp>

extern "C" {
#include "util/error.h"
#include "util/large_alloc.h"
}

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>


namespace {

using json = nlohmann::json;

const char *const supported_extensions[] = {
    "KHR_draco_mesh_compression", "KHR_mesh_quantization", "KHR_texture_transform",
    "KHR_materials_unlit", "KHR_materials_emissive_strength", "KHR_lights_punctual",
    // The light-path layers (gltf_layers_lightpath.cpp).
    "KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_dispersion",
    "KHR_materials_iridescence", "KHR_materials_anisotropy",
    // The coat layers (gltf_layers_coat.cpp).
    "KHR_materials_ior", "KHR_materials_specular", "KHR_materials_clearcoat", "KHR_materials_sheen",
    "KHR_materials_variants", // gltf_variants.cpp
    "EXT_mesh_gpu_instancing", // a draw per instance (visit_node)
};

double elapsed_ms(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// tinygltf hands every image's bytes to this callback: nothing is decoded here. A data: URI's
// bytes are kept (tinygltf has already decoded its base64); a bufferView's are left in place.
bool keep_encoded_image(tinygltf::Image *image, int, std::string *error, std::string *,
                        int, int, const unsigned char *bytes, int size, void *user_data)
{
    if (image->bufferView >= 0) {
        return true;
    }
    uint64_t limit = *static_cast<const uint64_t *>(user_data);
    if (size < 0 || uint64_t(size) > limit) {
        if (error) {
            *error += "a data: URI image of " + std::to_string(size) + " bytes is over the limit";
        }
        return false;
    }
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// Column-major 4x4 helpers for node transforms (in double, as glTF stores them).
struct mat4 {
    double m[16];
};

mat4 identity()
{
    mat4 r{};
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0;
    return r;
}

mat4 multiply(const mat4 &a, const mat4 &b)
{
    mat4 r{};
    for (int c = 0; c < 4; c++) {
        for (int row = 0; row < 4; row++) {
            double sum = 0.0;
            for (int k = 0; k < 4; k++) {
                sum += a.m[k * 4 + row] * b.m[c * 4 + k];
            }
            r.m[c * 4 + row] = sum;
        }
    }
    return r;
}

mat4 trs(const double t[3], const double q[4], const double s[3]);

// glTF 3.5.3: local = T * R * S, or the matrix when given.
mat4 local_transform(const tinygltf::Node &node)
{
    mat4 r = identity();
    if (node.matrix.size() == 16) {
        std::copy(node.matrix.begin(), node.matrix.end(), r.m);
        return r;
    }
    double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    if (node.translation.size() == 3) std::copy(node.translation.begin(), node.translation.end(), t);
    if (node.rotation.size() == 4) std::copy(node.rotation.begin(), node.rotation.end(), q);
    if (node.scale.size() == 3) std::copy(node.scale.begin(), node.scale.end(), s);
    return trs(t, q, s);
}

mat4 trs(const double t[3], const double q[4], const double s[3])
{
    mat4 r = identity();
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double rotation[9] = {
        1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
        2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
        2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y),
    };
    for (int c = 0; c < 3; c++) {
        for (int row = 0; row < 3; row++) {
            r.m[c * 4 + row] = rotation[c * 3 + row] * s[c];
        }
        r.m[12 + c] = t[c];
    }
    return r;
}

void store_matrix(const mat4 &m, float out[16])
{
    for (int i = 0; i < 16; i++) {
        out[i] = float(m.m[i]);
    }
}

double number(const tinygltf::Value &object, const char *key, double fallback)
{
    if (!object.IsObject() || !object.Has(key)) {
        return fallback;
    }
    const tinygltf::Value &v = object.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

// tinygltf's file access through the sandbox, remembering the last read: tinygltf's own message
// for a buffer that cannot be had names neither the buffer nor, for a wrong size, the sizes.
// A buffer cut down to what the drawn scene needs is served from memory (see gltf_ranges.h).
struct logged_fs {
    tinygltf::FsCallbacks inner;
    bvi_buffer_plan *plan = nullptr;
    size_t reads = 0;
    bool failed = false;
    size_t size = 0;
    std::string problem;

    static logged_fs &of(void *user_data) { return *static_cast<logged_fs *>(user_data); }

    static bool exists(const std::string &path, void *user_data)
    {
        return of(user_data).inner.FileExists(path, of(user_data).inner.user_data);
    }

    static std::string expand(const std::string &path, void *user_data)
    {
        return of(user_data).inner.ExpandFilePath(path, of(user_data).inner.user_data);
    }

    static bool read(std::vector<unsigned char> *out, std::string *error, const std::string &path,
                     void *user_data)
    {
        logged_fs &log = of(user_data);
        log.problem.clear();
        bool ok = (log.plan && bvi_serve_compacted(*log.plan, path, *out)) ||
                  log.inner.ReadWholeFile(out, &log.problem, path, log.inner.user_data);
        log.reads++;
        log.failed = !ok;
        log.size = ok ? out->size() : 0;
        if (error) {
            *error += log.problem;
        }
        return ok;
    }

    static bool write(std::string *error, const std::string &path, const std::vector<unsigned char> &bytes,
                      void *user_data)
    {
        return of(user_data).inner.WriteWholeFile(error, path, bytes, of(user_data).inner.user_data);
    }

    tinygltf::FsCallbacks callbacks() { return tinygltf::FsCallbacks{exists, expand, read, write, this}; }
};

// What the loader keeps of a buffer's JSON, to name it when tinygltf cannot load it.
struct json_buffer {
    std::string uri; // a file's (not a data: URI's: it may be large and is checked already)
    bool file;
    bool read; // through the file callbacks: a file, or a BIN chunk read in ranges (gltf_ranges.h)
    uint64_t byte_length;
};

class loader {
public:
    loader(const bvi_load_options &options, bv_load_report &report)
        : options_(options), report_(report), file_(options.path)
    {
    }

    bv_result run(bvi_scene_data &out)
    {
        bv_result result = parse();
        if (result == BV_SUCCESS) {
            auto started = std::chrono::steady_clock::now();
            result = convert_scene();
            report_.convert_ms = elapsed_ms(started);
        }
        if (result == BV_SUCCESS) {
            result = decode_images();
        }
        if (result == BV_SUCCESS) {
            result = read_animation_data();
        }
        if (result == BV_SUCCESS) {
            count_skipped();
            if (options_.facts) {
                collect_facts(*options_.facts);
            }
            result = hand_over(out);
        }
        return result;
    }

    ~loader()
    {
        for (bvi_primitive &p : primitives_) {
            bvi_primitive_free(&p);
        }
        for (bvi_image &image : images_) {
            bvi_image_release(&image);
        }
        bvi_scene_data_free_animation(&animation_);
    }

private:
    bv_result invalid(const std::string &where, const std::string &what)
    {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: %s%s%s", file_.c_str(), where.c_str(),
                        where.empty() ? "" : ": ", what.c_str());
    }

    void warn(const std::string &message)
    {
        report_.warnings++;
        std::string text = file_ + ": " + message;
        if (options_.log) {
            options_.log(BV_LOG_WARNING, text.c_str(), options_.log_user_data);
        } else {
            std::fprintf(stderr, "bumpview: warning: %s\n", text.c_str());
        }
    }

    // ---- parsing ------------------------------------------------------------------------

    bv_result parse()
    {
        char real[PATH_MAX];
        if (!realpath(file_.c_str(), real)) {
            return invalid("", std::string("cannot open: ") + std::strerror(errno));
        }
        std::string real_path = real;
        sandbox_.root = real_path.substr(0, real_path.find_last_of('/'));
        if (sandbox_.root.empty()) {
            sandbox_.root = "/";
        }
        sandbox_.allow_outside = options_.allow_outside_uris;
        sandbox_.max_bytes = options_.max_buffer_bytes;

        // A GLB is read in parts: here its header, JSON chunk and BIN chunk header, which the
        // checks need; its BIN chunk once the buffers are planned, only in the needed ranges when
        // much of it is not needed (check_before_parsing). Anything else is read whole: JSON text
        // is all needed, and a file without the magic is told apart (is_binary) and refused with
        // the same message as always from all of its bytes.
        std::vector<unsigned char> bytes;
        std::string error;
        real_path_ = real_path;
        if (!bvi_sandbox_read_head(sandbox_, real_path, 20, bytes, file_size_, error)) {
            return invalid("", error);
        }
        if (file_size_ > UINT_MAX) { // tinygltf takes the size as an unsigned int
            return invalid("", "file too large");
        }
        bool magic = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
        if (!read_to(magic ? bvi_glb_head_size(bytes, file_size_) : file_size_, bytes, error)) {
            return invalid("", error);
        }
        // The phase is all that turns the file's bytes into model_: checks and tinygltf. Draco
        // data is decoded later, mesh by mesh, only for the meshes the drawn scene reaches.
        auto started = std::chrono::steady_clock::now();
        bool binary = is_binary(bytes);
        binary_ = binary;
        bv_result result = check_before_parsing(bytes, binary);
        if (result == BV_SUCCESS) {
            result = parse_with_tinygltf(bytes, binary);
        }
        if (result == BV_SUCCESS) {
            result = check_extensions();
        }
        report_.parse_ms = elapsed_ms(started);
        return result;
    }

    bv_result parse_with_tinygltf(const std::vector<unsigned char> &bytes, bool binary)
    {
        if (bytes.size() > UINT_MAX) { // grown by a rewritten JSON (see bvi_hide_draco)
            return invalid("", "file too large");
        }
        tinygltf::TinyGLTF gltf;
        fs_log_.inner = bvi_sandbox_callbacks(&sandbox_);
        fs_log_.plan = &buffer_plan_;
        gltf.SetFsCallbacks(fs_log_.callbacks());
        gltf.SetImageLoader(keep_encoded_image, &sandbox_.max_bytes);
        std::string error, warning;
        bool ok = false;
        if (binary) {
            ok = gltf.LoadBinaryFromMemory(&model_, &error, &warning, bytes.data(),
                                           unsigned(bytes.size()), sandbox_.root);
        } else {
            ok = gltf.LoadASCIIFromString(&model_, &error, &warning,
                                          reinterpret_cast<const char *>(bytes.data()),
                                          unsigned(bytes.size()), sandbox_.root);
        }
        if (!ok) {
            return explain_failure(error);
        }
        bvi_restore_buffers(buffer_plan_, model_);
        report_.buffers = buffer_plan_.counts;
        if (!warning.empty()) {
            trim(warning);
            warn(warning);
        }
        return BV_SUCCESS;
    }

    // Reads the file on from the end of `bytes` up to byte `end`.
    bool read_to(uint64_t end, std::vector<unsigned char> &bytes, std::string &error) const
    {
        uint64_t from = bytes.size();
        if (end <= from) {
            return true;
        }
        bytes.resize(size_t(end));
        return bvi_sandbox_read_parts(sandbox_, real_path_, file_size_, {{from, end - from, from}}, bytes, error);
    }

    // A GLB by its magic; also by its name when the magic is wrong, to say so rather than
    // "invalid JSON", unless the file is JSON text after all (as other loaders take it).
    bool is_binary(const std::vector<unsigned char> &bytes) const
    {
        if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
            return true;
        }
        std::string extension = file_.size() >= 4 ? file_.substr(file_.size() - 4) : "";
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        auto text = std::find_if_not(bytes.begin(), bytes.end(), [](unsigned char c) { return std::isspace(c); });
        return extension == ".glb" && (text == bytes.end() || *text != '{');
    }

    // See gltf_precheck.h. Kept from the JSON for later: the buffers (to name one that tinygltf
    // cannot load), the plan of the buffers cut down to what the drawn scene needs (see
    // gltf_ranges.h) and the Draco primitives; either of the last two leaves `bytes` with a JSON
    // rewritten for tinygltf (see gltf_draco.h). A GLB's `bytes` come in through its BIN chunk's
    // header and leave as the whole file, or without the BIN chunk when the plan has read it.
    bv_result check_before_parsing(std::vector<unsigned char> &bytes, bool binary)
    {
        bvi_problem found;
        size_t json_size = 0;
        uint64_t bin_size = 0;
        json doc;
        if (!bvi_precheck_gltf(bytes, file_size_, binary, doc, json_size, bin_size, found)) {
            return invalid(found.where, found.what);
        }
        if (doc.contains("buffers")) {
            static const std::string no_uri;
            for (const json &buffer : doc["buffers"]) {
                const std::string &uri = buffer.contains("uri") ? buffer["uri"].get_ref<const std::string &>() : no_uri;
                bool external = !uri.empty() && uri.compare(0, 5, "data:") != 0;
                json_buffers_.push_back({external ? uri : "", external, external, buffer["byteLength"].get<uint64_t>()});
            }
        }
        // The plan first: it follows the Draco extensions to their bufferViews.
        bvi_glb_bin bin{real_path_, file_size_, 28 + uint64_t(json_size)};
        bool rewrite = bvi_plan_buffers(doc, options_.scene, binary && bin_size ? &bin : nullptr, sandbox_, buffer_plan_);
        std::string error;
        if (buffer_plan_.bin_chunk_read) {
            bytes.resize(20 + json_size); // tinygltf reads the chunk's buffer as a file (gltf_ranges.h)
            for (const bvi_buffer_plan::compacted &buffer : buffer_plan_.buffers) {
                json_buffers_[buffer.buffer].read |= buffer.uri.empty();
            }
        } else if (binary && !read_to(file_size_, bytes, error)) {
            return invalid("", error);
        }
        draco_ = bvi_hide_draco(doc);
        if (rewrite || !draco_.empty()) {
            bvi_rewrite_json(doc, binary, json_size, bytes);
        }
        return BV_SUCCESS;
    }

    // tinygltf stops at the first buffer it cannot load, after keeping the ones before it; when
    // that one is a file it tried to read, the read (or its size) says what is wrong.
    bv_result explain_failure(std::string error)
    {
        trim(error);
        size_t k = model_.buffers.size();
        size_t files_before = 0;
        for (size_t i = 0; i < k && i < json_buffers_.size(); i++) {
            files_before += json_buffers_[i].read;
        }
        if (k < json_buffers_.size() && json_buffers_[k].file && fs_log_.reads == files_before + 1) {
            const json_buffer &buffer = json_buffers_[k];
            std::string where = "buffers[" + std::to_string(k) + "]";
            if (fs_log_.failed) {
                return invalid(where + ".uri", bvi_printable(buffer.uri) + ": " + fs_log_.problem);
            }
            if (fs_log_.size != buffer.byte_length) {
                return invalid(where + ".uri", bvi_printable(buffer.uri) + " is " + std::to_string(fs_log_.size) +
                                                   " bytes, but " + where + ".byteLength is " +
                                                   std::to_string(buffer.byte_length));
            }
        }
        return invalid("", error.empty() ? "not a valid glTF file" : error);
    }

    // See gltf_draco.h.
    // Decodes the Draco primitives of one mesh, when it is first converted.
    bv_result decode_draco(int mesh_index)
    {
        std::vector<bvi_draco_primitive> mine;
        for (const bvi_draco_primitive &primitive : draco_) {
            if (primitive.mesh == size_t(mesh_index)) {
                mine.push_back(primitive);
            }
        }
        if (mine.empty()) {
            return BV_SUCCESS;
        }
        auto started = std::chrono::steady_clock::now();
        bvi_problem found;
        bool ok = bvi_decode_draco(model_, mine, found);
        report_.draco_ms += elapsed_ms(started);
        report_.draco_primitives += uint32_t(mine.size());
        return ok ? BV_SUCCESS : invalid(found.where, found.what);
    }

    static void trim(std::string &text)
    {
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
            text.pop_back();
        }
        std::replace(text.begin(), text.end(), '\n', ';');
    }

    static bool supported(const std::string &name)
    {
        for (const char *known : supported_extensions) {
            if (name == known) {
                return true;
            }
        }
        return false;
    }

    bv_result check_extensions()
    {
        for (size_t i = 0; i < model_.extensionsRequired.size(); i++) {
            if (!supported(model_.extensionsRequired[i])) {
                return invalid("extensionsRequired[" + std::to_string(i) + "]",
                               "required extension " + model_.extensionsRequired[i] +
                                   " is not supported");
            }
        }
        for (const std::string &name : model_.extensionsUsed) {
            if (!supported(name)) {
                warn("extension " + name + " is not supported and is ignored");
            }
        }
        return BV_SUCCESS;
    }

    // ---- the node graph ----------------------------------------------------------------------

    bv_result convert_scene()
    {
        if (model_.scenes.empty()) {
            return invalid("scenes", "the file has no scene to draw");
        }
        int scene = options_.scene >= 0 ? options_.scene
                                         : (model_.defaultScene >= 0 ? model_.defaultScene : 0);
        if (size_t(scene) >= model_.scenes.size()) {
            return invalid(options_.scene >= 0 ? "" : "scene",
                           "scene " + std::to_string(scene) + " does not exist (the file has " +
                               std::to_string(model_.scenes.size()) + ")");
        }
        bv_result result = choose_variant();
        if (result == BV_SUCCESS) {
            result = check_node_graph();
        }
        if (result != BV_SUCCESS) {
            return result;
        }
        mesh_primitives_.assign(model_.meshes.size(), {});
        mesh_converted_.assign(model_.meshes.size(), false);
        material_map_.assign(model_.materials.size(), -1);
        image_map_.assign(model_.images.size(), -1);
        texture_reached_.assign(model_.textures.size(), false);
        accessor_used_.assign(model_.accessors.size(), false);
        node_reached_.assign(model_.nodes.size(), false);

        drawn_scene_ = scene;
        const tinygltf::Scene &drawn = model_.scenes[size_t(scene)];
        for (size_t i = 0; i < drawn.nodes.size(); i++) {
            int root = drawn.nodes[i];
            std::string where = "scenes[" + std::to_string(scene) + "].nodes[" + std::to_string(i) + "]";
            if (root < 0 || size_t(root) >= model_.nodes.size()) {
                return invalid(where, "node " + std::to_string(root) + " does not exist");
            }
            if (parent_[size_t(root)] >= 0) {
                return invalid(where, "node " + std::to_string(root) + " is not a root (it is a child of node " +
                                          std::to_string(parent_[size_t(root)]) + ")");
            }
            result = visit_tree(root);
            if (result != BV_SUCCESS) {
                return result;
            }
        }
        return BV_SUCCESS;
    }

    // glTF 3.5.1: the node hierarchy is a set of disjoint trees: every node has at most one
    // parent, and no node is its own ancestor.
    bv_result check_node_graph()
    {
        parent_.assign(model_.nodes.size(), -1);
        for (size_t n = 0; n < model_.nodes.size(); n++) {
            const std::vector<int> &children = model_.nodes[n].children;
            for (size_t c = 0; c < children.size(); c++) {
                int child = children[c];
                std::string where = "nodes[" + std::to_string(n) + "].children[" + std::to_string(c) + "]";
                if (child < 0 || size_t(child) >= model_.nodes.size()) {
                    return invalid(where, "node " + std::to_string(child) + " does not exist");
                }
                if (size_t(child) == n) {
                    return invalid(where, "node " + std::to_string(n) + " is its own child");
                }
                if (parent_[size_t(child)] >= 0) {
                    return invalid(where, "node " + std::to_string(child) + " has two parents (nodes " +
                                              std::to_string(parent_[size_t(child)]) + " and " +
                                              std::to_string(n) + ")");
                }
                parent_[size_t(child)] = int(n);
            }
        }
        // With one parent each, a cycle is a loop of parent links that no root reaches; find it
        // here so that the traversal below can trust the trees.
        std::vector<int> mark(model_.nodes.size(), 0); // 0 new, 1 on the current walk, 2 done
        for (size_t start = 0; start < model_.nodes.size(); start++) {
            size_t n = start;
            while (mark[n] == 0) {
                mark[n] = 1;
                if (parent_[n] < 0) {
                    break;
                }
                n = size_t(parent_[n]);
            }
            if (mark[n] == 1 && parent_[n] >= 0) {
                return invalid("nodes[" + std::to_string(n) + "]", "the node graph has a cycle through node " +
                                                                        std::to_string(n));
            }
            for (size_t m = start; mark[m] == 1; m = size_t(parent_[m])) {
                mark[m] = 2;
                if (parent_[m] < 0) {
                    break;
                }
            }
        }
        return BV_SUCCESS;
    }

    bv_result visit_tree(int root)
    {
        std::vector<std::pair<int, mat4>> stack{{root, identity()}};
        while (!stack.empty()) {
            auto [index, parent_world] = stack.back();
            stack.pop_back();
            const tinygltf::Node &node = model_.nodes[size_t(index)];
            node_reached_[size_t(index)] = true;
            mat4 world = multiply(parent_world, local_transform(node));
            bv_result result = visit_node(index, node, world);
            if (result != BV_SUCCESS) {
                return result;
            }
            for (int child : node.children) {
                stack.push_back({child, world});
            }
        }
        return BV_SUCCESS;
    }

    bv_result visit_node(int index, const tinygltf::Node &node, const mat4 &world)
    {
        std::string where = "nodes[" + std::to_string(index) + "]";
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model_.meshes.size()) {
                return invalid(where + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
            }
            bv_result result = convert_mesh(node.mesh);
            if (result != BV_SUCCESS) {
                return result;
            }
            std::vector<mat4> instances;
            bool instanced = false;
            result = read_instances(where, node, instances, instanced);
            if (result != BV_SUCCESS) {
                return result;
            }
            for (uint32_t primitive : mesh_primitives_[size_t(node.mesh)]) {
                bvi_draw draw{};
                draw.primitive = primitive;
                draw.node = index;
                store_matrix(world, draw.world);
                if (!instanced) {
                    draws_.push_back(draw);
                }
                for (const mat4 &instance : instances) {
                    draw.instanced = true;
                    store_matrix(instance, draw.instance);
                    store_matrix(multiply(world, instance), draw.world);
                    draws_.push_back(draw);
                }
            }
        }
        if (node.camera >= 0) {
            if (size_t(node.camera) >= model_.cameras.size()) {
                return invalid(where + ".camera", "camera " + std::to_string(node.camera) + " does not exist");
            }
            add_camera(model_.cameras[size_t(node.camera)], world);
        }
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end()) {
            int light_index = int(number(light->second, "light", -1));
            if (light_index < 0 || size_t(light_index) >= model_.lights.size()) {
                return invalid(where + ".extensions.KHR_lights_punctual.light",
                               "light " + std::to_string(light_index) + " does not exist");
            }
            add_light(model_.lights[size_t(light_index)], world);
        }
        return BV_SUCCESS;
    }

    // EXT_mesh_gpu_instancing: each instance's T * R * S from the TRANSLATION, ROTATION and
    // SCALE accessors (all of one count; an absent one is the identity). The node then draws its
    // mesh once per instance, with world = node world * instance, and never on its own.
    bv_result read_instances(const std::string &where, const tinygltf::Node &node, std::vector<mat4> &out,
                             bool &instanced)
    {
        auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
        if (ext == node.extensions.end() || !ext->second.Has("attributes")) {
            return BV_SUCCESS;
        }
        instanced = true;
        const tinygltf::Value &attributes = ext->second.Get("attributes");
        const char *names[3] = {"TRANSLATION", "ROTATION", "SCALE"};
        const int components[3] = {3, 4, 3};
        std::vector<float> values[3];
        size_t count = SIZE_MAX;
        for (int a = 0; a < 3; a++) {
            if (!attributes.Has(names[a])) {
                continue;
            }
            std::string at = where + ".extensions.EXT_mesh_gpu_instancing.attributes." + names[a];
            int accessor = attributes.Get(names[a]).GetNumberAsInt(), have = 0;
            std::string error;
            if (accessor < 0 || size_t(accessor) >= model_.accessors.size()) {
                return invalid(at, "accessor " + std::to_string(accessor) + " does not exist");
            }
            if (!bvi_read_float_accessor(model_, accessor, components[a], 0, options_.max_buffer_bytes, values[a],
                                         have, error)) {
                return invalid(at, error);
            }
            accessor_used_[size_t(accessor)] = true;
            size_t n = values[a].size() / size_t(components[a]);
            if (count != SIZE_MAX && n != count) {
                return invalid(at, std::to_string(n) + " instances where another attribute has " + std::to_string(count));
            }
            count = n;
        }
        for (size_t i = 0; count != SIZE_MAX && i < count; i++) {
            double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
            for (int c = 0; c < 3 && !values[0].empty(); c++) t[c] = values[0][3 * i + size_t(c)];
            for (int c = 0; c < 4 && !values[1].empty(); c++) q[c] = values[1][4 * i + size_t(c)];
            for (int c = 0; c < 3 && !values[2].empty(); c++) s[c] = values[2][3 * i + size_t(c)];
            out.push_back(trs(t, q, s));
        }
        return BV_SUCCESS;
    }

    void add_camera(const tinygltf::Camera &camera, const mat4 &world)
    {
        bvi_camera out{};
        if (camera.type == "orthographic") {
            out.type = BVI_CAMERA_ORTHOGRAPHIC;
            out.xmag = float(camera.orthographic.xmag);
            out.ymag = float(camera.orthographic.ymag);
            out.znear = float(camera.orthographic.znear);
            out.zfar = float(camera.orthographic.zfar);
        } else {
            out.type = BVI_CAMERA_PERSPECTIVE;
            out.yfov = float(camera.perspective.yfov);
            out.aspect_ratio = float(camera.perspective.aspectRatio);
            out.znear = float(camera.perspective.znear);
            out.zfar = float(camera.perspective.zfar);
        }
        store_matrix(world, out.world);
        cameras_.push_back(out);
    }

    void add_light(const tinygltf::Light &light, const mat4 &world)
    {
        bvi_light out{};
        out.type = light.type == "point" ? BVI_LIGHT_POINT
                   : light.type == "spot" ? BVI_LIGHT_SPOT
                                          : BVI_LIGHT_DIRECTIONAL;
        for (int c = 0; c < 3; c++) {
            out.color[c] = light.color.size() == 3 ? float(light.color[size_t(c)]) : 1.0f;
        }
        out.intensity = float(light.intensity);
        out.range = float(light.range);
        out.inner_cone_angle = float(light.spot.innerConeAngle);
        out.outer_cone_angle = float(light.spot.outerConeAngle);
        store_matrix(world, out.world);
        lights_.push_back(out);
    }

    // ---- meshes ---------------------------------------------------------------------------

    bv_result convert_mesh(int mesh_index)
    {
        if (mesh_converted_[size_t(mesh_index)]) {
            return BV_SUCCESS;
        }
        mesh_converted_[size_t(mesh_index)] = true;
        bv_result decoded = decode_draco(mesh_index);
        if (decoded != BV_SUCCESS) {
            return decoded;
        }
        const tinygltf::Mesh &mesh = model_.meshes[size_t(mesh_index)];
        for (size_t p = 0; p < mesh.primitives.size(); p++) {
            std::string where = "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(p) + "]";
            bvi_primitive primitive{};
            bool skipped = false;
            bv_result result = BV_SUCCESS;
            try {
                result = convert_primitive(mesh.primitives[p], where, primitive, skipped);
                if (result == BV_SUCCESS && !skipped) {
                    mesh_primitives_[size_t(mesh_index)].push_back(uint32_t(primitives_.size()));
                    primitives_.push_back(primitive); // the loader owns its arrays from here
                    primitive_sources_.push_back({mesh_index, int(p)});
                }
            } catch (...) { // bad_alloc before that: they would leak
                bvi_primitive_free(&primitive);
                throw;
            }
            if (result != BV_SUCCESS) {
                bvi_primitive_free(&primitive);
                return result;
            }
            if (skipped) {
                report_.primitives.skipped++;
                continue;
            }
            report_.primitives.loaded++;
            report_.primitives.loaded_bytes +=
                uint64_t(primitive.vertex_count) * sizeof(float) *
                    (3 + (primitive.normals ? 3 : 0) + (primitive.tangents ? 4 : 0) +
                     (primitive.uv0 ? 2 : 0) + (primitive.uv1 ? 2 : 0) + (primitive.colors ? 4 : 0)) +
                uint64_t(primitive.index_count) * sizeof(uint32_t);
        }
        return BV_SUCCESS;
    }

    // ---- skins, morph targets and animations (gltf_animation.h) ---------------------------

    bvi_animation_reader animation_reader()
    {
        return bvi_animation_reader{model_, options_.max_buffer_bytes, accessor_used_,
                                    [this](const std::string &message) { warn(message); }};
    }

    bv_result read_deform(const tinygltf::Primitive &source, const std::string &where, bvi_primitive &out)
    {
        bvi_animation_reader reader = animation_reader();
        bvi_problem found;
        return bvi_read_primitive_deform(reader, source, where, out, found) ? BV_SUCCESS : invalid(found.where, found.what);
    }

    bv_result read_animation_data()
    {
        bvi_animation_reader reader = animation_reader();
        bvi_problem found;
        return bvi_read_animation_data(reader, node_reached_, mesh_primitives_, primitives_.data(), animation_, found)
                   ? BV_SUCCESS
                   : invalid(found.where, found.what);
    }

    // Reads an optional attribute into a malloc'd array; absent attributes leave it NULL.
    bv_result read_attribute(const tinygltf::Primitive &primitive, const std::string &where,
                             const char *name, int components, int alternative, size_t vertex_count,
                             float *&out, int *got_components = nullptr)
    {
        auto it = primitive.attributes.find(name);
        if (it == primitive.attributes.end()) {
            return BV_SUCCESS;
        }
        std::vector<float> values;
        int have = 0;
        std::string error;
        if (!bvi_read_float_accessor(model_, it->second, components, alternative,
                                     options_.max_buffer_bytes, values, have, error)) {
            return invalid(where + ".attributes." + name, error);
        }
        accessor_used_[size_t(it->second)] = true;
        size_t count = values.size() / size_t(have);
        if (vertex_count != 0 && count != vertex_count) {
            return invalid(where + ".attributes." + name,
                           std::to_string(count) + " elements where POSITION has " +
                               std::to_string(vertex_count));
        }
        out = bvi_copy_to_c(values);
        if (!out) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: %s: out of memory", file_.c_str(), where.c_str());
        }
        if (got_components) {
            *got_components = have;
        }
        return BV_SUCCESS;
    }

    // COLOR_0 as RGBA: a vec3 source gets alpha 1.
    bool widen_colors(bvi_primitive &p, int components)
    {
        if (!p.colors || components == 4) {
            return true;
        }
        float *rgba = static_cast<float *>(std::malloc(size_t(p.vertex_count) * 4 * sizeof(float)));
        if (!rgba) {
            return false;
        }
        for (uint32_t v = 0; v < p.vertex_count; v++) {
            std::memcpy(&rgba[4 * v], &p.colors[3 * v], 3 * sizeof(float));
            rgba[4 * v + 3] = 1.0f;
        }
        std::free(p.colors);
        p.colors = rgba;
        return true;
    }

    bv_result convert_primitive(const tinygltf::Primitive &source, const std::string &where,
                                bvi_primitive &out, bool &skipped)
    {
        int mode = source.mode < 0 ? TINYGLTF_MODE_TRIANGLES : source.mode;
        if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
            warn(where + ": mode " + std::to_string(mode) + " is not one of glTF's; not drawn");
            skipped = true;
            return BV_SUCCESS;
        }
        if (source.attributes.find("POSITION") == source.attributes.end()) {
            warn(where + ": no POSITION attribute; not drawn");
            skipped = true;
            return BV_SUCCESS;
        }
        bv_result result = read_attribute(source, where, "POSITION", 3, 0, 0, out.positions);
        size_t count = bvi_accessor_count(model_, source.attributes.at("POSITION"));
        if (result == BV_SUCCESS && count > UINT32_MAX - 1) {
            result = invalid(where, "too many vertices");
        }
        out.vertex_count = uint32_t(count);
        int color_components = 4;
        if (result == BV_SUCCESS) result = read_attribute(source, where, "NORMAL", 3, 0, count, out.normals);
        if (result == BV_SUCCESS) result = read_attribute(source, where, "TANGENT", 4, 0, count, out.tangents);
        if (result == BV_SUCCESS) result = read_attribute(source, where, "TEXCOORD_0", 2, 0, count, out.uv0);
        if (result == BV_SUCCESS) result = read_attribute(source, where, "TEXCOORD_1", 2, 0, count, out.uv1);
        if (result == BV_SUCCESS) {
            result = read_attribute(source, where, "COLOR_0", 4, 3, count, out.colors, &color_components);
        }
        if (result == BV_SUCCESS && !widen_colors(out, color_components)) {
            result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", file_.c_str());
        }
        if (result == BV_SUCCESS) result = read_deform(source, where, out);
        if (result == BV_SUCCESS) result = read_indices(source, where, mode, out);
        if (result == BV_SUCCESS) result = convert_material_of(source, where, out);
        if (result == BV_SUCCESS) {
            bvi_primitive_compute_bounds(&out);
        }
        return result;
    }

    bv_result read_indices(const tinygltf::Primitive &source, const std::string &where, int mode,
                           bvi_primitive &out)
    {
        std::vector<uint32_t> indices;
        if (source.indices >= 0) {
            std::string error;
            if (!bvi_read_index_accessor(model_, source.indices, options_.max_buffer_bytes, indices, error)) {
                return invalid(where + ".indices", error);
            }
            accessor_used_[size_t(source.indices)] = true;
            for (size_t i = 0; i < indices.size(); i++) {
                if (indices[i] >= out.vertex_count) {
                    return invalid(where + ".indices", "index " + std::to_string(indices[i]) + " at " +
                                                           std::to_string(i) + " is not below the vertex count " +
                                                           std::to_string(out.vertex_count));
                }
            }
        } else {
            indices.resize(out.vertex_count);
            for (uint32_t i = 0; i < out.vertex_count; i++) {
                indices[i] = i;
            }
        }
        out.mode = mode == TINYGLTF_MODE_POINTS ? BVI_MODE_POINTS
                   : mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP
                       ? BVI_MODE_LINES
                       : BVI_MODE_TRIANGLES;
        std::vector<uint32_t> triangles = out.mode == BVI_MODE_LINES       ? to_line_list(indices, mode)
                                          : out.mode == BVI_MODE_TRIANGLES ? to_triangle_list(indices, mode)
                                                                           : std::move(indices);
        size_t per = out.mode == BVI_MODE_TRIANGLES ? 3 : out.mode == BVI_MODE_LINES ? 2 : 1;
        if (triangles.size() % per != 0) {
            warn(where + ": " + std::to_string(triangles.size()) + " indices is not a whole number of " +
                 (per == 3 ? "triangles" : "lines") + "; the rest is dropped");
            triangles.resize(triangles.size() - triangles.size() % per);
        }
        out.index_count = uint32_t(triangles.size());
        out.indices = bvi_copy_to_c(triangles);
        if (!out.indices && !triangles.empty()) {
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", file_.c_str());
        }
        return BV_SUCCESS;
    }

    // glTF 3.7.2.1: a strip joins each index to the next, a loop its last back to its first.
    static std::vector<uint32_t> to_line_list(std::vector<uint32_t> &indices, int mode)
    {
        if (mode == TINYGLTF_MODE_LINE) {
            return std::move(indices);
        }
        std::vector<uint32_t> list;
        for (size_t i = 1; i < indices.size(); i++) {
            list.insert(list.end(), {indices[i - 1], indices[i]});
        }
        if (mode == TINYGLTF_MODE_LINE_LOOP && indices.size() > 2) {
            list.insert(list.end(), {indices.back(), indices.front()});
        }
        return list;
    }

    // glTF 3.7.2.2: strips alternate their winding; fans share their first vertex.
    static std::vector<uint32_t> to_triangle_list(std::vector<uint32_t> &indices, int mode)
    {
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            return std::move(indices);
        }
        std::vector<uint32_t> list;
        for (size_t i = 2; i < indices.size(); i++) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                bool even = (i % 2) == 0;
                list.insert(list.end(), {indices[i - 2], even ? indices[i - 1] : indices[i],
                                         even ? indices[i] : indices[i - 1]});
            } else {
                list.insert(list.end(), {indices[0], indices[i - 1], indices[i]});
            }
        }
        return list;
    }

    // ---- materials and textures ----------------------------------------------------------

    // KHR_materials_variants: the variant the caller names, by name or index; a usage error
    // listing the file's variants when it names none of them.
    bv_result choose_variant()
    {
        variant_ = -1;
        if (!options_.variant) {
            return BV_SUCCESS;
        }
        std::vector<std::string> names = bvi_variant_names(model_);
        variant_ = bvi_variant_find(names, options_.variant);
        if (variant_ >= 0) {
            return BV_SUCCESS;
        }
        std::string list;
        for (size_t i = 0; i < names.size(); i++) {
            list += (i ? ", " : "") + std::to_string(i) + " \"" + bvi_printable(names[i]) + "\"";
        }
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: --variant: no variant '%s' (%s%s)", file_.c_str(),
                        bvi_printable(options_.variant).c_str(), names.empty() ? "the file has no variants" : "the file's variants: ",
                        list.c_str());
    }

    bv_result convert_material_of(const tinygltf::Primitive &source, const std::string &where,
                                  bvi_primitive &out)
    {
        out.material = -1; // the default material
        int chosen = variant_ >= 0 ? bvi_variant_material(source, variant_) : -1;
        int index = chosen >= 0 ? chosen : source.material;
        if (index < 0) {
            return BV_SUCCESS;
        }
        if (size_t(index) >= model_.materials.size()) {
            return invalid(where + (chosen >= 0 ? ".extensions.KHR_materials_variants.mappings" : ".material"),
                           "material " + std::to_string(index) + " does not exist");
        }
        int &mapped = material_map_[size_t(index)];
        if (mapped < 0) {
            bvi_material material = bvi_material_default();
            bv_result result = convert_material(index, material);
            if (result != BV_SUCCESS) {
                return result;
            }
            mapped = int(materials_.size());
            materials_.push_back(material);
        }
        out.material = mapped;
        return BV_SUCCESS;
    }

    bv_result convert_material(int index, bvi_material &out)
    {
        const tinygltf::Material &m = model_.materials[size_t(index)];
        std::string where = "materials[" + std::to_string(index) + "]";
        const auto &pbr = m.pbrMetallicRoughness;
        for (size_t c = 0; c < 4 && pbr.baseColorFactor.size() == 4; c++) {
            out.base_color_factor[c] = float(pbr.baseColorFactor[c]);
        }
        out.metallic_factor = float(pbr.metallicFactor);
        out.roughness_factor = float(pbr.roughnessFactor);
        for (size_t c = 0; c < 3 && m.emissiveFactor.size() == 3; c++) {
            out.emissive_factor[c] = float(m.emissiveFactor[c]);
        }
        out.normal_scale = float(m.normalTexture.scale);
        out.occlusion_strength = float(m.occlusionTexture.strength);
        out.alpha_mode = m.alphaMode == "MASK" ? BVI_ALPHA_MASK
                         : m.alphaMode == "BLEND" ? BVI_ALPHA_BLEND
                                                  : BVI_ALPHA_OPAQUE;
        out.alpha_cutoff = float(m.alphaCutoff);
        out.double_sided = m.doubleSided;
        auto strength = m.extensions.find("KHR_materials_emissive_strength");
        if (strength != m.extensions.end()) {
            out.emissive_strength = float(number(strength->second, "emissiveStrength", 1.0));
        }
        out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
        bv_result layers = bvi_read_lightpath_layers(m, where, layer_reader(), out);
        if (layers != BV_SUCCESS) {
            return layers;
        }

        struct reference {
            const char *name;
            int texture, texcoord;
            const tinygltf::ExtensionMap *extensions;
            bvi_texture_ref *out;
            uint32_t use;
        } references[] = {
            {"pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
             &pbr.baseColorTexture.extensions, &out.base_color_texture, BVI_USE_SRGB},
            {"pbrMetallicRoughness.metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
             pbr.metallicRoughnessTexture.texCoord, &pbr.metallicRoughnessTexture.extensions,
             &out.metallic_roughness_texture, BVI_USE_LINEAR | BVI_USE_METALLIC_ROUGHNESS},
            {"normalTexture", m.normalTexture.index, m.normalTexture.texCoord, &m.normalTexture.extensions,
             &out.normal_texture, BVI_USE_LINEAR | BVI_USE_NORMAL},
            {"occlusionTexture", m.occlusionTexture.index, m.occlusionTexture.texCoord,
             &m.occlusionTexture.extensions, &out.occlusion_texture, BVI_USE_LINEAR | BVI_USE_OCCLUSION},
            {"emissiveTexture", m.emissiveTexture.index, m.emissiveTexture.texCoord, &m.emissiveTexture.extensions,
             &out.emissive_texture, BVI_USE_SRGB},
        };
        for (const reference &r : references) {
            if (r.texture < 0) {
                continue;
            }
            bv_result result = convert_texture_ref(where + "." + r.name, r.texture, r.texcoord,
                                                   *r.extensions, r.use, *r.out);
            if (result != BV_SUCCESS) {
                return result;
            }
        }
        return bvi_gltf_read_coat_layers(m, where, [this](auto &&...a) { return convert_texture_ref(a...); }, out);
    }

    // The material layers' textureInfo objects are JSON values (tinygltf parses only the core
    // ones): read here by the same reader as the core's.
    bvi_layer_reader layer_reader()
    {
        bvi_layer_reader reader;
        reader.texture = [this](const std::string &where, const tinygltf::Value &info, uint32_t use,
                                bvi_texture_ref &out) { return convert_texture_value(where, info, use, out); };
        reader.invalid = [this](const std::string &where, const std::string &what) { return invalid(where, what); };
        return reader;
    }

    bv_result convert_texture_value(const std::string &where, const tinygltf::Value &info, uint32_t use,
                                    bvi_texture_ref &out)
    {
        if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsInt()) {
            return invalid(where, "a textureInfo must be an object with an integer index");
        }
        tinygltf::ExtensionMap extensions;
        const tinygltf::Value &inner = info.Get("extensions");
        for (const std::string &key : inner.IsObject() ? inner.Keys() : std::vector<std::string>{}) {
            extensions[key] = inner.Get(key);
        }
        int index = info.Get("index").Get<int>();
        if (index < 0) {
            return invalid(where + ".index", "texture " + std::to_string(index) + " does not exist");
        }
        return convert_texture_ref(where, index, int(number(info, "texCoord", 0)), extensions, use, out);
    }

    static bvi_wrap wrap_mode(int gl)
    {
        switch (gl) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return BVI_WRAP_CLAMP_TO_EDGE;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return BVI_WRAP_MIRRORED_REPEAT;
        default: return BVI_WRAP_REPEAT;
        }
    }

    bv_result convert_texture_ref(const std::string &where, int texture_index, int texcoord,
                                  const tinygltf::ExtensionMap &extensions, uint32_t use,
                                  bvi_texture_ref &out)
    {
        if (size_t(texture_index) >= model_.textures.size()) {
            return invalid(where + ".index", "texture " + std::to_string(texture_index) + " does not exist");
        }
        const tinygltf::Texture &texture = model_.textures[size_t(texture_index)];
        if (texture.source < 0 || size_t(texture.source) >= model_.images.size()) {
            return invalid("textures[" + std::to_string(texture_index) + "].source",
                           "image " + std::to_string(texture.source) + " does not exist");
        }
        out = bvi_texture_ref{};
        out.texcoord = std::max(0, texcoord);
        if (texture.sampler >= 0) {
            if (size_t(texture.sampler) >= model_.samplers.size()) {
                return invalid("textures[" + std::to_string(texture_index) + "].sampler",
                               "sampler " + std::to_string(texture.sampler) + " does not exist");
            }
            const tinygltf::Sampler &sampler = model_.samplers[size_t(texture.sampler)];
            out.wrap_s = wrap_mode(sampler.wrapS);
            out.wrap_t = wrap_mode(sampler.wrapT);
            out.mag_filter = std::max(0, sampler.magFilter);
            out.min_filter = std::max(0, sampler.minFilter);
        }
        auto transform = extensions.find("KHR_texture_transform");
        if (transform != extensions.end()) {
            read_texture_transform(transform->second, out);
        }
        texture_reached_[size_t(texture_index)] = true;
        int &mapped = image_map_[size_t(texture.source)];
        if (mapped < 0) {
            mapped = int(images_.size());
            images_.push_back(bvi_image{});
            image_sources_.push_back(texture.source);
        }
        images_[size_t(mapped)].uses |= use;
        out.image = mapped;
        return BV_SUCCESS;
    }

    static void read_texture_transform(const tinygltf::Value &value, bvi_texture_ref &out)
    {
        bvi_texture_transform &t = out.transform;
        t.present = true;
        t.scale[0] = t.scale[1] = 1.0f;
        for (int axis = 0; axis < 2; axis++) {
            if (value.Has("offset") && value.Get("offset").IsArray() && value.Get("offset").ArrayLen() == 2) {
                t.offset[axis] = float(value.Get("offset").Get(axis).GetNumberAsDouble());
            }
            if (value.Has("scale") && value.Get("scale").IsArray() && value.Get("scale").ArrayLen() == 2) {
                t.scale[axis] = float(value.Get("scale").Get(axis).GetNumberAsDouble());
            }
        }
        t.rotation = float(number(value, "rotation", 0.0));
        if (value.Has("texCoord")) {
            out.texcoord = std::max(0, int(number(value, "texCoord", out.texcoord)));
        }
    }

    // ---- images -----------------------------------------------------------------------------

    bv_result decode_images()
    {
        std::vector<bvi_image_source> sources(image_sources_.size());
        for (size_t i = 0; i < image_sources_.size(); i++) {
            int index = image_sources_[i];
            const tinygltf::Image &image = model_.images[size_t(index)];
            bvi_image_source &source = sources[i];
            source.size_only = options_.normal_map_pixels_only && !(images_[i].uses & BVI_USE_NORMAL);
            source.keep_encoded = options_.keep_encoded_images;
            if (image.bufferView >= 0) {
                source.name = file_ + ": images[" + std::to_string(index) + "] (bufferView " +
                              std::to_string(image.bufferView) + ")";
                if (!locate_view(image.bufferView, source.bytes, source.size)) {
                    return invalid("images[" + std::to_string(index) + "].bufferView",
                                   "bufferView " + std::to_string(image.bufferView) +
                                       " does not exist or overruns its buffer");
                }
            } else if (image.as_is) {
                source.name = file_ + ": images[" + std::to_string(index) + "] (data: URI)";
                source.bytes = image.image.data();
                source.size = image.image.size();
            } else {
                source.name = file_ + ": images[" + std::to_string(index) + "] (" + image.uri + ")";
                source.file_path = image_file_path(image);
            }
        }
        auto started = std::chrono::steady_clock::now();
        int threads = int(std::max(1u, std::thread::hardware_concurrency()));
        std::string error;
        image_tags_.resize(options_.facts ? sources.size() : 0);
        bool ok = bvi_decode_images(sources, sandbox_, options_.max_image_side, threads,
                                    images_.data(), error, options_.facts ? image_tags_.data() : nullptr);
        report_.image_decode_ms = elapsed_ms(started);
        report_.image_threads = std::min<int>(threads, int(sources.size()));
        if (!ok) {
            return bvi_fail(BV_ERROR_INVALID_FILE, "%s", error.c_str());
        }
        for (const bvi_image &image : images_) {
            report_.images.loaded++;
            if (image.pixels) {
                report_.images.loaded_bytes += uint64_t(image.width) * uint64_t(image.height) * uint64_t(image.channels);
            }
        }
        return BV_SUCCESS;
    }

    bool locate_view(int view_index, const unsigned char *&bytes, size_t &size) const
    {
        if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size()) {
            return false;
        }
        const tinygltf::BufferView &view = model_.bufferViews[size_t(view_index)];
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) {
            return false;
        }
        const std::vector<unsigned char> &data = model_.buffers[size_t(view.buffer)].data;
        size_t end = 0;
        if (__builtin_add_overflow(view.byteOffset, view.byteLength, &end) || end > data.size()) {
            return false;
        }
        bytes = data.data() + view.byteOffset;
        size = view.byteLength;
        return true;
    }

    // An image file's path: an absolute one is taken as it is, for the sandbox to judge (as for
    // buffers).
    std::string image_file_path(const tinygltf::Image &image) const
    {
        std::string path = percent_decode(image.uri);
        return path.compare(0, 1, "/") == 0 ? path : sandbox_.root + "/" + path;
    }

    // URIs are percent-encoded (RFC 3986); "Box With Spaces" has "%20" in its file names.
    static std::string percent_decode(const std::string &uri)
    {
        std::string out;
        for (size_t i = 0; i < uri.size(); i++) {
            if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) &&
                std::isxdigit(uint8_t(uri[i + 2]))) {
                out.push_back(char(std::strtol(uri.substr(i + 1, 2).c_str(), nullptr, 16)));
                i += 2;
            } else {
                out.push_back(uri[i]);
            }
        }
        return out;
    }

    // ---- what was skipped ----------------------------------------------------------------------

    void count_skipped()
    {
        for (bool reached : node_reached_) {
            (reached ? report_.nodes.loaded : report_.nodes.skipped)++;
        }
        for (size_t m = 0; m < model_.meshes.size(); m++) {
            if (!mesh_converted_[m]) {
                report_.primitives.skipped += uint32_t(model_.meshes[m].primitives.size());
            }
        }
        for (size_t a = 0; a < model_.accessors.size(); a++) {
            bv_load_counts &counts = report_.accessors;
            uint64_t bytes = bvi_accessor_stored_bytes(model_, int(a));
            if (accessor_used_[a]) {
                counts.loaded++;
                counts.loaded_bytes += bytes;
            } else {
                counts.skipped++;
                counts.skipped_bytes += bytes;
            }
        }
        for (size_t i = 0; i < model_.images.size(); i++) {
            if (image_map_[i] >= 0) {
                continue;
            }
            report_.images.skipped++;
            report_.images.skipped_bytes += encoded_size(model_.images[i]);
        }
    }

    // An image's encoded size as the file gives it, without reading it: a bufferView's length (the
    // precheck has put it inside its buffer; its bytes may never have been read, see
    // gltf_ranges.h), a data: URI's bytes, or an image file's size under the decoder's rules.
    uint64_t encoded_size(const tinygltf::Image &image) const
    {
        if (image.bufferView >= 0 && size_t(image.bufferView) < model_.bufferViews.size()) {
            return model_.bufferViews[size_t(image.bufferView)].byteLength;
        }
        if (image.as_is || image.bufferView >= 0) {
            return image.image.size();
        }
        return bvi_sandbox_file_size(sandbox_, image_file_path(image));
    }

    void collect_facts(bvi_gltf_facts &facts) const
    {
        std::vector<uint64_t> image_bytes;
        for (const tinygltf::Image &image : model_.images) {
            image_bytes.push_back(encoded_size(image));
        }
        bvi_reach reach;
        reach.binary = binary_;
        reach.scene = drawn_scene_;
        reach.nodes = &node_reached_;
        reach.meshes = &mesh_converted_;
        reach.textures = &texture_reached_;
        reach.material_map = &material_map_;
        reach.image_map = &image_map_;
        reach.primitive_sources = &primitive_sources_;
        reach.image_tags = &image_tags_;
        reach.image_bytes = &image_bytes;
        reach.supported = supported;
        bvi_collect_facts(model_, reach, facts);
    }

    bv_result hand_over(bvi_scene_data &out)
    {
        out = bvi_scene_data{};
        out.primitives = bvi_copy_to_c(primitives_);
        out.materials = bvi_copy_to_c(materials_);
        out.images = bvi_copy_to_c(images_);
        out.draws = bvi_copy_to_c(draws_);
        out.cameras = bvi_copy_to_c(cameras_);
        out.lights = bvi_copy_to_c(lights_);
        if ((!primitives_.empty() && !out.primitives) || (!materials_.empty() && !out.materials) ||
            (!images_.empty() && !out.images) || (!draws_.empty() && !out.draws) ||
            (!cameras_.empty() && !out.cameras) || (!lights_.empty() && !out.lights)) {
            std::free(out.primitives);
            std::free(out.materials);
            std::free(out.images);
            std::free(out.draws);
            std::free(out.cameras);
            std::free(out.lights);
            out = bvi_scene_data{};
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", file_.c_str());
        }
        out.primitive_count = uint32_t(primitives_.size());
        out.material_count = uint32_t(materials_.size());
        out.image_count = uint32_t(images_.size());
        out.draw_count = uint32_t(draws_.size());
        out.camera_count = uint32_t(cameras_.size());
        out.light_count = uint32_t(lights_.size());
        out.nodes = animation_.nodes;
        out.node_count = animation_.node_count;
        out.skins = animation_.skins;
        out.skin_count = animation_.skin_count;
        out.animations = animation_.animations;
        out.animation_count = animation_.animation_count;
        animation_ = bvi_scene_data{};
        primitives_.clear(); // owned by `out` now
        images_.clear();
        return BV_SUCCESS;
    }

    const bvi_load_options &options_;
    bv_load_report &report_;
    std::string file_;
    bvi_sandbox sandbox_;
    std::string real_path_; // the file's, as read
    uint64_t file_size_ = 0;
    logged_fs fs_log_;
    bvi_buffer_plan buffer_plan_;
    std::vector<json_buffer> json_buffers_;
    std::vector<bvi_draco_primitive> draco_;
    tinygltf::Model model_;
    int variant_ = -1; // KHR_materials_variants: the chosen variant, -1: default materials
    std::vector<int> parent_;
    std::vector<bool> node_reached_, mesh_converted_, accessor_used_, texture_reached_;
    std::vector<bvi_primitive_source> primitive_sources_;
    std::vector<bvi_image_tags> image_tags_; // per scene image, with options_.facts
    bool binary_ = false;
    int drawn_scene_ = 0;
    std::vector<std::vector<uint32_t>> mesh_primitives_;
    std::vector<int> material_map_, image_map_, image_sources_;
    std::vector<bvi_primitive> primitives_;
    std::vector<bvi_material> materials_;
    std::vector<bvi_image> images_;
    std::vector<bvi_draw> draws_;
    std::vector<bvi_camera> cameras_;
    std::vector<bvi_light> lights_;
    bvi_scene_data animation_{}; // its nodes, skins and animations only, until handed over
};

} // namespace

extern "C" bv_result bvi_glue_load_gltf(const bvi_load_options *options, bvi_scene_data *out,
                                        bv_load_report *report)
{
    *report = bv_load_report{};
    try {
        loader load(*options, *report);
        return load.run(*out);
    } catch (const std::bad_alloc &) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", options->path);
    } catch (const std::exception &error) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: %s", options->path, error.what());
    }
}
