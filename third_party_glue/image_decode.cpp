#include "image_decode.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace {

// OpenImageIO picks a reader from the name; the bytes decide, not a URI's or mimeType's claim.
const char *name_for_format(const unsigned char *bytes, size_t size)
{
    static const unsigned char png[] = {0x89, 'P', 'N', 'G'};
    if (size >= 4 && std::equal(png, png + 4, bytes)) {
        return "image.png";
    }
    if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) {
        return "image.jpg";
    }
    return "image";
}

bool decode_one(const bvi_image_source &source, const bvi_sandbox &sandbox, uint32_t max_side,
                bvi_image &out, std::string &error)
{
    std::vector<unsigned char> file_bytes;
    const unsigned char *bytes = source.bytes;
    size_t size = source.size;
    if (!source.file_path.empty()) {
        if (!bvi_sandbox_read(sandbox, source.file_path, file_bytes, error)) {
            return false;
        }
        bytes = file_bytes.data();
        size = file_bytes.size();
    }
    if (size == 0) {
        error = source.name + ": empty image";
        return false;
    }
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    // No configuration spec: OpenImageIO 2.4 ignores the proxy when one is given.
    std::unique_ptr<OIIO::ImageInput> input =
        OIIO::ImageInput::open(name_for_format(bytes, size), nullptr, &memory);
    if (!input) {
        error = source.name + ": cannot decode image: " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.depth != 1 || spec.nchannels < 1) {
        error = source.name + ": image has no pixels";
        return false;
    }
    if (uint32_t(spec.width) > max_side || uint32_t(spec.height) > max_side) {
        error = source.name + ": image of " + std::to_string(spec.width) + "x" +
                std::to_string(spec.height) + " is over the size limit of " +
                std::to_string(max_side) + " per side (--max-image-size raises it)";
        return false;
    }
    int channels = std::min(spec.nchannels, 4);
    size_t bytes_out = size_t(spec.width) * size_t(spec.height) * size_t(channels);
    uint8_t *pixels = static_cast<uint8_t *>(std::malloc(bytes_out));
    if (!pixels) {
        error = source.name + ": out of memory";
        return false;
    }
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels)) {
        std::free(pixels);
        error = source.name + ": cannot decode image: " + input->geterror();
        return false;
    }
    out.width = spec.width;
    out.height = spec.height;
    out.channels = channels;
    out.pixels = pixels;
    return true;
}

} // namespace

bool bvi_decode_images(const std::vector<bvi_image_source> &sources, const bvi_sandbox &sandbox,
                       uint32_t max_side, int max_threads, bvi_image *out, std::string &error)
{
    // Our threads split the images; OpenImageIO's own pool would only oversubscribe the cores.
    OIIO::attribute("threads", 1);
    std::atomic<size_t> next{0};
    std::mutex error_lock;
    bool failed = false;
    auto work = [&]() {
        for (size_t i; (i = next.fetch_add(1)) < sources.size();) {
            std::string message;
            bool ok = false;
            try {
                ok = decode_one(sources[i], sandbox, max_side, out[i], message);
            } catch (const std::exception &exception) {
                message = sources[i].name + ": " + exception.what();
            }
            if (!ok) {
                std::lock_guard<std::mutex> guard(error_lock);
                if (!failed) {
                    failed = true;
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
    return !failed;
}
