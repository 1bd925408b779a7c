// Image files through OpenImageIO: screenshots out, images in.
#include "glue.h"
#include "png_memory.h"

#include "write_output.h"
#include "image_decode.h"
#include "large_alloc.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

namespace {

std::string last_oiio_error(const OIIO::ImageOutput *output)
{
    std::string message = output ? output->geterror() : std::string();
    if (message.empty()) {
        message = OIIO::geterror();
    }
    return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

bv_result write_through(const char *path, const char *temp_path, int width, int height,
                        int channels, const uint8_t *pixels)
{
    // The plugin is chosen from the real name's extension; the temporary only receives the bytes.
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path);
    if (!output) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, last_oiio_error(nullptr).c_str());
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    // zlib level 3 instead of PNG's usual 6: measured on a 1920x1080 screenshot, encoding takes
    // 83 ms instead of 185 ms for a file 12% larger; screenshots are written far more than kept.
    spec.attribute("png:compressionLevel", 3);
    if (!output->open(temp_path, spec) ||
        !output->write_image(OIIO::TypeDesc::UINT8, pixels) || !output->close()) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, last_oiio_error(output.get()).c_str());
    }
    return BV_SUCCESS;
}

} // namespace

extern "C" bv_result bvi_glue_image_write(const char *path, int width, int height, int channels,
                                          const uint8_t *pixels)
{
    return bvi_write_output(path, [&](const char *temp_path) {
        return write_through(path, temp_path, width, height, channels, pixels);
    });
}

static bv_result read_image(const char *path, bvi_image *out)
{
    // The pixels as stored: OpenImageIO would otherwise multiply colour by alpha (PNG's and TGA's
    // alpha are unassociated), which turns a normal map with an alpha channel into garbage.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read image: %s", path,
                        OIIO::geterror().c_str());
    }
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth != 1) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: image of %dx%dx%d with %d channels", path,
                        spec.width, spec.height, spec.depth, spec.nchannels);
    }
    size_t bytes = size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
    uint8_t *pixels = static_cast<uint8_t *>(bvi_large_alloc(bytes));
    if (!pixels) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: image of %dx%d: out of memory", path,
                        spec.width, spec.height);
    }
    if (!bvi_read_pixels8(*input, spec.nchannels, pixels)) {
        bvi_large_free(pixels);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read image: %s", path,
                        input->geterror().c_str());
    }
    *out = bvi_image{spec.width, spec.height, spec.nchannels, pixels, 0};
    return BV_SUCCESS;
}

extern "C" bv_result bvi_glue_image_read(const char *path, bvi_image *out)
{
    try {
        return read_image(path, out);
    } catch (const std::exception &error) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read image: %s", path, error.what());
    }
}

bool bvi_png_encode_append(int width, int height, int channels, const uint8_t *pixels,
                           std::vector<unsigned char> &out, std::string &error)
{
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create("png");
    if (!output || !output->set_ioproxy(&memory)) {
        error = last_oiio_error(output.get());
        return false;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 3); // as for screenshots: see write_through
    if (!output->open("memory.png", spec) || !output->write_image(OIIO::TypeDesc::UINT8, pixels) ||
        !output->close()) {
        error = last_oiio_error(output.get());
        return false;
    }
    out.insert(out.end(), encoded.begin(), encoded.end());
    return true;
}
