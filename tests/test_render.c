/* The built-in sample through the C API: size, non-uniform pixels, the normal map's effect under
 * two lights and switched off, determinism, and the image file round trip. */
#include "bumpview.h"
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240
#define PIXELS (WIDTH * HEIGHT)

static bv_context *context;
static bv_scene *scene;
static bv_target *target;

static const float light_a[3] = {-0.45f, 0.55f, 0.70f}; /* upper left front */
static const float light_b[3] = {0.60f, -0.20f, 0.77f}; /* lower right front */

static bv_image render(const float light[3], bv_normal_format format)
{
    bv_view_desc view = {.normal_format = format};
    memcpy(view.light_direction, light, sizeof view.light_direction);
    bv_image image = {0};
    bv_result result = bv_render(target, scene, &view);
    CHECK(result == BV_SUCCESS, "bv_render: %s", bv_last_error());
    result = bv_target_read_image(target, &image);
    CHECK(result == BV_SUCCESS, "bv_target_read_image: %s", bv_last_error());
    return image;
}

static int pixel_difference(const bv_image *a, const bv_image *b, int i)
{
    int sum = 0;
    for (int c = 0; c < 3; c++) {
        sum += abs((int)a->pixels[3 * i + c] - (int)b->pixels[3 * i + c]);
    }
    return sum;
}

/* Mean absolute difference per channel over the pixels where mask is set. */
static double masked_mean_difference(const bv_image *a, const bv_image *b, const bool *mask)
{
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < PIXELS; i++) {
        if (mask[i]) {
            sum += pixel_difference(a, b, i) / 3.0;
            count++;
        }
    }
    return count ? sum / count : 0.0;
}

/* Sum of luminance steps to the right and down neighbours: how much fine detail a region has. */
static double masked_detail(const bv_image *image, const bool *mask)
{
    double sum = 0.0;
    for (int y = 0; y + 1 < HEIGHT; y++) {
        for (int x = 0; x + 1 < WIDTH; x++) {
            int i = y * WIDTH + x;
            if (mask[i] && mask[i + 1] && mask[i + WIDTH]) {
                const uint8_t *p = &image->pixels[3 * i];
                sum += abs(p[1] - p[4]) + abs(p[1] - p[3 * WIDTH + 1]);
            }
        }
    }
    return sum;
}

static void test_size_and_content(const bv_image *image)
{
    CHECK(image->width == WIDTH && image->height == HEIGHT && image->channels == 3,
          "image is %dx%dx%d", image->width, image->height, image->channels);
    int differing = 0;
    for (int i = 1; i < PIXELS; i++) {
        differing += memcmp(&image->pixels[0], &image->pixels[3 * i], 3) != 0;
    }
    /* The background fills much of the frame; the objects must still make a good share. */
    CHECK(differing > PIXELS / 5, "only %d pixels differ from the first", differing);
}

/* The normal-mapped region is where switching the map off changes the image. */
static void test_normal_map_effect(void)
{
    bv_image lit_a = render(light_a, BV_NORMAL_FORMAT_RGB8);
    bv_image flat_a = render(light_a, BV_NORMAL_FORMAT_NONE);
    bv_image lit_b = render(light_b, BV_NORMAL_FORMAT_RGB8);
    bv_image flat_b = render(light_b, BV_NORMAL_FORMAT_NONE);
    test_size_and_content(&lit_a);

    bool *mask = calloc(PIXELS, sizeof *mask);
    int region = 0;
    for (int i = 0; i < PIXELS; i++) {
        mask[i] = pixel_difference(&lit_a, &flat_a, i) > 6;
        region += mask[i];
    }
    /* The panel and the sphere fill about a third of the frame; most of it is bumpy. */
    CHECK(region > PIXELS / 6, "normal-mapped region is only %d of %d pixels", region, PIXELS);

    double light_change = masked_mean_difference(&lit_a, &lit_b, mask);
    CHECK(light_change > 10.0, "region changes by %.2f levels between the two lights", light_change);
    double map_change_b = masked_mean_difference(&lit_b, &flat_b, mask);
    CHECK(map_change_b > 5.0, "under light B the map changes the region by %.2f levels only",
          map_change_b);
    /* Bumps make fine detail that the smooth interpolated normal cannot. */
    double detail_map = masked_detail(&lit_a, mask), detail_flat = masked_detail(&flat_a, mask);
    CHECK(detail_map > 2.0 * detail_flat, "detail with the map %.0f, without %.0f", detail_map,
          detail_flat);
    printf("normal-mapped region %d px; light change %.2f; map on/off under B %.2f; detail %.0f vs %.0f\n",
           region, light_change, map_change_b, detail_map, detail_flat);

    bv_image again = render(light_a, BV_NORMAL_FORMAT_RGB8);
    CHECK(memcmp(again.pixels, lit_a.pixels, (size_t)PIXELS * 3) == 0,
          "two renders of the same view differ");
    free(mask);
    bv_image_free(&again);
    bv_image_free(&lit_a);
    bv_image_free(&flat_a);
    bv_image_free(&lit_b);
    bv_image_free(&flat_b);
}

static void test_image_round_trip(const char *directory)
{
    bv_image image = render(light_a, BV_NORMAL_FORMAT_RGB8);
    char path[1024];
    snprintf(path, sizeof path, "%s/round_trip.png", directory);
    CHECK(bv_image_write(&image, path) == BV_SUCCESS, "bv_image_write: %s", bv_last_error());
    bv_image read = {0};
    CHECK(bv_image_read(path, &read) == BV_SUCCESS, "bv_image_read: %s", bv_last_error());
    CHECK(read.width == WIDTH && read.height == HEIGHT && read.channels == 3, "read %dx%dx%d",
          read.width, read.height, read.channels);
    CHECK(read.pixels && memcmp(read.pixels, image.pixels, (size_t)PIXELS * 3) == 0,
          "PNG round trip changed pixels");
    bv_image_free(&read);
    bv_image_free(&image);
}

static void test_errors(void)
{
    bv_target *bad = NULL;
    CHECK(bv_target_create(context, &(bv_target_desc){.width = -3, .height = 10}, &bad) ==
              BV_ERROR_INVALID_ARGUMENT && !bad,
          "negative width accepted");
    CHECK(strstr(bv_last_error(), "-3x10") != NULL, "message: %s", bv_last_error());

    bv_view_desc view = {.camera.fov_deg = 200.0f};
    CHECK(bv_render(target, scene, &view) == BV_ERROR_INVALID_ARGUMENT, "fov 200 accepted");
    CHECK(strstr(bv_last_error(), "field of view") != NULL, "message: %s", bv_last_error());

    bv_image image = render(light_a, BV_NORMAL_FORMAT_RGB8);
    const char *unwritable = "/nonexistent-bumpview-dir/shot.png";
    CHECK(bv_image_write(&image, unwritable) == BV_ERROR_IO, "write to a missing directory");
    CHECK(strstr(bv_last_error(), unwritable) != NULL, "message names no path: %s", bv_last_error());
    bv_image_free(&image);

    bv_image missing = {0};
    CHECK(bv_image_read("/nonexistent-bumpview.png", &missing) == BV_ERROR_INVALID_FILE,
          "reading a missing image");
    CHECK(strstr(bv_last_error(), "/nonexistent-bumpview.png") != NULL, "message: %s",
          bv_last_error());
}

/* Every storage format shades the bumpy sample like the float reference, and far from the render
 * without the map: a wrong decode path in the shader (say, oct8 read as RG) would not. */
static void test_formats_agree(void)
{
    bv_image reference = render(light_b, BV_NORMAL_FORMAT_RGB16F);
    bv_image flat = render(light_b, BV_NORMAL_FORMAT_NONE);
    bool *mask = calloc(PIXELS, sizeof *mask);
    for (int i = 0; i < PIXELS; i++) {
        mask[i] = pixel_difference(&reference, &flat, i) > 6;
    }
    double off = masked_mean_difference(&reference, &flat, mask);
    const bv_normal_format formats[] = {BV_NORMAL_FORMAT_RGB8, BV_NORMAL_FORMAT_RG8,
                                        BV_NORMAL_FORMAT_BC5, BV_NORMAL_FORMAT_BC5_DRIVER,
                                        BV_NORMAL_FORMAT_OCT8};
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        bv_image image = render(light_b, formats[f]);
        double d = masked_mean_difference(&image, &reference, mask);
        printf("%-10s mean difference to rgb16f %.3f levels (normal map off: %.2f)\n",
               bv_normal_format_name(formats[f]), d, off);
        /* 8-bit and BC5 quantization move a shade by a level or so; a wrong decode by tens. */
        CHECK(d < 2.5 && d < off / 8.0, "%s differs from rgb16f by %.3f levels (map off: %.2f)",
              bv_normal_format_name(formats[f]), d, off);
        bv_image_free(&image);
    }
    free(mask);
    bv_image_free(&reference);
    bv_image_free(&flat);
}

int main(int argc, char **argv)
{
    const char *directory = argc > 1 ? argv[1] : ".";
    bv_result result = bv_context_create(&(bv_context_desc){0}, &context);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "no context: %s\n", bv_last_error());
        return 1;
    }
    result = bv_scene_create(&(bv_scene_desc){0}, &scene);
    CHECK(result == BV_SUCCESS, "bv_scene_create: %s", bv_last_error());
    result = bv_target_create(context, &(bv_target_desc){.width = WIDTH, .height = HEIGHT}, &target);
    CHECK(result == BV_SUCCESS, "bv_target_create: %s", bv_last_error());
    if (scene && target) {
        test_normal_map_effect();
        test_formats_agree();
        test_image_round_trip(directory);
        test_errors();
    }
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    return check_exit_code();
}
