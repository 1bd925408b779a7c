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
// and the references it follows itself. On success `doc` is the parsed JSON and `json_size` the
// length of its text (a GLB's JSON chunk, else the whole file); else `out` says what is wrong.
bool bvi_precheck_gltf(const std::vector<unsigned char> &bytes, bool binary, nlohmann::json &doc,
                       size_t &json_size, bvi_problem &out);

#endif
