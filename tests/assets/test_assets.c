/* The glTF loader on the shared Khronos sample models (read in place, never copied) and on a
 * generated file: every listed variant loads and renders framed; Draco variants match their
 * uncompressed ones; scene choice; sparse accessors; percent-encoded URIs; what is skipped.
 *
 * usage: test_assets GROUP ASSETS_DIR WORK_DIR
 *   GROUP: render_all | draco_matches | multiple_scenes | sparse | uri_spaces | skip_unused
 * Exits 77 (ctest: skipped) when ASSETS_DIR is absent, except skip_unused, which needs none. */
#include "bumpview.h"
#include "check.h"
#include "load/scene.h"
#include "unused_scene.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define WIDTH 160
#define HEIGHT 120
#define PIXELS (WIDTH * HEIGHT)
#define SKIP_CODE 77

static const char *assets_dir;
static const char *work_dir;
static bv_context *context;
static bv_target *target;

/* ---- helpers ---------------------------------------------------------------------------------- */

static const char *asset(const char *relative)
{
    static char path[2048];
    snprintf(path, sizeof path, "%s/%s", assets_dir, relative);
    return path;
}

static double now_ms(void)
{
    return bv_now_ms();
}

/* Loads with the given descriptor (its path set here); NULL, with a failed check, on error. */
static bv_scene *load_desc(const char *path, bv_scene_desc desc)
{
    desc.path = path;
    bv_scene *scene = NULL;
    bv_result result = bv_scene_create(&desc, &scene);
    CHECK(result == BV_SUCCESS, "%s: bv_scene_create: %s", path, bv_last_error());
    return result == BV_SUCCESS ? scene : NULL;
}

static bv_scene *load(const char *path) { return load_desc(path, (bv_scene_desc){0}); }

static bv_scene_info info_of(const bv_scene *scene)
{
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    return info;
}

static bool make_target(void)
{
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS) {
        CHECK(false, "no context: %s", bv_last_error());
        return false;
    }
    bv_result result = bv_target_create(context, &(bv_target_desc){.width = WIDTH, .height = HEIGHT}, &target);
    CHECK(result == BV_SUCCESS, "bv_target_create: %s", bv_last_error());
    return result == BV_SUCCESS;
}

/* Renders the default view; an image with no pixels on failure. */
static bv_image render(bv_scene *scene, const char *name)
{
    bv_image image = {0};
    bv_result result = bv_render(target, scene, &(bv_view_desc){0});
    CHECK(result == BV_SUCCESS, "%s: bv_render: %s", name, bv_last_error());
    if (result == BV_SUCCESS) {
        result = bv_target_read_image(target, &image);
        CHECK(result == BV_SUCCESS, "%s: bv_target_read_image: %s", name, bv_last_error());
    }
    CHECK(!image.pixels || (image.width == WIDTH && image.height == HEIGHT && image.channels == 3),
          "%s: image is %dx%dx%d", name, image.width, image.height, image.channels);
    return image;
}

/* The pixels that differ from the background (the top-left corner pixel) and their box. */
typedef struct coverage {
    int count;
    int min_x, min_y, max_x, max_y;
} coverage;

/* More than this much (sum over RGB, 0..765) counts as "not background": it ignores nothing
 * the renderer makes (the clear colour is exact) yet is safe against a stray rounding step. */
#define BACKGROUND_TOLERANCE 6

static coverage measure(const bv_image *image)
{
    coverage c = {0, WIDTH, HEIGHT, -1, -1};
    if (!image->pixels) {
        return c;
    }
    const uint8_t *bg = image->pixels;
    for (int y = 0; y < HEIGHT; y++) {
        for (int x = 0; x < WIDTH; x++) {
            const uint8_t *p = &image->pixels[3 * (y * WIDTH + x)];
            int difference = abs(p[0] - bg[0]) + abs(p[1] - bg[1]) + abs(p[2] - bg[2]);
            if (difference > BACKGROUND_TOLERANCE) {
                c.count++;
                c.min_x = x < c.min_x ? x : c.min_x;
                c.min_y = y < c.min_y ? y : c.min_y;
                c.max_x = x > c.max_x ? x : c.max_x;
                c.max_y = y > c.max_y ? y : c.max_y;
            }
        }
    }
    return c;
}

static uint32_t read_be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Width and height from a PNG's IHDR chunk, read here, not by the library under test. */
static bool png_size(const char *path, int *width, int *height)
{
    uint8_t header[24];
    FILE *f = fopen(path, "rb");
    bool ok = f && fread(header, 1, sizeof header, f) == sizeof header &&
              memcmp(header + 1, "PNG", 3) == 0 && memcmp(header + 12, "IHDR", 4) == 0;
    if (f) {
        fclose(f);
    }
    if (ok) {
        *width = (int)read_be32(header + 16);
        *height = (int)read_be32(header + 20);
    }
    return ok;
}

static float extent_of(const float min[3], const float max[3], int axis) { return max[axis] - min[axis]; }

static float max_extent(const float min[3], const float max[3])
{
    return fmaxf(extent_of(min, max, 0), fmaxf(extent_of(min, max, 1), extent_of(min, max, 2)));
}

/* ---- a. every variant of INDEX.md loads and renders, framed ----------------------------------- */

#define MAX_VARIANTS 256

/* The first column of the "Asset variants" table: lines "| `Path/To/File.gltf` | ...". */
static int read_index(char paths[][512], int capacity)
{
    FILE *f = fopen(asset("INDEX.md"), "r");
    CHECK(f != NULL, "cannot open %s", asset("INDEX.md"));
    if (!f) {
        return 0;
    }
    char line[4096];
    bool in_table = false;
    int count = 0;
    while (fgets(line, sizeof line, f) && count < capacity) {
        if (strncmp(line, "## ", 3) == 0) {
            in_table = strncmp(line, "## Asset variants", 17) == 0;
        }
        const char *end = in_table && strncmp(line, "| `", 3) == 0 ? strchr(line + 3, '`') : NULL;
        if (end && end - (line + 3) < 512) {
            memcpy(paths[count], line + 3, (size_t)(end - (line + 3)));
            paths[count][end - (line + 3)] = '\0';
            count++;
        }
    }
    fclose(f);
    return count;
}

/* The share of the frame an object covers. The renderer frames the drawn scene's bounds just
 * inside the frustum, so every object covers a good share: measured over the 40 variants at
 * 160x120 it is 8.6% (RiggedSimple, a thin upright cylinder) to 72.3% (TextureTransformTest, a
 * flat panel face-on). Below 3% the object is lost or tiny (a wrong scale or transform, bounds
 * that include something not drawn); above 85% it overflows the frame or the background is
 * gone (a failed clear, a full-screen primitive). */
#define MIN_COVERAGE 0.03
#define MAX_COVERAGE 0.85

/* Checks the coverage and the framing of a rendered image; returns the share covered. */
static double check_framed(const char *name, const bv_image *image)
{
    coverage c = measure(image);
    double share = (double)c.count / PIXELS;
    CHECK(share >= MIN_COVERAGE, "%s: only %.1f%% of the pixels differ from the background", name,
          100.0 * share);
    CHECK(share <= MAX_COVERAGE, "%s: %.1f%% of the pixels differ from the background", name, 100.0 * share);
    /* Every corner of the bounds lies inside the frustum with a 6% margin (render.c), so nothing
     * drawn may reach the image's border (measured: 3 pixels away at the closest). */
    CHECK(c.count == 0 || (c.min_x > 0 && c.min_y > 0 && c.max_x < WIDTH - 1 && c.max_y < HEIGHT - 1),
          "%s: the object touches the border (box x %d..%d, y %d..%d)", name, c.min_x, c.max_x,
          c.min_y, c.max_y);
    return share;
}

static void test_render_all(void)
{
    static char paths[MAX_VARIANTS][512];
    int count = read_index(paths, MAX_VARIANTS);
    /* INDEX.md lists 40 variants today; a parser that finds few has misread the table. */
    CHECK(count >= 20, "INDEX.md: only %d variants found", count);
    printf("%d variants in INDEX.md\n", count);
    if (!make_target()) {
        return;
    }
    for (int i = 0; i < count; i++) {
        double started = now_ms();
        bv_scene *scene = load(asset(paths[i]));
        if (!scene) {
            continue;
        }
        bv_scene_info info = info_of(scene);
        CHECK(info.draw_count > 0 && info.triangle_count > 0, "%s: %u draws, %u triangles", paths[i],
              info.draw_count, info.triangle_count);
        bv_image image = render(scene, paths[i]);
        double share = check_framed(paths[i], &image);
        printf("  %5.1f%% covered, %5.0f ms  %s\n", 100.0 * share, now_ms() - started, paths[i]);
        bv_image_free(&image);
        bv_scene_destroy(scene);
    }
}

/* ---- b. Draco variants against their uncompressed ones ---------------------------------------- */

/* The KHR_draco_mesh_compression files do not state their quantization in the glTF JSON (it is
 * inside the Draco bitstream). The Khronos Draco samples were made with glTF-Pipeline, whose
 * default (as draco_encoder's) is 11 bits for positions; Draco quantizes all three axes over one
 * range, the largest extent of the attribute's box, into 2^bits - 1 steps, so a decoded position
 * lies within half a step of its source on each axis. */
#define POSITION_BITS 11

static float half_step(const bvi_primitive *p)
{
    return 0.5f * max_extent(p->bounds_min, p->bounds_max) / (float)((1 << POSITION_BITS) - 1);
}

/* The half step plus the float rounding of the dequantization (min + q * step), a few units in
 * the last place of the largest coordinate. Measured: in all four models the farthest vertex is
 * 0.98 to 1.00 of the half step, which confirms 11 bits (at 12 it could be 0.5 at most). */
static float vertex_tolerance(const bvi_primitive *p)
{
    float largest = 0.0f;
    for (int axis = 0; axis < 3; axis++) {
        largest = fmaxf(largest, fmaxf(fabsf(p->bounds_min[axis]), fabsf(p->bounds_max[axis])));
    }
    return half_step(p) + 4.0f * FLT_EPSILON * largest;
}

/* Largest over a's vertices of the Chebyshev distance to the nearest vertex of b (brute force:
 * these meshes have at most a few thousand vertices). */
static float farthest_nearest(const bvi_primitive *a, const bvi_primitive *b)
{
    float worst = 0.0f;
    for (uint32_t i = 0; i < a->vertex_count; i++) {
        const float *p = &a->positions[3 * i];
        float best = FLT_MAX;
        for (uint32_t j = 0; j < b->vertex_count && best > 0.0f; j++) {
            const float *q = &b->positions[3 * j];
            float d = fmaxf(fabsf(p[0] - q[0]), fmaxf(fabsf(p[1] - q[1]), fabsf(p[2] - q[2])));
            best = d < best ? d : best;
        }
        worst = best > worst ? best : worst;
    }
    return worst;
}

/* How far the world-space box can move when each object-space bound moves by up to h: the
 * corners go through the draw's matrix, so axis i moves by at most h * sum_j |M[i][j]|. */
static void world_tolerance(const bvi_scene_data *data, float out[3])
{
    out[0] = out[1] = out[2] = 0.0f;
    for (uint32_t d = 0; d < data->draw_count; d++) {
        const float *m = data->draws[d].world; /* column-major */
        float h = vertex_tolerance(&data->primitives[data->draws[d].primitive]);
        for (int i = 0; i < 3; i++) {
            float t = h * (fabsf(m[i]) + fabsf(m[4 + i]) + fabsf(m[8 + i]));
            out[i] = t > out[i] ? t : out[i];
        }
    }
}

static void compare_draws(const char *model, const bvi_scene_data *plain, const bvi_scene_data *draco)
{
    for (uint32_t d = 0; d < plain->draw_count && d < draco->draw_count; d++) {
        const bvi_primitive *p = &plain->primitives[plain->draws[d].primitive];
        const bvi_primitive *q = &draco->primitives[draco->draws[d].primitive];
        CHECK(p->index_count == q->index_count, "%s draw %u: %u triangles, Draco %u", model, d,
              p->index_count / 3, q->index_count / 3);
        float tolerance = vertex_tolerance(p);
        float to_plain = farthest_nearest(q, p), to_draco = farthest_nearest(p, q);
        /* Both ways: no Draco vertex off the source mesh, and no source vertex missing. */
        CHECK(to_plain <= tolerance, "%s draw %u: a Draco vertex is %g from the nearest source vertex "
              "(tolerance %g)", model, d, (double)to_plain, (double)tolerance);
        CHECK(to_draco <= tolerance, "%s draw %u: a source vertex is %g from the nearest Draco vertex "
              "(tolerance %g)", model, d, (double)to_draco, (double)tolerance);
        printf("  %s draw %u: %u/%u vertices, farthest %.3g (%.2f of the half step)\n", model, d,
               p->vertex_count, q->vertex_count, (double)fmaxf(to_plain, to_draco),
               (double)(fmaxf(to_plain, to_draco) / half_step(p)));
    }
}

static void compare_draco_pair(const char *model)
{
    char plain_path[256], draco_path[256];
    snprintf(plain_path, sizeof plain_path, "%s/glTF/%s.gltf", model, model);
    snprintf(draco_path, sizeof draco_path, "%s/glTF-Draco/%s.gltf", model, model);
    bv_scene *plain = load(asset(plain_path));
    bv_scene *draco = plain ? load(asset(draco_path)) : NULL;
    if (plain && draco) {
        bv_scene_info a = info_of(plain), b = info_of(draco);
        CHECK(a.triangle_count == b.triangle_count && a.triangle_count > 0,
              "%s: %u triangles, Draco %u", model, a.triangle_count, b.triangle_count);
        CHECK(a.draw_count == b.draw_count, "%s: %u draws, Draco %u", model, a.draw_count, b.draw_count);
        float tolerance[3];
        world_tolerance(&plain->data, tolerance);
        for (int axis = 0; axis < 3; axis++) {
            /* and the float rounding of the corners' transform into world space */
            tolerance[axis] += 4.0f * FLT_EPSILON * fmaxf(fabsf(a.bounds_min[axis]), fabsf(a.bounds_max[axis]));
            CHECK(fabsf(a.bounds_min[axis] - b.bounds_min[axis]) <= tolerance[axis] &&
                      fabsf(a.bounds_max[axis] - b.bounds_max[axis]) <= tolerance[axis],
                  "%s axis %d: bounds %g..%g, Draco %g..%g (tolerance %g)", model, axis,
                  (double)a.bounds_min[axis], (double)a.bounds_max[axis], (double)b.bounds_min[axis],
                  (double)b.bounds_max[axis], (double)tolerance[axis]);
        }
        printf("%s: %u triangles in %u draws, bounds within %.3g\n", model, a.triangle_count,
               a.draw_count, (double)fmaxf(tolerance[0], fmaxf(tolerance[1], tolerance[2])));
        compare_draws(model, &plain->data, &draco->data);
    }
    bv_scene_destroy(draco);
    bv_scene_destroy(plain);
}

/* Draco-only models: the decoded geometry must at least be a real, solid, life-sized object.
 * The glTF unit is the metre and both are real things: an avocado (about 6 cm tall) and a
 * figure (under 2 m); 1 cm .. 10 m allows for any sane export, while a decoder that left the
 * positions quantized (integers up to 2^11) or produced garbage falls outside. Both are solid
 * shapes, so no axis may be flatter than 5% of the largest. */
static void check_plausible(const char *path)
{
    bv_scene *scene = load(asset(path));
    if (!scene) {
        return;
    }
    bv_scene_info info = info_of(scene);
    float largest = max_extent(info.bounds_min, info.bounds_max);
    for (int axis = 0; axis < 3; axis++) {
        CHECK(isfinite(info.bounds_min[axis]) && isfinite(info.bounds_max[axis]), "%s: bounds not finite", path);
        CHECK(extent_of(info.bounds_min, info.bounds_max, axis) >= 0.05f * largest,
              "%s: axis %d extent %g of largest %g", path, axis,
              (double)extent_of(info.bounds_min, info.bounds_max, axis), (double)largest);
    }
    CHECK(largest >= 0.01f && largest <= 10.0f, "%s: largest extent %g m", path, (double)largest);
    CHECK(info.triangle_count > 0, "%s: no triangles", path);
    printf("%s: %u triangles, extent %.4g x %.4g x %.4g\n", path, info.triangle_count,
           (double)extent_of(info.bounds_min, info.bounds_max, 0),
           (double)extent_of(info.bounds_min, info.bounds_max, 1),
           (double)extent_of(info.bounds_min, info.bounds_max, 2));
    bv_scene_destroy(scene);
}

static void test_draco_matches(void)
{
    static const char *const pairs[] = {"Box", "Duck", "CesiumMilkTruck", "RiggedSimple"};
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        compare_draco_pair(pairs[i]);
    }
    check_plausible("Avocado/glTF-Draco/Avocado.gltf");
    check_plausible("BrainStem/glTF-Draco/BrainStem.gltf");
}

/* ---- c. MultipleScenes ------------------------------------------------------------------------ */

/* The file: "scene": 1; scenes[0] = node 0 = mesh 0, a triangle (3 indices, accessors 0 and 1,
 * 6 + 36 bytes); scenes[1] = node 1 = mesh 1, a square (6 indices, accessors 2 and 3,
 * 12 + 48 bytes). Both lie in x, y [0, 1], z 0, so only the triangle counts and the pixels
 * (a square covers twice the triangle's area in the same framing) tell them apart. */
static int scene_pixels(bv_scene *scene, const char *name, unsigned triangles, uint64_t used_bytes,
                        uint64_t skipped_bytes)
{
    bv_scene_info info = info_of(scene);
    CHECK(info.draw_count == 1 && info.triangle_count == triangles, "%s: %u draws, %u triangles",
          name, info.draw_count, info.triangle_count);
    CHECK(info.load.nodes.loaded == 1 && info.load.nodes.skipped == 1, "%s: nodes %u/%u", name,
          info.load.nodes.loaded, info.load.nodes.skipped);
    CHECK(info.load.accessors.loaded == 2 && info.load.accessors.loaded_bytes == used_bytes &&
              info.load.accessors.skipped == 2 && info.load.accessors.skipped_bytes == skipped_bytes,
          "%s: accessors %u (%llu B) loaded, %u (%llu B) skipped", name, info.load.accessors.loaded,
          (unsigned long long)info.load.accessors.loaded_bytes, info.load.accessors.skipped,
          (unsigned long long)info.load.accessors.skipped_bytes);
    for (int axis = 0; axis < 2; axis++) {
        CHECK(info.bounds_min[axis] == 0.0f && info.bounds_max[axis] == 1.0f, "%s: axis %d %g..%g",
              name, axis, (double)info.bounds_min[axis], (double)info.bounds_max[axis]);
    }
    bv_image image = render(scene, name);
    int pixels = measure(&image).count;
    bv_image_free(&image);
    return pixels;
}

static void test_multiple_scenes(void)
{
    const char *path = asset("MultipleScenes/glTF/MultipleScenes.gltf");
    if (!make_target()) {
        return;
    }
    bv_scene *by_default = load(path);
    bv_scene *first = load_desc(path, (bv_scene_desc){.override_scene = true, .scene = 0});
    bv_scene *second = load_desc(path, (bv_scene_desc){.override_scene = true, .scene = 1});
    if (by_default && first && second) {
        int square = scene_pixels(by_default, "default scene (1)", 2, 60, 42);
        int triangle = scene_pixels(first, "scene 0", 1, 42, 60);
        int again = scene_pixels(second, "scene 1", 2, 60, 42);
        double ratio = (double)square / (triangle > 0 ? triangle : 1);
        CHECK(ratio > 1.7 && ratio < 2.3, "square %d px, triangle %d px: ratio %.2f, not about 2",
              square, triangle, ratio);
        CHECK(again == square, "scene 1 asked for: %d px, by default %d px", again, square);
        printf("square %d px, triangle %d px (ratio %.2f)\n", square, triangle, ratio);
    }
    bv_scene *missing = NULL;
    bv_result result = bv_scene_create(&(bv_scene_desc){.path = path, .override_scene = true, .scene = 2},
                                       &missing);
    CHECK(result == BV_ERROR_INVALID_FILE && !missing, "scene 2 of 2: result %s", bv_result_string(result));
    CHECK(strstr(bv_last_error(), "scene 2") != NULL, "message: %s", bv_last_error());
    bv_scene_destroy(second);
    bv_scene_destroy(first);
    bv_scene_destroy(by_default);
}

/* ---- d. SimpleSparseAccessor ------------------------------------------------------------------- */

/* From SimpleSparseAccessor.gltf: indices are bufferView 0 (offset 0, 36 unsigned shorts);
 * POSITION is accessor 1: bufferView 1 (offset 72, 14 float vec3) with sparse count 3, indices
 * bufferView 2 (offset 240, unsigned short), values bufferView 3 (offset 248, float vec3). The
 * numbers themselves are read from the .bin here, independently of the loader. */
#define SPARSE_VERTICES 14
#define SPARSE_CORNERS 36
#define SPARSE_COUNT 3

typedef struct sparse_file {
    uint16_t corners[SPARSE_CORNERS];
    float base[SPARSE_VERTICES][3];
    uint16_t moved[SPARSE_COUNT];
    float values[SPARSE_COUNT][3];
} sparse_file;

static float read_le_float(const uint8_t *p)
{
    uint32_t bits = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
    float value;
    memcpy(&value, &bits, sizeof value);
    return value;
}

static bool read_sparse_file(sparse_file *out)
{
    uint8_t bin[284];
    FILE *f = fopen(asset("SimpleSparseAccessor/glTF/SimpleSparseAccessor.bin"), "rb");
    bool ok = f && fread(bin, 1, sizeof bin, f) == sizeof bin;
    if (f) {
        fclose(f);
    }
    CHECK(ok, "cannot read SimpleSparseAccessor.bin (284 bytes)");
    for (int i = 0; ok && i < SPARSE_CORNERS; i++) {
        out->corners[i] = (uint16_t)(bin[2 * i] | bin[2 * i + 1] << 8);
    }
    for (int v = 0; ok && v < SPARSE_VERTICES; v++) {
        for (int c = 0; c < 3; c++) {
            out->base[v][c] = read_le_float(&bin[72 + 12 * v + 4 * c]);
        }
    }
    for (int s = 0; ok && s < SPARSE_COUNT; s++) {
        out->moved[s] = (uint16_t)(bin[240 + 2 * s] | bin[240 + 2 * s + 1] << 8);
        for (int c = 0; c < 3; c++) {
            out->values[s][c] = read_le_float(&bin[248 + 12 * s + 4 * c]);
        }
    }
    return ok;
}

/* The position vertex v must have once the sparse values are applied. */
static const float *expected_position(const sparse_file *file, int v)
{
    for (int s = 0; s < SPARSE_COUNT; s++) {
        if (file->moved[s] == v) {
            return file->values[s];
        }
    }
    return file->base[v];
}

static void test_sparse(void)
{
    sparse_file file;
    bv_scene *scene = read_sparse_file(&file) ? load(asset("SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf")) : NULL;
    if (!scene) {
        return;
    }
    /* The check means something only if the sparse values really move their vertices. */
    for (int s = 0; s < SPARSE_COUNT; s++) {
        CHECK(file.moved[s] < SPARSE_VERTICES &&
                  memcmp(file.values[s], file.base[file.moved[s]], sizeof file.values[s]) != 0,
              "sparse entry %d does not move vertex %u", s, file.moved[s]);
    }
    CHECK(scene->data.draw_count == 1 && scene->data.primitive_count == 1, "%u draws", scene->data.draw_count);
    const bvi_primitive *p = &scene->data.primitives[0];
    CHECK(p->index_count == SPARSE_CORNERS, "%u indices", p->index_count);
    /* Corner by corner, so that it holds whether or not the primitive was de-indexed for its flat
     * normals (the file has no NORMAL): the drawn position of corner k is vertex corners[k]'s. */
    int wrong = 0, moved_corners = 0;
    for (uint32_t k = 0; k < p->index_count && k < SPARSE_CORNERS; k++) {
        const float *got = &p->positions[3 * p->indices[k]];
        const float *want = expected_position(&file, file.corners[k]);
        bool moved = want != file.base[file.corners[k]];
        moved_corners += moved;
        if (memcmp(got, want, 3 * sizeof(float)) != 0) {
            wrong++;
            fprintf(stderr, "corner %u (vertex %u%s): (%g, %g, %g), expected (%g, %g, %g)\n", k,
                    file.corners[k], moved ? ", sparse" : "", (double)got[0], (double)got[1],
                    (double)got[2], (double)want[0], (double)want[1], (double)want[2]);
        }
    }
    CHECK(wrong == 0, "%d of %u corners have the wrong position", wrong, p->index_count);
    CHECK(moved_corners > 0, "no corner uses a sparse vertex");
    /* The accessor's max (6, 4, 0) is reached only through the sparse values. */
    bv_scene_info info = info_of(scene);
    CHECK(info.bounds_max[0] == 6.0f && info.bounds_max[1] == 4.0f && info.bounds_min[0] == 0.0f,
          "bounds %g..%g x %g..%g", (double)info.bounds_min[0], (double)info.bounds_max[0],
          (double)info.bounds_min[1], (double)info.bounds_max[1]);
    printf("%d corners use the %d sparse vertices; all %u positions as expected\n", moved_corners,
           SPARSE_COUNT, p->index_count);
    bv_scene_destroy(scene);
}

/* ---- e. Box With Spaces ------------------------------------------------------------------------- */

/* From the .gltf: one material uses all three images (percent-encoded URIs): normalTexture
 * "Normal%20Map.png", baseColorTexture "glTF%20Logo%20With%20Spaces.png",
 * metallicRoughnessTexture "Roughness%20Metallic.png"; the buffer's URI has plain spaces. */
static void check_image(const bv_scene *scene, int image, const char *file, const char *use)
{
    char path[1024];
    snprintf(path, sizeof path, "Box With Spaces/glTF/%s", file);
    int width = 0, height = 0;
    CHECK(png_size(asset(path), &width, &height), "cannot read the PNG header of %s", asset(path));
    CHECK(image >= 0 && (uint32_t)image < scene->data.image_count, "%s: no image", use);
    if (image < 0 || (uint32_t)image >= scene->data.image_count) {
        return;
    }
    const bvi_image *decoded = &scene->data.images[image];
    CHECK(decoded->pixels && decoded->width == width && decoded->height == height,
          "%s: decoded %dx%d, %s is %dx%d", use, decoded->width, decoded->height, file, width, height);
    printf("%s: %s %dx%dx%d\n", use, file, decoded->width, decoded->height, decoded->channels);
}

static void test_uri_spaces(void)
{
    const char *name = "Box With Spaces/glTF/Box With Spaces.gltf";
    if (!make_target()) {
        return;
    }
    bv_scene *scene = load(asset(name));
    if (!scene) {
        return;
    }
    bv_scene_info info = info_of(scene);
    CHECK(info.image_count == 3 && info.load.images.loaded == 3 && info.load.images.skipped == 0,
          "%u images, %u decoded, %u skipped", info.image_count, info.load.images.loaded,
          info.load.images.skipped);
    CHECK(info.material_count == 1, "%u materials", info.material_count);
    if (info.material_count == 1) {
        const bvi_material *m = &scene->data.materials[0];
        check_image(scene, m->normal_texture.image, "Normal Map.png", "normalTexture");
        check_image(scene, m->base_color_texture.image, "glTF Logo With Spaces.png", "baseColorTexture");
        check_image(scene, m->metallic_roughness_texture.image, "Roughness Metallic.png",
                    "metallicRoughnessTexture");
    }
    bv_image image = render(scene, name);
    printf("%.1f%% covered\n", 100.0 * check_framed(name, &image));
    bv_image_free(&image);
    bv_scene_destroy(scene);
}

/* ---- f. the unused mesh and images of a generated file are skipped ------------------------------ */

static bool image_is_pattern(const bvi_image *image, int side)
{
    if (!image->pixels || image->width != side || image->height != side || image->channels != 3) {
        return false;
    }
    for (int y = 0; y < side; y++) {
        for (int x = 0; x < side; x++) {
            uint8_t rgb[3];
            bvt_pattern_pixel(x, y, side, rgb);
            if (memcmp(rgb, &image->pixels[3 * (y * side + x)], 3) != 0) {
                return false;
            }
        }
    }
    return true;
}

static void print_report(const char *name, const bv_load_report *r)
{
    printf("%s:\n", name);
    const struct { const char *what; const bv_load_counts *c; } rows[] = {
        {"nodes", &r->nodes}, {"primitives", &r->primitives}, {"accessors", &r->accessors}, {"images", &r->images},
        {"buffers", &r->buffers}};
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        printf("  %-10s loaded %u (%llu B), skipped %u (%llu B)\n", rows[i].what, rows[i].c->loaded,
               (unsigned long long)rows[i].c->loaded_bytes, rows[i].c->skipped,
               (unsigned long long)rows[i].c->skipped_bytes);
    }
    printf("  parse %.2f ms, convert %.2f ms, image decode %.2f ms\n", r->parse_ms, r->convert_ms,
           r->image_decode_ms);
}

/* The default scene: only the triangle and its 4x4 texture. */
static void check_default_scene(const bv_scene *scene, const bvt_unused_scene *file, bool with_unused)
{
    bv_scene_info info = info_of(scene);
    const bv_load_report *r = &info.load;
    uint32_t unused = with_unused ? 1 : 0;
    print_report(with_unused ? "with the unused mesh and images" : "without them", r);
    CHECK(info.draw_count == 1 && info.triangle_count == 1, "%u draws, %u triangles", info.draw_count,
          info.triangle_count);
    CHECK(info.bounds_max[0] == 1.0f && info.bounds_max[1] == 1.0f, "bounds reach %g, %g: more than the triangle",
          (double)info.bounds_max[0], (double)info.bounds_max[1]);
    CHECK(r->nodes.loaded == 1 && r->nodes.skipped == unused, "nodes %u/%u", r->nodes.loaded, r->nodes.skipped);
    CHECK(r->primitives.loaded == 1 && r->primitives.loaded_bytes == file->used_primitive_bytes,
          "primitives loaded %u (%llu B, expected 1 of %llu B)", r->primitives.loaded,
          (unsigned long long)r->primitives.loaded_bytes, (unsigned long long)file->used_primitive_bytes);
    CHECK(r->primitives.skipped == unused, "primitives skipped %u, expected %u", r->primitives.skipped, unused);
    CHECK(r->accessors.loaded == file->used_accessors && r->accessors.loaded_bytes == file->used_accessor_bytes,
          "accessors loaded %u (%llu B), expected %u (%llu B)", r->accessors.loaded,
          (unsigned long long)r->accessors.loaded_bytes, file->used_accessors,
          (unsigned long long)file->used_accessor_bytes);
    CHECK(r->accessors.skipped == file->unused_accessors && r->accessors.skipped_bytes == file->unused_accessor_bytes,
          "accessors skipped %u (%llu B), expected %u (%llu B)", r->accessors.skipped,
          (unsigned long long)r->accessors.skipped_bytes, file->unused_accessors,
          (unsigned long long)file->unused_accessor_bytes);
    /* Decoded: the 4x4 texture only (its pixels, as bytes); skipped: both large images. */
    CHECK(info.image_count == 1 && r->images.loaded == 1 && r->images.loaded_bytes == file->small_image_pixel_bytes,
          "images: %u in the scene, %u decoded (%llu B)", info.image_count, r->images.loaded,
          (unsigned long long)r->images.loaded_bytes);
    CHECK(info.image_count == 1 && image_is_pattern(&scene->data.images[0], BVT_SMALL_IMAGE_SIDE),
          "the decoded texture is not the 4x4 one written");
    CHECK(r->images.skipped == 2 * unused, "images skipped %u", r->images.skipped);
    /* The bufferView image's encoded bytes are counted, and the external one's too, as the header
     * says ("encoded file bytes (skipped)"). */
    uint64_t with_uri = file->big_image_png_bytes + file->uri_image_png_bytes;
    CHECK(r->images.skipped_bytes == with_uri, "images skipped %llu B, expected %llu B (bufferView "
          "%llu + file %llu)", (unsigned long long)r->images.skipped_bytes, (unsigned long long)with_uri,
          (unsigned long long)file->big_image_png_bytes, (unsigned long long)file->uri_image_png_bytes);
    /* Of the buffer, only the triangle's views are read from the .bin (or the GLB's BIN chunk):
     * the 12 MB of the unused mesh and image never are (check_bytes_read holds the kernel to it). */
    uint64_t unread = file->buffer_bytes - file->used_buffer_bytes;
    CHECK(r->buffers.loaded == 1 && r->buffers.skipped == 0 && r->buffers.loaded_bytes == file->used_buffer_bytes &&
              r->buffers.skipped_bytes == unread,
          "buffers: %u loaded (%llu B read), %u skipped (%llu B unread), expected 1 (%llu B), 0 (%llu B)",
          r->buffers.loaded, (unsigned long long)r->buffers.loaded_bytes, r->buffers.skipped,
          (unsigned long long)r->buffers.skipped_bytes, (unsigned long long)file->used_buffer_bytes,
          (unsigned long long)unread);
    CHECK(!with_unused || unread > 12000000, "only %llu B unread", (unsigned long long)unread);
}

/* Scene 1 draws the large mesh too: the same counts must then say "loaded", which shows that the
 * numbers above follow the scene and that the skipped images were valid and decodable. */
static void check_everything_used(const bv_scene *scene, const bvt_unused_scene *file)
{
    bv_scene_info info = info_of(scene);
    const bv_load_report *r = &info.load;
    print_report("scene 1, everything used", r);
    uint64_t pixels = file->small_image_pixel_bytes + 3ull * BVT_BIG_IMAGE_SIDE * BVT_BIG_IMAGE_SIDE +
                      3ull * BVT_URI_IMAGE_SIDE * BVT_URI_IMAGE_SIDE;
    CHECK(info.triangle_count == 1 + file->big_triangles, "%u triangles, expected %u", info.triangle_count,
          1 + file->big_triangles);
    CHECK(r->nodes.skipped == 0 && r->primitives.loaded == 2 && r->primitives.skipped == 0 &&
              r->accessors.skipped == 0 && r->accessors.skipped_bytes == 0 && r->images.skipped == 0,
          "something skipped in the scene that uses everything");
    CHECK(r->accessors.loaded_bytes == file->used_accessor_bytes + file->unused_accessor_bytes,
          "accessors loaded %llu B", (unsigned long long)r->accessors.loaded_bytes);
    CHECK(r->buffers.loaded == 1 && r->buffers.loaded_bytes == file->buffer_bytes && r->buffers.skipped_bytes == 0,
          "buffers: %u loaded (%llu B), %llu B unread; expected the whole %llu B", r->buffers.loaded,
          (unsigned long long)r->buffers.loaded_bytes, (unsigned long long)r->buffers.skipped_bytes,
          (unsigned long long)file->buffer_bytes);
    CHECK(info.image_count == 3 && r->images.loaded == 3 && r->images.loaded_bytes == pixels,
          "%u images decoded (%llu B, expected %llu B)", r->images.loaded,
          (unsigned long long)r->images.loaded_bytes, (unsigned long long)pixels);
    int patterns = 0;
    for (uint32_t i = 0; i < scene->data.image_count; i++) {
        const bvi_image *image = &scene->data.images[i];
        patterns += image_is_pattern(image, image->width);
    }
    CHECK(patterns == 3, "%d of 3 decoded images hold the pattern written", patterns);
}

/* Bytes this process has read so far through read(2) and pread(2), all threads (Linux's
 * /proc/self/io rchar): the kernel's count, against which the load report's claim that a buffer's
 * unneeded bytes are never read is checked. -1 where there is none. */
static long long bytes_read_so_far(void)
{
    FILE *file = fopen("/proc/self/io", "r");
    long long n = -1;
    char line[128];
    while (file && fgets(line, sizeof line, file) && sscanf(line, "rchar: %lld", &n) != 1) {
    }
    if (file) {
        fclose(file);
    }
    return n;
}

static long long file_bytes(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 ? (long long)info.st_size : -1;
}

/* The load of `file` (its default scene) read at most what the report says it read: its files
 * (the .gltf and .bin, or the .glb) less the buffer bytes the report says were never read, and
 * 64 KiB for anything else (such as /proc/self/io). Before GLBs were read in parts, the GLB's load
 * read all of its 12.7 MB. */
static void check_bytes_read(const bvt_unused_scene *file, long long read, const bv_scene *scene)
{
    if (read < 0 || !scene) {
        return;
    }
    bv_scene_info info = info_of(scene);
    const bv_load_report *r = &info.load;
    bool glb = strstr(file->gltf_path, ".glb") != NULL;
    long long files = file_bytes(file->gltf_path) + (glb ? 0 : (long long)file->buffer_bytes);
    long long bound = files - (long long)r->buffers.skipped_bytes + 65536;
    printf("  read by the process: %lld B of %lld B (at most %lld B by the report)\n", read, files, bound);
    CHECK(read <= bound, "%s: the process read %lld B, more than the %lld B the report allows (%llu B of "
          "buffers never read)", file->gltf_path, read, bound, (unsigned long long)r->buffers.skipped_bytes);
}

static void test_skip_unused(void)
{
    bvt_unused_scene with, without, glb;
    bool written = bvt_write_unused_scene(work_dir, "skip_with", true, &with) &&
                   bvt_write_unused_scene(work_dir, "skip_without", false, &without) &&
                   bvt_write_unused_scene_glb(work_dir, "skip_glb", &glb);
    CHECK(written, "cannot write the generated files into %s", work_dir);
    if (!written) {
        return;
    }
    /* The .gltf with its .bin, and the same as a GLB (the buffer in the BIN chunk). */
    const bvt_unused_scene *files[] = {&with, &glb};
    for (size_t i = 0; i < 2; i++) {
        long long before = bytes_read_so_far();
        bv_scene *a = load(files[i]->gltf_path);
        long long read_default = before < 0 ? -1 : bytes_read_so_far() - before;
        before = bytes_read_so_far();
        bv_scene *all = load_desc(files[i]->gltf_path, (bv_scene_desc){.override_scene = true, .scene = 1});
        long long read_all = before < 0 ? -1 : bytes_read_so_far() - before;
        printf("%s\n", files[i]->gltf_path);
        if (a) check_default_scene(a, files[i], true);
        check_bytes_read(files[i], read_default, a);
        if (all) check_everything_used(all, files[i]);
        /* The counter sees the reads: the whole buffer when everything is drawn. */
        CHECK(read_all < 0 || read_all >= (long long)files[i]->buffer_bytes, "%s, scene 1: the process read "
              "only %lld B of the %llu B buffer", files[i]->gltf_path, read_all,
              (unsigned long long)files[i]->buffer_bytes);
        bv_scene_destroy(all);
        bv_scene_destroy(a);
    }
    bv_scene *b = load(without.gltf_path);
    if (b) check_default_scene(b, &without, false);
    bv_scene_destroy(b);
}

/* ---- main ------------------------------------------------------------------------------------- */

/* ---- g. alpha stays unassociated ------------------------------------------------------------ */

/* glTF colours are not premultiplied: a 2x1 RGBA PNG, texel 0 (200, 100, 50) at alpha 64, must
 * decode as stored (OpenImageIO premultiplies PNG alpha unless told not to). */
static void test_unassociated_alpha(void)
{
    static const unsigned char png[] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
        0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01,
        0x08, 0x06, 0x00, 0x00, 0x00, 0xf4, 0x22, 0x7f, 0x8a, 0x00, 0x00, 0x00,
        0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x38, 0x91, 0x62, 0xe4,
        0xc0, 0x25, 0x22, 0xf7, 0x1f, 0x00, 0x0d, 0x10, 0x02, 0xda, 0x5d, 0xf5,
        0x68, 0xe4, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42,
        0x60, 0x82,
    };
    static const char gltf[] =
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        "\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,"
        "\"TEXCOORD_0\":1},\"material\":0}]}],\"materials\":[{\"pbrMetallicRoughness\":"
        "{\"baseColorTexture\":{\"index\":0}},\"alphaMode\":\"BLEND\"}],"
        "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"rgba.png\"}],"
        "\"buffers\":[{\"byteLength\":60,\"uri\":\"data:application/octet-stream;base64,"
        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/\"}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":24}],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\","
        "\"min\":[0,0,0],\"max\":[1,1,0]},{\"bufferView\":1,\"componentType\":5126,\"count\":3,"
        "\"type\":\"VEC2\"}]}";
    char png_path[1024], gltf_path[1024];
    snprintf(png_path, sizeof png_path, "%s/rgba.png", work_dir);
    snprintf(gltf_path, sizeof gltf_path, "%s/alpha.gltf", work_dir);
    FILE *f = fopen(png_path, "wb");
    CHECK(f && fwrite(png, 1, sizeof png, f) == sizeof png, "cannot write %s", png_path);
    if (f) {
        fclose(f);
    }
    f = fopen(gltf_path, "wb");
    CHECK(f && fwrite(gltf, 1, sizeof gltf - 1, f) == sizeof gltf - 1, "cannot write %s", gltf_path);
    if (f) {
        fclose(f);
    }
    bv_scene *scene = load(gltf_path);
    if (!scene) {
        return;
    }
    CHECK(scene->data.image_count == 1, "%u images", scene->data.image_count);
    if (scene->data.image_count == 1) {
        const bvi_image *image = &scene->data.images[0];
        const uint8_t *t = image->pixels;
        CHECK(image->channels == 4 && t[0] == 200 && t[1] == 100 && t[2] == 50 && t[3] == 64,
              "texel 0 decoded as (%d, %d, %d, %d) with %d channels, stored (200, 100, 50, 64)",
              t[0], t[1], t[2], t[3], image->channels);
    }
    bv_scene_destroy(scene);
}

static const struct group {
    const char *name;
    void (*run)(void);
    bool needs_assets;
} groups[] = {
    {"render_all", test_render_all, true},       {"draco_matches", test_draco_matches, true},
    {"multiple_scenes", test_multiple_scenes, true}, {"sparse", test_sparse, true},
    {"uri_spaces", test_uri_spaces, true},       {"skip_unused", test_skip_unused, false},
    {"unassociated_alpha", test_unassociated_alpha, false},
};

static bool is_directory(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 && S_ISDIR(info.st_mode);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_assets GROUP ASSETS_DIR WORK_DIR\n");
        return 2;
    }
    assets_dir = argv[2];
    work_dir = argv[3];
    for (size_t i = 0; i < sizeof groups / sizeof groups[0]; i++) {
        if (strcmp(argv[1], groups[i].name) != 0) {
            continue;
        }
        if (groups[i].needs_assets && !is_directory(assets_dir)) {
            printf("shared assets not found at %s; skipping\n", assets_dir);
            return SKIP_CODE;
        }
        double started = now_ms();
        groups[i].run();
        printf("%s: %.0f ms\n", groups[i].name, now_ms() - started);
        bv_target_destroy(target);
        bv_context_destroy(context);
        return check_exit_code();
    }
    fprintf(stderr, "test_assets: unknown group %s\n", argv[1]);
    return 2;
}
