// Only the parts of the buffers that the drawn scene needs (see gltf_ranges.h).
#include "gltf_ranges.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace {

using json = nlohmann::json;

// A buffer is cut down only when that saves real time: over 1 MiB and over a quarter of it
// unneeded. Below that, the extra work (a rewritten JSON, several reads) is not worth it.
const uint64_t min_unneeded_bytes = 1u << 20;
// Needed ranges closer than this are read as one: a read call costs more than a few KiB copied.
const uint64_t merge_gap = 4096;
// Ranges keep their offsets modulo this in the compacted buffer, so that every alignment in the
// file (glTF 3.6.2.4: accessors aligned to their component size) holds there too.
const uint64_t keep_alignment = 16;
// The file name that tinygltf is given for a compacted buffer: no buffer of the file may name one
// so (checked), so that the read callback can tell the compacted buffers.
const std::string marker_stem = "bumpview-compacted-buffer-";

// Whether the file name that ends `path` is `name` (with `prefix`: starts with it).
bool names(const std::string &path, const std::string &name, bool prefix = false)
{
    size_t slash = path.rfind('/');
    std::string last = slash == std::string::npos ? path : path.substr(slash + 1);
    return prefix ? last.compare(0, name.size(), name) == 0 : last == name;
}

const json &top(const json &doc, const char *name)
{
    static const json none = json::array();
    auto it = doc.find(name);
    return it != doc.end() && it->is_array() ? *it : none;
}

// The bufferViews that the loader may read for the drawn scene: of the accessors of its
// primitives (attributes, indices, sparse indices and values), of its Draco data and of the
// images of its materials' textures. A superset of what gltf_load.cpp reads (every attribute,
// and points and lines too, which it skips), found without trusting any index: the walk fails
// on one that does not exist, and then nothing is compacted.
class reached_views {
public:
    explicit reached_views(const json &doc)
        : doc_(doc), nodes_(top(doc, "nodes")), meshes_(top(doc, "meshes")),
          accessors_(top(doc, "accessors")), views_(top(doc, "bufferViews")),
          materials_(top(doc, "materials")), textures_(top(doc, "textures")), images_(top(doc, "images")),
          view_(views_.size(), false)
    {
    }

    // false when a reference on the way does not exist (the loader will say so).
    bool walk(int scene_choice)
    {
        const json &scenes = top(doc_, "scenes");
        auto given = doc_.find("scene");
        uint64_t scene = scene_choice >= 0 ? uint64_t(scene_choice)
                         : given != doc_.end() && given->is_number_unsigned() ? given->get<uint64_t>()
                                                                                : 0;
        if (scene >= scenes.size()) {
            return false;
        }
        std::vector<bool> node_seen(nodes_.size(), false), mesh_seen(meshes_.size(), false);
        std::vector<size_t> stack;
        for_each_index(scenes[scene], "nodes", nodes_, [&](size_t n) { stack.push_back(n); });
        while (!stack.empty() && !failed_) {
            size_t n = stack.back();
            stack.pop_back();
            if (node_seen[n]) { // a cycle or two parents: the loader's error; here only the end matters
                continue;
            }
            node_seen[n] = true;
            const json &node = nodes_[n];
            size_t mesh = 0;
            if (index(node, "mesh", meshes_, mesh) && !mesh_seen[mesh]) {
                mesh_seen[mesh] = true;
                visit_mesh(meshes_[mesh]);
            }
            for_each_index(node, "children", nodes_, [&](size_t child) { stack.push_back(child); });
        }
        visit_animation_data();
        return !failed_;
    }

    const std::vector<bool> &views() const { return view_; }

private:
    const json &doc_, &nodes_, &meshes_, &accessors_, &views_, &materials_, &textures_, &images_;
    std::vector<bool> view_;
    bool failed_ = false;

    // The index under `key`: false when absent; marks the walk failed when it is not an index of
    // `target`.
    bool index(const json &object, const char *key, const json &target, size_t &out)
    {
        auto it = object.find(key);
        if (it == object.end()) {
            return false;
        }
        return index_value(*it, target, out);
    }

    bool index_value(const json &value, const json &target, size_t &out)
    {
        if (!value.is_number_unsigned() || value.get<uint64_t>() >= target.size()) {
            failed_ = true;
            return false;
        }
        out = size_t(value.get<uint64_t>());
        return true;
    }

    template <typename F> void for_each_index(const json &object, const char *key, const json &target, F f)
    {
        auto it = object.find(key);
        for (size_t i = 0, n = 0; it != object.end() && it->is_array() && i < it->size(); i++) {
            if (index_value((*it)[i], target, n)) {
                f(n);
            }
        }
    }

    const json *member(const json &object, const char *key) const
    {
        auto it = object.find(key);
        return it != object.end() && it->is_object() ? &*it : nullptr;
    }

    void view(const json &object)
    {
        size_t v = 0;
        if (index(object, "bufferView", views_, v)) {
            view_[v] = true;
        }
    }

    void accessor(size_t a)
    {
        const json &accessor = accessors_[a];
        view(accessor);
        if (const json *sparse = member(accessor, "sparse")) {
            for (const char *part : {"indices", "values"}) {
                if (const json *p = member(*sparse, part)) {
                    view(*p);
                }
            }
        }
    }

    void visit_mesh(const json &mesh)
    {
        auto primitives = mesh.find("primitives");
        for (size_t p = 0; primitives != mesh.end() && p < primitives->size(); p++) {
            const json &primitive = (*primitives)[p];
            size_t a = 0, m = 0;
            if (const json *attributes = member(primitive, "attributes")) {
                for (const json &value : *attributes) {
                    if (index_value(value, accessors_, a)) {
                        accessor(a);
                    }
                }
            }
            if (index(primitive, "indices", accessors_, a)) {
                accessor(a);
            }
            auto targets = primitive.find("targets");
            for (size_t t = 0; targets != primitive.end() && targets->is_array() && t < targets->size(); t++) {
                for (const json &value : (*targets)[t]) {
                    if (index_value(value, accessors_, a)) {
                        accessor(a);
                    }
                }
            }
            if (index(primitive, "material", materials_, m)) {
                visit_material(materials_[m]);
            }
            if (const json *extensions = member(primitive, "extensions")) {
                if (const json *draco = member(*extensions, "KHR_draco_mesh_compression")) {
                    view(*draco);
                }
            }
        }
    }

    // Skins and animations are read whole (gltf_animation.cpp): their accessors are small.
    void visit_animation_data()
    {
        size_t a = 0;
        for (const json &skin : top(doc_, "skins")) {
            if (index(skin, "inverseBindMatrices", accessors_, a)) {
                accessor(a);
            }
        }
        for (const json &animation : top(doc_, "animations")) {
            auto samplers = animation.find("samplers");
            for (size_t s = 0; samplers != animation.end() && samplers->is_array() && s < samplers->size(); s++) {
                for (const char *key : {"input", "output"}) {
                    if (index((*samplers)[s], key, accessors_, a)) {
                        accessor(a);
                    }
                }
            }
        }
    }

    void texture(const json *info)
    {
        size_t t = 0, i = 0;
        if (info && index(*info, "index", textures_, t) && index(textures_[t], "source", images_, i)) {
            view(images_[i]);
        }
    }

    void visit_material(const json &material)
    {
        if (const json *pbr = member(material, "pbrMetallicRoughness")) {
            texture(member(*pbr, "baseColorTexture"));
            texture(member(*pbr, "metallicRoughnessTexture"));
        }
        for (const char *key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) {
            texture(member(material, key));
        }
    }
};

struct range {
    uint64_t from, length, to; // in the file's buffer, its length, in the compacted buffer
};

// Whether a buffer of `length` bytes is better cut down to the `needed` views; if so, `ranges` are
// their merged ranges, and where each goes in the compacted buffer of `compacted_size` bytes.
bool plan_ranges(const json &views, const std::vector<size_t> &needed, uint64_t length,
                 std::vector<range> &ranges, uint64_t &compacted_size)
{
    std::vector<range> found;
    for (size_t v : needed) {
        uint64_t offset = views[v].value("byteOffset", uint64_t(0));
        uint64_t size = views[v]["byteLength"].get<uint64_t>();
        if (offset > length || size > length - offset) {
            return false; // the loader reports it, against this buffer's real length
        }
        found.push_back({offset, size, 0});
    }
    std::sort(found.begin(), found.end(), [](const range &a, const range &b) { return a.from < b.from; });
    ranges.clear();
    for (const range &r : found) {
        if (!ranges.empty() && r.from <= ranges.back().from + ranges.back().length + merge_gap) {
            range &last = ranges.back();
            last.length = std::max(last.length, r.from + r.length - last.from);
        } else {
            ranges.push_back(r);
        }
    }
    uint64_t kept = 0, cursor = 0;
    for (range &r : ranges) {
        kept += r.length;
        r.to = cursor + (r.from - cursor) % keep_alignment;
        cursor = r.to + r.length;
    }
    compacted_size = std::max<uint64_t>(4, (cursor + 3) / 4 * 4); // never 0, even when nothing is needed
    return length - kept > min_unneeded_bytes && length - kept > length / 4;
}

// Only `ranges` of the buffer, read from the file `path` of `file_size` bytes where the buffer
// starts at `at`; false (nothing changed) when it cannot be.
bool read_compacted(const bvi_sandbox &sandbox, const std::string &path, uint64_t file_size, uint64_t at,
                    const std::vector<range> &ranges, uint64_t compacted_size, std::vector<unsigned char> &out)
{
    std::vector<bvi_file_part> parts;
    for (const range &r : ranges) {
        parts.push_back({at + r.from, r.length, r.to});
    }
    out.assign(size_t(compacted_size), 0);
    std::string error; // the whole read will say it again, as it always has
    return bvi_sandbox_read_parts(sandbox, path, file_size, parts, out, error);
}

// The needed views of a compacted buffer at their new offsets; the others at its first byte.
void rewrite_views(json &views, const std::vector<size_t> &on_buffer, const std::vector<bool> &needed,
                   const std::vector<range> &ranges, bvi_buffer_plan &plan)
{
    for (size_t v : on_buffer) {
        json &view = views[v];
        uint64_t offset = view.value("byteOffset", uint64_t(0));
        if (!needed[v]) {
            plan.unreached_views.push_back({v, view["byteLength"].get<uint64_t>()});
            view["byteOffset"] = 0;
            view["byteLength"] = 1;
            continue;
        }
        auto in = std::upper_bound(ranges.begin(), ranges.end(), offset,
                                   [](uint64_t at, const range &r) { return at < r.from; }) - 1;
        view["byteOffset"] = in->to + (offset - in->from);
    }
}

} // namespace

// Which views lie on each buffer, and which of them the drawn scene needs.
struct buffer_views {
    const std::vector<std::vector<size_t>> &on_buffer, &needed_on;
    const std::vector<bool> &needed;
};

// Buffer b cut down to the ranges the drawn scene's views need, read now, its views rewritten
// to point into the cut; false (and nothing changed) where it stays as it is.
static bool compact_buffer(json &doc, size_t b, const buffer_views &where, const bvi_glb_bin *bin,
                           size_t bin_buffers, const bvi_sandbox &sandbox, bvi_buffer_plan &plan)
{
    const json &views = top(doc, "bufferViews");
    json &buffer = doc["buffers"][b];
    auto uri = buffer.find("uri");
    bool bin_chunk = uri == buffer.end();
    bool data_uri = !bin_chunk && uri->get_ref<const std::string &>().compare(0, 5, "data:") == 0;
    if (bin_chunk ? !bin || bin_buffers != 1 : data_uri) {
        return false; // a data: URI is in memory already; BIN chunks shared by buffers are rare
    }
    uint64_t length = buffer["byteLength"].get<uint64_t>(), compacted_size = 0;
    std::vector<range> ranges;
    if (!plan_ranges(views, where.needed_on[b], length, ranges, compacted_size)) {
        return false;
    }
    bvi_buffer_plan::compacted record{b, bin_chunk ? "" : uri->get<std::string>(), marker_stem + std::to_string(b), {}};
    bool got = bin_chunk ? read_compacted(sandbox, bin->path, bin->file_size, bin->at, ranges, compacted_size, record.data)
                          : read_compacted(sandbox, bvi_sandbox_buffer_path(sandbox, record.uri), length, 0, ranges,
                                           compacted_size, record.data);
    if (!got) {
        return false;
    }
    plan.bin_chunk_read |= bin_chunk;
    buffer["uri"] = record.marker;
    buffer["byteLength"] = compacted_size;
    if (!where.on_buffer[b].empty()) { // (a file without bufferViews must not get a null one)
        rewrite_views(doc["bufferViews"], where.on_buffer[b], where.needed, ranges, plan);
    }
    uint64_t read = 0;
    for (const range &r : ranges) {
        read += r.length;
    }
    plan.counts.loaded_bytes -= length - read;
    plan.counts.skipped_bytes += length - read;
    if (read == 0) {
        plan.counts.loaded--;
        plan.counts.skipped++;
    }
    plan.buffers.push_back(std::move(record));
    return true;
}

bool bvi_plan_buffers(json &doc, int scene, const bvi_glb_bin *bin, const bvi_sandbox &sandbox,
                      bvi_buffer_plan &plan)
{
    plan = bvi_buffer_plan{};
    const json &buffers = top(doc, "buffers");
    for (const json &buffer : buffers) {
        plan.counts.loaded++;
        plan.counts.loaded_bytes += buffer["byteLength"].get<uint64_t>();
    }
    reached_views reach(doc);
    if (buffers.empty() || !reach.walk(scene)) {
        return false;
    }
    const std::vector<bool> &needed = reach.views();
    const json &views = top(doc, "bufferViews");
    std::vector<std::vector<size_t>> on_buffer(buffers.size()), needed_on(buffers.size());
    size_t bin_buffers = 0;
    for (const json &buffer : buffers) {
        auto uri = buffer.find("uri");
        bin_buffers += uri == buffer.end();
        const std::string *text = uri == buffer.end() ? nullptr : &uri->get_ref<const std::string &>();
        if (text && text->compare(0, 5, "data:") != 0 &&
            names(bvi_sandbox_buffer_path(sandbox, *text), marker_stem, true)) {
            return false;
        }
    }
    for (size_t v = 0; v < views.size(); v++) {
        uint64_t b = views[v]["buffer"].get<uint64_t>();
        if (b >= buffers.size()) {
            if (needed[v]) {
                return false; // the loader reports it
            }
            continue;
        }
        on_buffer[b].push_back(v);
        if (needed[v]) {
            needed_on[b].push_back(v);
        }
    }
    bool changed = false;
    buffer_views where{on_buffer, needed_on, needed};
    for (size_t b = 0; b < buffers.size(); b++) {
        changed |= compact_buffer(doc, b, where, bin, bin_buffers, sandbox, plan);
    }
    return changed;
}

bool bvi_serve_compacted(bvi_buffer_plan &plan, const std::string &path, std::vector<unsigned char> &out)
{
    for (bvi_buffer_plan::compacted &buffer : plan.buffers) {
        if (!buffer.marker.empty() && names(path, buffer.marker)) {
            out.swap(buffer.data);
            return true;
        }
    }
    return false;
}

void bvi_restore_buffers(const bvi_buffer_plan &plan, tinygltf::Model &model)
{
    for (const bvi_buffer_plan::compacted &buffer : plan.buffers) {
        if (buffer.buffer < model.buffers.size()) {
            model.buffers[buffer.buffer].uri = buffer.uri;
        }
    }
    for (const auto &[index, length] : plan.unreached_views) {
        tinygltf::BufferView &view = model.bufferViews[index];
        view.byteOffset = model.buffers[size_t(view.buffer)].data.size();
        view.byteLength = size_t(length);
    }
}
