/* PBR's exposure and tone maps against their published formulas: the built-in sample drawn with
 * no tone map at -1 EV gives each pixel's scene colour (to within 8-bit sRGB steps), and the
 * drawings with ACES (Hill's fit, the Khronos Sample Viewer's constants), Khronos PBR
 * Neutral (the Khronos 3D Commerce specification) and AgX (Blender's inset and outset in
 * Rec. 2020, the published log2 window and sigmoid fit) must be those formulas applied to it. Exposure:
 * +2 EV must quadruple every unclipped linear value. Single-sampled, so that no pixel mixes
 * samples before the comparison.
 * usage: test_tone_map */
#include "check.h"

#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240

static void aces_hill(const double in[3], double out[3])
{
    static const double to_ap1[3][3] = {{0.59719, 0.35458, 0.04823},
                                        {0.07600, 0.90834, 0.01566},
                                        {0.02840, 0.13383, 0.83777}};
    static const double from_ap1[3][3] = {{1.60475, -0.53108, -0.07367},
                                          {-0.10208, 1.10813, -0.00605},
                                          {-0.00327, -0.07276, 1.07602}};
    double v[3];
    for (int r = 0; r < 3; r++) {
        double x = to_ap1[r][0] * in[0] + to_ap1[r][1] * in[1] + to_ap1[r][2] * in[2];
        v[r] = (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.4329510) + 0.238081);
    }
    for (int r = 0; r < 3; r++) {
        out[r] = from_ap1[r][0] * v[0] + from_ap1[r][1] * v[1] + from_ap1[r][2] * v[2];
    }
}

static void multiply(const double m[3][3], const double in[3], double out[3])
{
    for (int r = 0; r < 3; r++) {
        out[r] = m[r][0] * in[0] + m[r][1] * in[1] + m[r][2] * in[2];
    }
}

/* AgX, base look, as its authors publish it (rows of the matrices: each sums to 1). */
static void agx(const double in[3], double out[3])
{
    static const double to_2020[3][3] = {{0.6274, 0.3293, 0.0433}, {0.0691, 0.9195, 0.0113},
                                         {0.0164, 0.0880, 0.8956}};
    static const double from_2020[3][3] = {{1.6605, -0.5876, -0.0728}, {-0.1246, 1.1329, -0.0083},
                                           {-0.0182, -0.1006, 1.1187}};
    static const double inset[3][3] = {{0.856627153315983, 0.0951212405381588, 0.0482516061458583},
                                       {0.137318972929847, 0.761241990602591, 0.101439036467562},
                                       {0.11189821299995, 0.0767994186031903, 0.811302368396859}};
    static const double outset[3][3] = {
        {1.1271005818144368, -0.11060664309660323, -0.016493938717834573},
        {-0.1413297634984383, 1.157823702216272, -0.016493938717834257},
        {-0.14132976349843826, -0.11060664309660294, 1.2519364065950405}};
    const double min_ev = -12.47393, max_ev = 4.026069;
    double a[3], b[3], c[3];
    multiply(to_2020, in, a);
    multiply(inset, a, b);
    for (int i = 0; i < 3; i++) {
        double x = (log2(fmax(b[i], 1e-10)) - min_ev) / (max_ev - min_ev);
        x = fmin(fmax(x, 0.0), 1.0);
        double x2 = x * x, x4 = x2 * x2;
        b[i] = 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 +
               0.1191 * x - 0.00232;
    }
    multiply(outset, b, c);
    for (int i = 0; i < 3; i++) {
        c[i] = pow(fmax(c[i], 0.0), 2.2);
    }
    multiply(from_2020, c, out);
    for (int i = 0; i < 3; i++) {
        out[i] = fmin(fmax(out[i], 0.0), 1.0);
    }
}

static void pbr_neutral(const double in[3], double out[3])
{
    const double start = 0.8 - 0.04, desaturation = 0.15;
    double x = fmin(in[0], fmin(in[1], in[2]));
    double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    double c[3] = {in[0] - offset, in[1] - offset, in[2] - offset};
    double peak = fmax(c[0], fmax(c[1], c[2]));
    if (peak < start) {
        memcpy(out, c, sizeof c);
        return;
    }
    double d = 1.0 - start;
    double new_peak = 1.0 - d * d / (peak + d - start);
    double g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    for (int i = 0; i < 3; i++) {
        out[i] = c[i] * new_peak / peak * (1.0 - g) + new_peak * g;
    }
}

static bool render(bv_target *target, bv_scene *scene, bv_tone_map tone_map, float ev, bv_image *out)
{
    bv_view_desc view = {.tone_map = tone_map, .exposure_ev = ev, .camera.yaw_deg = 30.0f,
                         .custom_background = true, .background = {1.0f, 0.0f, 1.0f}};
    return bv_render(target, scene, &view) == BV_SUCCESS && bv_target_read_image(target, out) == BV_SUCCESS;
}

static bool is_key(const uint8_t *p)
{
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

/* The largest and mean difference, in 8-bit levels, between `mapped` and `formula` applied to
 * the scene colour read from `plain` (no tone map), over the unclipped shaded pixels. */
static void compare_with_formula(const bv_image *plain, const bv_image *mapped,
                                 void (*formula)(const double *, double *), const char *name)
{
    double worst = 0.0, sum = 0.0;
    long count = 0;
    for (size_t i = 0; i < (size_t)WIDTH * HEIGHT; i++) {
        const uint8_t *p = &plain->pixels[3 * i], *m = &mapped->pixels[3 * i];
        if (is_key(p) || p[0] >= 250 || p[1] >= 250 || p[2] >= 250) {
            continue;
        }
        double scene[3], expected[3];
        for (int c = 0; c < 3; c++) {
            scene[c] = rt_srgb_to_linear(p[c] / 255.0);
        }
        formula(scene, expected);
        for (int c = 0; c < 3; c++) {
            double difference = fabs(255.0 * rt_linear_to_srgb(expected[c]) - m[c]);
            worst = fmax(worst, difference);
            sum += difference;
        }
        count++;
    }
    double mean = count ? sum / (3.0 * count) : 0.0;
    printf("%s: %ld pixels, largest difference %.2f levels, mean %.3f\n", name, count, worst, mean);
    CHECK(count > WIDTH * HEIGHT / 10, "%s: only %ld shaded pixels compared", name, count);
    CHECK(worst <= 2.5 && mean <= 0.5, "%s: %.2f levels at most, %.3f on average from the formula",
          name, worst, mean);
}

static void check_exposure(const bv_image *dim, const bv_image *bright)
{
    double worst = 0.0;
    long count = 0;
    for (size_t i = 0; i < 3 * (size_t)WIDTH * HEIGHT; i++) {
        if (is_key(&dim->pixels[i - i % 3]) || bright->pixels[i] >= 250 || dim->pixels[i] < 40) {
            continue;
        }
        double ratio = rt_srgb_to_linear(bright->pixels[i] / 255.0) / rt_srgb_to_linear(dim->pixels[i] / 255.0);
        worst = fmax(worst, fabs(ratio - 4.0));
        count++;
    }
    printf("exposure: +2 EV over %ld channels, ratio within %.3f of 4\n", count, worst);
    CHECK(count > WIDTH * HEIGHT / 10 && worst < 0.25, "+2 EV: the linear ratio is off 4 by %.3f", worst);
}

int main(void)
{
    bv_context *context = NULL;
    bv_target *target = NULL;
    bv_scene *scene = NULL;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS ||
        bv_target_create(context, &(bv_target_desc){.width = WIDTH, .height = HEIGHT, .samples = 1},
                         &target) != BV_SUCCESS ||
        bv_scene_create(&(bv_scene_desc){0}, &scene) != BV_SUCCESS) {
        fprintf(stderr, "set-up: %s\n", bv_last_error());
        return 1;
    }
    bv_image plain = {0}, plain_bright = {0}, aces = {0}, neutral = {0}, agx_image = {0};
    bool ok = render(target, scene, BV_TONE_MAP_NONE, -1.0f, &plain) &&
              render(target, scene, BV_TONE_MAP_NONE, 1.0f, &plain_bright) &&
              render(target, scene, BV_TONE_MAP_ACES, -1.0f, &aces) &&
              render(target, scene, BV_TONE_MAP_PBR_NEUTRAL, -1.0f, &neutral) &&
              render(target, scene, BV_TONE_MAP_AGX, -1.0f, &agx_image);
    CHECK(ok, "rendering failed: %s", bv_last_error());
    if (ok) {
        compare_with_formula(&plain, &aces, aces_hill, "aces");
        compare_with_formula(&plain, &neutral, pbr_neutral, "pbr-neutral");
        compare_with_formula(&plain, &agx_image, agx, "agx");
        check_exposure(&plain, &plain_bright);
        CHECK(memcmp(aces.pixels, neutral.pixels, 3 * (size_t)WIDTH * HEIGHT) != 0,
              "ACES and PBR Neutral drew the same pixels");
    }
    bv_image_free(&plain);
    bv_image_free(&plain_bright);
    bv_image_free(&aces);
    bv_image_free(&neutral);
    bv_image_free(&agx_image);
    bv_scene_destroy(scene);
    bv_target_destroy(target);
    bv_context_destroy(context);
    return check_exit_code();
}
