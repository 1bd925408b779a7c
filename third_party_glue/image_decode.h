// Glue-internal (C++): decoding the images a scene uses, in parallel, through OpenImageIO.
#ifndef BV_IMAGE_DECODE_H
#define BV_IMAGE_DECODE_H

#include "gltf_fs.h"
#include "scene_data.h"

#include <OpenImageIO/imageio.h>

#include <string>
#include <vector>

struct bvi_image_source {
    std::string name;      // for messages: the URI, or "images[3] (bufferView 5)"
    std::string file_path; // an external file to read through the sandbox, or empty
    const unsigned char *bytes = nullptr; // else the encoded bytes in memory
    size_t size = 0;
    bool size_only = false; // read the header alone: width, height and channels, no pixels
};

// Reads the first subimage's first `channels` channels as 8 bits: in one native read when the
// file is 8-bit already (OpenImageIO's converting path is several times slower), else converted.
bool bvi_read_pixels8(OIIO::ImageInput &input, int channels, uint8_t *pixels);

// What an image's bytes say about it beside its pixels (for bv_inspect_file).
struct bvi_image_tags {
    const char *format = "";    // "PNG" or "JPEG"
    uint32_t color_tags = 0;    // bvi_color_tag bits (gltf_facts.h)
    uint32_t gamma_100000 = 0;  // PNG gAMA's value
    std::string icc_name;       // PNG iCCP's profile name
};

// Decodes each source into `out[i]` (8 bits per channel, channels as stored), spreading the work
// over up to `max_threads` threads. Returns false with `error` naming the first image that failed.
// With `tags` (sized like `sources`), each image's colour-space tags are recorded too.
bool bvi_decode_images(const std::vector<bvi_image_source> &sources, const bvi_sandbox &sandbox,
                       uint32_t max_side, int max_threads, bvi_image *out, std::string &error,
                       bvi_image_tags *tags = nullptr);

#endif
