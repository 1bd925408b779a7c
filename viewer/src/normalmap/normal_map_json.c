/* bv_normal_map_reports_write_json: what `bumpview encode --json` prints, field by field in the
 * order docs/commands.md lists them. */
#include "bumpview.h"

#include "util/error.h"
#include "util/json_write.h"
#include "util/report_write.h"

#include <stdio.h>

static const char *format_name(bv_normal_format format)
{
    const char *name = bv_normal_format_name(format);
    return name ? name : "?";
}

static void json_error(FILE *out, const bv_angle_error *e)
{
    fprintf(out, "\"mean_deg\": %.9g, \"p99_deg\": %.9g, \"max_deg\": %.9g", e->mean_deg,
            e->p99_deg, e->max_deg);
}

static void json_format(FILE *out, const bv_normal_map_report *r, const char *output)
{
    fprintf(out, "    {\"format\": \"%s\", \"output\": ", format_name(r->format));
    if (output) {
        bvi_json_string(out, output);
    } else {
        fprintf(out, "null");
    }
    fprintf(out, ", \"dds_bytes\": %llu, \"gpu_bytes\": %llu, \"threads\": %d,\n",
            (unsigned long long)r->dds_bytes, (unsigned long long)r->gpu_bytes, r->threads);
    fprintf(out, "     \"levels\": [\n");
    for (int i = 0; i < r->level_count; i++) {
        const bv_normal_map_level *level = &r->levels[i];
        fprintf(out, "       {\"width\": %d, \"height\": %d, ", level->width, level->height);
        json_error(out, &level->error);
        fprintf(out, ", \"gpu_bytes\": %llu}%s\n", (unsigned long long)level->gpu_bytes,
                i + 1 < r->level_count ? "," : "");
    }
    fprintf(out, "     ],\n     \"chain\": {");
    json_error(out, &r->chain_error);
    fprintf(out, "},\n     \"timings_ms\": {\"decode\": %.3f, \"chain\": %.3f, \"encode\": %.3f, "
                 "\"measure\": %.3f, \"write\": %.3f",
            r->decode_ms, r->chain_ms, r->encode_ms, r->measure_ms, r->write_ms);
    if (r->gpu_measured) {
        fprintf(out, ", \"upload\": %.3f, \"gpu_check\": %.3f}", r->upload_ms, r->gpu_check_ms);
        fprintf(out, ",\n     \"gpu_check_max_deg\": %.9g}", r->gpu_check_max_deg);
    } else {
        fprintf(out, ", \"upload\": null, \"gpu_check\": null},\n     \"gpu_check_max_deg\": null}");
    }
}

typedef struct reports_json {
    const char *image;
    const bv_normal_map_report *reports;
    const char *const *outputs;
    int count;
} reports_json;

static void fill(FILE *out, const void *arg)
{
    const reports_json *all = arg;
    const bv_normal_map_report *first = &all->reports[0];
    const bv_normal_map_source *s = &first->source;
    fprintf(out, "{\"image\": ");
    bvi_json_string(out, all->image);
    fprintf(out, ", \"width\": %d, \"height\": %d, \"channels\": %d,\n", first->width,
            first->height, first->channels);
    fprintf(out, " \"source\": {\"texels\": %llu, \"below_horizon\": %llu, \"far_from_unit\": %llu, "
                 "\"grey\": %s},\n",
            (unsigned long long)s->texels, (unsigned long long)s->below_horizon,
            (unsigned long long)s->far_from_unit, s->grey ? "true" : "false");
    fprintf(out, " \"formats\": [\n");
    for (int i = 0; i < all->count; i++) {
        json_format(out, &all->reports[i], all->outputs ? all->outputs[i] : NULL);
        fprintf(out, "%s\n", i + 1 < all->count ? "," : "");
    }
    fprintf(out, " ]}\n");
}

bv_result bv_normal_map_reports_write_json(const char *image, const bv_normal_map_report *reports,
                                           const char *const *outputs, int count,
                                           bv_write_fn write, void *user_data)
{
    if (!image || !reports || count < 1 || !write) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "bv_normal_map_reports_write_json: NULL argument or no report");
    }
    reports_json all = {image, reports, outputs, count};
    char what[1024];
    snprintf(what, sizeof what, "%s: writing the report", image);
    return bvi_report_write(what, fill, &all, write, user_data);
}
