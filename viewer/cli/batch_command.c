/* `bumpview batch JOBS.json`: the jobs of a file rendered in one context (bv_batch_run); with
 * --scenarios, the scenarios of a Khronos Render Fidelity config instead. */
#include "arg_parser.h"
#include "cli.h"

#include <stdio.h>

static const char batch_usage[] =
    "usage: bumpview batch JOBS.json [--summary SUMMARY.json] [--output-dir DIR] [-v]\n"
    "       bumpview batch --scenarios CONFIG.json --models DIR --environments DIR [-o DIR]\n"
    "                      [--compare-with DIR] [--environment E] [--strict] [--summary SUMMARY.json]\n";

static const char batch_about[] =
    "bumpview batch: every job of JOBS.json rendered in one context, each asset loaded once, each\n"
    "image compared with its reference where the job names one (README, \"Batch runs\"). With\n"
    "--scenarios, each scenario of a Khronos Render Fidelity config as its Sample Viewer renders it\n"
    "(size, camera, environment, sky), written as DIR/NAME.png with DIR/summary.json; scenarios\n"
    "whose model or environment is not at hand are listed as skipped.\n";

static const char batch_epilog[] =
    "exit codes: 0 every job passed, 1 some differ from their references, 2 usage error,\n"
    "3 some failed (or the jobs file is bad), 4 no EGL/OpenGL\n";

typedef struct batch_options {
    const char *jobs, *summary, *output_dir;
    const char *scenarios, *models, *environments, *environment, *compare_with;
    bool strict, verbose;
} batch_options;

static const bvc_option batch_options_table[] = {
    {.name = "--summary", .value = "SUMMARY.json", .parse = bvc_store_string,
     .offset = offsetof(batch_options, summary),
     .help = "write each job's status, metric, threshold and times as JSON"},
    {.name = "--output-dir", .short_name = 'o', .value = "DIR", .parse = bvc_store_string,
     .offset = offsetof(batch_options, output_dir),
     .help = "where the images go, instead of the jobs file's output_dir (scenarios: default .)"},
    {.name = "--scenarios", .value = "CONFIG.json", .parse = bvc_store_string,
     .offset = offsetof(batch_options, scenarios),
     .help = "render the scenarios of a Khronos Render Fidelity config instead of a jobs file"},
    {.name = "--models", .value = "DIR", .parse = bvc_store_string,
     .offset = offsetof(batch_options, models),
     .help = "where the scenarios' models are: MODEL/VARIANT/FILE (any of glTF, glTF-Binary, "
             "glTF-Embedded, glTF-Draco) or the file itself"},
    {.name = "--environments", .value = "DIR", .parse = bvc_store_string,
     .offset = offsetof(batch_options, environments),
     .help = "where the scenarios' environment files are (found by their file names)"},
    {.name = "--environment", .value = "E", .parse = bvc_store_string,
     .offset = offsetof(batch_options, environment),
     .help = "light every scenario with E instead of its own: none, neutral or a file"},
    {.name = "--compare-with", .value = "DIR", .parse = bvc_store_string,
     .offset = offsetof(batch_options, compare_with),
     .help = "compare each scenario with DIR/NAME.png (or DIR/NAME/gltf-sample-viewer-golden.png)"},
    {.name = "--strict", .offset = offsetof(batch_options, strict),
     .help = "a scenario whose model or environment is missing fails instead of being skipped"},
    {.name = "--verbose", .short_name = 'v', .offset = offsetof(batch_options, verbose),
     .help = "print what the library reports as the jobs run"},
};

/* The one jobs file; "-" too is refused, as it always was. */
static bool take_jobs(bvc_parser *p, const char *arg, void *target)
{
    const char **jobs = target;
    if (*jobs || arg[0] == '-') {
        return bvc_usage_error(p, "batch: unexpected argument '%s'", arg);
    }
    *jobs = arg;
    return true;
}

static int parse_batch(int argc, char **argv, batch_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = batch_options_table,
         .count = BVC_COUNT_OF(batch_options_table), .target = out},
    };
    const bvc_command_line line = {
        .usage = batch_usage, .about = batch_about, .epilog = batch_epilog,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = take_jobs, .positional_target = &out->jobs,
        .unknown_option = "batch: unexpected argument '%s'",
        .missing_value = "batch: unexpected argument '%s'"};
    int code = bvc_parse_arguments(&line, argc, argv, bvc_usage_text);
    if (code != BVC_PARSED) {
        return code;
    }
    if (!out->jobs == !out->scenarios) {
        return bvc_usage_failure(out->jobs ? "batch: a jobs file or --scenarios, not both"
                                           : "batch needs a jobs file (or --scenarios CONFIG.json)",
                                 bvc_usage_text);
    }
    bool scenario_only = out->models || out->environments || out->environment || out->compare_with || out->strict;
    if (out->jobs && scenario_only) {
        return bvc_usage_failure("batch: --models, --environments, --environment, --compare-with and "
                                 "--strict go with --scenarios", bvc_usage_text);
    }
    if (out->scenarios && (!out->models || (!out->environments && !out->environment))) {
        return bvc_usage_failure("batch --scenarios needs --models DIR and --environments DIR "
                                 "(or --environment E)", bvc_usage_text);
    }
    return BVC_PARSED;
}

static int run_batch(int argc, char **argv)
{
    batch_options options = {0};
    int code = parse_batch(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_context *context = NULL;
    bv_result result = bv_context_create(
        &(bv_context_desc){.log = bvc_print_log, .log_user_data = &options.verbose}, &context);
    bv_batch_report report = {0};
    if (result == BV_SUCCESS) {
        bv_batch_desc desc = {.jobs_path = options.jobs, .summary_path = options.summary,
                              .output_dir = options.output_dir, .context = context,
                              .log = bvc_print_log, .log_user_data = &options.verbose,
                              .scenarios_path = options.scenarios, .models_dir = options.models,
                              .environments_dir = options.environments,
                              .environment_override = options.environment,
                              .compare_with = options.compare_with, .strict = options.strict};
        char summary[4096];
        if (options.scenarios && !options.summary) {
            snprintf(summary, sizeof summary, "%s/summary.json", options.output_dir ? options.output_dir : ".");
            desc.summary_path = summary;
        }
        result = bv_batch_run(&desc, &report);
    }
    bv_context_destroy(context);
    if (result != BV_SUCCESS) {
        return bvc_fail(result);
    }
    printf("batch %s: %u jobs, %u ok, %u different, %u failed", options.jobs ? options.jobs : options.scenarios,
           report.jobs, report.passed, report.different, report.failed);
    if (options.scenarios) {
        printf(", %u skipped", report.skipped);
    }
    printf(", %.0f ms\n", report.total_ms);
    return report.failed ? EXIT_BAD_INPUT : report.different ? EXIT_DIFFERENT : EXIT_OK;
}

const bvc_command bvc_batch_command = {
    .name = "batch",
    .summary = "render the jobs of a JSON file in one context, each against its reference",
    .run = run_batch,
};
