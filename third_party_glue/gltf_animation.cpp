// Skins, morph targets and animations out of tinygltf's model into the plain C scene. Every index
// is checked before it is followed and every count against what it must match (glTF 3.7.2.2,
// 3.8, 3.11), so that pose/ can trust what it is given.
#include "gltf_animation.h"
#include "gltf_accessor.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace {

std::string str(size_t n) { return std::to_string(n); }

template <typename T> T *c_array(size_t count)
{
    return count ? static_cast<T *>(std::calloc(count, sizeof(T))) : nullptr;
}

template <typename T> bool copy_out(const std::vector<T> &values, T *&out)
{
    out = c_array<T>(values.size());
    if (!values.empty() && !out) {
        throw std::bad_alloc();
    }
    if (out) {
        std::memcpy(out, values.data(), values.size() * sizeof(T));
    }
    return true;
}

// An accessor as floats, `components` per element, marked as read.
bool read_floats(bvi_animation_reader &reader, int accessor, int components, const std::string &where,
                 std::vector<float> &out, bvi_problem &found)
{
    int have = 0;
    std::string error;
    if (!bvi_read_float_accessor(reader.model, accessor, components, 0, reader.max_bytes, out, have, error)) {
        return found.set(where, error);
    }
    reader.accessor_used[size_t(accessor)] = true;
    return true;
}

bool attribute_index(const tinygltf::Primitive &source, const std::string &name, int &out)
{
    auto it = source.attributes.find(name);
    out = it == source.attributes.end() ? -1 : it->second;
    return out >= 0;
}

// glTF 3.7.3.3: JOINTS_n are unsigned bytes or shorts; WEIGHTS_n floats or normalized ones.
bool check_influence_types(const tinygltf::Model &model, int joints, int weights, const std::string &where,
                           const std::string &set, bvi_problem &found)
{
    const tinygltf::Accessor &j = model.accessors[size_t(joints)];
    const tinygltf::Accessor &w = model.accessors[size_t(weights)];
    if (j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        return found.set(where + ".attributes.JOINTS_" + set, "joints must be unsigned bytes or shorts");
    }
    if (w.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !w.normalized) {
        return found.set(where + ".attributes.WEIGHTS_" + set, "weights must be floats or normalized integers");
    }
    return true;
}

// One JOINTS_n / WEIGHTS_n pair into influence slots [4 * set, 4 * set + 4) of `out`.
bool read_influence_set(bvi_animation_reader &reader, const tinygltf::Primitive &source, const std::string &where,
                        size_t set, bvi_primitive &out, bvi_problem &found)
{
    int joints = -1, weights = -1;
    std::string n = str(set);
    if (!attribute_index(source, "JOINTS_" + n, joints) || !attribute_index(source, "WEIGHTS_" + n, weights)) {
        return found.set(where + ".attributes", "JOINTS_" + n + " and WEIGHTS_" + n + " must come together");
    }
    if (size_t(joints) >= reader.model.accessors.size() || size_t(weights) >= reader.model.accessors.size()) {
        return found.set(where + ".attributes", "the accessor of JOINTS_" + n + " or WEIGHTS_" + n + " does not exist");
    }
    if (!check_influence_types(reader.model, joints, weights, where, n, found)) {
        return false;
    }
    std::vector<float> j, w;
    if (!read_floats(reader, joints, 4, where + ".attributes.JOINTS_" + n, j, found) ||
        !read_floats(reader, weights, 4, where + ".attributes.WEIGHTS_" + n, w, found)) {
        return false;
    }
    size_t count = out.vertex_count;
    if (j.size() != 4 * count || w.size() != 4 * count) {
        return found.set(where + ".attributes", "JOINTS_" + n + " and WEIGHTS_" + n + " must have " + str(count) +
                                                    " elements, as POSITION has");
    }
    uint32_t stride = out.influence_count;
    for (size_t v = 0; v < count; v++) {
        for (size_t k = 0; k < 4; k++) {
            out.joints[v * stride + 4 * set + k] = uint16_t(j[4 * v + k]);
            out.weights[v * stride + 4 * set + k] = w[4 * v + k];
        }
    }
    return true;
}

// glTF 3.7.3.3: the weights of a vertex sum to one; ones that do not are normalized here (with a
// warning), and a vertex of no weight at all follows its first joint.
void normalize_weights(bvi_animation_reader &reader, const std::string &where, bvi_primitive &out)
{
    size_t off = 0, zero = 0;
    uint32_t stride = out.influence_count;
    for (uint32_t v = 0; v < out.vertex_count; v++) {
        float *w = &out.weights[size_t(v) * stride];
        double sum = 0.0;
        for (uint32_t k = 0; k < stride; k++) {
            sum += w[k];
        }
        if (sum <= 0.0) {
            w[0] = 1.0f;
            zero++;
            continue;
        }
        if (std::fabs(sum - 1.0) > 2e-3) { // past normalized-byte quantization, which files may show
            off++;
        }
        for (uint32_t k = 0; k < stride; k++) {
            w[k] = float(w[k] / sum);
        }
    }
    out.weights_normalized = uint32_t(off + zero);
    if (off || zero) {
        reader.warn(where + ": the skin weights of " + str(off + zero) + " of " + str(out.vertex_count) +
                    " vertices do not sum to one (" + str(zero) + " are all zero); normalized");
    }
}

bool read_influences(bvi_animation_reader &reader, const tinygltf::Primitive &source, const std::string &where,
                     bvi_primitive &out, bvi_problem &found)
{
    size_t sets = 0;
    int unused = -1;
    while (attribute_index(source, "JOINTS_" + str(sets), unused) || attribute_index(source, "WEIGHTS_" + str(sets), unused)) {
        sets++;
        if (sets > BVI_MAX_INFLUENCE_SETS) {
            return found.set(where + ".attributes", "more than " + str(BVI_MAX_INFLUENCE_SETS) + " JOINTS_n sets");
        }
    }
    if (sets == 0) {
        return true;
    }
    out.influence_count = uint32_t(4 * sets);
    out.joints = c_array<uint16_t>(size_t(out.vertex_count) * out.influence_count);
    out.weights = c_array<float>(size_t(out.vertex_count) * out.influence_count);
    if (out.vertex_count && (!out.joints || !out.weights)) {
        throw std::bad_alloc();
    }
    for (size_t set = 0; set < sets; set++) {
        if (!read_influence_set(reader, source, where, set, out, found)) {
            return false;
        }
    }
    normalize_weights(reader, where, out);
    return true;
}

bool read_target(bvi_animation_reader &reader, const std::map<std::string, int> &target, const std::string &where,
                 uint32_t vertex_count, bvi_morph_target &out, bvi_problem &found)
{
    struct { const char *name; float **array; } parts[] = {
        {"POSITION", &out.positions}, {"NORMAL", &out.normals}, {"TANGENT", &out.tangents}};
    for (const auto &part : parts) {
        auto it = target.find(part.name);
        if (it == target.end()) {
            continue;
        }
        std::string at = where + "." + part.name;
        std::vector<float> values;
        if (!read_floats(reader, it->second, 3, at, values, found)) {
            return false;
        }
        if (values.size() != 3 * size_t(vertex_count)) {
            return found.set(at, str(values.size() / 3) + " elements where POSITION has " + str(vertex_count));
        }
        copy_out(values, *part.array);
    }
    return true;
}

bool read_targets(bvi_animation_reader &reader, const tinygltf::Primitive &source, const std::string &where,
                  bvi_primitive &out, bvi_problem &found)
{
    if (source.targets.empty()) {
        return true;
    }
    if (source.targets.size() > BVI_MAX_MORPH_TARGETS) {
        return found.set(where + ".targets", str(source.targets.size()) + " morph targets, more than " +
                                                 str(BVI_MAX_MORPH_TARGETS));
    }
    out.targets = c_array<bvi_morph_target>(source.targets.size());
    if (!out.targets) {
        throw std::bad_alloc();
    }
    out.target_count = uint32_t(source.targets.size());
    for (size_t t = 0; t < source.targets.size(); t++) {
        if (!read_target(reader, source.targets[t], where + ".targets[" + str(t) + "]", out.vertex_count,
                         out.targets[t], found)) {
            return false;
        }
    }
    return true;
}

} // namespace

bool bvi_read_primitive_deform(bvi_animation_reader &reader, const tinygltf::Primitive &source,
                               const std::string &where, bvi_primitive &out, bvi_problem &found)
{
    return read_influences(reader, source, where, out, found) && read_targets(reader, source, where, out, found);
}

namespace {

// The morph target count of a file mesh, the same for all its primitives (glTF 3.7.2.2).
bool mesh_target_count(const tinygltf::Model &model, size_t mesh, size_t &out, bvi_problem &found)
{
    const tinygltf::Mesh &m = model.meshes[mesh];
    out = m.primitives.empty() ? 0 : m.primitives[0].targets.size();
    for (size_t p = 1; p < m.primitives.size(); p++) {
        if (m.primitives[p].targets.size() != out) {
            return found.set("meshes[" + str(mesh) + "].primitives[" + str(p) + "].targets",
                             str(m.primitives[p].targets.size()) + " morph targets where primitives[0] has " + str(out));
        }
    }
    if (!m.weights.empty() && m.weights.size() != out) {
        return found.set("meshes[" + str(mesh) + "].weights", str(m.weights.size()) + " weights for " + str(out) +
                                                               " morph targets");
    }
    return true;
}

// node.weights, else mesh.weights, else zeros (glTF 3.7.2.2).
bool node_weights(const tinygltf::Model &model, size_t n, bvi_node &out, bvi_problem &found)
{
    const tinygltf::Node &node = model.nodes[n];
    size_t count = 0;
    if (out.mesh < 0) {
        return true;
    }
    if (!mesh_target_count(model, size_t(out.mesh), count, found)) {
        return false;
    }
    if (!node.weights.empty() && node.weights.size() != count) {
        return found.set("nodes[" + str(n) + "].weights", str(node.weights.size()) + " weights for the " + str(count) +
                                                           " morph targets of mesh " + str(out.mesh));
    }
    const std::vector<double> &given = !node.weights.empty() ? node.weights : model.meshes[size_t(out.mesh)].weights;
    out.weight_count = uint32_t(count);
    out.weights = c_array<float>(count);
    if (count && !out.weights) {
        throw std::bad_alloc();
    }
    for (size_t i = 0; i < given.size(); i++) {
        out.weights[i] = float(given[i]);
    }
    return true;
}

bool read_node(const tinygltf::Model &model, size_t n, const std::vector<bool> &reached, bvi_node &out,
               bvi_problem &found)
{
    const tinygltf::Node &node = model.nodes[n];
    std::string where = "nodes[" + str(n) + "]";
    out.reached = reached[n];
    out.mesh = node.mesh;
    out.skin = node.skin;
    if (node.mesh >= 0 && size_t(node.mesh) >= model.meshes.size()) {
        return found.set(where + ".mesh", "mesh " + str(size_t(node.mesh)) + " does not exist");
    }
    if (node.skin >= 0 && size_t(node.skin) >= model.skins.size()) {
        return found.set(where + ".skin", "skin " + str(size_t(node.skin)) + " does not exist");
    }
    out.has_matrix = node.matrix.size() == 16;
    for (size_t i = 0; i < 16; i++) {
        out.matrix[i] = out.has_matrix ? float(node.matrix[i]) : (i % 5 == 0 ? 1.0f : 0.0f);
    }
    out.rotation[3] = 1.0f;
    out.scale[0] = out.scale[1] = out.scale[2] = 1.0f;
    for (size_t i = 0; i < 3 && node.translation.size() == 3; i++) out.translation[i] = float(node.translation[i]);
    for (size_t i = 0; i < 4 && node.rotation.size() == 4; i++) out.rotation[i] = float(node.rotation[i]);
    for (size_t i = 0; i < 3 && node.scale.size() == 3; i++) out.scale[i] = float(node.scale[i]);
    return node_weights(model, n, out, found);
}

bool read_nodes(const tinygltf::Model &model, const std::vector<bool> &reached, bvi_scene_data &out, bvi_problem &found)
{
    out.node_count = uint32_t(model.nodes.size());
    out.nodes = c_array<bvi_node>(model.nodes.size());
    if (out.node_count && !out.nodes) {
        throw std::bad_alloc();
    }
    for (size_t n = 0; n < model.nodes.size(); n++) {
        out.nodes[n].parent = -1;
    }
    for (size_t n = 0; n < model.nodes.size(); n++) { // the loader has checked the graph: one parent each
        for (int child : model.nodes[n].children) {
            out.nodes[size_t(child)].parent = int(n);
        }
        if (!read_node(model, n, reached, out.nodes[n], found)) {
            return false;
        }
    }
    return true;
}

bool read_skin(bvi_animation_reader &reader, size_t s, bvi_skin &out, bvi_problem &found)
{
    const tinygltf::Skin &skin = reader.model.skins[s];
    std::string where = "skins[" + str(s) + "]";
    if (skin.joints.empty() || skin.joints.size() > BVI_MAX_JOINTS) {
        return found.set(where + ".joints", str(skin.joints.size()) + " joints (1 to " + str(BVI_MAX_JOINTS) + " allowed)");
    }
    out.joint_count = uint32_t(skin.joints.size());
    out.skeleton = skin.skeleton;
    out.joints = c_array<uint32_t>(skin.joints.size());
    out.inverse_bind = c_array<float>(16 * skin.joints.size());
    if (!out.joints || !out.inverse_bind) {
        throw std::bad_alloc();
    }
    for (size_t j = 0; j < skin.joints.size(); j++) {
        if (skin.joints[j] < 0 || size_t(skin.joints[j]) >= reader.model.nodes.size()) {
            return found.set(where + ".joints[" + str(j) + "]", "node " + std::to_string(skin.joints[j]) + " does not exist");
        }
        out.joints[j] = uint32_t(skin.joints[j]);
        for (int i = 0; i < 16; i++) {
            out.inverse_bind[16 * j + size_t(i)] = i % 5 == 0 ? 1.0f : 0.0f;
        }
    }
    if (skin.inverseBindMatrices < 0) {
        return true; // glTF 3.8: identity matrices
    }
    std::vector<float> matrices;
    if (!read_floats(reader, skin.inverseBindMatrices, 16, where + ".inverseBindMatrices", matrices, found)) {
        return false;
    }
    if (matrices.size() < 16 * skin.joints.size()) {
        return found.set(where + ".inverseBindMatrices", str(matrices.size() / 16) + " matrices for " +
                                                             str(skin.joints.size()) + " joints");
    }
    std::memcpy(out.inverse_bind, matrices.data(), 16 * skin.joints.size() * sizeof(float));
    return true;
}

// glTF 3.7.3.3: every joint index of a skinned primitive names a joint of the node's skin.
bool check_joint_indices(const bvi_scene_data &out, size_t n, const std::vector<std::vector<uint32_t>> &mesh_primitives,
                         const bvi_primitive *primitives, bvi_problem &found)
{
    const bvi_node &node = out.nodes[n];
    if (node.skin < 0 || node.mesh < 0 || !node.reached) {
        return true;
    }
    uint32_t joints = out.skins[node.skin].joint_count;
    for (uint32_t p : mesh_primitives[size_t(node.mesh)]) {
        const bvi_primitive &primitive = primitives[p];
        size_t values = size_t(primitive.vertex_count) * primitive.influence_count;
        for (size_t i = 0; i < values; i++) {
            if (primitive.joints[i] >= joints) {
                return found.set("nodes[" + str(n) + "].skin",
                                 "mesh " + str(size_t(node.mesh)) + " has joint index " + str(primitive.joints[i]) +
                                     " at vertex " + str(i / primitive.influence_count) + ", but skin " +
                                     str(size_t(node.skin)) + " has " + str(joints) + " joints");
            }
        }
    }
    return true;
}

bool read_skins(bvi_animation_reader &reader, const std::vector<std::vector<uint32_t>> &mesh_primitives,
                const bvi_primitive *primitives, bvi_scene_data &out, bvi_problem &found)
{
    out.skin_count = uint32_t(reader.model.skins.size());
    out.skins = c_array<bvi_skin>(reader.model.skins.size());
    if (out.skin_count && !out.skins) {
        throw std::bad_alloc();
    }
    for (size_t s = 0; s < reader.model.skins.size(); s++) {
        if (!read_skin(reader, s, out.skins[s], found)) {
            return false;
        }
    }
    for (size_t n = 0; n < out.node_count; n++) {
        if (!check_joint_indices(out, n, mesh_primitives, primitives, found)) {
            return false;
        }
    }
    return true;
}

} // namespace

namespace {

bool parse_path(const std::string &name, bvi_animation_path &out)
{
    static const struct { const char *name; bvi_animation_path path; } paths[] = {
        {"translation", BVI_PATH_TRANSLATION}, {"rotation", BVI_PATH_ROTATION},
        {"scale", BVI_PATH_SCALE}, {"weights", BVI_PATH_WEIGHTS}};
    for (const auto &p : paths) {
        if (name == p.name) {
            out = p.path;
            return true;
        }
    }
    return false;
}

// glTF 3.11: input times are increasing (strictly: a key interval of zero has no tangent scale).
bool read_times(bvi_animation_reader &reader, const tinygltf::AnimationSampler &sampler, const std::string &where,
                bvi_animation_sampler &out, bvi_problem &found)
{
    std::vector<float> times;
    if (sampler.input < 0 || !read_floats(reader, sampler.input, 1, where + ".input", times, found)) {
        return found.what.empty() ? found.set(where + ".input", "no input accessor") : false;
    }
    for (size_t k = 0; k < times.size(); k++) {
        if (!std::isfinite(times[k])) {
            return found.set(where + ".input", "key " + str(k) + " has a time that is not finite");
        }
        if (k > 0 && !(times[k] > times[k - 1])) {
            return found.set(where + ".input", "key " + str(k) + " at " + std::to_string(times[k]) +
                                                   " s is not after key " + str(k - 1) + " at " +
                                                   std::to_string(times[k - 1]) + " s: times must increase");
        }
    }
    out.key_count = uint32_t(times.size());
    return copy_out(times, out.times);
}

bool read_sampler(bvi_animation_reader &reader, const tinygltf::AnimationSampler &sampler, const std::string &where,
                  uint32_t components, bvi_animation_sampler &out, bvi_problem &found)
{
    out.interpolation = sampler.interpolation == "STEP"          ? BVI_INTERPOLATION_STEP
                        : sampler.interpolation == "CUBICSPLINE" ? BVI_INTERPOLATION_CUBICSPLINE
                                                                 : BVI_INTERPOLATION_LINEAR;
    if (!sampler.interpolation.empty() && sampler.interpolation != "LINEAR" && sampler.interpolation != "STEP" &&
        sampler.interpolation != "CUBICSPLINE") {
        return found.set(where + ".interpolation", "unknown interpolation " + bvi_printable(sampler.interpolation));
    }
    if (!read_times(reader, sampler, where, out, found)) {
        return false;
    }
    std::vector<float> values;
    int element = components == 3 || components == 4 ? int(components) : 1;
    if (sampler.output < 0 || !read_floats(reader, sampler.output, element, where + ".output", values, found)) {
        return found.what.empty() ? found.set(where + ".output", "no output accessor") : false;
    }
    size_t per_key = (out.interpolation == BVI_INTERPOLATION_CUBICSPLINE ? 3 : 1) * size_t(components);
    if (out.key_count == 0 || values.size() != per_key * out.key_count) {
        return found.set(where + ".output", str(values.size() / size_t(element)) + " output elements for " +
                                                str(out.key_count) + " keys (" + sampler.interpolation + ", " +
                                                str(components) + " values each): they must be " +
                                                str(per_key * out.key_count / size_t(element)));
    }
    out.components = components;
    return copy_out(values, out.values);
}

// The floats per value a channel's path takes: 3, 4, or the node mesh's morph target count.
bool channel_components(const bvi_scene_data &data, const bvi_animation_channel &channel, const std::string &where,
                        uint32_t &out, bvi_problem &found)
{
    switch (channel.path) {
    case BVI_PATH_ROTATION: out = 4; return true;
    case BVI_PATH_WEIGHTS:
        out = data.nodes[channel.node].weight_count;
        return out > 0 ? true : found.set(where + ".target", "animates the weights of node " + str(channel.node) +
                                                                 ", whose mesh has no morph targets");
    default: out = 3; return true;
    }
}

bool read_channel(bvi_animation_reader &reader, const tinygltf::Animation &animation, size_t c,
                  const std::string &where, bvi_animation &out, std::vector<uint32_t> &sampler_components,
                  bvi_scene_data &data, bvi_problem &found)
{
    const tinygltf::AnimationChannel &channel = animation.channels[c];
    std::string at = where + ".channels[" + str(c) + "]";
    bvi_animation_channel &mine = out.channels[out.channel_count];
    if (channel.target_node < 0) { // KHR_animation_pointer and the like
        reader.warn(at + ": a channel without a target node is not played");
        return true;
    }
    if (size_t(channel.target_node) >= data.node_count) {
        return found.set(at + ".target.node", "node " + std::to_string(channel.target_node) + " does not exist");
    }
    if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size()) {
        return found.set(at + ".sampler", "sampler " + std::to_string(channel.sampler) + " does not exist");
    }
    if (!parse_path(channel.target_path, mine.path)) {
        reader.warn(at + ": target path " + bvi_printable(channel.target_path) + " is not played");
        return true;
    }
    mine.node = uint32_t(channel.target_node);
    mine.sampler = uint32_t(channel.sampler);
    uint32_t components = 0;
    if (!channel_components(data, mine, at, components, found)) {
        return false;
    }
    uint32_t &known = sampler_components[mine.sampler];
    if (known == 0) {
        known = components;
        std::string sampler_where = where + ".samplers[" + str(mine.sampler) + "]";
        if (!read_sampler(reader, animation.samplers[mine.sampler], sampler_where, components,
                          out.samplers[mine.sampler], found)) {
            return false;
        }
    } else if (known != components) {
        return found.set(at + ".sampler", "sampler " + str(mine.sampler) + " drives channels of " + str(known) +
                                              " and " + str(components) + " values");
    }
    out.channel_count++;
    return true;
}

bool read_animation(bvi_animation_reader &reader, size_t a, bvi_animation &out, bvi_scene_data &data, bvi_problem &found)
{
    const tinygltf::Animation &animation = reader.model.animations[a];
    std::string where = "animations[" + str(a) + "]";
    out.name = strdup(bvi_printable(animation.name).c_str());
    out.samplers = c_array<bvi_animation_sampler>(animation.samplers.size());
    out.channels = c_array<bvi_animation_channel>(animation.channels.size());
    if (!out.name || (!animation.samplers.empty() && !out.samplers) || (!animation.channels.empty() && !out.channels)) {
        throw std::bad_alloc();
    }
    out.sampler_count = uint32_t(animation.samplers.size());
    std::vector<uint32_t> components(animation.samplers.size(), 0);
    for (size_t c = 0; c < animation.channels.size(); c++) {
        if (!read_channel(reader, animation, c, where, out, components, data, found)) {
            return false;
        }
    }
    out.start = INFINITY;
    out.end = -INFINITY;
    for (uint32_t s = 0; s < out.sampler_count; s++) {
        const bvi_animation_sampler &sampler = out.samplers[s];
        if (sampler.key_count) {
            out.start = std::fmin(out.start, sampler.times[0]);
            out.end = std::fmax(out.end, sampler.times[sampler.key_count - 1]);
        }
    }
    if (out.start > out.end) {
        out.start = out.end = 0.0f;
    }
    return true;
}

bool read_animations(bvi_animation_reader &reader, bvi_scene_data &out, bvi_problem &found)
{
    out.animations = c_array<bvi_animation>(reader.model.animations.size());
    if (!reader.model.animations.empty() && !out.animations) {
        throw std::bad_alloc();
    }
    for (size_t a = 0; a < reader.model.animations.size(); a++) {
        out.animation_count = uint32_t(a + 1); // freed with the scene data if a later one fails
        if (!read_animation(reader, a, out.animations[a], out, found)) {
            return false;
        }
    }
    return true;
}

} // namespace

bool bvi_read_animation_data(bvi_animation_reader &reader, const std::vector<bool> &reached,
                             const std::vector<std::vector<uint32_t>> &mesh_primitives,
                             const bvi_primitive *primitives, bvi_scene_data &out, bvi_problem &found)
{
    return read_nodes(reader.model, reached, out, found) && read_skins(reader, mesh_primitives, primitives, out, found) &&
           read_animations(reader, out, found);
}
