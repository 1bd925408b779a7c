// The files an asset is made of: the file itself and the buffers and images its JSON names. Only
// the JSON is read (a GLB's JSON chunk), never the buffers: this runs on every reload.
#include "asset_files.h"

#include "util/error.h"
#include "gltf_fs.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;

// Larger JSON is left unread (the file is still watched): no sample asset comes near it.
constexpr uint64_t max_json_bytes = uint64_t(256) << 20;

uint32_t read_le32(const unsigned char *p)
{
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// The JSON text of a .gltf (the whole file) or a .glb (its first chunk); empty when unreadable.
std::string read_json(const std::string &path)
{
    std::string text;
    FILE *file = std::fopen(path.c_str(), "rb");
    if (!file) {
        return text;
    }
    unsigned char head[20];
    size_t got = std::fread(head, 1, sizeof head, file);
    uint64_t at = 0, length = 0;
    if (got == sizeof head && std::memcmp(head, "glTF", 4) == 0) {
        at = 20;
        length = read_le32(head + 12); // chunk 0: its length, then "JSON"
    } else if (std::fseek(file, 0, SEEK_END) == 0) {
        long size = std::ftell(file);
        length = size > 0 ? uint64_t(size) : 0;
    }
    if (length > 0 && length <= max_json_bytes && std::fseek(file, long(at), SEEK_SET) == 0) {
        text.resize(size_t(length));
        text.resize(std::fread(&text[0], 1, text.size(), file));
    }
    std::fclose(file);
    return text;
}

// An image URI as the loader decodes it (percent escapes only), joined to the asset's folder.
std::string image_path(const std::string &root, const std::string &uri)
{
    std::string decoded;
    for (size_t i = 0; i < uri.size(); i++) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            decoded += char(std::strtol(uri.substr(i + 1, 2).c_str(), nullptr, 16));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    return decoded.compare(0, 1, "/") == 0 ? decoded : root + "/" + decoded;
}

// Each "uri" of doc[key][...] that names a file.
void add_uris(const json &doc, const char *key, const bvi_sandbox &sandbox, bool buffers,
              std::vector<std::string> &out)
{
    auto list = doc.find(key);
    if (list == doc.end() || !list->is_array()) {
        return;
    }
    for (const json &item : *list) {
        auto uri = item.is_object() ? item.find("uri") : item.end();
        if (uri == item.end() || !uri->is_string()) {
            continue;
        }
        const std::string &text = uri->get_ref<const std::string &>();
        if (text.empty() || text.compare(0, 5, "data:") == 0) {
            continue;
        }
        std::string path = buffers ? bvi_sandbox_buffer_path(sandbox, text) : image_path(sandbox.root, text);
        if (!path.empty()) {
            out.push_back(path);
        }
    }
}

std::vector<std::string> list_files(const char *path)
{
    std::vector<std::string> files{path};
    char real[PATH_MAX];
    if (!realpath(path, real)) {
        return files;
    }
    bvi_sandbox sandbox;
    std::string real_path = real;
    sandbox.root = real_path.substr(0, real_path.find_last_of('/'));
    if (sandbox.root.empty()) {
        sandbox.root = "/";
    }
    std::string text = read_json(real_path);
    json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        return files;
    }
    add_uris(doc, "buffers", sandbox, true, files);
    add_uris(doc, "images", sandbox, false, files);
    return files;
}

} // namespace

extern "C" bv_result bvi_asset_files_list(const char *path, bvi_file_list *out)
{
    *out = bvi_file_list{};
    try {
        std::vector<std::string> files = list_files(path);
        out->paths = static_cast<char **>(std::calloc(files.size(), sizeof *out->paths));
        if (!out->paths) {
            throw std::bad_alloc();
        }
        for (const std::string &file : files) {
            char *copy = static_cast<char *>(std::malloc(file.size() + 1));
            if (!copy) {
                throw std::bad_alloc();
            }
            std::memcpy(copy, file.c_str(), file.size() + 1);
            out->paths[out->count++] = copy;
        }
    } catch (const std::exception &) {
        bvi_file_list_free(out);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: listing the asset's files: out of memory", path);
    }
    return BV_SUCCESS;
}

extern "C" void bvi_file_list_free(bvi_file_list *list)
{
    for (uint32_t i = 0; i < list->count; i++) {
        std::free(list->paths[i]);
    }
    std::free(list->paths);
    *list = bvi_file_list{};
}
