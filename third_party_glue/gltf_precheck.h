// Glue-internal (C++): the checks run on a glTF file before tinygltf sees it. tinygltf 2.7 trusts
// parts of its input that a file can make lie: it reads past the end of a GLB whose BIN chunk
// length counts its own header, recurses once per level of nested JSON (100000 levels overflow
// the stack), indexes its arrays with the unchecked numbers of a Draco extension (see
// gltf_draco.h) and silently drops a property of the wrong type ("mesh": "0" draws nothing).
// These checks run first, so that what reaches it is safe, and say where in the file the problem is.
#ifndef BV_GLTF_PRECHECK_H
#define BV_GLTF_PRECHECK_H

#include "gltf_shared.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <vector>

// Checks the file's `bytes` (a GLB when `binary`, else JSON text): a GLB's layout, the JSON's
// encoding, nesting and syntax, then the types of the properties tinygltf would drop or misread
// and the references it follows itself. A GLB's `bytes` may be only its first
// bvi_glb_head_size bytes, of a file of `file_size` bytes (JSON text: the whole file). On success
// `doc` is the parsed JSON, `json_size` the length of its text (a GLB's JSON chunk, else the whole
// file) and `bin_size` the length of a GLB's BIN chunk (0: none; its data follows the chunk's
// header, at 28 + json_size); else `out` says what is wrong.
bool bvi_precheck_gltf(const std::vector<unsigned char> &bytes, uint64_t file_size, bool binary,
                       nlohmann::json &doc, size_t &json_size, uint64_t &bin_size, bvi_problem &out);

// How many bytes of a GLB of `file_size` bytes the checks need, from its first 20 bytes `first`
// (fewer when the file is shorter): the header, the JSON chunk and the header of the chunk after
// it, as far as the file has them; just `first` when these lengths are already wrong.
uint64_t bvi_glb_head_size(const std::vector<unsigned char> &first, uint64_t file_size);

#endif
