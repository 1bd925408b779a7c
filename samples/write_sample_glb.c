/* Example: writes the built-in sample scene as a binary glTF file, using only the public API.
 * usage: write_sample_glb OUT.glb */
#include "bumpview.h"

#include <stdio.h>

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.glb\n", argv[0]);
        return 2;
    }
    bv_scene *scene = NULL;
    bv_result result = bv_scene_create(&(bv_scene_desc){0}, &scene);
    if (result == BV_SUCCESS) {
        result = bv_scene_write_glb(scene, argv[1], NULL);
    }
    bv_scene_destroy(scene);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "write_sample_glb: %s\n", bv_last_error());
        return result == BV_ERROR_IO ? 4 : 3;
    }
    return 0;
}
