// Glue-internal (C++): the file access tinygltf is given. Every read resolves symbolic links and
// must land inside the asset's own folder (unless allowed), and every file is size-capped.
#ifndef BV_GLTF_FS_H
#define BV_GLTF_FS_H

#include "tinygltf_config.h"

#include <cstdint>
#include <string>
#include <vector>

struct bvi_sandbox {
    std::string root; // realpath of the asset's folder
    bool allow_outside = false;
    uint64_t max_bytes = 0;
};

// Reads a whole file under the sandbox's rules; on failure `error` says why (naming the file).
bool bvi_sandbox_read(const bvi_sandbox &sandbox, const std::string &path,
                      std::vector<unsigned char> &out, std::string &error);
// The size of a file the sandbox would let us read, or 0 (missing, refused, not a regular file).
uint64_t bvi_sandbox_file_size(const bvi_sandbox &sandbox, const std::string &path);
// Callbacks for tinygltf::TinyGLTF::SetFsCallbacks; user_data is the bvi_sandbox.
tinygltf::FsCallbacks bvi_sandbox_callbacks(bvi_sandbox *sandbox);

#endif
