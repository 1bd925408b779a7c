/* The viewer's parts that need no window: the key and mouse state (viewer_state.c), the script
 * reader (viewer_script.c), the file watch (viewer_watch.c) and the asset's file list
 * (asset_files.cpp).
 * usage: test_viewer_parts state|script|watch|asset_files WORK_DIR [ASSETS_DIR]
 * asset_files exits 77 (ctest: skipped) without the shared assets. */
#include "check.h"
#include "app/viewer_script.h"
#include "app/viewer_state.h"
#include "app/viewer_watch.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SKIP_CODE 77

static bool near(float a, float b)
{
    return fabsf(a - b) <= 1e-4f * fmaxf(1.0f, fabsf(b));
}

static void test_formats_and_toggles(void)
{
    bvi_viewer_state s;
    bvi_viewer_state_init(&s, &(bv_view_desc){0}, false);
    /* n walks every storage format once and never lands on "none". */
    bv_normal_format seen[BV_NORMAL_FORMAT_COUNT] = {0};
    for (int i = 0; i < BV_NORMAL_FORMAT_COUNT - 1; i++) {
        CHECK(bvi_viewer_key(&s, 'n') == BVI_INPUT_REDRAW, "n redraws");
        CHECK(s.view.normal_format != BV_NORMAL_FORMAT_NONE, "n chose none");
        seen[i] = s.view.normal_format;
    }
    CHECK(s.view.normal_format == BV_NORMAL_FORMAT_RGB8, "n wraps back to rgb8, not %d", s.view.normal_format);
    for (int i = 0; i < BV_NORMAL_FORMAT_COUNT - 1; i++) {
        for (int j = 0; j < i; j++) {
            CHECK(seen[i] != seen[j], "format %d twice in the cycle", seen[i]);
        }
    }
    bvi_viewer_key(&s, 'N');
    CHECK(s.view.normal_format == BV_NORMAL_FORMAT_RGB16F, "N goes back to rgb16f, not %d", s.view.normal_format);
    /* m switches the map off and on again in the format it had. */
    bvi_viewer_key(&s, 'm');
    CHECK(s.view.normal_format == BV_NORMAL_FORMAT_NONE, "m switches the map off");
    bvi_viewer_key(&s, 'm');
    CHECK(s.view.normal_format == BV_NORMAL_FORMAT_RGB16F, "m restores rgb16f, not %d", s.view.normal_format);
    /* Starting with the map off, m switches it on in rgb8. */
    bvi_viewer_state_init(&s, &(bv_view_desc){.normal_format = BV_NORMAL_FORMAT_NONE}, false);
    bvi_viewer_key(&s, 'm');
    CHECK(s.view.normal_format == BV_NORMAL_FORMAT_RGB8, "m from none gives rgb8");

    bvi_viewer_key(&s, 'g');
    CHECK(s.view.flip_green, "g flips green");
    bvi_viewer_key(&s, 'g');
    CHECK(!s.view.flip_green, "g twice: not flipped");
    bvi_viewer_key(&s, 'p');
    CHECK(s.view.shading == BV_SHADING_PHONG, "p: phong");
    bvi_viewer_key(&s, 'p');
    CHECK(s.view.shading == BV_SHADING_PBR, "p twice: pbr");
    bvi_viewer_key(&s, 'V');
    CHECK(s.view.view == BV_VIEW_COUNT - 1, "V from lit wraps to the last view");
    bvi_viewer_key(&s, 'v');
    CHECK(s.view.view == BV_VIEW_LIT, "v back to lit");
    bvi_viewer_key(&s, 'k');
    CHECK(s.view.toksvig, "k: toksvig");
    CHECK(bvi_viewer_key(&s, 's') == BVI_INPUT_SCREENSHOT, "s: screenshot");
    CHECK(bvi_viewer_key(&s, '?') == BVI_INPUT_HELP, "?: help");
    CHECK(bvi_viewer_key(&s, 'q') == BVI_INPUT_QUIT, "q: quit");
    CHECK(bvi_viewer_key(&s, 'z') == 0, "z does nothing");
    char text[256];
    bvi_viewer_describe(&s, text, sizeof text);
    CHECK(strcmp(text, "rgb8 | pbr | lit | toksvig") == 0, "describe: '%s'", text);
    CHECK(strstr(bv_viewer_help_text(), "ctrl+left drag") != NULL, "the help names the light drag");
}

static void test_tangent_cycle(void)
{
    bvi_viewer_state s;
    bvi_viewer_state_init(&s, &(bv_view_desc){0}, false);
    CHECK(s.tangents == BVI_TANGENTS_FILE, "starts with the file's tangents");
    /* file -> generate (reload) -> derivative -> ignored -> file (reload). */
    unsigned e = bvi_viewer_key(&s, 't');
    CHECK(s.tangents == BVI_TANGENTS_GENERATE && s.generate_tangents && (e & BVI_INPUT_RELOAD),
          "t: generate, with a reload");
    e = bvi_viewer_key(&s, 't');
    CHECK(s.tangents == BVI_TANGENTS_DERIVATIVE && s.view.derivative_tangents && !(e & BVI_INPUT_RELOAD),
          "t: derivative, no reload");
    e = bvi_viewer_key(&s, 't');
    CHECK(s.tangents == BVI_TANGENTS_IGNORED && s.view.ignore_tangents && !s.view.derivative_tangents &&
              !(e & BVI_INPUT_RELOAD),
          "t: ignored, no reload");
    e = bvi_viewer_key(&s, 't');
    CHECK(s.tangents == BVI_TANGENTS_FILE && !s.generate_tangents && !s.view.ignore_tangents &&
              (e & BVI_INPUT_RELOAD),
          "t: file again, with a reload");
    e = bvi_viewer_key(&s, 'T');
    CHECK(s.tangents == BVI_TANGENTS_IGNORED && !(e & BVI_INPUT_RELOAD), "T: back to ignored");
    /* The command line's --tangents derivative starts there. */
    bvi_viewer_state_init(&s, &(bv_view_desc){.derivative_tangents = true}, false);
    CHECK(s.tangents == BVI_TANGENTS_DERIVATIVE, "initial derivative");
    bvi_viewer_state_init(&s, &(bv_view_desc){0}, true);
    CHECK(s.tangents == BVI_TANGENTS_GENERATE, "initial generate");
}

static void test_camera_and_light(void)
{
    bv_view_desc initial = {.camera = {.yaw_deg = 10.0f, .pitch_deg = 5.0f}};
    bvi_viewer_state s;
    bvi_viewer_state_init(&s, &initial, false);
    bvi_viewer_reset_camera(&s, 4.0f);
    CHECK(near(s.view.camera.distance, 4.0f), "reset: the framed distance");
    bvi_viewer_drag(&s, BVI_DRAG_ORBIT, 50.0f, 25.0f, 480);
    CHECK(near(s.view.camera.yaw_deg, 10.0f - 20.0f) && near(s.view.camera.pitch_deg, 15.0f),
          "orbit: yaw %g pitch %g", (double)s.view.camera.yaw_deg, (double)s.view.camera.pitch_deg);
    bvi_viewer_drag(&s, BVI_DRAG_ORBIT, 0.0f, 1000.0f, 480);
    CHECK(s.view.camera.pitch_deg <= 89.0f, "pitch clamped short of the pole: %g", (double)s.view.camera.pitch_deg);
    bvi_viewer_scroll(&s, 1.0f);
    CHECK(s.view.camera.distance < 4.0f, "wheel up zooms in: %g", (double)s.view.camera.distance);
    bvi_viewer_scroll(&s, -1e6f);
    CHECK(s.view.camera.distance <= 4e3f, "zoom out clamped: %g", (double)s.view.camera.distance);
    /* Pan at yaw 0, pitch 0: right is +X, up +Y; dragging right moves the centre to -X, by the
     * height of the view (2 d tan(fov/2)) per viewport height of drag. */
    bvi_viewer_reset_camera(&s, 4.0f);
    s.view.camera.yaw_deg = 0.0f, s.view.camera.pitch_deg = 0.0f;
    bvi_viewer_drag(&s, BVI_DRAG_PAN, 480.0f, 0.0f, 480);
    float expected = -2.0f * 4.0f * tanf(22.5f * 0.017453292f);
    CHECK(near(s.view.camera.center_offset[0], expected) && fabsf(s.view.camera.center_offset[1]) < 1e-5f &&
              fabsf(s.view.camera.center_offset[2]) < 1e-5f,
          "pan: offset %g %g %g, expected x %g", (double)s.view.camera.center_offset[0],
          (double)s.view.camera.center_offset[1], (double)s.view.camera.center_offset[2], (double)expected);
    bvi_viewer_drag(&s, BVI_DRAG_PAN, 0.0f, 480.0f, 480);
    CHECK(near(s.view.camera.center_offset[1], -expected), "pan down moves the centre up: %g",
          (double)s.view.camera.center_offset[1]);
    bvi_viewer_key(&s, 'r');
    CHECK(s.view.camera.yaw_deg == 10.0f && s.view.camera.pitch_deg == 5.0f &&
              s.view.camera.center_offset[0] == 0.0f && near(s.view.camera.distance, 4.0f),
          "r restores the initial camera");
    /* A file camera gives way to the orbit on the first drag; r brings it back. */
    bvi_viewer_state_init(&s, &(bv_view_desc){.camera = {.file_camera = 1}}, false);
    bvi_viewer_reset_camera(&s, 3.0f);
    bvi_viewer_drag(&s, BVI_DRAG_ORBIT, 10.0f, 0.0f, 480);
    CHECK(s.view.camera.file_camera == 0 && near(s.view.camera.distance, 3.0f), "orbiting leaves the file camera");
    bvi_viewer_key(&s, 'r');
    CHECK(s.view.camera.file_camera == 1, "r returns to the file camera");

    /* The light starts where the renderer's default puts it and l puts it back (as zero). */
    bvi_viewer_state_init(&s, &(bv_view_desc){0}, false);
    bvi_viewer_drag(&s, BVI_DRAG_LIGHT, 20.0f, -10.0f, 480);
    const float *d = s.view.light_direction;
    CHECK(d[0] != 0.0f || d[1] != 0.0f || d[2] != 0.0f, "the light moved");
    float azimuth = atan2f(d[0], d[2]) * 57.29578f, elevation = asinf(d[1]) * 57.29578f;
    float default_azimuth = atan2f(-0.45f, 0.70f) * 57.29578f;
    float default_elevation = asinf(0.55f / sqrtf(0.45f * 0.45f + 0.55f * 0.55f + 0.70f * 0.70f)) * 57.29578f;
    CHECK(fabsf(azimuth - (default_azimuth + 10.0f)) < 1e-3f && fabsf(elevation - (default_elevation + 5.0f)) < 1e-3f,
          "light at azimuth %g elevation %g, expected %g %g", (double)azimuth, (double)elevation,
          (double)(default_azimuth + 10.0f), (double)(default_elevation + 5.0f));
    bvi_viewer_key(&s, 'l');
    CHECK(d[0] == 0.0f && d[1] == 0.0f && d[2] == 0.0f, "l restores the default light");
}

/* Playback (viewer_playback.c) through the viewer's keys: play, the clock, the wrap, steps,
 * scrubs, the animation cycle and the speed, each checked against the time it must reach. */
static void test_playback(void)
{
    bvi_viewer_state s;
    bvi_viewer_state_init(&s, &(bv_view_desc){0}, false);
    CHECK(bvi_viewer_key(&s, ' ') == 0, "space does something in a scene without animations");
    bvi_playback_set_scene(&s.playback, 2, 0.0f, 2.0f);
    CHECK(!s.playback.posed && s.playback.time == 0.0f, "a new scene is posed before any key");
    CHECK(bvi_viewer_key(&s, ' ') == (BVI_INPUT_POSE | BVI_INPUT_REDRAW) && s.playback.playing, "space plays");
    CHECK(bvi_playback_advance(&s.playback, 0.5) && near(s.playback.time, 0.5f), "0.5 s played to %g", s.playback.time);
    bvi_viewer_key(&s, '+');
    bvi_playback_advance(&s.playback, 1.0); /* twice the speed: 0.5 + 2 = 2.5, wrapped to 0.5 */
    CHECK(near(s.playback.time, 0.5f), "x2 for 1 s from 0.5 in a 2 s loop gave %g", s.playback.time);
    bvi_viewer_key(&s, '-');
    CHECK(s.playback.speed == 1.0f, "- halves the speed back to 1, not %g", s.playback.speed);
    bvi_viewer_key(&s, '.');
    CHECK(!s.playback.playing && near(s.playback.time, 0.5f + BVI_PLAYBACK_STEP_S), ". pauses and steps to %g",
          s.playback.time);
    CHECK(!bvi_playback_advance(&s.playback, 1.0), "paused, the clock moved the time");
    bvi_viewer_key(&s, ',');
    bvi_viewer_key(&s, ',');
    CHECK(near(s.playback.time, 0.5f - BVI_PLAYBACK_STEP_S), ", steps back to %g", s.playback.time);
    bvi_viewer_key(&s, ']');
    CHECK(near(s.playback.time, 0.7f - BVI_PLAYBACK_STEP_S), "] scrubs a tenth of 2 s to %g", s.playback.time);
    for (int i = 0; i < 20; i++) {
        bvi_viewer_key(&s, ']');
    }
    CHECK(s.playback.time == 2.0f, "scrubbing stops at the end, not %g", s.playback.time);
    bvi_viewer_key(&s, '0');
    CHECK(s.playback.time == 0.0f, "0 goes back to the start");
    int cycle[4];
    for (int i = 0; i < 4; i++) {
        bvi_viewer_key(&s, 'a');
        cycle[i] = s.playback.animation;
    }
    CHECK(cycle[0] == 0 && cycle[1] == 1 && cycle[2] == -1 && cycle[3] == 0, "a cycles all, 0, 1: %d %d %d %d",
          cycle[0], cycle[1], cycle[2], cycle[3]);
    bvi_viewer_key(&s, 'A');
    CHECK(s.playback.animation == -1, "A goes back to all, not %d", s.playback.animation);
    for (int i = 0; i < 10; i++) {
        bvi_viewer_key(&s, '+');
    }
    CHECK(s.playback.speed == BVI_PLAYBACK_MAX_SPEED, "the speed stops at its limit, not %g", s.playback.speed);
    bv_pose_desc pose;
    char name[16];
    bvi_viewer_key(&s, 'a');
    bvi_playback_pose(&s.playback, &pose, name);
    CHECK(pose.time == s.playback.time && strcmp(pose.animation, "0") == 0, "the pose is animation %s at %g",
          pose.animation, pose.time);
    char title[256];
    bvi_viewer_describe(&s, title, sizeof title);
    CHECK(strstr(title, "anim 0 0.00/2.00 s x16") != NULL, "the title shows the animation and time: %s", title);
    bvi_playback_set_scene(&s.playback, 0, 0.0f, 0.0f);
    bvi_viewer_describe(&s, title, sizeof title);
    CHECK(strstr(title, "anim") == NULL, "a scene without animations shows none: %s", title);
}

static int test_state(void)
{
    test_formats_and_toggles();
    test_tangent_cycle();
    test_camera_and_light();
    test_playback();
    return check_exit_code();
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    CHECK(f != NULL, "cannot write %s", path);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int test_script(const char *work)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/good.txt", work);
    write_text(path, "# a comment\n"
                     "key g\n"
                     "  key ?\n"
                     "key escape\n"
                     "drag ctrl+shift+left 1 2 3.5 4\n"
                     "\n"
                     "scroll -2\n"
                     "shot out dir/a b.png\n"
                     "drop /tmp/x.glb\n"
                     "sleep 250\n"
                     "quit\n");
    bvi_script script;
    bv_result result = bvi_script_read(path, &script);
    CHECK(result == BV_SUCCESS, "good script: %s", bv_last_error());
    if (result == BV_SUCCESS) {
        CHECK(script.count == 9, "9 steps, not %u", script.count);
        const bvi_script_step *s = script.steps;
        CHECK(s[0].op == BVI_SCRIPT_KEY && s[0].key == 'g' && s[0].line == 2, "key g at line 2");
        CHECK(s[1].key == '?' && s[2].key == BVI_KEY_ESCAPE, "key ? and escape");
        CHECK(s[3].op == BVI_SCRIPT_DRAG && s[3].button == BVI_BUTTON_LEFT &&
                  s[3].mods == (BVI_MOD_CONTROL | BVI_MOD_SHIFT) && s[3].from[0] == 1.0f &&
                  s[3].to[0] == 3.5f && s[3].to[1] == 4.0f,
              "drag with two modifiers");
        CHECK(s[4].op == BVI_SCRIPT_SCROLL && s[4].amount == -2.0f, "scroll -2");
        CHECK(s[5].op == BVI_SCRIPT_SHOT && strcmp(s[5].path, "out dir/a b.png") == 0, "a path with spaces");
        CHECK(s[6].op == BVI_SCRIPT_DROP && s[7].op == BVI_SCRIPT_SLEEP && s[7].amount == 250.0f &&
                  s[8].op == BVI_SCRIPT_QUIT,
              "drop, sleep, quit");
        bvi_script_free(&script);
    }
    static const struct {
        const char *text, *message;
    } bad[] = {
        {"key\n", "bad.txt:1: key: expected"},
        {"key gg\n", "bad.txt:1: key"},
        {"\nkey g\ndrag left 1 2 3\n", "bad.txt:3: drag"},
        {"drag thumb 1 2 3 4\n", "bad.txt:1: drag"},
        {"scroll lots\n", "bad.txt:1: scroll"},
        {"sleep -1\n", "bad.txt:1: sleep"},
        {"shot\n", "bad.txt:1: expected a path"},
        {"quit now\n", "bad.txt:1: quit takes nothing"},
        {"dance\n", "bad.txt:1: unknown step"},
    };
    snprintf(path, sizeof path, "%s/bad.txt", work);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        write_text(path, bad[i].text);
        result = bvi_script_read(path, &script);
        CHECK(result == BV_ERROR_INVALID_FILE && strstr(bv_last_error(), bad[i].message),
              "'%s': %d, '%s' lacks '%s'", bad[i].text, result, bv_last_error(), bad[i].message);
    }
    snprintf(path, sizeof path, "%s/none.txt", work);
    result = bvi_script_read(path, &script);
    CHECK(result == BV_ERROR_INVALID_FILE && strstr(bv_last_error(), "none.txt: cannot read the script"),
          "missing script: %s", bv_last_error());
    return check_exit_code();
}

static int test_watch(const char *work)
{
    char gltf[4096], image[4096], fresh[4096];
    snprintf(gltf, sizeof gltf, "%s/watched.gltf", work);
    snprintf(image, sizeof image, "%s/tex one.png", work);
    snprintf(fresh, sizeof fresh, "%s/fresh.png", work);
    write_text(gltf, "{\"asset\": {\"version\": \"2.0\"}, \"images\": [{\"uri\": \"tex%20one.png\"}, "
                     "{\"uri\": \"data:image/png;base64,AAAA\"}], \"buffers\": [{\"uri\": \"b+c.bin\", \"byteLength\": 4}]}");
    write_text(image, "one");
    bvi_watch watch;
    bv_result result = bvi_watch_start(&watch, gltf);
    CHECK(result == BV_SUCCESS, "watch: %s", bv_last_error());
    if (result != BV_SUCCESS) {
        return check_exit_code();
    }
    CHECK(watch.files.count == 3, "the file, one image and one buffer (data: URIs aside): %u", watch.files.count);
    if (watch.files.count == 3) {
        CHECK(strstr(watch.files.paths[1], "/b c.bin") != NULL, "buffer URI decoded as tinygltf does: %s",
              watch.files.paths[1]);
        CHECK(strstr(watch.files.paths[2], "/tex one.png") != NULL, "image URI percent-decoded: %s",
              watch.files.paths[2]);
    }
    CHECK(!bvi_watch_changed(&watch), "nothing changed yet");
    /* In place: the size changes (a rewrite within the clock's resolution would keep the time). */
    write_text(image, "two!");
    CHECK(bvi_watch_changed(&watch), "a texture rewritten in place");
    bvi_watch_restamp(&watch);
    CHECK(!bvi_watch_changed(&watch), "restamped");
    /* Renamed into place, same size: the inode changes. */
    write_text(fresh, "two!");
    CHECK(rename(fresh, image) == 0, "rename");
    CHECK(bvi_watch_changed(&watch), "a texture renamed into place");
    bvi_watch_restamp(&watch);
    /* The missing buffer appears. */
    char buffer[4096];
    snprintf(buffer, sizeof buffer, "%s/b c.bin", work);
    write_text(buffer, "abcd");
    CHECK(bvi_watch_changed(&watch), "a missing file that appears");
    bvi_watch_restamp(&watch);
    unlink(image);
    CHECK(bvi_watch_changed(&watch), "a texture deleted");
    bvi_watch_free(&watch);
    /* A broken file is still watched, alone. */
    write_text(gltf, "{\"asset\": ");
    result = bvi_watch_start(&watch, gltf);
    CHECK(result == BV_SUCCESS && watch.files.count == 1, "broken JSON: the file alone (%u)", watch.files.count);
    bvi_watch_free(&watch);
    return check_exit_code();
}

static int test_asset_files(const char *assets)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/Box With Spaces/glTF/Box With Spaces.gltf", assets);
    struct stat info;
    if (stat(path, &info) != 0) {
        printf("the shared assets (%s) are missing: skipped\n", assets);
        return getenv("CI") && strcmp(getenv("CI"), "true") == 0 ? 1 : SKIP_CODE;
    }
    bvi_file_list list;
    bv_result result = bvi_asset_files_list(path, &list);
    CHECK(result == BV_SUCCESS && list.count == 5, "Box With Spaces: the .gltf, 3 images, 1 buffer: %u", list.count);
    for (uint32_t i = 0; i < list.count; i++) {
        CHECK(stat(list.paths[i], &info) == 0, "listed file %s exists", list.paths[i]);
    }
    bvi_file_list_free(&list);
    /* A GLB's JSON chunk: everything embedded, the file alone. */
    snprintf(path, sizeof path, "%s/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", assets);
    result = bvi_asset_files_list(path, &list);
    CHECK(result == BV_SUCCESS && list.count == 1, "DamagedHelmet.glb: the file alone: %u", list.count);
    bvi_file_list_free(&list);
    snprintf(path, sizeof path, "%s/DamagedHelmet/glTF/DamagedHelmet.gltf", assets);
    result = bvi_asset_files_list(path, &list);
    CHECK(result == BV_SUCCESS && list.count == 7, "DamagedHelmet.gltf: the file, 5 images, 1 buffer: %u", list.count);
    bvi_file_list_free(&list);
    return check_exit_code();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s state|script|watch|asset_files WORK_DIR [ASSETS_DIR]\n", argv[0]);
        return 2;
    }
    const char *work = argv[2];
    mkdir(work, 0777);
    if (strcmp(argv[1], "state") == 0) {
        return test_state();
    }
    if (strcmp(argv[1], "script") == 0) {
        return test_script(work);
    }
    if (strcmp(argv[1], "watch") == 0) {
        return test_watch(work);
    }
    if (strcmp(argv[1], "asset_files") == 0 && argc > 3) {
        return test_asset_files(argv[3]);
    }
    fprintf(stderr, "unknown case %s\n", argv[1]);
    return 2;
}
