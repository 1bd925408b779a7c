/* The files an asset is made of (asset_files.cpp): what the viewer watches for changes. */
#ifndef BV_ASSET_FILES_H
#define BV_ASSET_FILES_H

#include "bumpview.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct bvi_file_list {
    char **paths;
    uint32_t count;
} bvi_file_list;

/* The .gltf or .glb file at `path` and every buffer and image file its JSON names (data: URIs
 * aside), as the loader resolves them; names the file alone when its JSON cannot be read (a broken
 * file is still watched, to be reloaded once it is mended). Fails only for want of memory. */
bv_result bvi_asset_files_list(const char *path, bvi_file_list *out);
void bvi_file_list_free(bvi_file_list *list);

#ifdef __cplusplus
}
#endif

#endif
