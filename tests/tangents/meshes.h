/* Generated test meshes for tangent generation: shapes with known trouble spots. */
#ifndef BV_TEST_MESHES_H
#define BV_TEST_MESHES_H

#include "model/scene_data.h"

/* Each fills a primitive with malloc'd positions, normals, uv0 and indices. */
bool mesh_uv_sphere(bvi_primitive *p, int segments, int rings);
bool mesh_mirrored_grid(bvi_primitive *p, int cells);    /* UV islands mirrored in u and in v */
bool mesh_triangle_soup(bvi_primitive *p, uint32_t triangles, uint32_t seed);
bool mesh_with_degenerates(bvi_primitive *p, int cells); /* collapsed and zero-UV-area triangles */
void mesh_free(bvi_primitive *p);

#endif
