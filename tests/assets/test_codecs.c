/* Our PNG and JPEG codecs against OpenImageIO: every PNG and JPEG file under ASSETS_DIR decodes
 * to the same size, channel count and bytes through both. OpenImageIO was the project's decoder
 * before the codecs replaced it for start-up time, so any difference is a regression.
 * usage: test_codecs DIR [png]   (exits 77, skipped, when DIR is absent; `png`: a folder of PNGs
 * only, else both kinds must be there)
 *        test_codecs --write DIR   our PNG writer (its image data filtered and deflated in parts
 * on two threads): images of 1 to 4 channels and sizes that split unevenly, written to DIR, read
 * back by OpenImageIO and by our decoder, each giving the bytes written */
#define _XOPEN_SOURCE 700
#include "check.h"
#include "image/image_codec.h"
#include "image/image_file.h"
#include "util/large_alloc.h"
#include "image/oiio_loader.h"

#include <ftw.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static int files_compared, png_count, jpeg_count;

static uint8_t *read_file(const char *path, size_t *size)
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        return NULL;
    }
    fseek(file, 0, SEEK_END);
    long length = ftell(file);
    fseek(file, 0, SEEK_SET);
    uint8_t *bytes = length > 0 ? malloc((size_t)length) : NULL;
    if (bytes && fread(bytes, 1, (size_t)length, file) != (size_t)length) {
        free(bytes);
        bytes = NULL;
    }
    fclose(file);
    *size = (size_t)length;
    return bytes;
}

static void compare_file(const char *path)
{
    size_t size = 0;
    uint8_t *bytes = read_file(path, &size);
    CHECK(bytes, "%s: cannot read", path);
    if (!bytes) {
        return;
    }
    bvi_codec codec = bvi_codec_sniff(bytes, size);
    bvi_image ours = {0};
    bv_result result = bvi_image_decode(path, bytes, size, UINT32_MAX, &ours);
    bvi_image probed = {0};
    CHECK(bvi_image_probe(path, bytes, size, UINT32_MAX, &probed) == BV_SUCCESS && !probed.pixels &&
              probed.width == ours.width && probed.height == ours.height &&
              probed.channels == ours.channels,
          "%s: the headers say %dx%dx%d, the decode %dx%dx%d", path, probed.width, probed.height,
          probed.channels, ours.width, ours.height, ours.channels);
    free(bytes);
    CHECK(result == BV_SUCCESS, "%s: our codec: %s", path, bv_last_error());

    const bvi_oiio_module *oiio = NULL;
    CHECK(bvi_oiio_get(path, &oiio) == BV_SUCCESS, "%s", bv_last_error());
    bvi_image theirs = {0};
    char error[512];
    if (oiio) {
        int rc = oiio->read(path, bvi_large_alloc, &theirs.width, &theirs.height,
                            &theirs.channels, &theirs.pixels, error, sizeof error);
        CHECK(rc == 0, "%s: OpenImageIO: %s", path, error);
    }
    if (result == BV_SUCCESS && theirs.pixels) {
        size_t count = (size_t)ours.width * ours.height * ours.channels;
        bool same_shape = ours.width == theirs.width && ours.height == theirs.height &&
                          ours.channels == theirs.channels;
        CHECK(same_shape, "%s: ours %dx%dx%d, OpenImageIO's %dx%dx%d", path, ours.width,
              ours.height, ours.channels, theirs.width, theirs.height, theirs.channels);
        size_t differing = 0;
        for (size_t i = 0; same_shape && i < count; i++) {
            differing += ours.pixels[i] != theirs.pixels[i];
        }
        CHECK(differing == 0, "%s: %zu of %zu bytes differ", path, differing, count);
        printf("%-5s %5dx%-5d %d ch  %s\n", codec == BVI_CODEC_PNG ? "png" : "jpeg", ours.width,
               ours.height, ours.channels, path);
        files_compared++;
        png_count += codec == BVI_CODEC_PNG;
        jpeg_count += codec == BVI_CODEC_JPEG;
    }
    bvi_large_free(ours.pixels);
    bvi_large_free(theirs.pixels);
}

static int visit(const char *path, const struct stat *info, int type, struct FTW *where)
{
    (void)info;
    const char *dot = strrchr(path + where->base, '.');
    if (type == FTW_F && dot &&
        (!strcasecmp(dot, ".png") || !strcasecmp(dot, ".jpg") || !strcasecmp(dot, ".jpeg"))) {
        compare_file(path);
    }
    return 0;
}

/* Texels with smooth runs and noise, so that the filter and the compressor both have work. */
static void fill(uint8_t *pixels, int width, int height, int channels, uint32_t seed)
{
    for (int y = 0; y < height; y++) {
        for (int x = 0; x < width; x++) {
            for (int c = 0; c < channels; c++) {
                seed = seed * 1664525u + 1013904223u;
                uint8_t smooth = (uint8_t)(x * 3 + y * 5 + c * 40);
                pixels[((size_t)y * (size_t)width + (size_t)x) * (size_t)channels + (size_t)c] =
                    (seed >> 28) < 3 ? (uint8_t)(seed >> 20) : smooth;
            }
        }
    }
}

static int test_writer(const char *directory)
{
    const int sizes[][2] = {{1, 1}, {7, 3}, {33, 63}, {33, 64}, {65, 65}, {200, 127}, {1280, 720}};
    mkdir(directory, 0755);
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        for (int channels = 1; channels <= 4; channels++) {
            int w = sizes[s][0], h = sizes[s][1];
            size_t count = (size_t)w * (size_t)h * (size_t)channels;
            uint8_t *pixels = malloc(count);
            fill(pixels, w, h, channels, (uint32_t)(s * 4 + (size_t)channels));
            char path[4096];
            snprintf(path, sizeof path, "%s/written_%dx%dx%d.png", directory, w, h, channels);
            CHECK(bvi_image_write_file(path, w, h, channels, pixels) == BV_SUCCESS, "%s: %s", path,
                  bv_last_error());
            compare_file(path); /* ours and OpenImageIO's decodes agree */
            size_t size = 0;
            uint8_t *bytes = read_file(path, &size);
            bvi_image back = {0};
            bool read = bytes && bvi_image_decode(path, bytes, size, UINT32_MAX, &back) == BV_SUCCESS;
            CHECK(read && back.width == w && back.height == h && back.channels == channels &&
                      memcmp(back.pixels, pixels, count) == 0,
                  "%s: read back other texels than were written", path);
            bvi_large_free(back.pixels);
            free(bytes);
            free(pixels);
        }
    }
    printf("%d written PNGs read back the same by OpenImageIO and our decoder\n", files_compared);
    CHECK(files_compared == (int)(sizeof sizes / sizeof sizes[0]) * 4, "only %d files compared",
          files_compared);
    return check_exit_code();
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--write") == 0) {
        return test_writer(argv[2]);
    }
    bool png_only = argc == 3 && strcmp(argv[2], "png") == 0;
    if (argc != 2 && !png_only) {
        fprintf(stderr, "usage: test_codecs DIR [png]\n");
        return 2;
    }
    struct stat info;
    if (stat(argv[1], &info) != 0) {
        printf("skipped: %s is absent (the shared Khronos sample models)\n", argv[1]);
        return 77;
    }
    nftw(argv[1], visit, 16, FTW_PHYS);
    printf("%d files identical in both (%d PNG, %d JPEG)\n", files_compared, png_count, jpeg_count);
    CHECK(png_count > 0 && (png_only || jpeg_count > 0), "expected %s files under %s",
          png_only ? "PNG" : "both PNG and JPEG", argv[1]);
    return check_exit_code();
}
