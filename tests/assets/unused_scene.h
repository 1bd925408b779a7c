/* A generated glTF file for the loader's skipping: a small used triangle with a small texture,
 * beside a large mesh and large images that the default scene never reaches. Written by the
 * assets test (to check the load report) and by the load benchmark (to time the skipping).
 * Everything the loader should report is computed here from what was written, never from the
 * loader. */
#ifndef BV_TEST_UNUSED_SCENE_H
#define BV_TEST_UNUSED_SCENE_H

#include <stdbool.h>
#include <stdint.h>

/* The large unused mesh: a GRID_X x GRID_Y vertex grid (200,000 vertices). */
#define BVT_GRID_X 500
#define BVT_GRID_Y 400
/* The unused images: one embedded through a bufferView, one an external file (its URI). */
#define BVT_BIG_IMAGE_SIDE 1024
#define BVT_URI_IMAGE_SIDE 512
/* The used texture of the triangle. */
#define BVT_SMALL_IMAGE_SIDE 4

typedef struct bvt_unused_scene {
    char gltf_path[1024];          /* the .gltf (or .glb) */
    char uri_image_path[1024];     /* the external unused PNG (only with the unused parts) */
    /* What the file holds, by what the default scene (0) reaches. */
    uint32_t used_accessors, unused_accessors;
    uint64_t used_accessor_bytes, unused_accessor_bytes; /* count x element size */
    uint64_t used_primitive_bytes;   /* the triangle's floats and 32-bit indices, as converted */
    uint64_t small_image_pixel_bytes; /* decoded */
    uint64_t big_image_png_bytes;     /* encoded, in the buffer */
    uint64_t uri_image_png_bytes;     /* encoded, in its own file */
    uint32_t big_triangles;
    uint64_t buffer_bytes;      /* the buffer's byteLength */
    uint64_t used_buffer_bytes; /* the triangle's bufferViews, together at the buffer's start */
} bvt_unused_scene;

/* Writes DIRECTORY/NAME.gltf and NAME.bin (and, with the unused parts, NAME_unused.png). Scene 0 (the default) draws the triangle; scene 1 draws the triangle
 * and, with `with_unused`, the large mesh with the large images as its textures.
 * Returns false with a message on stderr when a file cannot be written. */
bool bvt_write_unused_scene(const char *directory, const char *name, bool with_unused,
                            bvt_unused_scene *out);

/* The same scene with the unused parts as DIRECTORY/NAME.glb, its buffer in the BIN chunk (and
 * NAME_unused.png beside it). */
bool bvt_write_unused_scene_glb(const char *directory, const char *name, bvt_unused_scene *out);

/* The pixel the generated images hold at (x, y) of a side x side image, RGB. */
void bvt_pattern_pixel(int x, int y, int side, uint8_t rgb[3]);

#endif
