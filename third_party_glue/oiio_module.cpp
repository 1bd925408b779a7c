// OpenImageIO for the image files that are neither PNG nor JPEG (TGA, TIFF, EXR, BMP, ...):
// built as a module that the core loads on first use (see oiio_module.h).
#include "image/oiio_module.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

namespace {

// OpenImageIO's messages run over several lines; ours are one.
void set_error(char *error, size_t size, std::string text)
{
    while (!text.empty() && text.back() == '\n') {
        text.pop_back();
    }
    for (size_t at; (at = text.find('\n')) != std::string::npos;) {
        text.replace(at, 1, "; ");
    }
    std::snprintf(error, size, "%s", text.empty() ? "unknown OpenImageIO error" : text.c_str());
}

std::string last_error(const std::string &own)
{
    return own.empty() ? OIIO::geterror() : own;
}

// 8-bit files are read natively in one call: OpenImageIO 2.4's read_image converts scanline by
// scanline even when nothing needs converting (a 2048x2048 JPEG took 45 ms instead of 8).
bool read_pixels8(OIIO::ImageInput &input, int channels, uint8_t *pixels)
{
    const OIIO::ImageSpec &spec = input.spec();
    if (spec.format == OIIO::TypeDesc::UINT8 && spec.channelformats.empty() &&
        channels == spec.nchannels) {
        return input.read_native_scanlines(0, 0, spec.y, spec.y + spec.height, 0, 0, channels, pixels);
    }
    return input.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels);
}

int read_file(const char *path, void *(*alloc)(size_t), int *width, int *height, int *channels,
              uint8_t **pixels, char *error, size_t error_size)
{
    // The pixels as stored: OpenImageIO would otherwise multiply colour by alpha (PNG's and
    // TGA's alpha are unassociated), which turns a normal map with an alpha channel into garbage.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        set_error(error, error_size, OIIO::geterror());
        return -1;
    }
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth != 1) {
        set_error(error, error_size, "image of " + std::to_string(spec.width) + "x" +
                                         std::to_string(spec.height) + "x" + std::to_string(spec.depth) +
                                         " with " + std::to_string(spec.nchannels) + " channels");
        return -1;
    }
    int kept = spec.nchannels < 4 ? spec.nchannels : 4;
    size_t bytes = size_t(spec.width) * size_t(spec.height) * size_t(kept);
    uint8_t *out = static_cast<uint8_t *>(alloc(bytes));
    if (!out) {
        set_error(error, error_size, "out of memory");
        return -1;
    }
    if (!read_pixels8(*input, kept, out)) {
        set_error(error, error_size, last_error(input->geterror()));
        *pixels = out; // the caller frees it with its own allocator's partner
        return -1;
    }
    *width = spec.width;
    *height = spec.height;
    *channels = kept;
    *pixels = out;
    return 0;
}

// Float RGB for environment maps: the channels read as float in one call, a grey image's one
// channel then spread over three from the end backwards (in place).
int read_float_file(const char *path, uint32_t max_side, void *(*alloc)(size_t), int *width,
                    int *height, float **pixels, char *error, size_t error_size)
{
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
    if (!input) {
        set_error(error, error_size, OIIO::geterror());
        return -1;
    }
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth != 1) {
        set_error(error, error_size, "image of " + std::to_string(spec.width) + "x" +
                                         std::to_string(spec.height) + "x" + std::to_string(spec.depth) +
                                         " with " + std::to_string(spec.nchannels) + " channels");
        return -1;
    }
    *width = spec.width;
    *height = spec.height;
    if (uint32_t(spec.width) > max_side || uint32_t(spec.height) > max_side) {
        return -2;
    }
    int kept = spec.nchannels >= 3 ? 3 : 1;
    size_t count = size_t(spec.width) * size_t(spec.height);
    float *out = static_cast<float *>(alloc(count * 3 * sizeof(float)));
    if (!out) {
        set_error(error, error_size, "out of memory");
        return -1;
    }
    *pixels = out; // the caller frees it, on failure too
    if (!input->read_image(0, 0, 0, kept, OIIO::TypeDesc::FLOAT, out)) {
        set_error(error, error_size, last_error(input->geterror()));
        return -1;
    }
    if (kept == 1) {
        for (size_t i = count; i-- > 0;) {
            out[i * 3] = out[i * 3 + 1] = out[i * 3 + 2] = out[i];
        }
    }
    return 0;
}

int write_file(const char *path, const char *temp_path, int width, int height, int channels,
               const uint8_t *pixels, char *error, size_t error_size)
{
    // The plugin is chosen from the real name's extension; the temporary only receives the bytes.
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path);
    if (!output) {
        set_error(error, error_size, OIIO::geterror());
        return -1;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    if (!output->open(temp_path, spec) || !output->write_image(OIIO::TypeDesc::UINT8, pixels) ||
        !output->close()) {
        set_error(error, error_size, last_error(output->geterror()));
        return -1;
    }
    return 0;
}

int read_guarded(const char *path, void *(*alloc)(size_t), int *width, int *height, int *channels,
                 uint8_t **pixels, char *error, size_t error_size)
{
    try {
        return read_file(path, alloc, width, height, channels, pixels, error, error_size);
    } catch (const std::exception &exception) {
        set_error(error, error_size, exception.what());
        return -1;
    }
}

int write_guarded(const char *path, const char *temp_path, int width, int height, int channels,
                  const uint8_t *pixels, char *error, size_t error_size)
{
    try {
        return write_file(path, temp_path, width, height, channels, pixels, error, error_size);
    } catch (const std::exception &exception) {
        set_error(error, error_size, exception.what());
        return -1;
    }
}

int read_float_guarded(const char *path, uint32_t max_side, void *(*alloc)(size_t), int *width,
                       int *height, float **pixels, char *error, size_t error_size)
{
    try {
        return read_float_file(path, max_side, alloc, width, height, pixels, error, error_size);
    } catch (const std::exception &exception) {
        set_error(error, error_size, exception.what());
        return -1;
    }
}

} // namespace

extern "C" __attribute__((visibility("default"))) const bvi_oiio_module *bvi_oiio_module_get(void)
{
    static const bvi_oiio_module module = {BVI_OIIO_MODULE_VERSION, read_guarded, write_guarded,
                                             read_float_guarded};
    return &module;
}
