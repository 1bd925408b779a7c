/* Synthetic glTF scenes for the material-layer tests: quads and spheres with normals, tangents
 * and texture coordinates, each with its own material (JSON text), an optional perspective
 * camera, written as one .gltf with its buffers as data: URIs. */
#ifndef BV_LAYER_SCENE_H
#define BV_LAYER_SCENE_H

#include <stdbool.h>

typedef enum ls_shape {
    LS_QUAD,   /* the square [-1, 1]^2 at z = 0 facing +Z; tangent +X, uv (0, 0) top left */
    LS_SPHERE, /* radius 1; tangent along the parallels (east), uv longitude, latitude */
} ls_shape;

typedef struct ls_object {
    ls_shape shape;
    float translation[3];
    float scale[3];          /* 0 0 0: 1 1 1 */
    float rotation[4];       /* quaternion xyzw; all 0: none */
    const char *material;    /* a material's JSON object, e.g. "{\"pbrMetallicRoughness\": {}}" */
} ls_object;

typedef struct ls_scene {
    const ls_object *objects;
    int object_count;
    bool camera;             /* a perspective camera at camera_position looking down -Z */
    float camera_position[3];
    float camera_yfov;       /* radians */
    const char *extensions_used;     /* JSON array items, e.g. "\"KHR_materials_transmission\"" */
    const char *extensions_required; /* NULL: none */
    const char *images_and_textures; /* ",\"images\": [...], \"textures\": [...]" or NULL */
} ls_scene;

/* A 1x1 RGB PNG of the given bytes as a data: URI (static storage, overwritten per call). */
const char *ls_png_uri(unsigned char r, unsigned char g, unsigned char b);
/* Writes the scene; false (message printed) on failure. */
bool ls_write_gltf(const char *path, const ls_scene *scene);

#endif
