#include "inspect_command.h"

#include "arg_parser.h"
#include "bumpview.h"
#include "cli.h"

#include <stdio.h>
#include <string.h>

static const char inspect_usage[] =
    "usage: bumpview inspect FILE [--json] [--strict] [--tangent-threshold DEG]\n"
    "                        [--green-confidence C] [--threads N] [loading options]\n";

static const char inspect_help[] =
    "bumpview inspect: what is in a glTF file and what is wrong with it\n"
    "\n"
    "Counts and sizes (what the drawn scene uses and what it skips), each image's GPU memory in\n"
    "each storage format, each normal-mapped primitive's UV islands, normals and tangents (the\n"
    "supplied ones against MikkTSpace on the same mesh), each normal map's texels, colour tag and\n"
    "green-channel convention (by the curl of its gradient field), and the extensions bumpview\n"
    "ignores. Findings are warnings (the asset renders wrong, or breaks a rule of glTF) or notes.\n"
    "\n"
    "options:\n"
    "  --json                    one JSON object instead of the text report\n"
    "  --strict                  exit 1 when there is any warning\n"
    "  --tangent-threshold DEG   supplied tangents further than this from MikkTSpace's are\n"
    "                            reported (default 10)\n"
    "  --green-confidence C      below this confidence (0 to 1) the green convention is\n"
    "                            undetermined (default 0.25)\n"
    "  --threads N               CPU threads (default 0: one per core)\n"
    "  --scene N, --allow-outside-uris, --max-buffer-size MIB, --max-image-size PIXELS\n"
    "                            loading, as for 'bumpview shot'\n"
    "\n"
    "exit codes: 0 inspected (whatever it found), 1 a warning with --strict, 2 usage error,\n"
    "3 the file cannot be read or is not valid glTF, 4 out of memory\n";

typedef struct inspect_options {
    bv_inspect_desc desc;
    bool json, strict, help;
} inspect_options;

static bool parse_one(bvc_parser *p, const char *arg, inspect_options *out)
{
    const char *value = NULL;
    bool ok = true;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        out->help = true;
    } else if (strcmp(arg, "--json") == 0) {
        out->json = true;
    } else if (strcmp(arg, "--strict") == 0) {
        out->strict = true;
    } else if (bvc_is_option(arg, "--tangent-threshold")) {
        ok = bvc_take_value(p, arg, "--tangent-threshold", &value) &&
             bvc_parse_float(p, "--tangent-threshold", value, &out->desc.tangent_threshold_deg) &&
             ((out->desc.tangent_threshold_deg > 0.0f && out->desc.tangent_threshold_deg <= 180.0f) ||
              bvc_usage_error(p, "--tangent-threshold: must be over 0 and at most 180 degrees"));
    } else if (bvc_is_option(arg, "--green-confidence")) {
        float confidence = 0.0f;
        ok = bvc_take_value(p, arg, "--green-confidence", &value) &&
             bvc_parse_float(p, "--green-confidence", value, &confidence) &&
             ((confidence > 0.0f && confidence <= 1.0f) ||
              bvc_usage_error(p, "--green-confidence: must be over 0 and at most 1"));
        out->desc.green_min_confidence = confidence;
    } else if (bvc_is_option(arg, "--threads")) {
        ok = bvc_take_value(p, arg, "--threads", &value) &&
             bvc_parse_int(p, "--threads", value, 0, 256, &out->desc.threads);
    } else if (bvc_parse_loading_option(p, arg, &out->desc.scene, &ok)) {
        /* parsed */
    } else if (arg[0] == '-' && arg[1] != '\0') {
        ok = bvc_usage_error(p, "unknown option '%s'", arg);
    } else if (out->desc.scene.path) {
        ok = bvc_usage_error(p, "more than one input file ('%s' and '%s')", out->desc.scene.path, arg);
    } else {
        out->desc.scene.path = arg;
    }
    return ok;
}

static void write_stdout(const char *bytes, size_t length, void *user_data)
{
    (void)user_data;
    fwrite(bytes, 1, length, stdout);
}

int run_inspect(int argc, char **argv)
{
    inspect_options options = {0};
    char error[512];
    bvc_parser p = {.argc = argc, .argv = argv, .error = error, .error_size = sizeof error};
    while (p.next < argc) {
        if (!parse_one(&p, argv[p.next++], &options)) {
            fprintf(stderr, "bumpview: %s\n%s", error, inspect_usage);
            return EXIT_USAGE;
        }
    }
    if (options.help) {
        printf("%s%s", inspect_usage, inspect_help);
        return EXIT_OK;
    }
    if (!options.desc.scene.path) {
        fprintf(stderr, "bumpview: inspect needs an input FILE\n%s", inspect_usage);
        return EXIT_USAGE;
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
