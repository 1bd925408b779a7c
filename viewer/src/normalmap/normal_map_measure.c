#include "normal_map_measure.h"

#include "angle_stats.h"
#include "util/error.h"
#include "util/large_alloc.h"

bv_result bvi_normal_map_measure(const bvi_normal_chain *chain, const bvi_encoded_map *map,
                                 int threads, bv_normal_map_report *report)
{
    if (map->level_count != chain->level_count) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map of %d levels against a chain of %d",
                        map->level_count, chain->level_count);
    }
    size_t total = 0;
    for (int i = 0; i < map->level_count; i++) {
        const bvi_normal_level *reference = &chain->levels[i];
        if (map->levels[i].width != reference->width || map->levels[i].height != reference->height) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "level %d is %dx%d, the chain's %dx%d", i,
                            map->levels[i].width, map->levels[i].height, reference->width,
                            reference->height);
        }
        total += (size_t)reference->width * (size_t)reference->height;
    }
    size_t top = (size_t)chain->levels[0].width * (size_t)chain->levels[0].height;
    /* Every level's angles are kept, so that the chain's percentile is exact. */
    float *angles = bvi_large_alloc(total * sizeof(float));
    float *decoded = bvi_large_alloc(3 * top * sizeof(float));
    if (!angles || !decoded) {
        bvi_large_free(angles);
        bvi_large_free(decoded);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "measuring a %dx%d normal map: out of memory",
                        chain->levels[0].width, chain->levels[0].height);
    }
    size_t offset = 0;
    for (int i = 0; i < map->level_count; i++) {
        const bvi_normal_level *reference = &chain->levels[i];
        size_t texels = (size_t)reference->width * (size_t)reference->height;
        bvi_normal_level_decode(map->format, &map->levels[i], decoded);
        bvi_angles_deg(decoded, reference->normals, texels, threads, angles + offset);
        /* The summary reorders only this level's part; the chain's needs no order. */
        report->levels[i].error = bvi_angle_summary(angles + offset, texels);
        offset += texels;
    }
    report->chain_error = bvi_angle_summary(angles, total);
    bvi_large_free(angles);
    bvi_large_free(decoded);
    return BV_SUCCESS;
}
