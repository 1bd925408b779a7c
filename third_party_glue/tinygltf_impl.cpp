// tinygltf's implementation, compiled once here with Draco and without its own image codecs:
// images are decoded by our PNG and JPEG codecs (image_decode.cpp), lazily, and only those the
// drawn scene uses.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_ENABLE_DRACO
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "tinygltf_config.h"
