/* `bumpview inspect FILE`: what is in a glTF file and what is wrong with it (bv_inspect_file). */
#include "options.h"

#include <stdio.h>

static const char inspect_usage[] =
    "usage: bumpview inspect FILE [--json] [--strict] [--tangent-threshold DEG]\n"
    "                        [--green-confidence C] [--threads N] [loading options]\n";

static const char inspect_about[] =
    "bumpview inspect: what is in a glTF file and what is wrong with it\n"
    "\n"
    "Counts and sizes (what the drawn scene uses and what it skips), each image's GPU memory in\n"
    "each storage format, each normal-mapped primitive's UV islands, normals and tangents (the\n"
    "supplied ones against MikkTSpace on the same mesh), each normal map's texels, colour tag and\n"
    "green-channel convention (by the curl of its gradient field), and the extensions bumpview\n"
    "ignores. Findings are warnings (the asset renders wrong, or breaks a rule of glTF) or notes.\n";

static const char inspect_epilog[] =
    "exit codes: 0 inspected (whatever it found), 1 a warning with --strict, 2 usage error,\n"
    "3 the file cannot be read or is not valid glTF, 4 out of memory\n";

typedef struct inspect_options {
    bv_inspect_desc desc;
    bool json, strict;
} inspect_options;

#define INSPECT(field) offsetof(inspect_options, field)

static const bvc_option inspect_options_table[] = {
    {.name = "--json", .offset = INSPECT(json),
     .help = "one JSON object instead of the text report"},
    {.name = "--strict", .offset = INSPECT(strict),
     .help = "exit 1 when there is any warning"},
    {.name = "--tangent-threshold", .value = "DEG", .parse = bvc_store_float,
     .offset = INSPECT(desc.tangent_threshold_deg), .max = 180, .max_included = true,
     .limit = "must be over 0 and at most 180 degrees",
     .help = "supplied tangents further than this from MikkTSpace's are reported (default 10)"},
    {.name = "--green-confidence", .value = "C", .parse = bvc_store_float_as_double,
     .offset = INSPECT(desc.green_min_confidence), .max = 1, .max_included = true,
     .limit = "must be over 0 and at most 1",
     .help = "below this confidence (0 to 1) the green convention is undetermined (default "
             "0.25)"},
    {.name = "--threads", .value = "N", .parse = bvc_store_int, .offset = INSPECT(desc.threads),
     .max = 256,
     .help = "CPU threads (default 0: one per core)"},
};

static void write_stdout(const char *bytes, size_t length, void *user_data)
{
    (void)user_data;
    fwrite(bytes, 1, length, stdout);
}

static int parse_inspect(int argc, char **argv, inspect_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = inspect_options_table,
         .count = BVC_COUNT_OF(inspect_options_table), .target = out},
        {.title = "loading options (as for 'bumpview shot'):", .options = bvc_loading_options,
         .count = bvc_loading_option_count, .target = &out->desc.scene, .style = BVC_BRIEF},
    };
    const bvc_command_line line = {
        .usage = inspect_usage, .about = inspect_about, .epilog = inspect_epilog,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = bvc_take_input, .positional_target = &out->desc.scene.path};
    int code = bvc_parse_arguments(&line, argc, argv, inspect_usage);
    if (code != BVC_PARSED) {
        return code;
    }
    if (!out->desc.scene.path) {
        return bvc_usage_failure("inspect needs an input FILE", inspect_usage);
    }
    return BVC_PARSED;
}

static int run_inspect(int argc, char **argv)
{
    inspect_options options = {0};
    int code = parse_inspect(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_inspect_report *report = NULL;
    bv_result result = bv_inspect_file(&options.desc, &report);
    if (result != BV_SUCCESS) {
        return bvc_fail(result);
    }
    result = bv_inspect_report_write(report, options.json ? BV_INSPECT_JSON : BV_INSPECT_TEXT,
                                     write_stdout, NULL);
    bool warned = report->warning_count > 0;
    bv_inspect_report_free(report);
    if (result != BV_SUCCESS) {
        return bvc_fail(result);
    }
    if (fflush(stdout) != 0) {
        fprintf(stderr, "bumpview: error: cannot write the report to standard output\n");
        return EXIT_SYSTEM;
    }
    return options.strict && warned ? EXIT_DIFFERENT : EXIT_OK;
}

const bvc_command bvc_inspect_command = {
    .name = "inspect",
    .summary = "tell what is in a glTF file and what is wrong with it",
    .run = run_inspect,
};
