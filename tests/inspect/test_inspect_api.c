/* bv_inspect_file through the C API (a shared model, the scene override, errors, both writers),
 * and the measures it rests on, on inputs whose answers are known by construction: UV islands,
 * degenerate and UV-less triangles, normals and tangents of a hand-made mesh; the curl test on
 * normal maps made from a height field in either convention, on ribs and on noise. */
#include "bumpview.h"
#include "check.h"

#include "inspect/inspect_map.h"
#include "inspect/inspect_mesh.h"
#include "normalmap/normal_formats.h"
#include "unused_scene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *assets;
static const char *work_dir;

/* ---- a hand-made mesh ----------------------------------------------------------------------------- */

/* Three unit quads in z = 0, two triangles each, +z normals: A at x 0..1 laid out as is
 * (u = x, v = 1 - y: glTF's v runs down), B at x 1..2 mirrored in u (u = 2 - x), sharing A's
 * edge x = 1 with the same UVs, and C apart at x 3..4 as is. Then a degenerate triangle (a
 * repeated index) and one with no UV area, on vertices of their own. Tangents are what
 * MikkTSpace gives such quads: +x with w = +1 where laid out as is, -x with w = -1 mirrored. */
enum { QUADS = 3, EXTRA_VERTICES = 6, VERTICES = 4 * QUADS + EXTRA_VERTICES };

typedef struct test_mesh {
    float positions[3 * VERTICES], normals[3 * VERTICES], tangents[4 * VERTICES], uvs[2 * VERTICES];
    uint32_t indices[3 * (2 * QUADS + 2)];
    bvi_primitive primitive;
} test_mesh;

static void make_mesh(test_mesh *m)
{
    memset(m, 0, sizeof *m);
    const float x0[QUADS] = {0.0f, 1.0f, 3.0f};
    const bool mirrored[QUADS] = {false, true, false};
    uint32_t k = 0;
    for (int q = 0; q < QUADS; q++) {
        for (int corner = 0; corner < 4; corner++) {
            uint32_t v = (uint32_t)(4 * q + corner);
            float x = x0[q] + (float)(corner & 1), y = (float)(corner >> 1);
            float *p = &m->positions[3 * v], *n = &m->normals[3 * v], *t = &m->tangents[4 * v];
            p[0] = x, p[1] = y, p[2] = 0.0f;
            n[2] = 1.0f;
            m->uvs[2 * v] = mirrored[q] ? 2.0f - x : x - x0[q];
            m->uvs[2 * v + 1] = 1.0f - y;
            t[0] = mirrored[q] ? -1.0f : 1.0f;
            t[3] = mirrored[q] ? -1.0f : 1.0f;
        }
        uint32_t b = (uint32_t)(4 * q);
        /* Counter-clockwise seen from +z: (0, 1, 3) and (0, 3, 2) of the quad's corners. */
        const uint32_t quad[6] = {b, b + 1, b + 3, b, b + 3, b + 2};
        memcpy(&m->indices[k], quad, sizeof quad);
        k += 6;
    }
    uint32_t e = 4 * QUADS;
    for (uint32_t v = e; v < VERTICES; v++) {
        m->positions[3 * v] = 10.0f + (float)(v - e);
        m->positions[3 * v + 1] = (float)((v - e) % 2);
        m->normals[3 * v + 2] = 1.0f;
        m->tangents[4 * v] = m->tangents[4 * v + 3] = 1.0f;
        m->uvs[2 * v] = 0.25f; /* the same UV everywhere: no UV area */
        m->uvs[2 * v + 1] = 0.75f;
    }
    const uint32_t extra[6] = {e, e, e + 1, e + 2, e + 3, e + 4};
    memcpy(&m->indices[k], extra, sizeof extra);
    m->primitive = (bvi_primitive){
        .vertex_count = VERTICES,
        .positions = m->positions,
        .normals = m->normals,
        .tangents = m->tangents,
        .uv0 = m->uvs,
        .index_count = (uint32_t)(sizeof m->indices / sizeof m->indices[0]),
        .indices = m->indices,
    };
}

static void test_mesh_measures(void)
{
    static test_mesh m;
    make_mesh(&m);
    bv_inspect_primitive out = {0};
    CHECK(bvi_inspect_mesh(&m.primitive, true, m.uvs, 10.0f, 1, &out) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(out.triangles == 8 && out.vertices == VERTICES, "%u triangles, %u vertices", out.triangles, out.vertices);
    CHECK(out.degenerate_triangles == 1, "%u degenerate", out.degenerate_triangles);
    CHECK(out.zero_uv_area_triangles == 1, "%u without UV area", out.zero_uv_area_triangles);
    /* A and B share an edge but not an orientation: three islands, B mirrored. */
    CHECK(out.uv_islands == 3 && out.mirrored_uv_islands == 1, "%u islands, %u mirrored", out.uv_islands,
          out.mirrored_uv_islands);
    CHECK(out.zero_normals == 0 && out.non_unit_normals == 0, "normals %u %u", out.zero_normals, out.non_unit_normals);
    CHECK(out.tangents_supplied && out.tangents_used && out.uvs_present, "flags");
    CHECK(out.compared_corners == 18, "%u corners compared (the quads' 18)", out.compared_corners);
    CHECK(out.tangent_angle_corners == 0 && out.tangent_w_corners == 0 && out.tangent_max_angle_deg < 0.01f,
          "exact tangents: %u over, %u w, max %g", out.tangent_angle_corners, out.tangent_w_corners,
          (double)out.tangent_max_angle_deg);
    CHECK(out.non_perpendicular_tangents == 0, "%u not perpendicular", out.non_perpendicular_tangents);

    /* Vertex 0 (A's corner in both of A's triangles): tangent turned 45 degrees in the plane,
     * then w flipped; vertex 5 (B's): normal scaled; vertex 8 (C's): tangent tilted 30 degrees
     * out of the plane; vertex 9: a zero normal. */
    make_mesh(&m);
    m.tangents[0] = m.tangents[1] = sqrtf(0.5f);
    m.tangents[3] = -1.0f;
    m.normals[3 * 5 + 2] = 0.5f;
    m.tangents[4 * 8 + 0] = cosf(0.5235988f);
    m.tangents[4 * 8 + 2] = sinf(0.5235988f);
    m.normals[3 * 9 + 2] = 0.0f;
    out = (bv_inspect_primitive){0};
    CHECK(bvi_inspect_mesh(&m.primitive, true, m.uvs, 10.0f, 1, &out) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(out.non_unit_normals == 1 && out.zero_normals == 1, "%u not unit, %u zero", out.non_unit_normals,
          out.zero_normals);
    CHECK(out.non_perpendicular_tangents == 1, "%u not perpendicular (vertex 8)", out.non_perpendicular_tangents);
    /* Vertex 0 is a corner of 2 triangles; vertex 8 of 2 (C's (8, 9, 11) and (8, 11, 10)). */
    CHECK(out.tangent_w_corners == 2, "%u corners with w flipped", out.tangent_w_corners);
    CHECK(out.tangent_angle_corners >= 4, "%u corners over 10 degrees", out.tangent_angle_corners);
    CHECK(out.tangent_max_angle_deg > 29.0f, "largest %g", (double)out.tangent_max_angle_deg);

    /* Not normal-mapped: no UV, island or tangent measures. */
    make_mesh(&m);
    out = (bv_inspect_primitive){0};
    CHECK(bvi_inspect_mesh(&m.primitive, false, NULL, 10.0f, 1, &out) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(out.degenerate_triangles == 1 && out.uv_islands == 0 && out.compared_corners == 0 &&
          out.zero_uv_area_triangles == 0, "not normal-mapped: %u %u %u", out.degenerate_triangles,
          out.uv_islands, out.compared_corners);
}

/* ---- normal maps of known convention -------------------------------------------------------------- */

enum { SIDE = 128 };

/* h = 0.6 sin(2 pi c / 32) cos(2 pi r / 24) + 0.4 sin(2 pi (c + r) / 40), in texels. */
static void height_gradient(double c, double r, double *dc, double *dr)
{
    const double k1 = 2 * M_PI / 32, k2 = 2 * M_PI / 24, k3 = 2 * M_PI / 40;
    *dc = 0.6 * k1 * cos(k1 * c) * cos(k2 * r) + 0.4 * k3 * cos(k3 * (c + r));
    *dr = -0.6 * k2 * sin(k1 * c) * sin(k2 * r) + 0.4 * k3 * cos(k3 * (c + r));
}

typedef enum map_kind { MAP_PLUS_Y, MAP_MINUS_Y, MAP_RIBS, MAP_NOISE } map_kind;

/* The normal of each texel: a +Y map has n ~ (-dh/dc, +dh/dr, 1) in image axes (rows down,
 * green up the image), a -Y one the green negated. */
static void make_normals(map_kind kind, float *normals)
{
    srand(11);
    for (int r = 0; r < SIDE; r++) {
        for (int c = 0; c < SIDE; c++) {
            double dc, dr;
            height_gradient(c, r, &dc, &dr);
            double n[3] = {-4 * dc, 4 * dr, 1.0};
            if (kind == MAP_MINUS_Y) {
                n[1] = -n[1];
            } else if (kind == MAP_RIBS) {
                n[0] = -0.8 * cos(2 * M_PI * c / 16.0), n[1] = 0.0;
            } else if (kind == MAP_NOISE) {
                n[0] = rand() / (double)RAND_MAX - 0.5, n[1] = rand() / (double)RAND_MAX - 0.5;
            }
            double length = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int i = 0; i < 3; i++) {
                normals[3 * (r * SIDE + c) + i] = (float)(n[i] / length);
            }
        }
    }
}

static double score_of(map_kind kind)
{
    static float normals[3 * SIDE * SIDE];
    make_normals(kind, normals);
    bvi_normal_level level = {.width = SIDE, .height = SIDE, .normals = normals};
    bvi_curl_energy e = bvi_normal_level_curl(&level, 2);
    CHECK(e.cells == (SIDE - 1) * (SIDE - 1), "%llu cells", (unsigned long long)e.cells);
    double total = e.as_stored + e.flipped;
    return total > 0 ? (e.flipped - e.as_stored) / total : 0.0;
}

/* The same through 8-bit texels and bvi_inspect_normal_map, as a file's map goes. */
static void test_map_report(void)
{
    static float normals[3 * SIDE * SIDE];
    static uint8_t pixels[3 * SIDE * SIDE];
    const struct {
        map_kind kind;
        bv_green_convention green;
    } cases[] = {{MAP_PLUS_Y, BV_GREEN_OPENGL}, {MAP_MINUS_Y, BV_GREEN_DIRECTX},
                 {MAP_RIBS, BV_GREEN_UNDETERMINED}, {MAP_NOISE, BV_GREEN_UNDETERMINED}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        make_normals(cases[i].kind, normals);
        for (size_t t = 0; t < 3 * SIDE * SIDE; t++) {
            pixels[t] = (uint8_t)lrintf((normals[t] * 0.5f + 0.5f) * 255.0f);
        }
        bvi_image image = {.width = SIDE, .height = SIDE, .channels = 3, .pixels = pixels};
        bv_inspect_normal_map map = {0};
        CHECK(bvi_inspect_normal_map(&image, 0.25, 2, &map) == BV_SUCCESS, "%s", bv_last_error());
        CHECK(map.green == cases[i].green, "map %zu: green %d (confidence %g), expected %d", i, (int)map.green,
              map.green_confidence, (int)cases[i].green);
        CHECK(!map.height_map && map.below_horizon == 0 && map.far_from_unit == 0, "map %zu: texels", i);
        CHECK(fabs(map.curl_as_stored + map.curl_flipped - 1.0) < 1e-9 || cases[i].kind == MAP_RIBS,
              "map %zu: the readings' shares add up to 1: %g + %g", i, map.curl_as_stored, map.curl_flipped);
    }
    /* Grey: a height map, no convention. Blue as b / 255: far from unit, unit that way. */
    for (size_t t = 0; t < 3 * SIDE * SIDE; t++) {
        pixels[t] = (uint8_t)((t / 3) % 251);
    }
    bvi_image grey = {.width = SIDE, .height = SIDE, .channels = 1, .pixels = pixels};
    bv_inspect_normal_map map = {0};
    CHECK(bvi_inspect_normal_map(&grey, 0.25, 2, &map) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(map.height_map && map.grey && map.green == BV_GREEN_UNDETERMINED, "grey: %d %d %d", map.height_map,
          map.grey, (int)map.green);
    /* Grey to within a few levels (a grey image through lossy chroma): still a height map. */
    for (size_t t = 0; t < SIDE * SIDE; t++) {
        uint8_t l = (uint8_t)(20 + t % 200);
        pixels[3 * t] = l, pixels[3 * t + 1] = (uint8_t)(l + 3), pixels[3 * t + 2] = (uint8_t)(l - 2);
    }
    bvi_image near_grey = {.width = SIDE, .height = SIDE, .channels = 3, .pixels = pixels};
    map = (bv_inspect_normal_map){0};
    CHECK(bvi_inspect_normal_map(&near_grey, 0.25, 2, &map) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(map.height_map && !map.grey && map.near_grey == SIDE * SIDE, "near grey: %d %d %llu", map.height_map,
          map.grey, (unsigned long long)map.near_grey);
    make_normals(MAP_PLUS_Y, normals);
    for (size_t t = 0; t < SIDE * SIDE; t++) {
        for (int c = 0; c < 3; c++) {
            float v = c < 2 ? normals[3 * t + c] * 0.5f + 0.5f : normals[3 * t + c];
            pixels[3 * t + c] = (uint8_t)lrintf(v * 255.0f);
        }
    }
    bvi_image unsigned_z = {.width = SIDE, .height = SIDE, .channels = 3, .pixels = pixels};
    map = (bv_inspect_normal_map){0};
    CHECK(bvi_inspect_normal_map(&unsigned_z, 0.25, 2, &map) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(map.far_from_unit > 0 && map.unit_as_unsigned_z == map.far_from_unit, "unsigned z: %llu far, %llu unit so",
          (unsigned long long)map.far_from_unit, (unsigned long long)map.unit_as_unsigned_z);
}

static void test_curl(void)
{
    double plus = score_of(MAP_PLUS_Y), minus = score_of(MAP_MINUS_Y);
    double ribs = score_of(MAP_RIBS), noise = score_of(MAP_NOISE);
    CHECK(plus > 0.95, "+Y height field: score %g", plus);
    CHECK(minus < -0.95, "-Y height field: score %g", minus);
    CHECK(ribs == 0.0, "ribs: score %g", ribs);
    CHECK(fabs(noise) < 0.1, "noise: score %g", noise);
}

/* ---- the public API ------------------------------------------------------------------------------- */

typedef struct text_buffer {
    char *text;
    size_t length;
} text_buffer;

static void collect(const char *bytes, size_t length, void *user_data)
{
    text_buffer *b = user_data;
    char *grown = realloc(b->text, b->length + length + 1);
    if (grown) {
        memcpy(grown + b->length, bytes, length);
        b->length += length;
        grown[b->length] = '\0';
        b->text = grown;
    }
}

static uint64_t bc5_chain(int w, int h)
{
    uint64_t total = 0;
    for (;;) {
        total += 16ull * (uint64_t)((w + 3) / 4) * (uint64_t)((h + 3) / 4);
        if (w == 1 && h == 1) {
            return total;
        }
        w = w > 1 ? w / 2 : 1, h = h > 1 ? h / 2 : 1;
    }
}

static void test_api_on_asset(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb", assets);
    bv_inspect_report *r = NULL;
    CHECK(bv_inspect_file(&(bv_inspect_desc){.scene.path = path}, &r) == BV_SUCCESS, "%s", bv_last_error());
    if (!r) {
        return;
    }
    CHECK(strcmp(r->path, path) == 0 && r->binary && r->scene == 0, "%s", r->path);
    CHECK(r->counts.meshes.in_file == 1 && r->counts.meshes.used == 1 && r->counts.draws == 1, "counts");
    CHECK(r->primitive_count == 1 && r->normal_map_count == 1, "%u primitives, %u maps", r->primitive_count,
          r->normal_map_count);
    CHECK(r->tangent_threshold_deg == 10.0f && r->green_min_confidence == 0.25, "defaults");
    if (r->normal_map_count == 1) {
        const bv_inspect_normal_map *m = &r->normal_maps[0];
        const bv_inspect_image *image = &r->images[m->image];
        CHECK(image->normal_map == 0 && (image->uses & BV_IMAGE_USE_NORMAL), "image %d", m->image);
        CHECK(image->normal_gpu_bytes[BV_NORMAL_FORMAT_BC5] == bc5_chain(image->width, image->height),
              "bc5 %llu", (unsigned long long)image->normal_gpu_bytes[BV_NORMAL_FORMAT_BC5]);
        CHECK(image->normal_gpu_bytes[BV_NORMAL_FORMAT_NONE] == 0, "none");
        CHECK(m->green == BV_GREEN_OPENGL && m->green_confidence > 0.5, "green %d %g", (int)m->green,
              m->green_confidence);
    }
    CHECK(r->warning_count == 0 && r->finding_count == r->note_count, "%u warnings", r->warning_count);
    for (uint32_t i = 0; i < r->finding_count; i++) {
        CHECK(bv_finding_code_name(r->findings[i].code) && *r->findings[i].message && *r->findings[i].subject,
              "finding %u", i);
    }
    text_buffer json = {0}, text = {0};
    CHECK(bv_inspect_report_write(r, BV_INSPECT_JSON, collect, &json) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(bv_inspect_report_write(r, BV_INSPECT_TEXT, collect, &text) == BV_SUCCESS, "%s", bv_last_error());
    CHECK(json.text && json.text[0] == '{' && strstr(json.text, "\"mirrored-uv-islands\""), "JSON");
    CHECK(text.text && strncmp(text.text, path, strlen(path)) == 0 && strstr(text.text, "findings:"), "text");
    CHECK(bv_inspect_report_write(r, (bv_inspect_style)7, collect, &text) == BV_ERROR_INVALID_ARGUMENT, "style");
    free(json.text);
    free(text.text);
    bv_inspect_report_free(r);

    /* MultipleScenes draws scene 1 by default; scene 0 when asked. */
    snprintf(path, sizeof path, "%s/MultipleScenes/glTF/MultipleScenes.gltf", assets);
    for (int scene = -1; scene <= 0; scene++) {
        bv_inspect_desc desc = {.scene = {.path = path, .override_scene = scene >= 0, .scene = scene}};
        r = NULL;
        CHECK(bv_inspect_file(&desc, &r) == BV_SUCCESS, "%s", bv_last_error());
        CHECK(r && r->scene == (scene < 0 ? 1 : 0) && r->counts.scenes.in_file == 2, "scene %d", r ? r->scene : -9);
        bv_inspect_report_free(r);
    }
}

/* The generated file with parts the default scene does not reach (tests/assets/unused_scene.h):
 * what is used and skipped, against what its writer says it wrote. */
static void test_skipped_parts(void)
{
    bvt_unused_scene written;
    if (!bvt_write_unused_scene(work_dir, "inspect_unused", true, &written)) {
        CHECK(false, "cannot write the unused scene into %s", work_dir);
        return;
    }
    for (int scene = 0; scene <= 1; scene++) {
        bv_inspect_report *r = NULL;
        bv_inspect_desc desc = {.scene = {.path = written.gltf_path, .override_scene = true, .scene = scene}};
        CHECK(bv_inspect_file(&desc, &r) == BV_SUCCESS, "%s", bv_last_error());
        if (!r) {
            continue;
        }
        const bv_inspect_counts *c = &r->counts;
        CHECK(c->meshes.in_file == 2 && c->meshes.used == (scene ? 2u : 1u), "scene %d: meshes %llu of %llu", scene,
              (unsigned long long)c->meshes.used, (unsigned long long)c->meshes.in_file);
        CHECK(c->triangles.in_file == 1 + (uint64_t)written.big_triangles &&
                  c->triangles.used == (scene ? c->triangles.in_file : 1u),
              "scene %d: triangles %llu of %llu (the grid has %u)", scene, (unsigned long long)c->triangles.used,
              (unsigned long long)c->triangles.in_file, written.big_triangles);
        CHECK(c->images.in_file == 3 && c->images.used == (scene ? 3u : 1u), "scene %d: images %llu of %llu", scene,
              (unsigned long long)c->images.used, (unsigned long long)c->images.in_file);
        uint64_t skipped_bytes = 0, small = 0;
        for (uint32_t i = 0; i < r->image_count; i++) {
            const bv_inspect_image *image = &r->images[i];
            if (!image->used) {
                CHECK(image->width == 0 && image->color_gpu_bytes == 0, "images[%u] skipped, not decoded", i);
                skipped_bytes += image->file_bytes;
            } else if (image->width == BVT_SMALL_IMAGE_SIDE) {
                small = image->color_gpu_bytes;
            }
        }
        if (scene == 0) {
            CHECK(skipped_bytes == written.big_image_png_bytes + written.uri_image_png_bytes,
                  "skipped images: %llu bytes, written %llu + %llu", (unsigned long long)skipped_bytes,
                  (unsigned long long)written.big_image_png_bytes, (unsigned long long)written.uri_image_png_bytes);
            /* 4x4, 2x2 and 1x1 RGB levels of the base colour: 63 bytes. */
            CHECK(small == 3 * (16 + 4 + 1), "the small texture's colour bytes: %llu", (unsigned long long)small);
        }
        bv_inspect_report_free(r);
    }
}

static void test_api_errors(void)
{
    bv_inspect_report *r = (bv_inspect_report *)&r;
    CHECK(bv_inspect_file(NULL, &r) == BV_ERROR_INVALID_ARGUMENT, "NULL desc");
    CHECK(bv_inspect_file(&(bv_inspect_desc){0}, &r) == BV_ERROR_INVALID_ARGUMENT && !r, "no path");
    CHECK(bv_inspect_file(&(bv_inspect_desc){.scene.path = "x.gltf"}, NULL) == BV_ERROR_INVALID_ARGUMENT, "NULL out");
    const char *missing = "/nonexistent/folder/missing.glb";
    CHECK(bv_inspect_file(&(bv_inspect_desc){.scene.path = missing}, &r) == BV_ERROR_INVALID_FILE && !r,
          "missing file");
    CHECK(strstr(bv_last_error(), missing) != NULL, "the message names the file: %s", bv_last_error());
    CHECK(bv_inspect_file(&(bv_inspect_desc){.scene.path = missing, .tangent_threshold_deg = -1.0f}, &r) ==
              BV_ERROR_INVALID_ARGUMENT, "negative threshold");
    CHECK(bv_inspect_file(&(bv_inspect_desc){.scene.path = missing, .green_min_confidence = 1.5}, &r) ==
              BV_ERROR_INVALID_ARGUMENT, "confidence over 1");
    CHECK(bv_finding_code_name(BV_FINDING_CODE_COUNT) == NULL, "code name past the end");
    for (int code = 0; code < BV_FINDING_CODE_COUNT; code++) {
        CHECK(bv_finding_code_name((bv_finding_code)code) != NULL, "code %d has a name", code);
    }
    bv_inspect_report_free(NULL);
}

int main(int argc, char **argv)
{
    assets = argc > 1 ? argv[1] : "../shared/assets";
    work_dir = argc > 2 ? argv[2] : ".";
    test_mesh_measures();
    test_curl();
    test_map_report();
    test_api_errors();
    test_skipped_parts();
    char probe[4096];
    snprintf(probe, sizeof probe, "%s/INDEX.md", assets);
    FILE *f = fopen(probe, "r");
    if (!f) {
        printf("the shared assets are not at %s: their part is skipped\n", assets);
        check_exit_code();
        return check_failures ? 1 : 77;
    }
    fclose(f);
    test_api_on_asset();
    return check_exit_code();
}
