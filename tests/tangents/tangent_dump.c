/* Writes meshes for the MikkTSpace oracle (oracle.mjs): every normal-mapped primitive of the
 * shared assets (one variant per model) and generated meshes, de-indexed, with our corner
 * tangents and, where the file supplies them, its own.
 * usage: tangent_dump OUT_DIR [ASSETS_DIR]
 * Each mesh is OUT_DIR/<name>.bin: "BVTG", corners, has_file_tangents (u32 each), then per
 * corner positions[3], normals[3], uvs[2], ours[4] and, if present, file tangents[4] (f32). */
#include "bumpview.h"
#include "meshes.h"
#include "tangents/mikk_tangents.h"
#include "load/scene.h"
#include "tangents/tangents.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int written = 0;

static void write_block(FILE *f, const float *source, const uint32_t *indices, uint32_t corners, int n)
{
    for (uint32_t k = 0; k < corners; k++) {
        fwrite(&source[(size_t)indices[k] * n], sizeof(float), (size_t)n, f);
    }
}

static bool dump(const char *dir, const char *name, const bvi_primitive *p, const float *uvs,
                 const float *file_tangents)
{
    uint32_t corners = p->index_count;
    float *ours = malloc((size_t)corners * 4 * sizeof(float) + 1);
    uint8_t *defined = malloc((size_t)corners + 1);
    bvi_mikk_input input = {p->positions, p->normals, uvs, p->vertex_count, p->indices, corners, 0};
    bvi_mikk_stats stats;
    if (!ours || !defined || bvi_mikktspace_corners(&input, ours, defined, &stats) != BV_SUCCESS) {
        free(ours);
        free(defined);
        return false;
    }
    char path[2048];
    snprintf(path, sizeof path, "%s/%s.bin", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) {
        free(ours);
        free(defined);
        return false;
    }
    uint32_t header[3] = {0, corners, file_tangents != NULL};
    memcpy(header, "BVTG", 4);
    fwrite(header, sizeof header, 1, f);
    write_block(f, p->positions, p->indices, corners, 3);
    write_block(f, p->normals, p->indices, corners, 3);
    write_block(f, uvs, p->indices, corners, 2);
    fwrite(ours, sizeof(float), (size_t)corners * 4, f);
    if (file_tangents) {
        write_block(f, file_tangents, p->indices, corners, 4);
    }
    fwrite(defined, 1, corners, f);
    fclose(f);
    free(ours);
    free(defined);
    written++;
    printf("%s: %u triangles, %u degenerate, %u fallback corners\n", name, corners / 3,
           stats.degenerate_triangles, stats.fallback_corners);
    return true;
}

static void dump_asset(const char *dir, const char *assets, const char *relative)
{
    char path[2048], name[256];
    snprintf(path, sizeof path, "%s/%s", assets, relative);
    bv_scene *scene = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = path}, &scene) != BV_SUCCESS) {
        fprintf(stderr, "tangent_dump: %s\n", bv_last_error());
        exit(1);
    }
    const bvi_scene_data *data = &scene->data;
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        const bvi_primitive *p = &data->primitives[i];
        if (p->material < 0 || data->materials[p->material].normal_texture.image < 0) {
            continue;
        }
        bool owned = false;
        float *uvs = bvi_tangent_uvs(p, &data->materials[p->material].normal_texture, &owned);
        snprintf(name, sizeof name, "%.*s-%u", (int)strcspn(relative, "/"), relative, i);
        if (uvs && !dump(dir, name, p, uvs, p->tangents_generated ? NULL : p->tangents)) {
            exit(1);
        }
        if (owned) {
            free(uvs);
        }
    }
    bv_scene_destroy(scene);
}

static void dump_generated(const char *dir, const char *name, bool made, bvi_primitive *p)
{
    if (!made || !dump(dir, name, p, p->uv0, NULL)) {
        fprintf(stderr, "tangent_dump: cannot make %s\n", name);
        exit(1);
    }
    mesh_free(p);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: tangent_dump OUT_DIR [ASSETS_DIR]\n");
        return 2;
    }
    bvi_primitive p;
    dump_generated(argv[1], "gen-uv-sphere", mesh_uv_sphere(&p, 48, 24), &p);
    dump_generated(argv[1], "gen-mirrored-grid", mesh_mirrored_grid(&p, 24), &p);
    dump_generated(argv[1], "gen-triangle-soup", mesh_triangle_soup(&p, 3000, 7), &p);
    dump_generated(argv[1], "gen-degenerates", mesh_with_degenerates(&p, 24), &p);
    /* One variant per model: the meshes are the same in the others. */
    static const char *const assets[] = {
        "Avocado/glTF-Draco/Avocado.gltf",
        "Box With Spaces/glTF/Box With Spaces.gltf",
        "ClearCoatTest/glTF/ClearCoatTest.gltf",
        "DamagedHelmet/glTF-Binary/DamagedHelmet.glb",
        "NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb",
        "NormalTangentTest/glTF-Binary/NormalTangentTest.glb",
        "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf",
    };
    if (argc > 2) {
        for (size_t i = 0; i < sizeof assets / sizeof assets[0]; i++) {
            dump_asset(argv[1], argv[2], assets[i]);
        }
    }
    printf("%d meshes written\n", written);
    return 0;
}
