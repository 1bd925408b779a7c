/* bv_normal_map_encode through the C API: argument and file errors with their messages, the report
 * of a small map with and without a context; and the internals it rests on: the percentile
 * selection against a sort, tiny angles, and the DDS writer's refusals. */
#include "bumpview.h"
#include "check.h"

#include "normalmap/angle_stats.h"
#include "normalmap/dds_write.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static char dir[4096];

/* A path in the work directory; each call has its own buffer (a test makes fewer than 16). */
static const char *in_dir(const char *name)
{
    static char path[16][4200];
    static int next;
    char *out = path[next++ % 16];
    snprintf(out, sizeof path[0], "%s/%s", dir, name);
    return out;
}

static int compare_floats(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static void test_percentile(void)
{
    const size_t sizes[] = {1, 2, 3, 100, 101, 1000, 4099};
    srand(7);
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        size_t n = sizes[s];
        float *values = malloc(n * sizeof *values), *sorted = malloc(n * sizeof *sorted);
        double sum = 0.0;
        for (size_t i = 0; i < n; i++) {
            /* Few distinct values among many: the duplicates a partition must survive. */
            values[i] = (float)(rand() % (s % 2 ? 7 : 1000)) * 0.25f;
            sorted[i] = values[i];
            sum += values[i];
        }
        qsort(sorted, n, sizeof *sorted, compare_floats);
        size_t rank = (size_t)ceil(0.99 * (double)n);
        bv_angle_error e = bvi_angle_summary(values, n);
        CHECK(e.p99_deg == sorted[rank - 1], "n %zu: p99 %g, sorted says %g", n, e.p99_deg,
              (double)sorted[rank - 1]);
        CHECK(e.max_deg == sorted[n - 1], "n %zu: max %g", n, e.max_deg);
        CHECK(fabs(e.mean_deg - sum / (double)n) < 1e-9, "n %zu: mean %g", n, e.mean_deg);
        free(values);
        free(sorted);
    }
}

static void test_tiny_angle(void)
{
    float a[3] = {0.0f, 0.0f, 1.0f};
    float b[3] = {(float)sin(1e-4 * M_PI / 180.0), 0.0f, (float)cos(1e-4 * M_PI / 180.0)};
    double deg = bvi_angle_deg(a, b);
    CHECK(fabs(deg - 1e-4) < 2e-6, "1e-4 degrees measured as %g", deg);
    CHECK(bvi_angle_deg(a, a) == 0.0, "a vector is %g degrees from itself", bvi_angle_deg(a, a));
}

static void test_dds_refusals(void)
{
    uint8_t data[8] = {0};
    bvi_encoded_map map = {.format = BV_NORMAL_FORMAT_BC5_DRIVER, .level_count = 1};
    map.levels[0] = (bvi_encoded_level){.width = 2, .height = 2, .data = data, .bytes = 8};
    bv_result result = bvi_dds_write(in_dir("driver.dds"), &map, NULL);
    CHECK(result == BV_ERROR_INVALID_ARGUMENT && strstr(bv_last_error(), "read back"),
          "bc5-driver data written: %s", bv_last_error());
    map.format = BV_NORMAL_FORMAT_RG8;
    map.levels[0].bytes = 7;
    result = bvi_dds_write(in_dir("short.dds"), &map, NULL);
    CHECK(result == BV_ERROR_INVALID_ARGUMENT && strstr(bv_last_error(), "level 0"),
          "a short level written: %s", bv_last_error());
    map.levels[0].bytes = 8;
    uint64_t bytes = 0;
    result = bvi_dds_write(in_dir("good.dds"), &map, &bytes);
    CHECK(result == BV_SUCCESS && bytes == 148 + 8, "2x2 RG8: %s, %llu bytes", bv_last_error(),
          (unsigned long long)bytes);
}

/* A 16x8 map of gentle bumps, written through the API's own image writer. */
static const char *write_map(void)
{
    static uint8_t pixels[16 * 8 * 3];
    for (int y = 0; y < 8; y++) {
        for (int x = 0; x < 16; x++) {
            double sx = 0.5 * sin(x * 0.4), sy = 0.5 * cos(y * 0.7);
            double l = sqrt(sx * sx + sy * sy + 1.0);
            double n[3] = {sx / l, sy / l, 1.0 / l};
            for (int c = 0; c < 3; c++) {
                pixels[3 * (y * 16 + x) + c] = (uint8_t)lround((n[c] * 0.5 + 0.5) * 255.0);
            }
        }
    }
    const char *path = in_dir("map.png");
    bv_image image = {16, 8, 3, pixels};
    CHECK(bv_image_write(&image, path) == BV_SUCCESS, "bv_image_write: %s", bv_last_error());
    return path;
}

static void test_errors(const char *map)
{
    bv_normal_map_report report;
    CHECK(bv_normal_map_encode(NULL, &report) == BV_ERROR_INVALID_ARGUMENT, "NULL desc accepted");
    bv_result result = bv_normal_map_encode(
        &(bv_normal_map_desc){.image_path = map, .format = BV_NORMAL_FORMAT_NONE}, &report);
    CHECK(result == BV_ERROR_INVALID_ARGUMENT && strstr(bv_last_error(), map) &&
              strstr(bv_last_error(), "not a normal-map storage format"),
          "format none: %s", bv_last_error());
    result = bv_normal_map_encode(
        &(bv_normal_map_desc){.image_path = map, .format = BV_NORMAL_FORMAT_BC5_DRIVER}, &report);
    CHECK(result == BV_ERROR_INVALID_ARGUMENT && strstr(bv_last_error(), "bc5-driver needs a bv_context"),
          "bc5-driver without a context: %s", bv_last_error());
    const char *missing = in_dir("missing.png");
    result = bv_normal_map_encode(&(bv_normal_map_desc){.image_path = missing}, &report);
    CHECK(result == BV_ERROR_INVALID_FILE && strstr(bv_last_error(), missing),
          "missing image: %d %s", (int)result, bv_last_error());
    const char *unwritable = in_dir("no-such-dir/out.dds");
    result = bv_normal_map_encode(&(bv_normal_map_desc){.image_path = map, .dds_path = unwritable},
                                  &report);
    CHECK(result == BV_ERROR_IO && strstr(bv_last_error(), unwritable) && report.decode_ms == 0.0,
          "unwritable output: %d %s (decode %g ms: the work ran first)", (int)result,
          bv_last_error(), report.decode_ms);
    for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
        bv_normal_format back = BV_NORMAL_FORMAT_COUNT;
        CHECK(bv_normal_format_from_name(bv_normal_format_name((bv_normal_format)f), &back) &&
                  back == (bv_normal_format)f,
              "format %d's name does not come back", f);
    }
    bv_normal_format ignored;
    CHECK(!bv_normal_format_from_name("dxt1", &ignored), "dxt1 is a format");
}

static void test_report(const char *map)
{
    bv_normal_map_report report;
    bv_result result = bv_normal_map_encode(
        &(bv_normal_map_desc){.image_path = map, .format = BV_NORMAL_FORMAT_RG8, .threads = 1},
        &report);
    CHECK(result == BV_SUCCESS, "rg8 without a context: %s", bv_last_error());
    CHECK(report.width == 16 && report.height == 8 && report.channels == 3 && report.level_count == 5,
          "report of %dx%d, %d channels, %d levels", report.width, report.height, report.channels,
          report.level_count);
    CHECK(!report.gpu_measured && report.upload_ms == 0.0, "GPU figures without a context");
    CHECK(report.levels[4].width == 1 && report.levels[4].height == 1, "last level %dx%d",
          report.levels[4].width, report.levels[4].height);
    CHECK(report.gpu_bytes == 2 * (128 + 32 + 8 + 2 + 1), "rg8 GPU bytes %llu",
          (unsigned long long)report.gpu_bytes);
    CHECK(report.source.texels == 128 && !report.source.grey && report.source.below_horizon == 0,
          "source stats: %llu texels", (unsigned long long)report.source.texels);
    CHECK(report.levels[0].error.max_deg < 1.5 && report.chain_error.max_deg >= report.levels[0].error.max_deg,
          "rg8 errors: level 0 max %g, chain max %g", report.levels[0].error.max_deg,
          report.chain_error.max_deg);

    bv_context *context = NULL;
    result = bv_context_create(&(bv_context_desc){0}, &context);
    CHECK(result == BV_SUCCESS, "bv_context_create: %s", bv_last_error());
    if (!context) {
        return;
    }
    const char *dds = in_dir("map.dds");
    result = bv_normal_map_encode(&(bv_normal_map_desc){.image_path = map, .dds_path = dds,
                                                        .context = context},
                                  &report);
    CHECK(result == BV_SUCCESS && report.gpu_measured, "rgb8 with a context: %s", bv_last_error());
    CHECK(report.gpu_check_max_deg < 1e-3, "rgb8: the GPU decodes %g degrees from the CPU",
          report.gpu_check_max_deg);
    CHECK(report.levels[0].error.max_deg < 1e-3, "rgb8 level 0 is not the source: %g",
          report.levels[0].error.max_deg);
    CHECK(report.dds_bytes == 148 + 4 * (128 + 32 + 8 + 2 + 1), "rgb8 DDS of %llu bytes",
          (unsigned long long)report.dds_bytes);
    result = bv_normal_map_encode(&(bv_normal_map_desc){.image_path = map,
                                                        .format = BV_NORMAL_FORMAT_BC5_DRIVER,
                                                        .context = context},
                                  &report);
    CHECK(result == BV_SUCCESS && report.gpu_bytes == 16 * (8 + 2 + 1 + 1 + 1),
          "bc5-driver: %s, %llu GPU bytes", bv_last_error(), (unsigned long long)report.gpu_bytes);
    bv_context_destroy(context);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_encode_api WORK_DIR\n");
        return 2;
    }
    snprintf(dir, sizeof dir, "%s", argv[1]);
    test_percentile();
    test_tiny_angle();
    test_dds_refusals();
    const char *map = write_map();
    test_errors(map);
    test_report(map);
    return check_exit_code();
}
