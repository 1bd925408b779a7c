// Glue-internal (C++): every glue file includes tinygltf through here, so that all see the
// same configuration as the one implementation in tinygltf_impl.cpp.
#ifndef BV_TINYGLTF_CONFIG_H
#define BV_TINYGLTF_CONFIG_H

#ifndef TINYGLTF_ENABLE_DRACO
#define TINYGLTF_ENABLE_DRACO
#endif
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

#endif
