#include "image_limits.h"

#include "util/error.h"

bv_result bvi_image_check_side(const char *name, uint32_t width, uint32_t height,
                               uint32_t max_side)
{
    if (width < 1 || height < 1) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: image has no pixels", name);
    }
    if (width > max_side || height > max_side) {
        return bvi_fail(BV_ERROR_INVALID_FILE,
                        "%s: image of %ux%u is over the size limit of %u per side "
                        "(--max-image-size raises it)", name, width, height, max_side);
    }
    return BV_SUCCESS;
}
