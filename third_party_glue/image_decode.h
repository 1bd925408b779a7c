// Glue-internal (C++): decoding the images a scene uses, in parallel, through our PNG and JPEG
// codecs (image_codec.h).
#ifndef BV_IMAGE_DECODE_H
#define BV_IMAGE_DECODE_H

#include "gltf_fs.h"
#include "image/image_tags.h"
#include "model/scene_data.h"

#include <string>
#include <vector>

struct bvi_image_source {
    std::string name;      // for messages: the URI, or "images[3] (bufferView 5)"
    std::string file_path; // an external file to read through the sandbox, or empty
    const unsigned char *bytes = nullptr; // else the encoded bytes in memory
    size_t size = 0;
    bool size_only = false; // the headers alone: width, height and channels, no pixels
    bool keep_encoded = false; // copy the bytes and the name into the bvi_image
};

// Decodes each source into `out[i]` (8 bits per channel, channels as stored), spreading the work
// over up to `max_threads` threads. Returns false with `error` naming the first image that failed.
// With `tags` (sized like `sources`), each image's colour-space tags are read too.
bool bvi_decode_images(const std::vector<bvi_image_source> &sources, const bvi_sandbox &sandbox,
                       uint32_t max_side, int max_threads, bvi_image *out, std::string &error,
                       bvi_image_tags *tags = nullptr);

#endif
