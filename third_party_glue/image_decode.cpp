#include "image_decode.h"

#include "image/image_codec.h"
#include "util/large_alloc.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace {

bool decode_one(const bvi_image_source &source, const bvi_sandbox &sandbox, uint32_t max_side,
                bvi_image &out, std::string &error, bvi_image_tags *tags)
{
    std::vector<unsigned char> file_bytes;
    const unsigned char *bytes = source.bytes;
    size_t size = source.size;
    if (!source.file_path.empty()) {
        if (!bvi_sandbox_read(sandbox, source.file_path, file_bytes, error)) {
            error = source.name + ": " + error;
            return false;
        }
        bytes = file_bytes.data();
        size = file_bytes.size();
    }
    if (size == 0) {
        error = source.name + ": empty image";
        return false;
    }
    // glTF's images are PNG or JPEG, and the bytes decide, not a URI's or mimeType's claim.
    if (bvi_codec_sniff(bytes, size) == BVI_CODEC_UNKNOWN) {
        std::string start;
        for (size_t i = 0; i < std::min<size_t>(size, 4); i++) {
            char hex[4];
            std::snprintf(hex, sizeof hex, i ? " %02x" : "%02x", bytes[i]);
            start += hex;
        }
        error = source.name + ": not a PNG or JPEG image (it starts with bytes " + start + ")";
        return false;
    }
    if (tags) {
        bvi_image_read_tags(bytes, size, tags);
    }
    uint32_t uses = out.uses; // the codecs fill the whole struct
    bv_result result = source.size_only ? bvi_image_probe(source.name.c_str(), bytes, size, max_side, &out)
                                        : bvi_image_decode(source.name.c_str(), bytes, size, max_side, &out);
    out.uses = uses;
    if (result == BV_ERROR_UNSUPPORTED) {
        error = source.name + ": a CMYK JPEG, which glTF does not allow";
        return false;
    }
    if (result != BV_SUCCESS) {
        error = bv_last_error();
        return false;
    }
    if (source.keep_encoded) {
        out.encoded = static_cast<uint8_t *>(bvi_large_alloc(size));
        out.name = strdup(source.name.c_str());
        if (!out.encoded || !out.name) {
            error = source.name + ": out of memory";
            return false;
        }
        std::memcpy(out.encoded, bytes, size);
        out.encoded_size = size;
    }
    return true;
}

} // namespace

bool bvi_decode_images(const std::vector<bvi_image_source> &sources, const bvi_sandbox &sandbox,
                       uint32_t max_side, int max_threads, bvi_image *out, std::string &error,
                       bvi_image_tags *tags)
{
    // Largest first: the encoded size predicts the decode time well enough, and starting the
    // longest job first keeps one slow image (a progressive JPEG) from finishing alone at the end.
    std::vector<size_t> order(sources.size());
    std::vector<uint64_t> encoded_size(sources.size());
    for (size_t i = 0; i < sources.size(); i++) {
        order[i] = i;
        encoded_size[i] = sources[i].file_path.empty() ? sources[i].size
                                                       : bvi_sandbox_file_size(sandbox, sources[i].file_path);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return encoded_size[a] > encoded_size[b]; });
    std::atomic<size_t> next{0};
    std::mutex error_lock;
    size_t failed_index = SIZE_MAX;
    auto work = [&]() {
        for (size_t n; (n = next.fetch_add(1)) < sources.size();) {
            size_t i = order[n];
            std::string message;
            bool ok = false;
            try {
                ok = decode_one(sources[i], sandbox, max_side, out[i], message, tags ? &tags[i] : nullptr);
            } catch (const std::exception &exception) {
                message = sources[i].name + ": " + exception.what();
            }
            if (!ok) {
                std::lock_guard<std::mutex> guard(error_lock);
                // The lowest index, whichever thread finished first: the same message every run.
                if (i < failed_index) {
                    failed_index = i;
                    error = message;
                }
            }
        }
    };
    int threads = std::max(1, std::min<int>(max_threads, int(sources.size())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; t++) {
        pool.emplace_back(work);
    }
    work();
    for (std::thread &thread : pool) {
        thread.join();
    }
    return failed_index == SIZE_MAX;
}
