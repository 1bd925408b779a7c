/* OrientationTest, TextureCoordinateTest, TextureTransformTest and TextureTransformMultiTest as
 * numbers, from what each model's README says a correct render shows, at positions computed
 * from the scene's bounds and the file's layout; then a loose structural look at the model's
 * reference screenshot (rt_structure_similarity).
 *
 * Usage: test_asset_views orientation|texture_coordinate|texture_transform|texture_transform_multi
 *        ASSETS_DIR [OUTPUT_DIR] */
#include "check.h"
#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define KEY_TOLERANCE 24
#define DEG_TO_RAD 0.017453292519943295

static const uint8_t key_color[3] = {255, 0, 255};
static const char *output_dir;

/* ---- shared pieces ----------------------------------------------------------------------- */

typedef struct front_view {
    rt_session session;
    bv_scene *scene;
    bv_scene_info info;
    rt_front_frame frame;
    bv_image image;
} front_view;

static bv_view_desc front_desc(void)
{
    return (bv_view_desc){
        .camera = {.orthographic = true},
        .light_direction = {-0.2f, 0.3f, 1.0f}, /* nearly from the eye: faces evenly lit */
        .custom_background = true,
        .background = {key_color[0] / 255.0f, key_color[1] / 255.0f, key_color[2] / 255.0f},
    };
}

/* Loads the model, renders the orthographic front view over the key colour and measures the
 * world-to-pixel mapping. */
static bool front_view_open(front_view *f, const char *path, int width, int height, const char *name)
{
    *f = (front_view){0};
    if (!rt_session_open(&f->session, width, height) || !(f->scene = rt_scene_load(path))) {
        return false;
    }
    bv_scene_get_info(f->scene, &f->info);
    bv_view_desc view = front_desc();
    if (!rt_render(&f->session, f->scene, &view, &f->image) ||
        !rt_front_frame_measure(&f->image, key_color, KEY_TOLERANCE, &f->info, &f->frame)) {
        return false;
    }
    CHECK(fabs(f->frame.scale_x / f->frame.scale_y - 1.0) < 0.02,
          "%s: the bounds do not fit the foreground: %.2f and %.2f pixels per unit", name,
          f->frame.scale_x, f->frame.scale_y);
    rt_save(&f->image, output_dir, name);
    printf("%s: %.2f pixels per unit (from the width %.2f, the height %.2f)\n", name, f->frame.scale,
           f->frame.scale_x, f->frame.scale_y);
    return true;
}

static void front_view_close(front_view *f)
{
    bv_image_free(&f->image);
    bv_scene_destroy(f->scene);
    rt_session_close(&f->session);
}

static const uint8_t *pixel_at(const bv_image *image, int x, int y)
{
    x = x < 0 ? 0 : x >= image->width ? image->width - 1 : x;
    y = y < 0 ? 0 : y >= image->height ? image->height - 1 : y;
    return &image->pixels[3 * ((size_t)y * image->width + x)];
}

/* A world-space rectangle (centre, half sizes) as a pixel range. */
typedef struct pixel_rect {
    int x0, y0, x1, y1; /* inclusive */
} pixel_rect;

static pixel_rect world_rect(const rt_front_frame *f, double cx, double cy, double half_w, double half_h)
{
    double ax, ay, bx, by;
    rt_front_to_pixel(f, cx - half_w, cy + half_h, &ax, &ay);
    rt_front_to_pixel(f, cx + half_w, cy - half_h, &bx, &by);
    return (pixel_rect){(int)ceil(ax), (int)ceil(ay), (int)floor(bx) - 1, (int)floor(by) - 1};
}

typedef enum hue {
    HUE_NONE, HUE_RED, HUE_GREEN, HUE_BLUE, HUE_CYAN, HUE_MAGENTA, HUE_YELLOW,
} hue;

static const char *const hue_names[] = {"none", "red", "green", "blue", "cyan", "magenta", "yellow"};

/* The saturated primary or secondary a pixel shows: channels at 55% of the brightest or more
 * are on. Dim pixels and unsaturated ones (the darkest channel above 45% of the brightest:
 * greys, whites, tints such as OrientationTest's light blue cube) are none. */
static hue hue_of(const uint8_t *p)
{
    int max = p[0] > p[1] ? p[0] : p[1];
    max = p[2] > max ? p[2] : max;
    int min = p[0] < p[1] ? p[0] : p[1];
    min = p[2] < min ? p[2] : min;
    if (max < 70 || min * 100 > 45 * max) {
        return HUE_NONE;
    }
    int bits = 0;
    for (int c = 0; c < 3; c++) {
        bits |= p[c] * 100 >= 55 * max ? 1 << c : 0;
    }
    static const hue by_bits[8] = {HUE_NONE, HUE_RED, HUE_GREEN, HUE_YELLOW, HUE_BLUE, HUE_MAGENTA,
                                   HUE_CYAN, HUE_NONE};
    return by_bits[bits];
}

/* The hue most pixels of the rectangle show (ignoring none). */
static hue dominant_hue(const bv_image *image, pixel_rect r, double *share)
{
    int counts[7] = {0}, total = 0;
    for (int y = r.y0; y <= r.y1; y++) {
        for (int x = r.x0; x <= r.x1; x++) {
            counts[hue_of(pixel_at(image, x, y))]++;
            total++;
        }
    }
    int best = HUE_RED;
    for (int h = HUE_RED; h <= HUE_YELLOW; h++) {
        best = counts[h] > counts[best] ? h : best;
    }
    *share = total ? (double)counts[best] / total : 0.0;
    return (hue)best;
}

static double dark_share(const bv_image *image, pixel_rect r, double luma_below)
{
    int dark = 0, total = 0;
    for (int y = r.y0; y <= r.y1; y++) {
        for (int x = r.x0; x <= r.x1; x++) {
            dark += rt_luma(image, x, y) < luma_below;
            total++;
        }
    }
    return total ? (double)dark / total : 0.0;
}

/* ---- the reference screenshot -------------------------------------------------------------- */

/* Cells per side of the reduced images: 12 keeps each model's large shapes (quads, tiles, the
 * cube's faces) a few cells wide; measured, the similarity varies by 0.01 to 0.05 from 12 to 24
 * except on TextureTransformMultiTest, whose reference looks from a little below (0.87 at 12,
 * 0.44 at 24). */
#define REFERENCE_CELLS 12
/* Measured: 0.73 (TextureCoordinateTest), 0.95 (TextureTransformTest), 0.87 (Multi, whose
 * reference looks from a little below), 0.87 (OrientationTest, saturated pixels: the reference's
 * metallic cube reflects a sky we do not have, so its luma does not compare); the controls reach
 * 0.82 at most (TextureTransformTest's own reference mirrored: its layout is nearly symmetric),
 * other models' references stay under 0.1. A render must pass 0.6 and beat both controls. */
#define REFERENCE_THRESHOLD 0.6

/* The mean colour of the image's four corner patches (a twentieth of each side): the reference's
 * background, which our render then uses, so that a light sky against our dark grey does not
 * turn the correlation around. */
static void corner_color(const bv_image *image, float out[3])
{
    int pw = image->width / 20 + 1, ph = image->height / 20 + 1, count = 0;
    double sum[3] = {0};
    for (int corner = 0; corner < 4; corner++) {
        int x0 = corner & 1 ? image->width - pw : 0, y0 = corner & 2 ? image->height - ph : 0;
        for (int y = y0; y < y0 + ph; y++) {
            for (int x = x0; x < x0 + pw; x++) {
                const uint8_t *p = &image->pixels[(size_t)image->channels * ((size_t)y * image->width + x)];
                for (int c = 0; c < 3; c++) {
                    sum[c] += p[image->channels >= 3 ? c : 0];
                }
                count++;
            }
        }
    }
    for (int c = 0; c < 3; c++) {
        out[c] = (float)(sum[c] / count / 255.0);
    }
}

/* Structural similarity of a perspective render (camera chosen to match the reference's
 * roughly) with the reference, against two controls: the reference mirrored, and another
 * model's reference. The references come from another renderer (image-based lighting, other
 * tone mapping, JPEG), so only coarse structure can agree. The thresholds are per model, from
 * measured values (see the report in the log). */
static void check_reference(const char *assets, const char *model, const char *reference,
                            const char *other_model, const char *other_reference, bv_camera camera,
                            rt_feature feature, double threshold)
{
    char path[4096], ref_path[4096], other_path[4096];
    rt_model_path(path, sizeof path, assets, model, "glTF", "gltf");
    snprintf(ref_path, sizeof ref_path, "%s/%s/screenshot/%s", assets, model, reference);
    snprintf(other_path, sizeof other_path, "%s/%s/screenshot/%s", assets, other_model, other_reference);
    bv_image ref = {0}, other = {0}, ours = {0};
    if (bv_image_read(ref_path, &ref) != BV_SUCCESS || bv_image_read(other_path, &other) != BV_SUCCESS) {
        CHECK(false, "reference screenshot: %s", bv_last_error());
        return;
    }
    rt_session s;
    bv_scene *scene = NULL;
    if (rt_session_open(&s, ref.width * 2, ref.height * 2) && (scene = rt_scene_load(path))) {
        bv_view_desc view = {.camera = camera, .custom_background = true};
        corner_color(&ref, view.background);
        if (rt_render(&s, scene, &view, &ours)) {
            char name[256];
            snprintf(name, sizeof name, "%s_reference_view.png", model);
            rt_save(&ours, output_dir, name);
            double same = rt_structure_similarity(&ours, &ref, REFERENCE_CELLS, feature, false);
            double mirrored = rt_structure_similarity(&ours, &ref, REFERENCE_CELLS, feature, true);
            double unrelated = rt_structure_similarity(&ours, &other, REFERENCE_CELLS, feature, false);
            printf("reference %s/%s: structure similarity %.3f (threshold %.2f); controls: "
                   "mirrored %.3f, %s's %.3f\n", model, reference, same, threshold, mirrored,
                   other_model, unrelated);
            CHECK(same >= threshold, "%s: structure similarity %.3f < %.2f", model, same, threshold);
            CHECK(same > mirrored && same > unrelated,
                  "%s: the reference is not closer than the controls", model);
        }
    }
    bv_image_free(&ours);
    bv_image_free(&ref);
    bv_image_free(&other);
    bv_scene_destroy(scene);
    rt_session_close(&s);
}

/* ---- TextureCoordinateTest --------------------------------------------------------------- */

/* Four textured quads of side 1.0 in the corners of the bounds (the back plane is smaller),
 * coloured and named after the corner they sit in. A correct UV orientation (glTF's v down the
 * image) puts the template's checkered corner marks at each quad's outer corner; v flipped
 * would put them at the corner below or above. */
#define TC_QUAD 1.0
#define TC_ZONE 0.18 /* corner zone side: misses the text ("Top Left" starts 0.22 in) */

static void check_texture_coordinate(const char *assets)
{
    char path[4096];
    rt_model_path(path, sizeof path, assets, "TextureCoordinateTest", "glTF-Binary", "glb");
    if (!rt_require_file(path)) {
        exit(RT_SKIP);
    }
    front_view f;
    if (front_view_open(&f, path, 480, 480, "texture_coordinate.png")) {
        static const struct {
            const char *name;
            int sx, sy; /* which corner: -1 left/bottom, +1 right/top */
            hue color;
        } quads[4] = {
            {"top left", -1, 1, HUE_YELLOW},
            {"top right", 1, 1, HUE_RED},
            {"bottom left", -1, -1, HUE_BLUE},
            {"bottom right", 1, -1, HUE_GREEN},
        };
        for (int q = 0; q < 4; q++) {
            double corner_x = quads[q].sx > 0 ? f.info.bounds_max[0] : f.info.bounds_min[0];
            double corner_y = quads[q].sy > 0 ? f.info.bounds_max[1] : f.info.bounds_min[1];
            double cx = corner_x - quads[q].sx * 0.5 * TC_QUAD, cy = corner_y - quads[q].sy * 0.5 * TC_QUAD;
            double share;
            hue h = dominant_hue(&f.image, world_rect(&f.frame, cx, cy, 0.3, 0.3), &share);
            /* Corner zones: the outer one, and its mirror images across the quad's axes. */
            double zone = 0.5 * TC_ZONE, reach = 0.5 * TC_QUAD - zone - 0.01;
            double outer = dark_share(&f.image, world_rect(&f.frame, cx + quads[q].sx * reach,
                                                           cy + quads[q].sy * reach, zone, zone), 60);
            double v_mirror = dark_share(&f.image, world_rect(&f.frame, cx + quads[q].sx * reach,
                                                              cy - quads[q].sy * reach, zone, zone), 60);
            double u_mirror = dark_share(&f.image, world_rect(&f.frame, cx - quads[q].sx * reach,
                                                              cy + quads[q].sy * reach, zone, zone), 60);
            printf("texture coordinates, %-12s: %s (%.0f%% of the centre), dark share of the outer "
                   "corner %.2f, v-mirrored corner %.2f, u-mirrored corner %.2f\n", quads[q].name,
                   hue_names[h], 100 * share, outer, v_mirror, u_mirror);
            CHECK(h == quads[q].color && share > 0.5, "%s quad shows %s", quads[q].name, hue_names[h]);
            CHECK(outer > 0.15 && v_mirror < 0.03 && u_mirror < 0.03,
                  "%s quad: the corner marks are not at its outer corner", quads[q].name);
        }
    }
    front_view_close(&f);
    check_reference(assets, "TextureCoordinateTest", "screenshot.png", "TextureTransformTest",
                    "screenshot.jpg", (bv_camera){0}, RT_FEATURE_LUMA, REFERENCE_THRESHOLD);
}

/* ---- TextureTransformTest ------------------------------------------------------------------- */

/* Six unit quads in two rows 1.1 apart, filling the bounds' width; the top row tests offsets
 * (the UV texture's quadrant each must show: green U, blue V, cyan UV; yellow means the offset
 * was not applied), the bottom row rotation, scale and all three with the arrow texture, whose
 * tip must touch the green "correct" marker rather than the yellow "not supported" or red
 * "error" markers (child nodes placed where each interpretation puts the tip). */
#define TT_PITCH 1.1
#define TT_QUAD 1.0

typedef struct blob {
    double x, y; /* centroid, pixels */
    int count;
} blob;

/* The centroid of the pixels of one hue in a rectangle (the markers are small and one each). */
static blob hue_blob(const bv_image *image, pixel_rect r, hue wanted)
{
    blob b = {0};
    for (int y = r.y0; y <= r.y1; y++) {
        for (int x = r.x0; x <= r.x1; x++) {
            if (hue_of(pixel_at(image, x, y)) == wanted) {
                b.x += x + 0.5;
                b.y += y + 0.5;
                b.count++;
            }
        }
    }
    if (b.count) {
        b.x /= b.count;
        b.y /= b.count;
    }
    return b;
}

/* Distance (world units) from a point to the nearest black (arrow) pixel of the rectangle. */
static double nearest_dark(const bv_image *image, pixel_rect r, double px, double py, double scale)
{
    double best = 1e30;
    for (int y = r.y0; y <= r.y1; y++) {
        for (int x = r.x0; x <= r.x1; x++) {
            const uint8_t *p = pixel_at(image, x, y);
            if (p[0] < 60 && p[1] < 60 && p[2] < 60) { /* black, not a dim red */
                double dx = x + 0.5 - px, dy = y + 0.5 - py;
                double d = sqrt(dx * dx + dy * dy);
                best = d < best ? d : best;
            }
        }
    }
    return best / scale;
}

/* The gap (world units) between the arrow and a marker: from the marker's centre to the nearest
 * black pixel, less half the marker's side (its pixels are a square, white check included in
 * area only roughly, hence a generous limit below). 1e9 when the marker is absent. */
static double marker_gap(const front_view *f, pixel_rect quad, blob marker)
{
    if (!marker.count) {
        return 1e9;
    }
    double half_side = 0.5 * sqrt((double)marker.count) / f->frame.scale;
    return nearest_dark(&f->image, quad, marker.x, marker.y, f->frame.scale) - half_side;
}

static void check_texture_transform(const char *assets)
{
    char path[4096];
    rt_model_path(path, sizeof path, assets, "TextureTransformTest", "glTF", "gltf");
    if (!rt_require_file(path)) {
        exit(RT_SKIP);
    }
    front_view f;
    if (front_view_open(&f, path, 640, 480, "texture_transform.png")) {
        double top_y = f.info.bounds_max[1] - 0.5 * TT_QUAD, bottom_y = top_y - TT_PITCH;
        static const hue offsets[3] = {HUE_GREEN, HUE_BLUE, HUE_CYAN};
        static const char *const offset_names[3] = {"offset U", "offset V", "offset UV"};
        for (int q = 0; q < 3; q++) {
            double cx = f.info.bounds_min[0] + 0.5 * TT_QUAD + q * TT_PITCH, share;
            hue h = dominant_hue(&f.image, world_rect(&f.frame, cx, top_y, 0.4, 0.4), &share);
            printf("texture transform, %-9s: %s (%.0f%% of the quad)\n", offset_names[q], hue_names[h],
                   100 * share);
            CHECK(h == offsets[q] && share > 0.4, "%s shows %s", offset_names[q], hue_names[h]);
        }
        static const char *const names[3] = {"rotation", "scale", "all"};
        for (int q = 0; q < 3; q++) {
            double cx = f.info.bounds_min[0] + 0.5 * TT_QUAD + q * TT_PITCH;
            /* Markers may sit just outside the quad: search half the pitch around it. */
            pixel_rect around = world_rect(&f.frame, cx, bottom_y, 0.5 * TT_PITCH, 0.5 * TT_PITCH);
            pixel_rect quad = world_rect(&f.frame, cx, bottom_y, 0.5 * TT_QUAD, 0.5 * TT_QUAD);
            blob correct = hue_blob(&f.image, around, HUE_GREEN);
            blob unsupported = hue_blob(&f.image, around, HUE_YELLOW);
            blob wrong = hue_blob(&f.image, around, HUE_RED);
            double d_correct = marker_gap(&f, quad, correct);
            double d_unsupported = marker_gap(&f, quad, unsupported);
            double d_wrong = marker_gap(&f, quad, wrong);
            printf("texture transform, %-9s: gap from the arrow to the correct marker %.3f, to "
                   "not-supported %.3f, to error %.3f (world units; 1e9: no such marker)\n", names[q], d_correct,
                   d_unsupported, d_wrong);
            /* Measured: 0.04 to 0.07 to the correct marker (the tip ends at its edge; the gap is
             * rough, the white check in the marker counts toward its side), 0.26 or more to the
             * others. The markers are 0.1 or 0.15 wide. */
            CHECK(correct.count > 0 && d_correct < 0.09, "%s: the arrow misses the correct marker", names[q]);
            CHECK(d_unsupported > d_correct + 0.15 && d_wrong > d_correct + 0.15,
                  "%s: the arrow is as near a wrong marker", names[q]);
        }
    }
    front_view_close(&f);
    check_reference(assets, "TextureTransformTest", "screenshot.jpg", "TextureCoordinateTest",
                    "screenshot.png", (bv_camera){0}, RT_FEATURE_LUMA, REFERENCE_THRESHOLD);
}

/* ---- TextureTransformMultiTest -------------------------------------------------------------- */

/* Nine rows of three 0.2 tiles (UV 0 with a transform, UV 1 with a transform, a sample without),
 * 0.25 apart, the first row's centre 0.25 below the top of the bounds, the columns 1.1, 1.35 and
 * 1.6 from their left. Each transformed tile must look like its row's sample. Clearcoat (rows
 * 7-9) is not supported: all three tiles are the same dark, which the README counts as a pass. */
#define TTM_ROWS 9
#define TTM_TILE 0.2
#define TTM_PITCH 0.25

#define TTM_CELLS 8

/* The tile's inner 90% as TTM_CELLS x TTM_CELLS cell means per channel (optionally mirrored left
 * to right): a checkmark's shape survives, the sub-pixel placement of its sharp edges (which
 * differs between a transformed and a plain tile by up to half a pixel) does not. */
static void tile_cells(const front_view *f, double cx, double y, double shift_x, double shift_y,
                       bool mirrored, double *cells)
{
    double px, py;
    rt_front_to_pixel(&f->frame, cx, y, &px, &py);
    px += shift_x;
    py += shift_y;
    double half = 0.45 * TTM_TILE * f->frame.scale, step = 2 * half / (TTM_CELLS * 4);
    memset(cells, 0, sizeof(double) * TTM_CELLS * TTM_CELLS * 3);
    for (int sy = 0; sy < TTM_CELLS * 4; sy++) {
        for (int sx = 0; sx < TTM_CELLS * 4; sx++) {
            double dx = -half + (sx + 0.5) * step, dy = -half + (sy + 0.5) * step;
            int cell = (sy / 4) * TTM_CELLS + (mirrored ? TTM_CELLS - 1 - sx / 4 : sx / 4);
            for (int c = 0; c < 3; c++) {
                cells[3 * cell + c] += rt_sample(&f->image, px + dx, py + dy, c) / 16.0;
            }
        }
    }
}

static double cells_difference(const double *a, const double *b)
{
    double sum = 0;
    for (int i = 0; i < TTM_CELLS * TTM_CELLS * 3; i++) {
        sum += fabs(a[i] - b[i]);
    }
    return sum / (TTM_CELLS * TTM_CELLS * 3);
}

/* The transformed tiles' checkmarks sit 1.5 pixels (0.005 units, 2.5% of a tile) left of the
 * sample's at this size, in both UV sets: the file's offsets place them so (the transform itself
 * follows the extension: T * R * S). The best registration within +-2 pixels is compared, which
 * no wrong transform (a crossed-out circle, a turned or mirrored mark) can use to pass. */
static double registered_difference(const front_view *f, double x, double y,
                                    const double *sample_cells, double *shift)
{
    double best = 1e30, cells[TTM_CELLS * TTM_CELLS * 3];
    for (int j = -4; j <= 4; j++) {
        for (int i = -4; i <= 4; i++) {
            tile_cells(f, x, y, 0.5 * i, 0.5 * j, false, cells);
            double d = cells_difference(cells, sample_cells);
            if (d < best) {
                best = d;
                *shift = 0.5 * i;
            }
        }
    }
    return best;
}

static void check_texture_transform_multi(const char *assets)
{
    static const char *const rows[TTM_ROWS] = {
        "base colour", "emission", "normal", "metal/rough", "occlusion", "unlit",
        "clearcoat", "clearcoat rough", "clearcoat normal",
    };
    char path[4096];
    rt_model_path(path, sizeof path, assets, "TextureTransformMultiTest", "glTF", "gltf");
    if (!rt_require_file(path)) {
        exit(RT_SKIP);
    }
    front_view f;
    if (front_view_open(&f, path, 640, 768, "texture_transform_multi.png")) {
        double column_x[3];
        for (int c = 0; c < 3; c++) {
            column_x[c] = f.info.bounds_min[0] + 1.1 + c * TTM_PITCH;
        }
        for (int r = 0; r < TTM_ROWS; r++) {
            double y = f.info.bounds_max[1] - TTM_PITCH * (r + 1);
            double sample_cells[TTM_CELLS * TTM_CELLS * 3], mirrored_cells[TTM_CELLS * TTM_CELLS * 3];
            tile_cells(&f, column_x[2], y, 0, 0, false, sample_cells);
            tile_cells(&f, column_x[2], y, 0, 0, true, mirrored_cells);
            double plain_uv0_cells[TTM_CELLS * TTM_CELLS * 3], shift0 = 0, shift1 = 0;
            tile_cells(&f, column_x[0], y, 0, 0, false, plain_uv0_cells);
            double unregistered = cells_difference(plain_uv0_cells, sample_cells);
            double uv0 = registered_difference(&f, column_x[0], y, sample_cells, &shift0);
            double uv1 = registered_difference(&f, column_x[1], y, sample_cells, &shift1);
            /* The sample against its mirror image: the size of difference a wrongly transformed
             * checkmark (mirrored, turned or a crossed-out circle instead) makes. */
            double contrast = cells_difference(sample_cells, mirrored_cells);
            printf("texture transform multi, %-16s: UV 0 vs sample %5.2f (%5.2f unregistered), UV 1 "
                   "vs sample %5.2f, x shifts %+.1f %+.1f px; the sample against its mirror image: "
                   "%6.2f\n", rows[r], uv0, unregistered, uv1, shift0, shift1, contrast);
            /* Measured: at most about 1.1 where right; a wrong shape differs by about the
             * contrast (8 to 100 on the lit rows). */
            double limit = fmax(3.0, 0.2 * contrast);
            CHECK(uv0 < limit && uv1 < limit, "%s row: the transformed tiles differ from the sample "
                  "(%.2f, %.2f; limit %.2f)", rows[r], uv0, uv1, limit);
        }
    }
    front_view_close(&f);
    check_reference(assets, "TextureTransformMultiTest", "screenshot.jpg", "TextureTransformTest",
                    "screenshot.jpg", (bv_camera){0}, RT_FEATURE_LUMA, REFERENCE_THRESHOLD);
}

/* ---- OrientationTest ------------------------------------------------------------------------ */

/* Six arrows on the faces of a cube, rotated by their nodes (quaternions for X1, Y1, Z1, matrices
 * for X2, Y2, Z2), each with a target of its colour baked into vertex data. Seen straight down
 * the face's axis, a correct arrow's axis passes through its target: the angle between the arrow's
 * principal axis and the line from the arrow to the target is ~0, while a transposed rotation
 * would turn it away by twice the node's angle (10 to 140 degrees for these arrows). */
#define ORIENTATION_SIZE 400
#define ORIENTATION_LIMIT_DEG 3.0

typedef struct component {
    int count;
    double sx, sy, sxx, syy, sxy;
} component;

/* The two largest 4-connected regions of a hue: the arrow and its target. */
static void largest_components(const bv_image *image, hue wanted, component out[2])
{
    int w = image->width, h = image->height;
    int *label = calloc((size_t)w * h, sizeof *label);
    int *stack = malloc(sizeof(int) * (size_t)w * h);
    out[0] = out[1] = (component){0};
    int next = 0;
    for (int start = 0; start < w * h; start++) {
        if (label[start] || hue_of(&image->pixels[3 * (size_t)start]) != wanted) {
            continue;
        }
        component c = {0};
        int top = 0;
        stack[top++] = start;
        label[start] = ++next;
        while (top) {
            int i = stack[--top], x = i % w, y = i / w;
            c.count++;
            c.sx += x;
            c.sy += y;
            c.sxx += (double)x * x;
            c.syy += (double)y * y;
            c.sxy += (double)x * y;
            const int neighbours[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
            for (int k = 0; k < 4; k++) {
                int nx = neighbours[k][0], ny = neighbours[k][1];
                if (nx >= 0 && ny >= 0 && nx < w && ny < h && !label[ny * w + nx] &&
                    hue_of(&image->pixels[3 * ((size_t)ny * w + nx)]) == wanted) {
                    label[ny * w + nx] = next;
                    stack[top++] = ny * w + nx;
                }
            }
        }
        if (c.count > out[0].count) {
            out[1] = out[0];
            out[0] = c;
        } else if (c.count > out[1].count) {
            out[1] = c;
        }
    }
    free(label);
    free(stack);
}

/* Angle (degrees) between the arrow's principal axis and the line from it to the target. */
static double aim_error_deg(const component *arrow, const component *target)
{
    double n = arrow->count, mx = arrow->sx / n, my = arrow->sy / n;
    double cxx = arrow->sxx / n - mx * mx, cyy = arrow->syy / n - my * my, cxy = arrow->sxy / n - mx * my;
    double axis = 0.5 * atan2(2 * cxy, cxx - cyy);
    double tx = target->sx / target->count - mx, ty = target->sy / target->count - my;
    double angle = fabs(atan2(ty, tx) - axis) / DEG_TO_RAD;
    angle = fmod(angle, 180.0);
    return angle > 90.0 ? 180.0 - angle : angle;
}

static void check_orientation(const char *assets)
{
    static const struct {
        const char *arrow;
        float yaw, pitch;
        hue color;
    } faces[6] = {
        {"X1 (quaternion)", 90, 0, HUE_RED},   {"X2 (matrix)", -90, 0, HUE_CYAN},
        {"Y1 (quaternion)", 0, 90, HUE_GREEN}, {"Y2 (matrix)", 0, -90, HUE_MAGENTA},
        {"Z1 (quaternion)", 0, 0, HUE_BLUE},   {"Z2 (matrix)", 180, 0, HUE_YELLOW},
    };
    char path[4096];
    rt_model_path(path, sizeof path, assets, "OrientationTest", "glTF-Binary", "glb");
    if (!rt_require_file(path)) {
        exit(RT_SKIP);
    }
    rt_session s;
    bv_scene *scene = NULL;
    bv_image image = {0};
    if (rt_session_open(&s, ORIENTATION_SIZE, ORIENTATION_SIZE) && (scene = rt_scene_load(path))) {
        for (int f = 0; f < 6; f++) {
            /* The light comes from about 30 degrees off the eye: the face and its arrow are lit,
             * and the arrow's mirror highlight (metallic 0.4) does not wash its colour out. */
            double yaw = faces[f].yaw * DEG_TO_RAD, pitch = faces[f].pitch * DEG_TO_RAD;
            bv_view_desc view = {
                .camera = {.yaw_deg = faces[f].yaw, .pitch_deg = faces[f].pitch, .orthographic = true},
                .light_direction = {(float)(cos(pitch) * sin(yaw)) + 0.35f, (float)sin(pitch) + 0.35f,
                                    (float)(cos(pitch) * cos(yaw)) + 0.35f},
            };
            if (!rt_render(&s, scene, &view, &image)) {
                CHECK(false, "orientation render failed");
                continue;
            }
            char name[64];
            snprintf(name, sizeof name, "orientation_%d.png", f);
            rt_save(&image, output_dir, name);
            component parts[2];
            largest_components(&image, faces[f].color, parts);
            bool found = parts[0].count > 200 && parts[1].count > 20;
            double error = found ? aim_error_deg(&parts[0], &parts[1]) : 180.0;
            printf("orientation, arrow %-16s (%s): %d arrow and %d target pixels, aim off by %.2f "
                   "degrees\n", faces[f].arrow, hue_names[faces[f].color], parts[0].count,
                   parts[1].count, error);
            CHECK(found, "arrow %s or its target not found", faces[f].arrow);
            CHECK(error < ORIENTATION_LIMIT_DEG, "arrow %s misses its target by %.1f degrees",
                  faces[f].arrow, error);
        }
    }
    bv_image_free(&image);
    bv_scene_destroy(scene);
    rt_session_close(&s);
    /* The reference looks from the front right, above. */
    check_reference(assets, "OrientationTest", "screenshot.png", "TextureCoordinateTest",
                    "screenshot.png", (bv_camera){.yaw_deg = 40, .pitch_deg = 25, .distance = 20}, RT_FEATURE_SATURATED, REFERENCE_THRESHOLD);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s CASE ASSETS_DIR [OUTPUT_DIR]\n", argv[0]);
        return 2;
    }
    output_dir = argc > 3 ? argv[3] : NULL;
    if (strcmp(argv[1], "orientation") == 0) {
        check_orientation(argv[2]);
    } else if (strcmp(argv[1], "texture_coordinate") == 0) {
        check_texture_coordinate(argv[2]);
    } else if (strcmp(argv[1], "texture_transform") == 0) {
        check_texture_transform(argv[2]);
    } else if (strcmp(argv[1], "texture_transform_multi") == 0) {
        check_texture_transform_multi(argv[2]);
    } else {
        fprintf(stderr, "unknown case %s\n", argv[1]);
        return 2;
    }
    return check_exit_code();
}
