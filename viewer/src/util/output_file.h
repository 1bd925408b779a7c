/* Internal: files that appear whole or not at all. Writers write a temporary beside the output
 * (same directory, so rename is atomic) and commit it; on failure they discard it. Nothing is
 * ever written elsewhere. Callable from the C++ glue. */
#ifndef BV_OUTPUT_FILE_H
#define BV_OUTPUT_FILE_H

#include "bumpview.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Creates an empty, unique temporary beside `path` and writes its name into `temp_path`. */
bv_result bvi_output_begin(const char *path, char *temp_path, size_t temp_path_size);
/* Renames the temporary onto `path`; removes the temporary if that fails. */
bv_result bvi_output_commit(const char *temp_path, const char *path);
void bvi_output_discard(const char *temp_path);

#ifdef __cplusplus
}
#endif

#endif
