// The file handed to tinygltf with the JSON the glue changed (see gltf_rewrite.h).
#include "gltf_rewrite.h"
#include "gltf_shared.h"

#include <nlohmann/json.hpp>

#include <string>

namespace {

// The same GLB with another JSON chunk (space-padded to 4 bytes, glTF 2.0 section 4.4.3).
std::vector<unsigned char> replace_glb_json(const std::vector<unsigned char> &glb, size_t json_size,
                                            std::string text)
{
    text.append((4 - text.size() % 4) % 4, ' ');
    std::vector<unsigned char> out(glb.begin(), glb.begin() + 12);
    auto put_u32 = [&out](size_t at, uint64_t value) {
        for (int i = 0; i < 4; i++) {
            out[at + size_t(i)] = uint8_t(value >> (8 * i));
        }
    };
    out.resize(20);
    put_u32(12, text.size());
    put_u32(16, bvi_glb_chunk_json);
    out.reserve(out.size() + text.size() + (glb.size() - 20 - json_size));
    out.insert(out.end(), text.begin(), text.end());
    out.insert(out.end(), glb.begin() + 20 + long(json_size), glb.end());
    put_u32(8, out.size());
    return out;
}

} // namespace

void bvi_rewrite_json(const nlohmann::json &doc, bool binary, size_t json_size, std::vector<unsigned char> &bytes)
{
    std::string text = doc.dump();
    bytes = binary ? replace_glb_json(bytes, json_size, std::move(text))
                   : std::vector<unsigned char>(text.begin(), text.end());
}
