#include "image_decode.h"

#include "gltf_facts.h"
#include "large_alloc.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace {

// OpenImageIO picks a reader from the name; the bytes decide, not a URI's or mimeType's claim.
// glTF's images are PNG or JPEG; anything else gets no name (and no reader).
const char *name_for_format(const unsigned char *bytes, size_t size)
{
    static const unsigned char png[] = {0x89, 'P', 'N', 'G'};
    if (size >= 4 && std::equal(png, png + 4, bytes)) {
        return "image.png";
    }
    if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) {
        return "image.jpg";
    }
    return nullptr;
}

std::string hex_start(const unsigned char *bytes, size_t size)
{
    std::string out;
    for (size_t i = 0; i < std::min<size_t>(size, 4); i++) {
        char text[4];
        std::snprintf(text, sizeof text, i ? " %02x" : "%02x", bytes[i]);
        out += text;
    }
    return out;
}

uint32_t read_u32be(const unsigned char *p)
{
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// The colour-space chunks of a PNG (PNG 1.2, 4.2.2): sRGB, gAMA (100000 / gamma; 100000 is
// linear and claims nothing) and iCCP (a profile name, then the compressed profile).
void note_png_chunk(const unsigned char *type, const unsigned char *data, uint32_t length,
                    bvi_image_tags &tags)
{
    if (std::memcmp(type, "sRGB", 4) == 0) {
        tags.color_tags |= BVI_TAG_SRGB;
    } else if (std::memcmp(type, "gAMA", 4) == 0 && length == 4 && read_u32be(data) != 100000) {
        tags.color_tags |= BVI_TAG_GAMMA;
        tags.gamma_100000 = read_u32be(data);
    } else if (std::memcmp(type, "iCCP", 4) == 0) {
        tags.color_tags |= BVI_TAG_ICC;
        const unsigned char *end = static_cast<const unsigned char *>(std::memchr(data, 0, std::min<uint32_t>(length, 80)));
        tags.icc_name.assign(reinterpret_cast<const char *>(data), end ? size_t(end - data) : 0);
    }
}

// A JPEG's ICC profile travels in APP2 segments that start "ICC_PROFILE\0" (ICC.1, B.4); the
// markers up to the first scan are walked.
void note_jpeg_segments(const unsigned char *bytes, size_t size, bvi_image_tags &tags)
{
    static const char icc[] = "ICC_PROFILE";
    size_t at = 2;
    while (at + 4 <= size && bytes[at] == 0xff && bytes[at + 1] != 0xda) {
        size_t length = size_t(bytes[at + 2]) << 8 | bytes[at + 3];
        if (bytes[at + 1] == 0xe2 && length >= 2 + sizeof icc && at + 2 + length <= size &&
            std::memcmp(bytes + at + 4, icc, sizeof icc) == 0) {
            tags.color_tags |= BVI_TAG_ICC;
        }
        at += 2 + length;
    }
}

// The chunk layout of a PNG: the signature, then chunks (length, type, data, CRC) up to IEND,
// each inside the file. OpenImageIO 2.4's libpng error handler returns to libpng, which then
// prints "libpng error: ..." on stderr itself: a truncated file, the commonest damage, is caught
// here instead. (Damage inside the compressed data still reaches libpng and its stray line.)
// With `tags`, the colour-space chunks are noted on the way.
bool check_png_chunks(const unsigned char *bytes, size_t size, std::string &problem, bvi_image_tags *tags)
{
    size_t at = 8;
    while (size >= at && size - at >= 12) {
        uint32_t length = read_u32be(bytes + at);
        bool end = std::memcmp(bytes + at + 4, "IEND", 4) == 0;
        if (length > size - at - 12) {
            std::string type(reinterpret_cast<const char *>(bytes + at + 4), 4);
            std::replace_if(type.begin(), type.end(), [](char c) { return !std::isalnum(uint8_t(c)); }, '?');
            problem = "truncated PNG: its " + type + " chunk at byte " + std::to_string(at) +
                      " runs past the end (" + std::to_string(size) + " bytes)";
            return false;
        }
        if (tags) {
            note_png_chunk(bytes + at + 4, bytes + at + 8, length, *tags);
        }
        at += 12 + size_t(length);
        if (end) {
            return true;
        }
    }
    problem = "truncated PNG: it ends after " + std::to_string(size) + " bytes without an IEND chunk";
    return false;
}

// OpenImageIO's messages run over several lines; ours are one.
std::string one_line(std::string text)
{
    while (!text.empty() && text.back() == '\n') {
        text.pop_back();
    }
    for (size_t at; (at = text.find('\n')) != std::string::npos;) {
        text.replace(at, 1, "; ");
    }
    return text;
}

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
    const char *format = name_for_format(bytes, size);
    if (!format) {
        error = source.name + ": not a PNG or JPEG image (it starts with bytes " +
                hex_start(bytes, size) + ")";
        return false;
    }
    std::string problem;
    bool png = std::strcmp(format, "image.png") == 0;
    if (png && !check_png_chunks(bytes, size, problem, tags)) {
        error = source.name + ": " + problem;
        return false;
    }
    if (tags) {
        tags->format = png ? "PNG" : "JPEG";
        if (!png) {
            note_jpeg_segments(bytes, size, *tags);
        }
    }
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    // glTF's colours are not premultiplied, and OpenImageIO premultiplies PNG alpha unless told
    // not to (an RGBA texel (200, 100, 50, 64) read back as (50, 25, 12)). With a configuration
    // spec, OpenImageIO 2.4 takes the proxy only from the spec's "oiio:ioproxy" attribute.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    void *proxy = &memory;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(format, &config);
    if (!input) {
        error = source.name + ": cannot decode image: " + one_line(OIIO::geterror());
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
    if (source.size_only) {
        out.width = spec.width;
        out.height = spec.height;
        out.channels = channels;
        return true;
    }
    size_t bytes_out = size_t(spec.width) * size_t(spec.height) * size_t(channels);
    uint8_t *pixels = static_cast<uint8_t *>(bvi_large_alloc(bytes_out));
    if (!pixels) {
        error = source.name + ": out of memory";
        return false;
    }
    if (!bvi_read_pixels8(*input, channels, pixels)) {
        bvi_large_free(pixels);
        error = source.name + ": cannot decode image: " + one_line(input->geterror());
        return false;
    }
    out.width = spec.width;
    out.height = spec.height;
    out.channels = channels;
    out.pixels = pixels;
    return true;
}

} // namespace

// 8-bit images, nearly all of glTF's, are read in their native layout in one call: OpenImageIO
// 2.4's read_image converts scanline by scanline even when nothing needs converting, which made
// a 2048x2048 JPEG decode take 45 ms instead of 8 (measured on DamagedHelmet's). Other formats
// (16-bit PNG) go through the converting path to 8 bits.
bool bvi_read_pixels8(OIIO::ImageInput &input, int channels, uint8_t *pixels)
{
    const OIIO::ImageSpec &spec = input.spec();
    if (spec.format == OIIO::TypeDesc::UINT8 && spec.channelformats.empty() && channels == spec.nchannels) {
        return input.read_native_scanlines(0, 0, spec.y, spec.y + spec.height, 0, 0, channels, pixels);
    }
    return input.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels);
}


bool bvi_decode_images(const std::vector<bvi_image_source> &sources, const bvi_sandbox &sandbox,
                       uint32_t max_side, int max_threads, bvi_image *out, std::string &error,
                       bvi_image_tags *tags)
{
    // Our threads split the images; OpenImageIO's own pool would only oversubscribe the cores.
    OIIO::attribute("threads", 1);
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
