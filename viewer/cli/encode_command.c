/* `bumpview encode IMAGE --format F`: a normal map in a storage format, measured, and written as
 * DDS. */
#include "encode_report.h"
#include "options.h"

#include <stdio.h>
#include <string.h>

static const char encode_usage[] =
    "usage: bumpview encode IMAGE --format F [--output OUT.dds] [--json] [--threads N] [--no-gpu]\n"
    "       bumpview encode IMAGE --format all [--json] [--threads N] [--no-gpu]\n";

static const char encode_about[] =
    "bumpview encode: a normal map in one storage format, measured\n"
    "\n"
    "The float mip chain is built from IMAGE (averaged and renormalized per level), every level\n"
    "is encoded in the format, and the CPU decode of exactly what the GPU holds (for bc5-driver,\n"
    "the blocks read back from the driver) is compared with the chain: mean, 99th percentile\n"
    "and maximum angle per level and over the chain. The map is uploaded (timed) and decoded by\n"
    "the GPU texel for texel; the GPU check is the largest angle between that and the CPU's.\n";

static const char encode_epilog[] =
    "exit codes: 0 success, 2 usage error, 3 bad input image, 4 no EGL/OpenGL or output not\n"
    "writable\n";

typedef struct encode_options {
    const char *input;
    bool format_given;
    bool all_formats;        /* --format all: every storage format side by side */
    bv_normal_format format; /* otherwise */
    const char *output;      /* NULL: measure only */
    bool json;
    int threads;             /* 0: one per core */
    bool no_gpu;             /* no context: no upload, no GPU check, no bc5-driver */
    bv_platform platform;
} encode_options;

/* The storage formats, and "all": "none" (normal mapping off) is no format to encode in. */
static bool format_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    encode_options *out = field;
    out->format_given = true;
    if (strcmp(text, "all") == 0) {
        out->all_formats = true;
        return true;
    }
    bv_normal_format format = BV_NORMAL_FORMAT_RGB8;
    if (!bv_normal_format_from_name(text, &format) || format == BV_NORMAL_FORMAT_NONE) {
        return bvc_not_one_of(p, option->name, text, bvc_format_name, BV_NORMAL_FORMAT_COUNT,
                              BV_NORMAL_FORMAT_NONE, "all");
    }
    out->format = format;
    return true;
}

#define ENCODE(field) offsetof(encode_options, field)

static const bvc_option encode_options_table[] = {
    {.name = "--format", .short_name = 'f', .value = "F", .parse = format_value,
     .help = "rgb8, rg8, bc5 (bumpview's encoder), bc5-driver (the OpenGL driver's), oct8 "
             "(hemi-octahedral RG8), rgb16f (the baseline), or all: every format side by side, "
             "nothing written"},
    {.name = "--output", .short_name = 'o', .value = "OUT.dds", .parse = bvc_store_string,
     .offset = ENCODE(output),
     .help = "write the encoded mip chain as DDS (DX10 header: BC5_UNORM, R8G8_UNORM, "
             "R8G8B8A8_UNORM or R16G16B16A16_FLOAT); written whole or not at all"},
    {.name = "--json", .offset = ENCODE(json),
     .help = "the figures as one JSON object instead of a table"},
    {.name = "--threads", .value = "N", .parse = bvc_store_int, .offset = ENCODE(threads),
     .max = 256,
     .help = "CPU threads (default 0: one per core)"},
    {.name = "--no-gpu", .offset = ENCODE(no_gpu),
     .help = "no OpenGL context: no upload time, no GPU check, no bc5-driver"},
    {.name = "--egl-platform", .value = "P", .parse = bvc_platform_value, .offset = ENCODE(platform),
     .help = "auto (default), device or surfaceless; also BV_EGL_PLATFORM"},
};

static bool take_image(bvc_parser *p, const char *arg, void *target)
{
    const char **input = target;
    if (*input) {
        return bvc_usage_error(p, "more than one input image ('%s' and '%s')", *input, arg);
    }
    *input = arg;
    return true;
}

/* What the options say together, once all are read; NULL when nothing is wrong. */
static const char *combination_error(const encode_options *o, char *buffer, size_t size)
{
    if (!o->input) {
        return "encode needs an input IMAGE";
    }
    if (!o->format_given) {
        char names[256];
        bvc_name_list(names, sizeof names, bvc_format_name, BV_NORMAL_FORMAT_COUNT,
                      BV_NORMAL_FORMAT_NONE, "all");
        snprintf(buffer, size, "--format F is required (%s)", names);
        return buffer;
    }
    if (o->output && !*o->output) {
        return "--output: the path is empty";
    }
    if (o->all_formats && o->output) {
        return "--format all measures only: it takes no --output";
    }
    if (o->no_gpu && !o->all_formats && o->format == BV_NORMAL_FORMAT_BC5_DRIVER) {
        return "--format bc5-driver needs the GPU: the driver encodes (drop --no-gpu)";
    }
    return NULL;
}

static int parse_encode(int argc, char **argv, encode_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = encode_options_table,
         .count = BVC_COUNT_OF(encode_options_table), .target = out},
    };
    const bvc_command_line line = {
        .usage = encode_usage, .about = encode_about, .epilog = encode_epilog,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = take_image, .positional_target = &out->input};
    int code = bvc_parse_arguments(&line, argc, argv, encode_usage);
    if (code != BVC_PARSED) {
        return code;
    }
    char error[512];
    const char *problem = combination_error(out, error, sizeof error);
    return problem ? bvc_usage_failure(problem, encode_usage) : BVC_PARSED;
}

/* What a map that is not a tangent-space normal map looks like, said once on stderr. */
static void warn_about_source(const char *image, const bv_normal_map_source *source)
{
    if (source->grey) {
        fprintf(stderr, "bumpview: warning: %s: every texel is grey: a height map, not a normal "
                        "map?\n", image);
    } else if (source->below_horizon * 100 > source->texels) {
        fprintf(stderr, "bumpview: warning: %s: %llu of %llu texels point below the surface "
                        "(z < 0): not a tangent-space normal map?\n", image,
                (unsigned long long)source->below_horizon, (unsigned long long)source->texels);
    }
}

static int run_formats(const encode_options *options, bv_context *context)
{
    bvc_encode_result results[BV_NORMAL_FORMAT_COUNT];
    int count = 0;
    for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
        bv_normal_format format = (bv_normal_format)f;
        bool wanted = options->all_formats ? format != BV_NORMAL_FORMAT_NONE
                                           : format == options->format;
        /* Without a context there is no driver to encode bc5-driver. */
        if (!wanted || (format == BV_NORMAL_FORMAT_BC5_DRIVER && !context)) {
            continue;
        }
        bv_normal_map_desc desc = {
            .image_path = options->input,
            .format = format,
            .dds_path = options->output,
            .context = context,
            .threads = options->threads,
        };
        bvc_encode_result *result = &results[count];
        result->output = options->output;
        bv_result status = bv_normal_map_encode(&desc, &result->report);
        if (status != BV_SUCCESS) {
            return bvc_fail(status);
        }
        count++;
    }
    warn_about_source(options->input, &results[0].report.source);
    if (options->json) {
        bv_result status = bvc_print_encode_json(stdout, options->input, results, count);
        if (status != BV_SUCCESS) {
            return bvc_fail(status);
        }
    } else if (options->all_formats) {
        bvc_print_formats_table(stdout, options->input, results, count);
    } else {
        bvc_print_encode_table(stdout, options->input, &results[0]);
    }
    return EXIT_OK;
}

static int run_encode(int argc, char **argv)
{
    encode_options options = {0};
    int code = parse_encode(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_context *context = NULL;
    if (!options.no_gpu) {
        bv_result result =
            bv_context_create(&(bv_context_desc){.platform = options.platform}, &context);
        if (result != BV_SUCCESS) {
            return bvc_fail(result);
        }
    }
    code = run_formats(&options, context);
    bv_context_destroy(context);
    return code;
}

const bvc_command bvc_encode_command = {
    .name = "encode",
    .summary = "encode a normal map in a storage format, measure its error and its GPU cost",
    .run = run_encode,
};
