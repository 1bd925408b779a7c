/* bv_environment_load: placeholder until the prefilter lands (issue 15). */
#include "bumpview.h"

#include "util/error.h"

bv_result bv_environment_load(const bv_environment_desc *desc, bv_environment **out_environment)
{
    (void)desc;
    *out_environment = NULL;
    return bvi_fail(BV_ERROR_UNSUPPORTED, "environments are not built yet");
}

void bv_environment_destroy(bv_environment *environment)
{
    (void)environment;
}

bv_result bv_environment_get_stats(const bv_environment *environment, bv_environment_stats *out_stats)
{
    (void)environment;
    (void)out_stats;
    return BV_ERROR_UNSUPPORTED;
}

#include "environment_data.h"

/* Placeholder: a 1x1 table of (1, 0, 0) until the baked table lands. */
static const uint16_t placeholder_lut_texels[3] = {0x3c00, 0, 0};
static const bvi_brdf_lut placeholder_lut = {1, placeholder_lut_texels};

const bvi_brdf_lut *bvi_brdf_lut_get(void)
{
    return &placeholder_lut;
}
