#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void rt_model_path(char *out, size_t size, const char *assets, const char *model, const char *variant,
                   const char *extension)
{
    snprintf(out, size, "%s/%s/%s/%s.%s", assets, model, variant, model, extension);
}

bool rt_require_file(const char *path)
{
    if (access(path, R_OK) == 0) {
        return true;
    }
    printf("SKIPPED: %s is missing; the render tests need the shared Khronos sample models "
           "(../shared/assets, see its INDEX.md)\n", path);
    return false;
}

bool rt_session_open(rt_session *s, int width, int height)
{
    *s = (rt_session){.width = width, .height = height};
    if (bv_context_create(&(bv_context_desc){0}, &s->context) != BV_SUCCESS ||
        bv_target_create(s->context, &(bv_target_desc){.width = width, .height = height},
                         &s->target) != BV_SUCCESS) {
        fprintf(stderr, "context or target: %s\n", bv_last_error());
        rt_session_close(s);
        return false;
    }
    return true;
}

void rt_session_close(rt_session *s)
{
    bv_target_destroy(s->target);
    bv_context_destroy(s->context);
    *s = (rt_session){0};
}

bv_scene *rt_scene_load(const char *path)
{
    bv_scene *scene = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = path}, &scene) != BV_SUCCESS) {
        fprintf(stderr, "%s: %s\n", path, bv_last_error());
        return NULL;
    }
    return scene;
}

bool rt_render(rt_session *s, bv_scene *scene, const bv_view_desc *view, bv_image *out)
{
    bv_image_free(out);
    if (bv_render(s->target, scene, view) != BV_SUCCESS ||
        bv_target_read_image(s->target, out) != BV_SUCCESS) {
        fprintf(stderr, "render: %s\n", bv_last_error());
        return false;
    }
    return true;
}

bool rt_is_key(const bv_image *image, int x, int y, const uint8_t key[3], int tolerance)
{
    const uint8_t *p = &image->pixels[(size_t)image->channels * ((size_t)y * image->width + x)];
    int distance = abs(p[0] - key[0]) + abs(p[1] - key[1]) + abs(p[2] - key[2]);
    return distance <= tolerance;
}

bool rt_front_frame_measure(const bv_image *image, const uint8_t key[3], int tolerance,
                            const bv_scene_info *info, rt_front_frame *out)
{
    int x0 = image->width, x1 = -1, y0 = image->height, y1 = -1;
    for (int y = 0; y < image->height; y++) {
        for (int x = 0; x < image->width; x++) {
            if (!rt_is_key(image, x, y, key, tolerance)) {
                x0 = x < x0 ? x : x0;
                x1 = x > x1 ? x : x1;
                y0 = y < y0 ? y : y0;
                y1 = y > y1 ? y : y1;
            }
        }
    }
    if (x1 < x0) {
        return false;
    }
    /* A pixel counts as foreground once more than about half of it is covered, so the edges of
     * the covered span lie at the outer sides of the first and last foreground pixels, +- 0.5. */
    double width = info->bounds_max[0] - info->bounds_min[0];
    double height = info->bounds_max[1] - info->bounds_min[1];
    out->scale_x = (x1 + 1 - x0) / width;
    out->scale_y = (y1 + 1 - y0) / height;
    out->scale = 0.5 * (out->scale_x + out->scale_y);
    out->origin_x = 0.5 * (x0 + x1 + 1) - out->scale * 0.5 * (info->bounds_min[0] + info->bounds_max[0]);
    out->origin_y = 0.5 * (y0 + y1 + 1) + out->scale * 0.5 * (info->bounds_min[1] + info->bounds_max[1]);
    return true;
}

void rt_front_to_pixel(const rt_front_frame *f, double wx, double wy, double *px, double *py)
{
    *px = f->origin_x + f->scale * wx;
    *py = f->origin_y - f->scale * wy;
}

static double texel(const bv_image *image, int x, int y, int c)
{
    x = x < 0 ? 0 : x >= image->width ? image->width - 1 : x;
    y = y < 0 ? 0 : y >= image->height ? image->height - 1 : y;
    return image->pixels[(size_t)image->channels * ((size_t)y * image->width + x) + c];
}

double rt_sample(const bv_image *image, double px, double py, int c)
{
    double fx = px - 0.5, fy = py - 0.5;
    int ix = (int)floor(fx), iy = (int)floor(fy);
    double ax = fx - ix, ay = fy - iy;
    double top = texel(image, ix, iy, c) * (1 - ax) + texel(image, ix + 1, iy, c) * ax;
    double bottom = texel(image, ix, iy + 1, c) * (1 - ax) + texel(image, ix + 1, iy + 1, c) * ax;
    return top * (1 - ay) + bottom * ay;
}

double rt_srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

double rt_linear_to_srgb(double c)
{
    c = c < 0.0 ? 0.0 : c > 1.0 ? 1.0 : c;
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

double rt_luma(const bv_image *image, int x, int y)
{
    if (image->channels < 3) {
        return texel(image, x, y, 0);
    }
    return 0.2126 * texel(image, x, y, 0) + 0.7152 * texel(image, x, y, 1) + 0.0722 * texel(image, x, y, 2);
}

/* What a pixel contributes to its cell: luma, or 255 for a saturated colour (chroma over 60% of
 * the brightest channel, which at least 70) and 0 for anything else. */
static double feature_of(const bv_image *image, int x, int y, rt_feature feature)
{
    if (feature == RT_FEATURE_LUMA || image->channels < 3) {
        return rt_luma(image, x, y);
    }
    double r = texel(image, x, y, 0), g = texel(image, x, y, 1), b = texel(image, x, y, 2);
    double max = fmax(r, fmax(g, b)), min = fmin(r, fmin(g, b));
    return max >= 70 && max - min > 0.6 * max ? 255.0 : 0.0;
}

/* Mean feature of side x side cells over the centred crop of `image` with aspect `aspect`. */
static void reduce(const bv_image *image, double aspect, int side, rt_feature feature, bool mirrored,
                   double *cells)
{
    double crop_w = image->width, crop_h = image->height;
    if (crop_w / crop_h > aspect) {
        crop_w = crop_h * aspect;
    } else {
        crop_h = crop_w / aspect;
    }
    double left = 0.5 * (image->width - crop_w), top = 0.5 * (image->height - crop_h);
    double *sum = calloc((size_t)side * side, sizeof *sum);
    int *count = calloc((size_t)side * side, sizeof *count);
    for (int y = (int)ceil(top); y < (int)(top + crop_h); y++) {
        for (int x = (int)ceil(left); x < (int)(left + crop_w); x++) {
            int cx = (int)((x - left) / crop_w * side), cy = (int)((y - top) / crop_h * side);
            cx = cx >= side ? side - 1 : cx;
            cy = cy >= side ? side - 1 : cy;
            if (mirrored) {
                cx = side - 1 - cx;
            }
            sum[cy * side + cx] += feature_of(image, x, y, feature);
            count[cy * side + cx]++;
        }
    }
    for (int i = 0; i < side * side; i++) {
        cells[i] = count[i] ? sum[i] / count[i] : 0.0;
    }
    free(sum);
    free(count);
}

static double pearson(const double *a, const double *b, int n)
{
    double ma = 0, mb = 0;
    for (int i = 0; i < n; i++) {
        ma += a[i];
        mb += b[i];
    }
    ma /= n;
    mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (int i = 0; i < n; i++) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / sqrt(saa * sbb) : 0.0;
}

double rt_structure_similarity(const bv_image *a, const bv_image *b, int side, rt_feature feature,
                               bool mirror_b)
{
    /* Both are cropped to the narrower aspect, so that the same part of the scene is compared. */
    double aspect_a = (double)a->width / a->height, aspect_b = (double)b->width / b->height;
    double aspect = aspect_a < aspect_b ? aspect_a : aspect_b;
    double *cells_a = malloc(sizeof(double) * side * side), *cells_b = malloc(sizeof(double) * side * side);
    reduce(a, aspect, side, feature, false, cells_a);
    reduce(b, aspect, side, feature, mirror_b, cells_b);
    double r = pearson(cells_a, cells_b, side * side);
    free(cells_a);
    free(cells_b);
    return r;
}

void rt_save(const bv_image *image, const char *dir, const char *name)
{
    if (!dir) {
        return;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (bv_image_write(image, path) != BV_SUCCESS) {
        fprintf(stderr, "note: could not write %s: %s\n", path, bv_last_error());
    }
}
