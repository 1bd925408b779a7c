// Glue-internal (C++): reading only the parts of the buffers that the drawn scene needs.
// tinygltf reads every buffer whole (and a GLB whole, then copies its BIN chunk), although the loader
// converts only what the drawn scene reaches: a small model beside large unused meshes or images
// in the same buffer paid for all of it. So, before tinygltf sees the JSON, the bufferViews that
// the drawn scene reaches are found, and a buffer of which a large part is not needed is cut down
// to the needed ranges, read with pread (through the sandbox) from its file or from the GLB's BIN
// chunk, of which the loader has read only the header and JSON chunk before: the unneeded bytes
// are never read. tinygltf is given the compacted buffer as a file of its own (a marker URI, served
// from memory), and the GLB without its BIN chunk. The JSON that tinygltf parses is rewritten to
// match (the buffer's URI and byteLength, the reached views' byteOffsets; its other views point at
// its first byte, which tinygltf only takes the address of), and after parsing
// bvi_restore_buffers gives the model back the original URIs and the unreached views' lengths.
//
// Anything doubtful (a reference that does not exist, a reached view outside its buffer, a file
// of another size than byteLength, over the size cap, outside the sandbox, unreadable) leaves the
// buffer whole: tinygltf and the loader then read it and report the problem as they always have,
// against the original sizes.
#ifndef BV_GLTF_RANGES_H
#define BV_GLTF_RANGES_H

#include "bumpview.h"
#include "gltf_fs.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

struct bvi_buffer_plan {
    struct compacted {
        size_t buffer;
        std::string uri;    // the file's, as the JSON gave it; empty for the GLB's BIN chunk
        std::string marker; // the URI that tinygltf is given instead (bvi_serve_compacted)
        std::vector<unsigned char> data; // the needed bytes, until tinygltf takes them
    };
    std::vector<compacted> buffers;
    bool bin_chunk_read = false; // the BIN chunk's buffer is among them: the GLB needs no BIN chunk
    std::vector<std::pair<size_t, uint64_t>> unreached_views; // index, original byteLength
    bv_load_counts counts; // buffers (see bv_load_report)
};

// Where a GLB's BIN chunk lies in its file, for reading only the needed ranges of it.
struct bvi_glb_bin {
    std::string path;       // the GLB
    uint64_t file_size = 0; // checked again as the ranges are read
    uint64_t at = 0;        // the chunk's data in the file
};

// Plans and reads the buffers of `doc` (already through bvi_precheck_gltf, Draco not yet hidden)
// for drawing scene `scene` (-1: the file's `scene`, else 0). `bin`: the GLB's BIN chunk, or null
// (JSON text, or a GLB without one). When the BIN chunk's buffer is compacted (`bin_chunk_read`),
// the GLB must be handed to tinygltf without its BIN chunk; otherwise the chunk is to be read whole.
// Returns whether `doc` changed, and with it what tinygltf must be given (bvi_rewrite_json).
bool bvi_plan_buffers(nlohmann::json &doc, int scene, const bvi_glb_bin *bin, const bvi_sandbox &sandbox,
                      bvi_buffer_plan &plan);

// For tinygltf's file read of `path`: when it is a compacted buffer's marker, moves that buffer's
// bytes to `out` and returns true.
bool bvi_serve_compacted(bvi_buffer_plan &plan, const std::string &path, std::vector<unsigned char> &out);

// After tinygltf has parsed: the compacted buffers get their URIs back, and the views it was not
// given get their lengths back, at an offset past their buffer's end, so that a read of one fails
// loudly rather than reading other bytes.
void bvi_restore_buffers(const bvi_buffer_plan &plan, tinygltf::Model &model);

#endif
