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
