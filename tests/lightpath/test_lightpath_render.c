/* The light-path layers rendered, each with the layer and with it stripped, against what its
 * extension's formulas predict (tone map none, so that values are linear; scenes made here):
 *   transmission  a thin panel over an unlit background passes (A - B) base (1 - F0) of the
 *                 difference between two backgrounds A and B; stripped, nothing
 *   volume        the same through a slab of thickness t: Beer-Lambert, c^(t / d) per channel
 *   dispersion    an edge seen through a tilted slab splits by channel as Snell's law at the
 *                 spec's per-channel iors predicts; without dispersion it does not
 *   iridescence   a thin film's colour at normal incidence orders its channels as the Airy
 *                 reflectance does, and shifts toward the rim; stripped, grey
 *   anisotropy    the highlight's half-maximum extents on a sphere have the ratio the spec's
 *                 anisotropic GGX gives, and a rotation of 90 degrees swaps them
 *   view          the anisotropy debug view is (d + 1) / 2 of the rotated direction
 * usage: test_lightpath_render CASE WORK_DIR */
#include "check.h"
#include "layer_scene.h"

#include "bumpview.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 256
#define HEIGHT 256
#define YFOV 0.6f
#define CAMERA_Z 5.0f
#define PI 3.14159265358979

static bv_context *context;
static bv_target *target;
static const char *work_dir;
static bv_environment *environment; /* the "environment" case: the neutral studio */
static bool skipped; /* ctest 77: no environment in this build */

#define USED "\"KHR_materials_transmission\", \"KHR_materials_volume\", \"KHR_materials_dispersion\", " \
             "\"KHR_materials_iridescence\", \"KHR_materials_anisotropy\", \"KHR_materials_unlit\""

static double linear(const bv_image *image, int x, int y, int c)
{
    double v = image->pixels[(size_t)image->channels * ((size_t)y * (size_t)image->width + (size_t)x) + (size_t)c] / 255.0;
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

/* The mean linear value of channel c over a (2r+1)^2 block at x, y. */
static double block(const bv_image *image, int x, int y, int r, int c)
{
    double sum = 0.0;
    for (int dy = -r; dy <= r; dy++) {
        for (int dx = -r; dx <= r; dx++) {
            sum += linear(image, x + dx, y + dy, c);
        }
    }
    return sum / ((2 * r + 1) * (2 * r + 1));
}

/* Writes the scene, renders it from its camera and reads it back; false on failure. */
static bool render(const char *name, const ls_object *objects, int count, const bv_view_desc *view_in,
                   bv_image *out)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.gltf", work_dir, name);
    ls_scene scene = {.objects = objects, .object_count = count, .camera = true,
                      .camera_position = {0, 0, CAMERA_Z}, .camera_yfov = YFOV, .extensions_used = USED};
    bv_scene *loaded = NULL;
    bool ok = ls_write_gltf(path, &scene) && bv_scene_create(&(bv_scene_desc){.path = path}, &loaded) == BV_SUCCESS;
    bv_view_desc view = *view_in;
    view.camera.file_camera = 1;
    view.tone_map = BV_TONE_MAP_NONE;
    view.environment = environment;
    view.environment_intensity = environment ? 1.0f : 0.0f;
    ok = ok && bv_render(target, loaded, &view) == BV_SUCCESS && bv_target_read_image(target, out) == BV_SUCCESS;
    CHECK(ok, "%s: %s", name, bv_last_error());
    if (ok) {
        char png[1024];
        snprintf(png, sizeof png, "%s/%s.png", work_dir, name);
        bv_image_write(out, png);
    }
    bv_scene_destroy(loaded);
    return ok;
}

/* An unlit background quad of colour `rgb` behind everything. */
static const char *unlit(char *buffer, size_t size, const double rgb[3])
{
    snprintf(buffer, size, "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [%g, %g, %g, 1]}, "
             "\"extensions\": {\"KHR_materials_unlit\": {}}}", rgb[0], rgb[1], rgb[2]);
    return buffer;
}

/* The panel's pass-through: (pixel over A - pixel over B) / (A - B) at the image centre. */
static void pass_through(const char *name, const char *panel, double out[3])
{
    static const double a[3] = {0.8, 0.4, 0.2}, b[3] = {0.1, 0.15, 0.5};
    char background[256];
    bv_image over[2] = {{0}};
    bv_view_desc view = {.light_direction = {0.0f, 1.0f, -0.2f}};
    for (int i = 0; i < 2; i++) {
        ls_object objects[2] = {
            {.shape = LS_QUAD, .translation = {0, 0, -2}, .scale = {4, 4, 1},
             .material = unlit(background, sizeof background, i ? b : a)},
            {.shape = LS_QUAD, .scale = {0.6f, 0.6f, 1}, .material = panel},
        };
        char label[128];
        snprintf(label, sizeof label, "%s_%c", name, i ? 'b' : 'a');
        render(label, objects, 2, &view, &over[i]);
    }
    for (int c = 0; c < 3; c++) {
        out[c] = over[0].pixels && over[1].pixels
                     ? (block(&over[0], WIDTH / 2, HEIGHT / 2, 3, c) - block(&over[1], WIDTH / 2, HEIGHT / 2, 3, c)) /
                           (a[c] - b[c])
                     : NAN;
    }
    bv_image_free(&over[0]);
    bv_image_free(&over[1]);
}

static void case_transmission(void)
{
    const double base[3] = {0.5, 0.8, 1.0};
    char panel[512], stripped[512];
    snprintf(panel, sizeof panel, "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [%g, %g, %g, 1], "
             "\"metallicFactor\": 0, \"roughnessFactor\": 0}, \"extensions\": {\"KHR_materials_transmission\": "
             "{\"transmissionFactor\": 1}}}", base[0], base[1], base[2]);
    snprintf(stripped, sizeof stripped, "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [%g, %g, %g, 1], "
             "\"metallicFactor\": 0, \"roughnessFactor\": 0}}", base[0], base[1], base[2]);
    double with[3], without[3];
    pass_through("transmission", panel, with);
    pass_through("transmission_stripped", stripped, without);
    /* glTF's dielectric: F0 = 0.04 facing the camera, so 0.96 of the light passes. */
    for (int c = 0; c < 3; c++) {
        double expected = base[c] * (1.0 - 0.04);
        printf("transmission channel %d: passes %.4f of the background (expected %.4f); stripped %.4f\n", c,
               with[c], expected, without[c]);
        CHECK(fabs(with[c] - expected) < 0.02, "transmission channel %d: %.4f, expected %.4f", c, with[c], expected);
        CHECK(fabs(without[c]) < 0.01, "stripped transmission channel %d passes %.4f", c, without[c]);
    }
}

static void case_volume(void)
{
    const double color[3] = {0.5, 0.8, 0.9}, distance = 1.0, thickness = 0.5;
    char thin[512], slab[768];
    snprintf(thin, sizeof thin, "{\"pbrMetallicRoughness\": {\"metallicFactor\": 0, \"roughnessFactor\": 0}, "
             "\"extensions\": {\"KHR_materials_transmission\": {\"transmissionFactor\": 1}}}");
    snprintf(slab, sizeof slab, "{\"pbrMetallicRoughness\": {\"metallicFactor\": 0, \"roughnessFactor\": 0}, "
             "\"extensions\": {\"KHR_materials_transmission\": {\"transmissionFactor\": 1}, \"KHR_materials_volume\": "
             "{\"thicknessFactor\": %g, \"attenuationDistance\": %g, \"attenuationColor\": [%g, %g, %g]}}}",
             thickness, distance, color[0], color[1], color[2]);
    double with[3], without[3];
    pass_through("volume", slab, with);
    pass_through("volume_stripped", thin, without);
    for (int c = 0; c < 3; c++) {
        /* Beer-Lambert with sigma = -ln(c) / d over the thickness: c^(t / d). */
        double expected = exp(log(color[c]) / distance * thickness), ratio = with[c] / without[c];
        printf("volume channel %d: transmittance %.4f (expected c^(t/d) = %.4f)\n", c, ratio, expected);
        CHECK(fabs(ratio - expected) < 0.02, "volume channel %d: %.4f, expected %.4f", c, ratio, expected);
    }
}

/* Where along row y channel c crosses halfway between its left and right levels, from x0 to x1. */
static double crossing(const bv_image *image, int y, int x0, int x1, int c)
{
    double left = linear(image, x0, y, c), right = linear(image, x1, y, c), half = 0.5 * (left + right);
    for (int x = x0; x < x1; x++) {
        double p = linear(image, x, y, c), q = linear(image, x + 1, y, c);
        if ((p - half) * (q - half) <= 0.0 && p != q) {
            return x + 0.5 + (half - p) / (q - p);
        }
    }
    return NAN;
}

/* Snell's law in vector form (GLSL's refract), eta = 1 / ior. */
static void refract3(const double i[3], const double n[3], double eta, double out[3])
{
    double d = i[0] * n[0] + i[1] * n[1] + i[2] * n[2];
    double k = 1.0 - eta * eta * (1.0 - d * d);
    for (int a = 0; a < 3; a++) {
        out[a] = eta * i[a] - (eta * d + sqrt(k)) * n[a];
    }
}

/* The image column of the point where the ray through the image centre, refracted into a slab
 * with normal n at ior, leaves it after `thickness` (the spec's volume model). */
static double exit_column(const double n[3], double ior, double thickness)
{
    const double in[3] = {0, 0, -1};
    double r[3];
    refract3(in, n, 1.0 / ior, r);
    double x = thickness * r[0], z = thickness * r[2];
    return WIDTH / 2.0 + WIDTH / 2.0 * (x / (CAMERA_Z - z)) / tan(YFOV / 2.0);
}

static void case_dispersion(void)
{
    const double ior = 1.5, dispersion = 5.0, thickness = 1.0, tilt = 40.0 * PI / 180.0;
    char slab[768], plain[768];
    const char *format = "{\"pbrMetallicRoughness\": {\"metallicFactor\": 0, \"roughnessFactor\": 0}, "
                         "\"extensions\": {\"KHR_materials_transmission\": {\"transmissionFactor\": 1}, "
                         "\"KHR_materials_volume\": {\"thicknessFactor\": %g}, \"KHR_materials_dispersion\": "
                         "{\"dispersion\": %g}}}";
    snprintf(slab, sizeof slab, format, thickness, dispersion);
    snprintf(plain, sizeof plain, format, thickness, 0.0);
    /* An edge of white and black behind the slab, the slab turned about Y; the edge is placed
     * where the refracted centre ray meets the background, so that it shows near the centre. */
    double n[3] = {sin(tilt), 0, cos(tilt)};
    double green_shift = exit_column(n, ior, thickness) - WIDTH / 2.0;
    double world_per_pixel = 2.0 * (CAMERA_Z + 2.0) * tan(YFOV / 2.0) / WIDTH;
    float edge = (float)(green_shift * world_per_pixel);
    char white[256], black[256];
    const double one[3] = {1, 1, 1}, zero[3] = {0, 0, 0};
    double measured[2];
    for (int i = 0; i < 2; i++) {
        ls_object objects[3] = {
            {.shape = LS_QUAD, .translation = {edge - 4.0f, 0, -2}, .scale = {4, 4, 1},
             .material = unlit(white, sizeof white, one)},
            {.shape = LS_QUAD, .translation = {edge + 4.0f, 0, -2}, .scale = {4, 4, 1},
             .material = unlit(black, sizeof black, zero)},
            {.shape = LS_QUAD, .scale = {0.8f, 0.8f, 1}, .material = i ? plain : slab,
             .rotation = {0, (float)sin(tilt / 2), 0, (float)cos(tilt / 2)}},
        };
        bv_image image = {0};
        bv_view_desc view = {.light_direction = {0.0f, 1.0f, -0.2f}};
        if (!render(i ? "dispersion_stripped" : "dispersion", objects, 3, &view, &image)) {
            return;
        }
        double red = crossing(&image, HEIGHT / 2, WIDTH / 2 - 30, WIDTH / 2 + 30, 0);
        double blue = crossing(&image, HEIGHT / 2, WIDTH / 2 - 30, WIDTH / 2 + 30, 2);
        measured[i] = red - blue;
        bv_image_free(&image);
    }
    /* The spec's iors: ior -+ (ior - 1) 0.025 dispersion for red and blue. The edge shows where
     * the exit point is at the edge, so a channel whose exit lies further right sees it further
     * left: the split is the difference of exit columns, reversed. */
    double half = (ior - 1.0) * 0.025 * dispersion;
    double expected = exit_column(n, ior + half, thickness) - exit_column(n, ior - half, thickness);
    printf("dispersion: red edge minus blue edge %.2f px (expected %.2f); without dispersion %.2f px\n",
           measured[0], expected, measured[1]);
    CHECK(isfinite(measured[0]) && fabs(measured[0] - expected) < 0.3 * fabs(expected) + 0.5,
          "dispersion: %.2f px, expected %.2f", measured[0], expected);
    CHECK(fabs(expected) > 2.0, "the scene must split the channels visibly (%.2f px)", expected);
    CHECK(isfinite(measured[1]) && fabs(measured[1]) < 0.5, "without dispersion the channels split by %.2f px",
          measured[1]);
}

/* Airy's reflectance of a film (index film, thickness d nm) on a substrate (index base) at
 * normal incidence for wavelength lambda: |(r12 + r23 e^{i delta}) / (1 + r12 r23 e^{i delta})|^2. */
static double airy(double film, double base, double d, double lambda)
{
    double r12 = (1.0 - film) / (1.0 + film), r23 = (film - base) / (film + base);
    double delta = 4.0 * PI * film * d / lambda;
    double nr = r12 + r23 * cos(delta), ni = r23 * sin(delta);
    double dr = 1.0 + r12 * r23 * cos(delta), di = r12 * r23 * sin(delta);
    return (nr * nr + ni * ni) / (dr * dr + di * di);
}

static void case_iridescence(void)
{
    const double thicknesses[2] = {250.0, 160.0};
    for (int t = 0; t < 3; t++) {
        char sphere[768];
        if (t < 2) {
            snprintf(sphere, sizeof sphere, "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0, 0, 0, 1], "
                     "\"metallicFactor\": 0, \"roughnessFactor\": 0}, \"extensions\": {\"KHR_materials_iridescence\": "
                     "{\"iridescenceFactor\": 1, \"iridescenceIor\": 1.3, \"iridescenceThicknessMaximum\": %g}}}",
                     thicknesses[t]);
        } else {
            snprintf(sphere, sizeof sphere, "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0, 0, 0, 1], "
                     "\"metallicFactor\": 0, \"roughnessFactor\": 0}}");
        }
        ls_object object = {.shape = LS_SPHERE, .material = sphere};
        bv_view_desc view = {.light_direction = {0.0f, 0.0f, -1.0f}, .exposure_ev = 3.0f};
        bv_image image = {0};
        char name[64];
        snprintf(name, sizeof name, t < 2 ? "iridescence_%.0f" : "iridescence_stripped", thicknesses[t % 2]);
        if (!render(name, &object, 1, &view, &image)) {
            return;
        }
        /* The sphere's centre faces the camera; the rim point is 0.8 of the way out along x. */
        double radius_px = WIDTH / 2.0 / (tan(YFOV / 2.0) * sqrt(CAMERA_Z * CAMERA_Z - 1.0));
        int rim_x = (int)(WIDTH / 2 + 0.8 * radius_px);
        double centre[3], rim[3];
        for (int c = 0; c < 3; c++) {
            centre[c] = block(&image, WIDTH / 2, HEIGHT / 2, 2, c);
            rim[c] = block(&image, rim_x, HEIGHT / 2, 1, c);
        }
        double centre_rb = centre[0] / centre[2], rim_rb = rim[0] / rim[2];
        if (t < 2) {
            double red = airy(1.3, 1.5, thicknesses[t], 610.0), blue = airy(1.3, 1.5, thicknesses[t], 465.0);
            printf("iridescence %.0f nm: centre R/B %.3f (Airy at 610/465 nm: %.3f), rim R/B %.3f\n", thicknesses[t],
                   centre_rb, red / blue, rim_rb);
            CHECK((centre_rb > 1.0) == (red / blue > 1.0) && fabs(log(centre_rb)) > 0.1,
                  "iridescence %.0f nm: R/B %.3f where Airy says %.3f", thicknesses[t], centre_rb, red / blue);
            CHECK(fabs(log(rim_rb / centre_rb)) > 0.15, "iridescence %.0f nm: no colour shift toward the rim "
                  "(R/B %.3f at the centre, %.3f at the rim)", thicknesses[t], centre_rb, rim_rb);
        } else {
            printf("iridescence stripped: centre R/B %.3f, rim R/B %.3f\n", centre_rb, rim_rb);
            CHECK(fabs(centre_rb - 1.0) < 0.03 && fabs(rim_rb - 1.0) < 0.03,
                  "without iridescence the reflection is coloured: R/B %.3f, %.3f", centre_rb, rim_rb);
        }
        bv_image_free(&image);
    }
}

/* The highlight's half-maximum extent along the centre row and column, in pixels. */
static void highlight_extent(const bv_image *image, double *along_x, double *along_y)
{
    int cx = WIDTH / 2, cy = HEIGHT / 2;
    double peak = linear(image, cx, cy, 1), floor_x = 1e9, floor_y = 1e9;
    double radius_px = WIDTH / 2.0 / (tan(YFOV / 2.0) * sqrt(CAMERA_Z * CAMERA_Z - 1.0));
    int reach = (int)(0.9 * radius_px);
    for (int d = -reach; d <= reach; d++) {
        floor_x = fmin(floor_x, linear(image, cx + d, cy, 1));
        floor_y = fmin(floor_y, linear(image, cx, cy + d, 1));
    }
    int nx = 0, ny = 0;
    for (int d = -reach; d <= reach; d++) {
        nx += linear(image, cx + d, cy, 1) - floor_x > 0.5 * (peak - floor_x);
        ny += linear(image, cx, cy + d, 1) - floor_y > 0.5 * (peak - floor_y);
    }
    *along_x = nx;
    *along_y = ny;
}

static void case_anisotropy(void)
{
    const double roughness = 0.4, strength = 0.5;
    /* The spec's D across the sphere's front, light and eye along +Z: at the normal tilted by
     * s = sin(angle) toward a direction of alpha a, D falls to half where
     * (s^2 / a^2 + 1 - s^2)^2 = 2, so s = sqrt((sqrt 2 - 1) / (1 / a^2 - 1)); the projected
     * extents go as s. */
    double alpha = roughness * roughness, at = alpha + (1.0 - alpha) * strength * strength;
    double expected = sqrt((1.0 / (alpha * alpha) - 1.0) / (1.0 / (at * at) - 1.0));
    const char *format = "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [1, 1, 1, 1], \"metallicFactor\": 1, "
                         "\"roughnessFactor\": %g}, \"extensions\": {\"KHR_materials_anisotropy\": "
                         "{\"anisotropyStrength\": %g, \"anisotropyRotation\": %g}}}";
    double ratios[3];
    for (int i = 0; i < 3; i++) {
        char sphere[512];
        snprintf(sphere, sizeof sphere, format, roughness, i == 2 ? 0.0 : strength, i == 1 ? PI / 2 : 0.0);
        ls_object object = {.shape = LS_SPHERE, .material = sphere};
        bv_view_desc view = {.light_direction = {0.0f, 0.0f, 1.0f}, .exposure_ev = -4.0f};
        bv_image image = {0};
        static const char *const names[3] = {"anisotropy", "anisotropy_rotated", "anisotropy_stripped"};
        if (!render(names[i], &object, 1, &view, &image)) {
            return;
        }
        double x, y;
        highlight_extent(&image, &x, &y);
        ratios[i] = x / y;
        printf("%s: highlight %.0f x %.0f px, ratio %.3f\n", names[i], x, y, ratios[i]);
        bv_image_free(&image);
    }
    printf("anisotropy: expected extent ratio %.3f (the spec's D)\n", expected);
    CHECK(fabs(ratios[0] / expected - 1.0) < 0.2, "anisotropy: ratio %.3f, expected %.3f", ratios[0], expected);
    CHECK(fabs(ratios[1] * expected - 1.0) < 0.2, "rotated 90 degrees: ratio %.3f, expected %.3f", ratios[1],
          1.0 / expected);
    CHECK(fabs(ratios[2] - 1.0) < 0.1, "isotropic: ratio %.3f", ratios[2]);
}

/* The debug view on a quad whose tangent is +X: (d + 1) / 2 of the direction, rotated by
 * anisotropyRotation (and, with a texture, from its RG first). */
static void case_view(void)
{
    const double rotation = 30.0 * PI / 180.0;
    char images[512];
    snprintf(images, sizeof images, ", \"images\": [{\"uri\": \"%s\"}], \"textures\": [{\"source\": 0}]",
             ls_png_uri(0, 255, 255));
    for (int textured = 0; textured < 2; textured++) {
        char quad[512];
        snprintf(quad, sizeof quad, "{\"extensions\": {\"KHR_materials_anisotropy\": {\"anisotropyStrength\": 1, "
                 "\"anisotropyRotation\": %g%s}}}", rotation, textured ? ", \"anisotropyTexture\": {\"index\": 0}" : "");
        ls_object object = {.shape = LS_QUAD, .material = quad};
        ls_scene scene = {.objects = &object, .object_count = 1, .camera = true, .camera_position = {0, 0, CAMERA_Z},
                          .camera_yfov = YFOV, .extensions_used = USED, .images_and_textures = textured ? images : NULL};
        char path[1024];
        snprintf(path, sizeof path, "%s/anisotropy_view_%d.gltf", work_dir, textured);
        bv_scene *loaded = NULL;
        bv_image image = {0};
        bv_view_desc view = {.view = BV_VIEW_ANISOTROPY, .camera.file_camera = 1};
        bool ok = ls_write_gltf(path, &scene) && bv_scene_create(&(bv_scene_desc){.path = path}, &loaded) == BV_SUCCESS &&
                  bv_render(target, loaded, &view) == BV_SUCCESS && bv_target_read_image(target, &image) == BV_SUCCESS;
        CHECK(ok, "anisotropy view: %s", bv_last_error());
        if (ok) {
            /* The texture's RG (0, 1) is the direction (-1, 1), normalised, before the rotation. */
            double angle = rotation + (textured ? 0.75 * PI : 0.0);
            double expected[3] = {127.5 * (cos(angle) + 1.0), 127.5 * (sin(angle) + 1.0), 127.5};
            const uint8_t *p = &image.pixels[3 * ((size_t)(HEIGHT / 2) * WIDTH + WIDTH / 2)];
            printf("anisotropy view%s: (%d, %d, %d), expected (%.1f, %.1f, %.1f)\n", textured ? " (textured)" : "",
                   p[0], p[1], p[2], expected[0], expected[1], expected[2]);
            for (int c = 0; c < 3; c++) {
                CHECK(fabs(p[c] - expected[c]) <= 1.5, "anisotropy view channel %d: %d, expected %.1f", c, p[c],
                      expected[c]);
            }
        }
        bv_image_free(&image);
        bv_scene_destroy(loaded);
    }
}

/* The layers' variants with image-based lighting: the pass-through, Beer-Lambert and dispersion
 * numbers hold under the neutral studio (the environment adds light, which the difference of
 * two backgrounds cancels), and the iridescent and anisotropic spheres draw and differ from
 * their stripped renders. */
static void case_environment(void)
{
    if (bv_environment_load(&(bv_environment_desc){.cache_dir = ""}, &environment) != BV_SUCCESS) {
        printf("skipped: no neutral environment: %s\n", bv_last_error());
        skipped = true;
        return;
    }
    case_transmission();
    case_volume();
    case_dispersion();
    const char *materials[4] = {
        "{\"pbrMetallicRoughness\": {\"metallicFactor\": 1, \"roughnessFactor\": 0.4}, \"extensions\": "
        "{\"KHR_materials_anisotropy\": {\"anisotropyStrength\": 0.8}}}",
        "{\"pbrMetallicRoughness\": {\"metallicFactor\": 1, \"roughnessFactor\": 0.4}}",
        "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0, 0, 0, 1], \"metallicFactor\": 0, \"roughnessFactor\": 0.1}, "
        "\"extensions\": {\"KHR_materials_iridescence\": {\"iridescenceFactor\": 1}}}",
        "{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0, 0, 0, 1], \"metallicFactor\": 0, \"roughnessFactor\": 0.1}}",
    };
    static const char *const names[4] = {"environment_anisotropy", "environment_anisotropy_stripped",
                                          "environment_iridescence", "environment_iridescence_stripped"};
    bv_image images[4] = {{0}};
    for (int i = 0; i < 4; i++) {
        ls_object sphere = {.shape = LS_SPHERE, .material = materials[i]};
        render(names[i], &sphere, 1, &(bv_view_desc){.light_direction = {0.0f, 0.0f, -1.0f}}, &images[i]);
    }
    for (int i = 0; i < 4; i += 2) {
        double difference = 0.0;
        for (size_t p = 0; images[i].pixels && images[i + 1].pixels && p < (size_t)3 * WIDTH * HEIGHT; p++) {
            difference += fabs((double)images[i].pixels[p] - images[i + 1].pixels[p]);
        }
        difference /= 3.0 * WIDTH * HEIGHT;
        printf("%s: mean difference from stripped %.2f levels\n", names[i], difference);
        CHECK(difference > 0.5, "%s: the layer changes nothing (%.2f levels)", names[i], difference);
    }
    for (int i = 0; i < 4; i++) {
        bv_image_free(&images[i]);
    }
    bv_environment_destroy(environment);
    environment = NULL;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_lightpath_render transmission|volume|dispersion|iridescence|anisotropy|view "
                "WORK_DIR\n");
        return 2;
    }
    work_dir = argv[2];
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS ||
        bv_target_create(context, &(bv_target_desc){.width = WIDTH, .height = HEIGHT, .samples = 1}, &target) !=
            BV_SUCCESS) {
        fprintf(stderr, "no context or target: %s\n", bv_last_error());
        return 1;
    }
    static const struct {
        const char *name;
        void (*run)(void);
    } cases[] = {{"transmission", case_transmission}, {"volume", case_volume}, {"dispersion", case_dispersion},
                 {"iridescence", case_iridescence}, {"anisotropy", case_anisotropy}, {"view", case_view},
                 {"environment", case_environment}};
    bool found = false;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        if (strcmp(argv[1], cases[i].name) == 0) {
            cases[i].run();
            found = true;
        }
    }
    CHECK(found, "unknown case %s", argv[1]);
    bv_target_destroy(target);
    bv_context_destroy(context);
    return skipped && check_failures == 0 ? 77 : check_exit_code();
}
