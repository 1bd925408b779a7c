#include "encode_command.h"

#include "bumpview.h"
#include "encode_options.h"
#include "encode_report.h"
#include "cli.h"

#include <stdio.h>

static const char encode_usage[] =
    "usage: bumpview encode IMAGE --format F [--output OUT.dds] [--json] [--threads N] [--no-gpu]\n"
    "       bumpview encode IMAGE --format all [--json] [--threads N] [--no-gpu]\n";

static const char encode_help[] =
    "bumpview encode: a normal map in one storage format, measured\n"
    "\n"
    "The float mip chain is built from IMAGE (averaged and renormalized per level), every level\n"
    "is encoded in the format, and the CPU decode of exactly what the GPU holds (for bc5-driver,\n"
    "the blocks read back from the driver) is compared with the chain: mean, 99th percentile\n"
    "and maximum angle per level and over the chain. The map is uploaded (timed) and decoded by\n"
    "the GPU texel for texel; the GPU check is the largest angle between that and the CPU's.\n"
    "\n"
    "options:\n"
    "  -f, --format F        rgb8, rg8, bc5 (bumpview's encoder), bc5-driver (the OpenGL\n"
    "                        driver's), oct8 (hemi-octahedral RG8), rgb16f (the baseline), or\n"
    "                        all: every format side by side, nothing written\n"
    "  -o, --output OUT.dds  write the encoded mip chain as DDS (DX10 header: BC5_UNORM,\n"
    "                        R8G8_UNORM, R8G8B8A8_UNORM or R16G16B16A16_FLOAT); written whole\n"
    "                        or not at all\n"
    "  --json                the figures as one JSON object instead of a table\n"
    "  --threads N           CPU threads (default 0: one per core)\n"
    "  --no-gpu              no OpenGL context: no upload time, no GPU check, no bc5-driver\n"
    "  --egl-platform P      auto (default), device or surfaceless; also BV_EGL_PLATFORM\n"
    "\n"
    "exit codes: 0 success, 2 usage error, 3 bad input image, 4 no EGL/OpenGL or output not\n"
    "writable\n";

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
    encode_result results[BV_NORMAL_FORMAT_COUNT];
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
        encode_result *result = &results[count];
        result->output = options->output;
        bv_result status = bv_normal_map_encode(&desc, &result->report);
        if (status != BV_SUCCESS) {
            return bvc_fail(status);
        }
        count++;
    }
    warn_about_source(options->input, &results[0].report.source);
    if (options->json) {
        print_encode_json(stdout, options->input, results, count);
    } else if (options->all_formats) {
        print_formats_table(stdout, options->input, results, count);
    } else {
        print_encode_table(stdout, options->input, &results[0]);
    }
    return EXIT_OK;
}

int run_encode(int argc, char **argv)
{
    encode_options options;
    char error[512];
    if (!parse_encode_options(argc, argv, &options, error, sizeof error)) {
        fprintf(stderr, "bumpview: %s\n%s", error, encode_usage);
        return EXIT_USAGE;
    }
    if (options.help) {
        printf("%s%s", encode_usage, encode_help);
        return EXIT_OK;
    }
    bv_context *context = NULL;
    if (!options.no_gpu) {
        bv_result result =
            bv_context_create(&(bv_context_desc){.platform = options.platform}, &context);
        if (result != BV_SUCCESS) {
            return bvc_fail(result);
        }
    }
    int code = run_formats(&options, context);
    bv_context_destroy(context);
    return code;
}
