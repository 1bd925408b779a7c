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
// The path that tinygltf reads for a buffer's (non-data:) `uri` through our callbacks: the URI
// percent-decoded as tinygltf decodes it, joined to the asset's folder unless absolute.
std::string bvi_sandbox_buffer_path(const bvi_sandbox &sandbox, const std::string &uri);

// A part of a file: `length` bytes at `offset`, to be stored at `to` in the output.
struct bvi_file_part {
    uint64_t offset, length, to;
};
// Reads `parts` of a file under the same rules as bvi_sandbox_read (the size cap applies to the
// whole file) into `out`, which must be large enough; fails unless the file has `whole_size`
// bytes. On failure `error` says why (naming the file).
bool bvi_sandbox_read_parts(const bvi_sandbox &sandbox, const std::string &path, uint64_t whole_size,
                            const std::vector<bvi_file_part> &parts, std::vector<unsigned char> &out,
                            std::string &error);
// Reads the first `length` bytes of a file (all of it when it is shorter) under the same rules as
// bvi_sandbox_read (the size cap applies to the whole file), and gives the file's size, for
// reading more of it with bvi_sandbox_read_parts: a GLB is read in parts (see gltf_load.cpp).
bool bvi_sandbox_read_head(const bvi_sandbox &sandbox, const std::string &path, size_t length,
                           std::vector<unsigned char> &out, uint64_t &file_size, std::string &error);
// Callbacks for tinygltf::TinyGLTF::SetFsCallbacks; user_data is the bvi_sandbox.
tinygltf::FsCallbacks bvi_sandbox_callbacks(bvi_sandbox *sandbox);

#endif
