// Glue-internal (C++): writes an output file whole or not at all (see output_file.h), turning
// any C++ exception of the writer into a bv_result, so that none crosses into C.
#ifndef BV_WRITE_OUTPUT_H
#define BV_WRITE_OUTPUT_H

extern "C" {
#include "util/error.h"
#include "util/output_file.h"
}

#include <exception>
#include <limits.h>

// `write(temp_path)` writes the file's bytes into the temporary and returns a bv_result.
template <typename Writer> bv_result bvi_write_output(const char *path, Writer write)
{
    char temp_path[PATH_MAX + 16];
    bv_result result = bvi_output_begin(path, temp_path, sizeof temp_path);
    if (result != BV_SUCCESS) {
        return result;
    }
    try {
        result = write(static_cast<const char *>(temp_path));
    } catch (const std::exception &error) {
        result = bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, error.what());
    }
    if (result != BV_SUCCESS) {
        bvi_output_discard(temp_path);
        return result;
    }
    return bvi_output_commit(temp_path, path);
}

#endif
