/* Image-based lighting rendered, against what energy conservation and the Khronos Sample
 * Viewer's orientation predict (tone map none, no key light; scenes and environments made here):
 *   furnace      a uniform white environment of radiance 1: spheres of white metal and of white
 *                dielectric at roughness 0 to 1 reflect 1 everywhere inside their silhouettes
 *                (measured at exposure -1, so that a gain above 1 would show and not clip)
 *   orientation  an environment with a distinct colour around each axis direction, built by the
 *                Sample Viewer's panorama mapping, seen in a mirror sphere from +Z: each colour
 *                where the reflection of the view ray points along its axis; turned by 90 degrees,
 *                the colours move as the Sample Viewer's rotation moves them
 * usage: test_ibl CASE WORK_DIR */
#include "check.h"
#include "environment/hdr_write.h"
#include "lightpath/layer_scene.h"

#include "bumpview.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979
#define SIZE 128      /* the target: one sphere filling most of it */
#define CAMERA_Z 3.2f
#define YFOV 0.75f

static bv_context *context;
static bv_target *target;
static const char *work_dir;

static double linear(const bv_image *image, int x, int y, int c)
{
    double v = image->pixels[(size_t)image->channels * ((size_t)y * (size_t)image->width + (size_t)x) + (size_t)c] / 255.0;
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

static bool alpha_full(const bv_image *image, int x, int y)
{
    return image->pixels[(size_t)image->channels * ((size_t)y * (size_t)image->width + (size_t)x) + 3] == 255;
}

/* One unit sphere of `material` at the origin, seen from +Z, in `environment`. */
static bool render_sphere(const char *name, const char *material, const bv_environment *environment,
                          const bv_view_desc *view_in, bv_image *out)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.gltf", work_dir, name);
    ls_object sphere = {.shape = LS_SPHERE, .material = material};
    ls_scene scene = {.objects = &sphere, .object_count = 1, .camera = true,
                      .camera_position = {0, 0, CAMERA_Z}, .camera_yfov = YFOV};
    bv_scene *loaded = NULL;
    bool ok = ls_write_gltf(path, &scene) &&
              bv_scene_create(&(bv_scene_desc){.path = path}, &loaded) == BV_SUCCESS;
    bv_view_desc view = *view_in;
    view.camera.file_camera = 1;
    view.tone_map = BV_TONE_MAP_NONE;
    view.environment = environment;
    view.no_key_light = true;
    view.transparent_background = true; /* alpha 255: inside the silhouette */
    ok = ok && bv_render(target, loaded, &view) == BV_SUCCESS &&
         bv_target_read_image(target, out) == BV_SUCCESS;
    CHECK(ok, "%s: %s", name, bv_last_error());
    if (ok) {
        snprintf(path, sizeof path, "%s/%s.png", work_dir, name);
        bv_image_write(out, path);
    }
    bv_scene_destroy(loaded);
    return ok;
}

static bv_environment *load_panorama(const char *name, int width, int height, const float *rgb)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.hdr", work_dir, name);
    bv_environment *environment = NULL;
    bool ok = hdr_write(path, width, height, rgb) &&
              bv_environment_load(&(bv_environment_desc){.path = path, .cache_dir = "",
                                                         .specular_size = 64},
                                  &environment) == BV_SUCCESS;
    CHECK(ok, "%s: %s", path, bv_last_error());
    return ok ? environment : NULL;
}

/* ---- furnace ------------------------------------------------------------------------------------ */

static void furnace(void)
{
    enum { W = 64, H = 32 };
    static float white[W * H * 3];
    for (int i = 0; i < W * H * 3; i++) {
        white[i] = 1.0f;
    }
    bv_environment *environment = load_panorama("white", W, H, white);
    const bv_view_desc view = {.exposure_ev = -1.0f}; /* radiance 1 lands at 0.5 */
    for (int metal = 1; metal >= 0 && environment; metal--) {
        printf("%s  roughness: min .. max of reflected / incident inside the silhouette\n",
               metal ? "white metal" : "white dielectric");
        for (int step = 0; step <= 10; step++) {
            double roughness = step / 10.0;
            char name[64], material[256];
            snprintf(name, sizeof name, "furnace_%s_%d", metal ? "metal" : "dielectric", step);
            snprintf(material, sizeof material,
                     "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [1, 1, 1, 1], "
                     "\"metallicFactor\": %d, \"roughnessFactor\": %g}}", metal, roughness);
            bv_image image = {0};
            if (!render_sphere(name, material, environment, &view, &image)) {
                continue;
            }
            double low = 1e9, high = -1e9;
            int inside = 0;
            for (int y = 0; y < image.height; y++) {
                for (int x = 0; x < image.width; x++) {
                    if (!alpha_full(&image, x, y)) {
                        continue;
                    }
                    inside++;
                    for (int c = 0; c < 3; c++) {
                        double ratio = linear(&image, x, y, c) / 0.5;
                        low = ratio < low ? ratio : low;
                        high = ratio > high ? ratio : high;
                    }
                }
            }
            printf("  %.1f  %.4f .. %.4f  (%d pixels)\n", roughness, low, high, inside);
            CHECK(inside > SIZE * SIZE / 4, "%s: the sphere covers only %d pixels", name, inside);
            CHECK(low >= 0.98 && high <= 1.02, "%s: %.4f .. %.4f, not within 2%% of 1", name, low, high);
            bv_image_free(&image);
        }
    }
    bv_environment_destroy(environment);
}

/* ---- orientation -------------------------------------------------------------------------------- */

/* The colour of each axis direction: +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow. */
static const float axis_colors[6][3] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};

static int dominant_axis(const double d[3])
{
    int axis = 0;
    for (int i = 1; i < 3; i++) {
        axis = fabs(d[i]) > fabs(d[axis]) ? i : axis;
    }
    return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}

/* The Sample Viewer's mapping of a panorama pixel to a world direction at its default rotation
 * (its loader keeps the top row first; its cube build reads (0.5 + atan2(d.z, d.x) / 2pi,
 * acos(d.y) / pi) with its y negated and undone again; its lookup turns by rotateY(90 deg)):
 * world r is at u = 0.5 + atan2(-r.x, r.z) / 2pi, v = acos(r.y) / pi, top row v = 0. */
static void sample_viewer_direction(double u, double v, double out[3])
{
    double theta = v * PI, phi = (u - 0.5) * 2.0 * PI;
    out[0] = -sin(theta) * sin(phi);
    out[1] = cos(theta);
    out[2] = sin(theta) * cos(phi);
}

/* Which axis colour a pixel shows (-1: none clearly). */
static int color_at(const bv_image *image, int x, int y)
{
    double rgb[3];
    for (int c = 0; c < 3; c++) {
        rgb[c] = linear(image, x, y, c);
    }
    for (int a = 0; a < 6; a++) {
        bool match = true;
        for (int c = 0; c < 3; c++) {
            match = match && fabs(rgb[c] - axis_colors[a][c]) < 0.25;
        }
        if (match) {
            return a;
        }
    }
    return -1;
}

static const char *const axis_names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

/* Where on the sphere's image the reflection of the view ray points along each axis: the centre
 * reflects +Z back; where the normal leans 45 degrees right, up, left or down, the reflection is
 * +X, +Y, -X, -Y (the camera is far enough that its rays are nearly parallel). */
static void check_mirror(const bv_image *image, const char *label, const int expected[5])
{
    /* The sphere's projected radius: its silhouette's half width across the middle row. */
    int left = SIZE, right = -1;
    for (int x = 0; x < SIZE; x++) {
        if (alpha_full(image, x, SIZE / 2)) {
            left = x < left ? x : left;
            right = x > right ? x : right;
        }
    }
    double cx = 0.5 * (left + right + 1), radius = 0.5 * (right - left + 1);
    /* A ray at angle a from the axis reaches the sphere's point of normal angle n; over a
     * distance of 3.2 radii, n of 45 degrees projects to about 0.66 of the silhouette's radius. */
    double reach = 0.66 * radius;
    const int points[5][2] = {{0, 0}, {1, 0}, {0, -1}, {-1, 0}, {0, 1}}; /* centre, right, up, left, down */
    for (int i = 0; i < 5; i++) {
        int x = (int)(cx + points[i][0] * reach), y = (int)(cx + points[i][1] * reach);
        int seen = color_at(image, x, y);
        CHECK(seen == expected[i], "%s: at (%d, %d) the mirror shows %s, the Sample Viewer's "
              "convention %s", label, x, y, seen >= 0 ? axis_names[seen] : "no axis colour",
              axis_names[expected[i]]);
    }
}

static void orientation(void)
{
    enum { W = 256, H = 128 };
    static float panorama[W * H * 3];
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            double d[3];
            sample_viewer_direction((x + 0.5) / W, (y + 0.5) / H, d);
            memcpy(&panorama[3 * (y * W + x)], axis_colors[dominant_axis(d)], sizeof axis_colors[0]);
        }
    }
    bv_environment *environment = load_panorama("axes", W, H, panorama);
    const char *mirror = "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [1, 1, 1, 1], "
                         "\"metallicFactor\": 1, \"roughnessFactor\": 0}}";
    bv_image image = {0};
    if (environment && render_sphere("mirror", mirror, environment, &(bv_view_desc){0}, &image)) {
        check_mirror(&image, "rotation 0", (const int[5]){4, 0, 2, 1, 3});
    }
    bv_image_free(&image);
    /* The Sample Viewer's rotation: lookups turn by rotateY(angle), so at 90 degrees the direction
     * +X reads the environment's -Z, +Z its +X, -X its +Z. */
    if (environment && render_sphere("mirror_90", mirror, environment,
                                     &(bv_view_desc){.environment_rotation_deg = 90.0f}, &image)) {
        check_mirror(&image, "rotation 90", (const int[5]){0, 5, 2, 4, 3});
    }
    bv_image_free(&image);
    bv_environment_destroy(environment);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s furnace|orientation WORK_DIR\n", argv[0]);
        return 2;
    }
    work_dir = argv[2];
    bool ok = bv_context_create(&(bv_context_desc){0}, &context) == BV_SUCCESS &&
              bv_target_create(context, &(bv_target_desc){.width = SIZE, .height = SIZE}, &target) ==
                  BV_SUCCESS;
    CHECK(ok, "context: %s", bv_last_error());
    if (ok && strcmp(argv[1], "furnace") == 0) {
        furnace();
    } else if (ok && strcmp(argv[1], "orientation") == 0) {
        orientation();
    } else if (ok) {
        fprintf(stderr, "unknown case %s\n", argv[1]);
        return 2;
    }
    bv_target_destroy(target);
    bv_context_destroy(context);
    return check_exit_code();
}
