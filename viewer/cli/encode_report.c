#include "encode_report.h"

#include <stdint.h>

static const char *name_of(bv_normal_format format)
{
    const char *name = bv_normal_format_name(format);
    return name ? name : "?";
}

static void print_header_line(FILE *out, const char *image, const bv_normal_map_report *r)
{
    fprintf(out, "%s: %dx%d, %d channel%s, %d mip levels\n", image, r->width, r->height,
            r->channels, r->channels == 1 ? "" : "s", r->level_count);
}

static void print_source(FILE *out, const bv_normal_map_source *s)
{
    fprintf(out, "source: %llu texels, %llu below the horizon, %llu far from unit length%s\n",
            (unsigned long long)s->texels, (unsigned long long)s->below_horizon,
            (unsigned long long)s->far_from_unit,
            s->grey ? "; grey everywhere: a height map, not a normal map?" : "");
}

static void print_error(FILE *out, const bv_angle_error *e)
{
    fprintf(out, " %9.4f %9.4f %9.4f", e->mean_deg, e->p99_deg, e->max_deg);
}

void bvc_print_encode_table(FILE *out, const char *image, const bvc_encode_result *result)
{
    const bv_normal_map_report *r = &result->report;
    print_header_line(out, image, r);
    fprintf(out, "format %s", name_of(r->format));
    if (result->output) {
        fprintf(out, ", written to %s (%llu bytes)", result->output,
                (unsigned long long)r->dds_bytes);
    }
    fprintf(out, "\n\nerror against the float chain, degrees\n");
    fprintf(out, "level       size      mean       p99       max   GPU bytes\n");
    for (int i = 0; i < r->level_count; i++) {
        const bv_normal_map_level *level = &r->levels[i];
        char size[32];
        snprintf(size, sizeof size, "%dx%d", level->width, level->height);
        fprintf(out, "%5d %10s", i, size);
        print_error(out, &level->error);
        fprintf(out, " %11llu\n", (unsigned long long)level->gpu_bytes);
    }
    fprintf(out, "chain %10s", "all");
    print_error(out, &r->chain_error);
    fprintf(out, " %11llu\n\n", (unsigned long long)r->gpu_bytes);
    print_source(out, &r->source);
    fprintf(out, "time (ms, %d threads): decode %.1f, chain %.1f, encode %.1f, measure %.1f", r->threads,
            r->decode_ms, r->chain_ms, r->encode_ms, r->measure_ms);
    if (r->gpu_measured) {
        fprintf(out, ", upload %.1f, GPU check %.1f", r->upload_ms, r->gpu_check_ms);
    }
    if (result->output) {
        fprintf(out, ", write %.1f", r->write_ms);
    }
    fprintf(out, "\n");
    if (r->gpu_measured) {
        fprintf(out, "GPU check: the GPU's decode is within %.3g degrees of the CPU's\n",
                r->gpu_check_max_deg);
    } else {
        fprintf(out, "GPU check: not run (no OpenGL context)\n");
    }
}

void bvc_print_formats_table(FILE *out, const char *image, const bvc_encode_result *results, int count)
{
    if (count < 1) {
        return;
    }
    print_header_line(out, image, &results[0].report);
    fprintf(out, "\nerror against the float chain, degrees; times in ms\n");
    fprintf(out, "%-10s %10s   %-29s   %-29s %8s %8s %10s\n", "format", "GPU bytes",
            "level 0: mean / p99 / max", "chain: mean / p99 / max", "encode", "upload",
            "GPU-CPU");
    for (int i = 0; i < count; i++) {
        const bv_normal_map_report *r = &results[i].report;
        fprintf(out, "%-10s %10llu  ", name_of(r->format), (unsigned long long)r->gpu_bytes);
        print_error(out, &r->levels[0].error);
        fprintf(out, "  ");
        print_error(out, &r->chain_error);
        if (r->gpu_measured) {
            fprintf(out, " %8.1f %8.1f %10.3g\n", r->encode_ms, r->upload_ms, r->gpu_check_max_deg);
        } else {
            fprintf(out, " %8.1f %8s %10s\n", r->encode_ms, "-", "-");
        }
    }
    fprintf(out, "\n");
    print_source(out, &results[0].report.source);
}

static void write_to_file(const char *bytes, size_t length, void *user_data)
{
    fwrite(bytes, 1, length, user_data);
}

bv_result bvc_print_encode_json(FILE *out, const char *image, const bvc_encode_result *results,
                                int count)
{
    bv_normal_map_report reports[BV_NORMAL_FORMAT_COUNT];
    const char *outputs[BV_NORMAL_FORMAT_COUNT];
    for (int i = 0; i < count && i < BV_NORMAL_FORMAT_COUNT; i++) {
        reports[i] = results[i].report;
        outputs[i] = results[i].output;
    }
    return bv_normal_map_reports_write_json(image, reports, outputs,
                                            count < BV_NORMAL_FORMAT_COUNT ? count : BV_NORMAL_FORMAT_COUNT,
                                            write_to_file, out);
}
