/* `bumpview export FILE --output OUT.glb`: the drawn scene written back as binary glTF. */
#include "options.h"

#include <stdio.h>

static const char export_usage[] =
    "usage: bumpview export FILE --output OUT.glb [--generate-tangents]\n"
    "                       [--time SECONDS [--animation all|N|NAME] --bake-pose] [loading options]\n";

static const char export_about[] =
    "bumpview export: the drawn scene written back as binary glTF with a TANGENT on each\n"
    "normal-mapped primitive: the file's where present, MikkTSpace's elsewhere (all of them\n"
    "MikkTSpace's with --generate-tangents). Skinned and morphed meshes are written as posed (as\n"
    "authored, or at --time with --bake-pose), without skins, morph targets or animations.\n";

static const char export_epilog[] =
    "exit codes: 0 written, 2 usage error, 3 bad input file, 4 output not writable\n";

#define SHOT(field) offsetof(bvc_shot_options, field)

static const bvc_option export_options[] = {
    {.name = "--output", .short_name = 'o', .value = "OUT.glb", .parse = bvc_store_string,
     .offset = SHOT(output),
     .help = "the binary glTF file to write"},
    {.name = "--generate-tangents", .offset = SHOT(scene.generate_tangents),
     .help = "MikkTSpace's tangents on every normal-mapped primitive, in place of the file's"},
    {.name = "--bake-pose", .offset = SHOT(pose.bake),
     .help = "write the posed geometry (positions, normals, tangents after morphing and skinning, "
             "node transforms applied) at --time, or as authored without it; needed with --time, "
             "since the file written has no skins or animations"},
    {.name = "--verbose", .short_name = 'v', .offset = SHOT(verbose),
     .help = "print what was loaded and skipped"},
};

/* Export takes shot's options too, so that one command line can serve both; of them only
 * --tangents generate changes what is written. */
static int parse_export(int argc, char **argv, bvc_shot_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = export_options, .count = BVC_COUNT_OF(export_options),
         .target = out},
        {.title = "animation (with --bake-pose):", .options = bvc_pose_option_table,
         .count = bvc_pose_option_count, .target = &out->pose},
        {.title = "loading options:", .options = bvc_loading_options,
         .count = bvc_loading_option_count, .target = &out->scene},
        {.title = "accepted as for 'bumpview shot', so that one command line can serve both (of "
                  "them only --tangents generate changes the file):",
         .options = bvc_drawing_options, .count = bvc_drawing_option_count, .target = out,
         .style = BVC_BRIEF},
        {.options = bvc_shot_option_table, .count = bvc_shot_option_count, .target = out,
         .style = BVC_BRIEF},
        {.options = bvc_comparison_options, .count = bvc_comparison_option_count,
         .target = &out->compare, .style = BVC_BRIEF},
    };
    const bvc_command_line line = {
        .usage = export_usage, .about = export_about, .epilog = export_epilog,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = bvc_take_input, .positional_target = &out->input};
    int code = bvc_parse_output_command(&line, argc, argv, &out->output);
    if (code == BVC_PARSED && !out->input) {
        return bvc_usage_failure("export needs an input FILE", bvc_usage_text);
    }
    if (code == BVC_PARSED && out->pose.timed && !out->pose.bake) {
        return bvc_usage_failure("export --time and --animation need --bake-pose: the file written has no skins "
                                 "or animations, only the posed geometry", bvc_usage_text);
    }
    return code;
}

static int run_export(int argc, char **argv)
{
    bvc_shot_options options = {0};
    int code = parse_export(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_scene *scene = NULL;
    bv_result result = bvc_load_scene(&options, &scene);
    if (result == BV_SUCCESS) {
        result = bv_scene_write_glb(scene, options.output,
                                    &(bv_export_desc){.generated_tangents = true});
    }
    bv_scene_destroy(scene);
    return result == BV_SUCCESS ? EXIT_OK : bvc_fail(result);
}

const bvc_command bvc_export_command = {
    .name = "export",
    .summary = "write the drawn scene back as binary glTF, with tangents",
    .run = run_export,
};
