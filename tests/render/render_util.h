/* Helpers of the render.* tests: one context and target, renders read back as images, the
 * mapping from world to pixels of an orthographic front view, sampling, and a loose structural
 * comparison against a reference screenshot. Only the public API (bumpview.h) is used. */
#ifndef BV_RENDER_UTIL_H
#define BV_RENDER_UTIL_H

#include "bumpview.h"

#include <stdbool.h>

/* ctest's SKIP_RETURN_CODE for these tests. */
#define RT_SKIP 77

typedef struct rt_session {
    bv_context *context;
    bv_target *target;
    int width, height;
} rt_session;

/* The shared assets' path of a model's file ("<assets>/<model>/<variant>/<model>.<ext>"). */
void rt_model_path(char *out, size_t size, const char *assets, const char *model, const char *variant,
                   const char *extension);
/* Prints why and returns false when `path` cannot be read (the test then exits RT_SKIP). */
bool rt_require_file(const char *path);

bool rt_session_open(rt_session *s, int width, int height);
void rt_session_close(rt_session *s);
/* bv_scene_create on `path`; NULL (with the message printed) if it fails. */
bv_scene *rt_scene_load(const char *path);
/* Renders `view` and reads it back; false (message printed) on failure. */
bool rt_render(rt_session *s, bv_scene *scene, const bv_view_desc *view, bv_image *out);

/* An orthographic front view (looking down -Z) of a scene over a key background: each world
 * x, y maps to pixel coordinates x = origin_x + scale * x, y = origin_y - scale * y (pixel
 * centres at integer + 0.5). The mapping comes from the scene's bounds and where the
 * foreground actually lies in the image, so nothing depends on the renderer's framing margin. */
typedef struct rt_front_frame {
    double scale, origin_x, origin_y;
    double scale_x, scale_y; /* the two measured scales, which must agree for the bounds to fit */
} rt_front_frame;

/* Pixels whose colour is farther than `tolerance` (8-bit units, summed over channels) from the
 * key colour `key` (8-bit sRGB) count as foreground. False if there is none. */
bool rt_front_frame_measure(const bv_image *image, const uint8_t key[3], int tolerance,
                            const bv_scene_info *info, rt_front_frame *out);
void rt_front_to_pixel(const rt_front_frame *f, double wx, double wy, double *px, double *py);

/* Bilinear sample of channel c at continuous pixel coordinates (centres at integer + 0.5),
 * clamped at the edges. */
double rt_sample(const bv_image *image, double px, double py, int c);
/* The sRGB transfer function (IEC 61966-2-1), on values from 0 to 1; the encoding clamps. */
double rt_srgb_to_linear(double c);
double rt_linear_to_srgb(double c);
/* Rec. 709 luma of the sRGB-encoded pixel, 0 to 255. */
double rt_luma(const bv_image *image, int x, int y);
/* True when the key colour (within tolerance) is at integer pixel x, y. */
bool rt_is_key(const bv_image *image, int x, int y, const uint8_t key[3], int tolerance);

/* Structural similarity with a reference screenshot: both images (the one with the wider aspect
 * cropped to the other's) are reduced to side x side cells of a feature's mean, and the cells
 * are correlated (Pearson, -1 to 1). Coarse cells keep where shapes are and lose the detail in
 * which another renderer's lighting, tone mapping and JPEG differ. mirror_b mirrors b left to
 * right: a negative control that keeps all of b's statistics. */
typedef enum rt_feature {
    RT_FEATURE_LUMA,      /* Rec. 709 luma */
    RT_FEATURE_SATURATED, /* share of strongly saturated pixels (coloured objects on grey) */
} rt_feature;
double rt_structure_similarity(const bv_image *a, const bv_image *b, int side, rt_feature feature,
                               bool mirror_b);

/* Writes the image under dir (for a look when a test fails); failures are only reported. */
void rt_save(const bv_image *image, const char *dir, const char *name);

#endif
