#include "gltf_accessor.h"
#include "gltf_shared.h"

#include <algorithm>
#include <cstring>

namespace {

int type_components(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

// glTF 3.11: normalized integers map to [0, 1] or [-1, 1]; plain integers keep their value.
float read_component(const unsigned char *p, int type, bool normalized)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        float v = float(int8_t(p[0]));
        return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default: return 0.0f;
    }
}

uint32_t read_index(const unsigned char *p, int type)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    default: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
}

// Where `count` elements of `element_size` bytes start inside buffer view `view_index`, at
// `offset`, and how far apart they are; checks that all of them lie inside the view and the
// view inside its buffer.
bool locate(const tinygltf::Model &model, int view_index, size_t offset, size_t count,
            size_t element_size, bool strided, const unsigned char *&base, size_t &stride,
            std::string &error)
{
    if (view_index < 0 || size_t(view_index) >= model.bufferViews.size()) {
        error = "bufferView " + std::to_string(view_index) + " does not exist";
        return false;
    }
    const tinygltf::BufferView &view = model.bufferViews[size_t(view_index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
        error = "bufferViews[" + std::to_string(view_index) + "].buffer " +
                std::to_string(view.buffer) + " does not exist";
        return false;
    }
    const tinygltf::Buffer &buffer = model.buffers[size_t(view.buffer)];
    size_t view_end = 0;
    if (__builtin_add_overflow(view.byteOffset, view.byteLength, &view_end) ||
        view_end > buffer.data.size()) {
        error = "bufferViews[" + std::to_string(view_index) + "] (offset " +
                std::to_string(view.byteOffset) + ", length " + std::to_string(view.byteLength) +
                ") overruns its buffer of " + std::to_string(buffer.data.size()) + " bytes";
        return false;
    }
    stride = (strided && view.byteStride != 0) ? size_t(view.byteStride) : element_size;
    if (stride < element_size) {
        error = "bufferViews[" + std::to_string(view_index) + "].byteStride " +
                std::to_string(stride) + " is smaller than the element (" +
                std::to_string(element_size) + " bytes)";
        return false;
    }
    std::string elements = std::to_string(count) + " elements of " + std::to_string(element_size) +
                           " bytes every " + std::to_string(stride) + " from offset " +
                           std::to_string(offset);
    size_t span = 0, end = 0;
    if (count > 0 && (__builtin_mul_overflow(count - 1, stride, &span) ||
                      __builtin_add_overflow(span, element_size, &span) ||
                      __builtin_add_overflow(span, offset, &end))) {
        error = elements + " end beyond 2^64 bytes (the count overflows)";
        return false;
    }
    if (count > 0 && end > view.byteLength) {
        error = elements + " overrun bufferViews[" + std::to_string(view_index) + "] of " +
                std::to_string(view.byteLength) + " bytes";
        return false;
    }
    base = buffer.data.data() + view.byteOffset + offset;
    return true;
}

bool apply_sparse(const tinygltf::Model &model, const tinygltf::Accessor &accessor, int components,
                  std::vector<float> &out, std::string &error)
{
    const auto &sparse = accessor.sparse;
    if (sparse.count < 1 || size_t(sparse.count) > accessor.count) {
        error = "sparse.count " + std::to_string(sparse.count) + " is not in 1.." +
                std::to_string(accessor.count);
        return false;
    }
    int index_type = sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        error = "sparse.indices.componentType " + std::to_string(index_type) + " is not unsigned";
        return false;
    }
    size_t count = size_t(sparse.count);
    const unsigned char *indices = nullptr, *values = nullptr;
    size_t index_stride = 0, value_stride = 0;
    size_t value_size = size_t(bvi_component_size(accessor.componentType)) * size_t(components);
    std::string where;
    if (!locate(model, sparse.indices.bufferView, size_t(std::max(0, sparse.indices.byteOffset)),
                count, size_t(bvi_component_size(index_type)), false, indices, index_stride, where)) {
        error = "sparse.indices: " + where;
        return false;
    }
    if (!locate(model, sparse.values.bufferView, size_t(std::max(0, sparse.values.byteOffset)),
                count, value_size, false, values, value_stride, where)) {
        error = "sparse.values: " + where;
        return false;
    }
    int component_bytes = bvi_component_size(accessor.componentType);
    for (size_t i = 0; i < count; i++) {
        uint32_t target = read_index(indices + i * index_stride, index_type);
        if (target >= accessor.count) {
            error = "sparse.indices[" + std::to_string(i) + "] = " + std::to_string(target) +
                    " is not below the accessor's count " + std::to_string(accessor.count);
            return false;
        }
        for (int c = 0; c < components; c++) {
            out[size_t(target) * size_t(components) + size_t(c)] = read_component(
                values + i * value_stride + size_t(c * component_bytes), accessor.componentType,
                accessor.normalized);
        }
    }
    return true;
}

const tinygltf::Accessor *find(const tinygltf::Model &model, int index, std::string &error)
{
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        error = "accessor " + std::to_string(index) + " does not exist";
        return nullptr;
    }
    return &model.accessors[size_t(index)];
}

} // namespace

size_t bvi_accessor_count(const tinygltf::Model &model, int index)
{
    return (index >= 0 && size_t(index) < model.accessors.size()) ? model.accessors[size_t(index)].count : 0;
}

uint64_t bvi_accessor_stored_bytes(const tinygltf::Model &model, int index)
{
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        return 0;
    }
    const tinygltf::Accessor &a = model.accessors[size_t(index)];
    return uint64_t(a.count) * uint64_t(bvi_component_size(a.componentType)) *
           uint64_t(type_components(a.type));
}

bool bvi_read_float_accessor(const tinygltf::Model &model, int index, int components,
                             int alternative_components, uint64_t max_bytes,
                             std::vector<float> &out, int &element_components, std::string &error)
{
    const tinygltf::Accessor *accessor = find(model, index, error);
    if (!accessor) {
        return false;
    }
    int have = type_components(accessor->type);
    if (have != components && (alternative_components == 0 || have != alternative_components)) {
        error = "accessor " + std::to_string(index) + " has " + std::to_string(have) +
                " components per element, expected " + std::to_string(components);
        return false;
    }
    int size = bvi_component_size(accessor->componentType);
    if (size == 0) {
        error = "accessor " + std::to_string(index) + " has an invalid componentType " +
                std::to_string(accessor->componentType);
        return false;
    }
    // The range in the buffer first, then the size limit, both before anything is allocated;
    // the float array is 4 * count * components bytes, compared without overflowing.
    const unsigned char *base = nullptr;
    size_t stride = 0;
    std::string where;
    if (accessor->bufferView >= 0 &&
        !locate(model, accessor->bufferView, accessor->byteOffset, accessor->count,
                size_t(size) * size_t(have), true, base, stride, where)) {
        error = "accessor " + std::to_string(index) + ": " + where;
        return false;
    }
    if (accessor->count == 0 || accessor->count > max_bytes / 4 / uint64_t(have)) {
        error = "accessor " + std::to_string(index) + " count " + std::to_string(accessor->count) +
                (accessor->count == 0 ? " is zero" : " is over the size limit");
        return false;
    }
    size_t total = accessor->count * size_t(have);
    element_components = have;
    out.assign(total, 0.0f); // glTF 3.6.2.3: no bufferView means zeros (before sparse values)
    if (base) {
        float *dst = out.data();
        for (size_t i = 0; i < accessor->count; i++) {
            const unsigned char *element = base + i * stride;
            for (int c = 0; c < have; c++) {
                *dst++ = read_component(element + c * size, accessor->componentType,
                                        accessor->normalized);
            }
        }
    }
    if (accessor->sparse.isSparse) {
        if (!apply_sparse(model, *accessor, have, out, where)) {
            error = "accessor " + std::to_string(index) + " " + where;
            return false;
        }
    }
    return true;
}

bool bvi_read_index_accessor(const tinygltf::Model &model, int index, uint64_t max_bytes,
                             std::vector<uint32_t> &out, std::string &error)
{
    const tinygltf::Accessor *accessor = find(model, index, error);
    if (!accessor) {
        return false;
    }
    int type = accessor->componentType;
    if (accessor->type != TINYGLTF_TYPE_SCALAR ||
        (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
        error = "index accessor " + std::to_string(index) +
                " is not a scalar of unsigned byte, short or int";
        return false;
    }
    // As for attributes: the range, then the limit (compared without overflowing), then memory.
    const unsigned char *base = nullptr;
    size_t stride = 0;
    std::string where;
    if (accessor->bufferView >= 0 &&
        !locate(model, accessor->bufferView, accessor->byteOffset, accessor->count,
                size_t(bvi_component_size(type)), true, base, stride, where)) {
        error = "index accessor " + std::to_string(index) + ": " + where;
        return false;
    }
    if (accessor->count > max_bytes / 4) {
        error = "index accessor " + std::to_string(index) + " count " +
                std::to_string(accessor->count) + " is over the size limit";
        return false;
    }
    out.assign(accessor->count, 0);
    if (base) {
        for (size_t i = 0; i < accessor->count; i++) {
            out[i] = read_index(base + i * stride, type);
        }
    }
    if (accessor->sparse.isSparse) {
        std::vector<float> values(out.begin(), out.end());
        // Index values up to 2^24 survive the float round trip exactly; sparse index accessors
        // beyond that are not met in practice and are refused rather than rounded.
        if (accessor->count > (1u << 24) || !apply_sparse(model, *accessor, 1, values, where)) {
            error = "index accessor " + std::to_string(index) + " sparse: " +
                    (where.empty() ? "too large" : where);
            return false;
        }
        for (size_t i = 0; i < out.size(); i++) {
            out[i] = uint32_t(values[i]);
        }
    }
    return true;
}
