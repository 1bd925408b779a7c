/* An environment file read as float RGB through the OpenImageIO module (image/oiio_loader.h). */
#include "panorama.h"

#include "image/image_limits.h"
#include "image/oiio_loader.h"
#include "util/error.h"
#include "util/large_alloc.h"

#include <math.h>
#include <stdlib.h>

/* Radiance the halves cannot hold, negative or not a number would spread through every
 * filtered texel they touch: they are clamped to [0, the largest half] first. */
static void sanitize(float *rgb, size_t count)
{
    for (size_t i = 0; i < count; i++) {
        float v = rgb[i];
        rgb[i] = !(v > 0.0f) ? 0.0f : v > 65504.0f ? 65504.0f : v;
    }
}

bv_result bvi_panorama_read(const char *path, uint32_t max_side, const bvi_log_sink *sink,
                            bvi_panorama *out)
{
    out->width = out->height = 0;
    out->rgb = NULL;
    const bvi_oiio_module *oiio;
    bv_result result = bvi_oiio_get(path, &oiio);
    if (result != BV_SUCCESS) {
        return result;
    }
    char error[512] = "";
    int width = 0, height = 0;
    float *pixels = NULL;
    int status = oiio->read_float(path, max_side, bvi_large_alloc, &width, &height, &pixels,
                                  error, sizeof error);
    if (status == -2) {
        return bvi_image_check_side(path, (uint32_t)width, (uint32_t)height, max_side);
    }
    if (status != 0) {
        bvi_large_free(pixels);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the environment: %s", path, error);
    }
    if (width < 2 || height < 1 || abs(width - 2 * height) > width / 100) {
        bvi_log(sink, BV_LOG_WARNING,
                "%s: %dx%d is not the 2:1 of an equirectangular panorama; read as one anyway",
                path, width, height);
    }
    sanitize(pixels, (size_t)width * (size_t)height * 3);
    out->width = width;
    out->height = height;
    out->rgb = pixels;
    return BV_SUCCESS;
}
