/* The interactive viewer: a window's events (or a script's steps) change the view state, and a
 * frame is drawn only when something changed; between events the loop sleeps in GLFW, waking
 * every poll interval to stat the scene's files. */
#include "util/clock.h"
#include "util/error.h"
#include "viewer_script.h"
#include "viewer_state.h"
#include "viewer_watch.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

_Static_assert(BVI_MOD_SHIFT == GLFW_MOD_SHIFT && BVI_MOD_CONTROL == GLFW_MOD_CONTROL &&
                   BVI_MOD_ALT == GLFW_MOD_ALT,
               "script modifiers are GLFW's");
_Static_assert(BVI_BUTTON_LEFT == GLFW_MOUSE_BUTTON_LEFT && BVI_BUTTON_RIGHT == GLFW_MOUSE_BUTTON_RIGHT &&
                   BVI_BUTTON_MIDDLE == GLFW_MOUSE_BUTTON_MIDDLE,
               "script buttons are GLFW's");

#define DEFAULT_POLL_MS 250
#define SCRIPT_DRAG_STEPS 8 /* cursor moves per scripted drag, as a real drag sends several */

typedef struct viewer {
    const bv_viewer_desc *desc;
    bv_window *window;
    GLFWwindow *glfw;
    bv_target *target;
    int target_size[2];
    bv_scene *scene;
    char *path;       /* the scene's file; NULL: the built-in sample */
    bvi_watch watch;  /* its files (none for the sample) */
    bvi_viewer_state state;
    bvi_script script;
    uint32_t next_step;
    double sleep_until;
    bool dirty, quit;
    char *dropped;    /* a file dropped on the window, opened by the loop */
    bvi_drag drag;
    double cursor[2];
    double render_ms, frame_ms;
    double played_at; /* when the playback last moved on (seconds, now_s) */
    char error[400];  /* the last failed load's message, in the title until a load succeeds */
    int next_screenshot;
    bv_result fatal;  /* a failure that ends the loop */
    bv_viewer_report report;
} viewer;

static double now_s(void)
{
    return bvi_now_ms() * 1e-3;
}

static void viewer_log(const viewer *v, bv_log_level level, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void viewer_log(const viewer *v, bv_log_level level, const char *format, ...)
{
    char message[4096];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    if (v->desc->log) {
        v->desc->log(level, message, v->desc->log_user_data);
    } else if (level == BV_LOG_INFO) {
        printf("%s\n", message);
        fflush(stdout);
    } else {
        fprintf(stderr, "bumpview: %s\n", message);
    }
}

static const char *asset_name(const viewer *v)
{
    if (!v->path) {
        return "built-in sample";
    }
    const char *slash = strrchr(v->path, '/');
    return slash ? slash + 1 : v->path;
}

static void update_title(viewer *v)
{
    char view[256], title[1024];
    bvi_viewer_describe(&v->state, view, sizeof view);
    int n = snprintf(title, sizeof title, "bumpview: %s | %s | %.1f ms", asset_name(v), view, v->frame_ms);
    if (v->error[0] && n >= 0 && (size_t)n < sizeof title) {
        snprintf(title + n, sizeof title - (size_t)n, " | ERROR: %s", v->error);
    }
    glfwSetWindowTitle(v->glfw, title);
}

/* The target follows the window's framebuffer; the framing distance follows its aspect. */
static bv_result fit_target(viewer *v, int width, int height)
{
    if (v->target) {
        bv_target_destroy(v->target);
        v->target = NULL;
    }
    bv_target_desc desc = {.width = width, .height = height, .samples = v->desc->samples};
    bv_result result = bv_target_create(bv_window_get_context(v->window), &desc, &v->target);
    if (result == BV_SUCCESS) {
        v->target_size[0] = width, v->target_size[1] = height;
        v->state.framed_distance = bv_camera_framing_distance(v->scene, &v->state.initial.camera,
                                                              (float)width / (float)height);
    }
    return result;
}

/* Renders the view and shows it; with `out_shown`, also reads back what the window got. */
static bv_result draw(viewer *v, bv_image *out_shown)
{
    int width = 0, height = 0;
    bv_window_get_framebuffer_size(v->window, &width, &height);
    if (width < 1 || height < 1) {
        v->dirty = false; /* minimised: drawn again when restored */
        return out_shown ? bvi_fail(BV_ERROR_GL, "the window is minimised: nothing to read back")
                         : BV_SUCCESS;
    }
    bv_result result = BV_SUCCESS;
    if (!v->target || v->target_size[0] != width || v->target_size[1] != height) {
        result = fit_target(v, width, height);
    }
    double started = now_s();
    if (result == BV_SUCCESS) {
        result = bv_render(v->target, v->scene, &v->state.view);
    }
    double rendered = now_s();
    if (result == BV_SUCCESS) {
        result = bv_window_present(v->window, v->target, out_shown);
    }
    if (result != BV_SUCCESS) {
        return result;
    }
    double presented = now_s();
    v->render_ms = (rendered - started) * 1e3;
    v->frame_ms = (presented - started) * 1e3;
    v->report.frames++;
    v->report.last_frame_ms = v->frame_ms;
    v->dirty = false;
    update_title(v);
    if (v->desc->print_frame_times) {
        viewer_log(v, BV_LOG_INFO, "frame %u: render %.2f ms, present %.2f ms (%dx%d)", v->report.frames,
                   v->render_ms, v->frame_ms - v->render_ms, width, height);
    }
    return BV_SUCCESS;
}

/* The scene at the playback's time, once a key or play has moved it (until then as authored). */
static void pose_scene(viewer *v)
{
    if (!v->scene || !v->state.playback.posed) {
        return;
    }
    char name[16];
    bv_pose_desc pose;
    bvi_playback_pose(&v->state.playback, &pose, name);
    if (bv_scene_pose(v->scene, &pose) != BV_SUCCESS) {
        viewer_log(v, BV_LOG_WARNING, "error: %s", bv_last_error());
    }
}

/* The playback told what the scene has, and the scene posed at its time. */
static void playback_scene(viewer *v)
{
    bv_scene_info info;
    bv_scene_get_info(v->scene, &info);
    bvi_playback_set_scene(&v->state.playback, info.animation_count, info.animation_start, info.animation_end);
    pose_scene(v);
}

static bv_result load_scene(const viewer *v, const char *path, bv_scene **out)
{
    bv_scene_desc desc = v->desc->scene;
    desc.path = path;
    desc.generate_tangents = v->state.generate_tangents;
    return bv_scene_create(&desc, out);
}

/* Loads `path` in place of the scene, drawn once before the old one goes; on any failure the old
 * scene stays, the error goes to the log and the title, and the next change of the files retries.
 * `keep_camera`: a reload; else a new asset, framed afresh. */
static bv_result open_scene(viewer *v, const char *path, bool keep_camera)
{
    double started = now_s();
    bool same_file = path && v->path ? strcmp(path, v->path) == 0 : path == v->path; /* or both the sample */
    if (same_file) {
        /* What is about to be read: should the load fail, a change made meanwhile (the rest of
         * a file being written) still shows at the next poll. */
        bvi_watch_restamp(&v->watch);
    }
    bvi_watch watch = {0};
    char *path_copy = path ? strdup(path) : NULL;
    bv_result result = (path && !path_copy) ? bvi_fail(BV_ERROR_OUT_OF_MEMORY, "out of memory") : BV_SUCCESS;
    if (result == BV_SUCCESS && path) {
        result = bvi_watch_start(&watch, path); /* stamped before reading: a change meanwhile shows */
    }
    bv_scene *scene = NULL;
    if (result == BV_SUCCESS) {
        result = load_scene(v, path, &scene);
    }
    if (result == BV_SUCCESS) {
        bv_scene *old = v->scene;
        bvi_viewer_state before = v->state;
        v->scene = scene;
        playback_scene(v); /* a reload keeps the time */
        if (!keep_camera) {
            int width = 0, height = 0;
            bv_window_get_framebuffer_size(v->window, &width, &height);
            float aspect = height > 0 ? (float)width / (float)height : 1.0f;
            bvi_viewer_reset_camera(&v->state, bv_camera_framing_distance(scene, &v->state.initial.camera, aspect));
        }
        result = draw(v, NULL);
        if (result == BV_SUCCESS) {
            bv_scene_destroy(old);
        } else {
            v->scene = old;
            v->state = before;
            bv_scene_destroy(scene);
        }
    }
    if (result != BV_SUCCESS) {
        snprintf(v->error, sizeof v->error, "%s", bv_last_error());
        viewer_log(v, BV_LOG_WARNING, "error: %s; keeping the last good scene (%s)", v->error, asset_name(v));
        v->report.failed_reloads++;
        bvi_watch_free(&watch);
        free(path_copy);
        v->dirty = true;
        update_title(v);
        return result;
    }
    bvi_watch_free(&v->watch);
    v->watch = watch;
    free(v->path);
    v->path = path_copy;
    v->error[0] = '\0';
    v->report.reloads++;
    update_title(v);
    /* `path` may have been the old v->path, freed above. */
    viewer_log(v, BV_LOG_INFO, "%s %s (%.0f ms)", same_file ? "reloaded" : "opened",
               v->path ? v->path : "the built-in sample", (now_s() - started) * 1e3);
    return BV_SUCCESS;
}

/* The first free DIR/bumpview-NNN.png. */
static void next_screenshot_path(viewer *v, char *out, size_t size)
{
    const char *dir = v->desc->screenshot_dir ? v->desc->screenshot_dir : ".";
    do {
        snprintf(out, size, "%s/bumpview-%03d.png", dir, v->next_screenshot++);
    } while (access(out, F_OK) == 0);
}

/* What the window shows (drawn again, read back from it) to `path`, or to the next free name. */
static bv_result save_screenshot(viewer *v, const char *path)
{
    char name[PATH_MAX];
    if (!path) {
        next_screenshot_path(v, name, sizeof name);
        path = name;
    }
    bv_image shown = {0};
    bv_result result = draw(v, &shown);
    if (result == BV_SUCCESS) {
        result = bv_image_write(&shown, path);
    }
    bv_image_free(&shown);
    if (result == BV_SUCCESS) {
        v->report.screenshots++;
        viewer_log(v, BV_LOG_INFO, "saved %s", path);
    } else {
        viewer_log(v, BV_LOG_WARNING, "error: screenshot: %s", bv_last_error());
    }
    return result;
}

static void apply(viewer *v, unsigned effect)
{
    if (effect & BVI_INPUT_POSE) {
        pose_scene(v);
    }
    if (effect & BVI_INPUT_REDRAW) {
        v->dirty = true;
    }
    if (effect & BVI_INPUT_RELOAD) {
        if (open_scene(v, v->path, true) != BV_SUCCESS) {
            v->state.generate_tangents = !v->state.generate_tangents; /* the scene did not change */
        }
    }
    if (effect & BVI_INPUT_SCREENSHOT) {
        save_screenshot(v, NULL);
    }
    if (effect & BVI_INPUT_HELP) {
        const char *help = bv_viewer_help_text();
        viewer_log(v, BV_LOG_INFO, "%.*s", (int)strlen(help) - 1, help); /* the log adds the newline */
    }
    if (effect & BVI_INPUT_QUIT) {
        v->quit = true;
    }
}

static void on_key(viewer *v, int key)
{
    if (key == BVI_KEY_ESCAPE) {
        v->quit = true;
    } else if (key == BVI_KEY_F1) {
        apply(v, BVI_INPUT_HELP);
    } else if (key > 0) {
        apply(v, bvi_viewer_key(&v->state, (uint32_t)key));
    }
}

static bvi_drag drag_for(int button, int mods)
{
    if (button == BVI_BUTTON_LEFT) {
        if (mods & (BVI_MOD_CONTROL | BVI_MOD_ALT)) {
            return BVI_DRAG_LIGHT;
        }
        return (mods & BVI_MOD_SHIFT) ? BVI_DRAG_PAN : BVI_DRAG_ORBIT;
    }
    return (button == BVI_BUTTON_RIGHT || button == BVI_BUTTON_MIDDLE) ? BVI_DRAG_PAN : BVI_DRAG_NONE;
}

static void on_button(viewer *v, int button, bool pressed, int mods, double x, double y)
{
    if (pressed && v->drag == BVI_DRAG_NONE) {
        v->drag = drag_for(button, mods);
        v->cursor[0] = x, v->cursor[1] = y;
    } else if (!pressed) {
        v->drag = BVI_DRAG_NONE;
    }
}

static void on_cursor(viewer *v, double x, double y)
{
    if (v->drag != BVI_DRAG_NONE) {
        int width = 0, height = 0;
        glfwGetWindowSize(v->glfw, &width, &height);
        apply(v, bvi_viewer_drag(&v->state, v->drag, (float)(x - v->cursor[0]),
                                 (float)(y - v->cursor[1]), height));
    }
    v->cursor[0] = x, v->cursor[1] = y;
}

/* ---- GLFW's callbacks ----------------------------------------------------------------------- */

static viewer *viewer_of(GLFWwindow *window)
{
    return glfwGetWindowUserPointer(window);
}

static void key_callback(GLFWwindow *window, int key, int scancode, int action, int mods)
{
    (void)scancode, (void)mods;
    if (action == GLFW_PRESS && key == GLFW_KEY_ESCAPE) {
        on_key(viewer_of(window), BVI_KEY_ESCAPE);
    } else if (action == GLFW_PRESS && key == GLFW_KEY_F1) {
        on_key(viewer_of(window), BVI_KEY_F1);
    }
}

/* Characters, not keys: shift+n is 'N' and '?' is '?' whatever the keyboard layout. */
static void char_callback(GLFWwindow *window, unsigned int codepoint)
{
    if (codepoint < 128) {
        on_key(viewer_of(window), (int)codepoint);
    }
}

/* Where the last motion event put the cursor, not glfwGetCursorPos: on X11 that asks the server
 * where the pointer is now, which may be past moves still queued behind this press. */
static void button_callback(GLFWwindow *window, int button, int action, int mods)
{
    viewer *v = viewer_of(window);
    on_button(v, button, action == GLFW_PRESS, mods, v->cursor[0], v->cursor[1]);
}

static void cursor_callback(GLFWwindow *window, double x, double y)
{
    on_cursor(viewer_of(window), x, y);
}

static void scroll_callback(GLFWwindow *window, double dx, double dy)
{
    (void)dx;
    viewer *v = viewer_of(window);
    apply(v, bvi_viewer_scroll(&v->state, (float)dy));
}

static void drop_callback(GLFWwindow *window, int count, const char **paths)
{
    viewer *v = viewer_of(window);
    if (count > 0 && !v->dropped) {
        v->dropped = strdup(paths[0]);
    }
}

static void refresh_callback(GLFWwindow *window)
{
    viewer_of(window)->dirty = true;
}

static void resize_callback(GLFWwindow *window, int width, int height)
{
    (void)width, (void)height;
    viewer_of(window)->dirty = true;
}

static void listen_to_window(viewer *v)
{
    glfwSetWindowUserPointer(v->glfw, v);
    glfwSetKeyCallback(v->glfw, key_callback);
    glfwSetCharCallback(v->glfw, char_callback);
    glfwSetMouseButtonCallback(v->glfw, button_callback);
    glfwSetCursorPosCallback(v->glfw, cursor_callback);
    glfwSetScrollCallback(v->glfw, scroll_callback);
    glfwSetDropCallback(v->glfw, drop_callback);
    glfwSetWindowRefreshCallback(v->glfw, refresh_callback);
    glfwSetFramebufferSizeCallback(v->glfw, resize_callback);
    glfwGetCursorPos(v->glfw, &v->cursor[0], &v->cursor[1]);
}

/* ---- the script ------------------------------------------------------------------------------ */

static void run_step(viewer *v, const bvi_script_step *step)
{
    switch (step->op) {
    case BVI_SCRIPT_KEY: on_key(v, step->key); break;
    case BVI_SCRIPT_DRAG:
        on_cursor(v, step->from[0], step->from[1]);
        on_button(v, step->button, true, step->mods, step->from[0], step->from[1]);
        for (int i = 1; i <= SCRIPT_DRAG_STEPS; i++) {
            double t = (double)i / SCRIPT_DRAG_STEPS;
            on_cursor(v, step->from[0] + t * (step->to[0] - step->from[0]),
                      step->from[1] + t * (step->to[1] - step->from[1]));
        }
        on_button(v, step->button, false, step->mods, step->to[0], step->to[1]);
        break;
    case BVI_SCRIPT_SCROLL: apply(v, bvi_viewer_scroll(&v->state, step->amount)); break;
    case BVI_SCRIPT_DROP: open_scene(v, step->path, false); break;
    case BVI_SCRIPT_SHOT:
        if (save_screenshot(v, step->path) != BV_SUCCESS) {
            v->fatal = bvi_fail(BV_ERROR_IO, "%s:%d: shot %s: %s", v->desc->script_path, step->line,
                                step->path, bv_last_error());
        }
        break;
    case BVI_SCRIPT_SLEEP: v->sleep_until = now_s() + step->amount * 1e-3; break;
    case BVI_SCRIPT_QUIT: v->quit = true; break;
    }
}

/* ---- the loop --------------------------------------------------------------------------------- */

static void check_files(viewer *v)
{
    if (v->path && bvi_watch_changed(&v->watch)) {
        open_scene(v, v->path, true);
    }
}

static void run_loop(viewer *v)
{
    double poll_s = (v->desc->poll_ms > 0 ? v->desc->poll_ms : DEFAULT_POLL_MS) * 1e-3;
    double last_poll = now_s();
    v->dirty = true;
    while (!v->quit && v->fatal == BV_SUCCESS && !glfwWindowShouldClose(v->glfw)) {
        bool scripted = v->next_step < v->script.count;
        double now = now_s();
        if (scripted && now >= v->sleep_until) {
            glfwPollEvents();
            run_step(v, &v->script.steps[v->next_step++]);
            v->quit |= v->next_step == v->script.count; /* the script's end closes the window */
        } else {
            double wait = poll_s - (now - last_poll);
            if (scripted && v->sleep_until - now < wait) {
                wait = v->sleep_until - now;
            }
            if (v->dirty || wait <= 0.0) {
                glfwPollEvents();
            } else {
                glfwWaitEventsTimeout(wait); /* asleep until an event or the next poll */
            }
        }
        if (v->dropped) {
            char *path = v->dropped;
            v->dropped = NULL;
            open_scene(v, path, false);
            free(path);
        }
        if (now_s() - last_poll >= poll_s) {
            last_poll = now_s();
            check_files(v);
        }
        double clock = now_s();
        if (bvi_playback_advance(&v->state.playback, clock - v->played_at)) {
            pose_scene(v);
            v->dirty = true; /* so the loop polls instead of waiting: the next frame is due */
        }
        v->played_at = clock;
        if (v->dirty && v->fatal == BV_SUCCESS) {
            v->fatal = draw(v, NULL);
        }
    }
}

static bv_result check_desc(const bv_viewer_desc *desc)
{
    if (!desc) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_viewer_run: NULL argument");
    }
    if (desc->poll_ms < 0 || desc->samples < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_viewer_run: poll_ms %d, samples %d: must be >= 0",
                        desc->poll_ms, desc->samples);
    }
    return BV_SUCCESS;
}

static void release(viewer *v)
{
    bv_target_destroy(v->target);
    bv_scene_destroy(v->scene); /* the scene's GPU objects live in the window's context */
    bv_window_destroy(v->window);
    bvi_watch_free(&v->watch);
    bvi_script_free(&v->script);
    free(v->path);
    free(v->dropped);
}

bv_result bv_viewer_run(const bv_viewer_desc *desc, bv_viewer_report *out_report)
{
    if (out_report) {
        *out_report = (bv_viewer_report){0};
    }
    bv_result result = check_desc(desc);
    if (result != BV_SUCCESS) {
        return result;
    }
    viewer v = {.desc = desc, .next_screenshot = 1};
    bvi_viewer_state_init(&v.state, &desc->view, desc->scene.generate_tangents);
    /* The script and the scene first: bad input fails before a window opens. */
    if (desc->script_path) {
        result = bvi_script_read(desc->script_path, &v.script);
    }
    const char *path = desc->scene.path;
    if (result == BV_SUCCESS && path) {
        v.path = strdup(path);
        result = v.path ? bvi_watch_start(&v.watch, path) : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "out of memory");
    }
    if (result == BV_SUCCESS) {
        result = load_scene(&v, path, &v.scene);
        if (result == BV_SUCCESS) {
            playback_scene(&v);
        }
    }
    if (result == BV_SUCCESS) {
        bv_window_desc window = desc->window;
        window.title = window.title ? window.title : "bumpview";
        result = bv_window_create(&window, &v.window);
    }
    if (result == BV_SUCCESS) {
        v.glfw = bv_window_get_glfw_window(v.window);
        listen_to_window(&v);
        int width = 0, height = 0;
        bv_window_get_framebuffer_size(v.window, &width, &height);
        float aspect = height > 0 ? (float)width / (float)height : 1.0f;
        bvi_viewer_reset_camera(&v.state, bv_camera_framing_distance(v.scene, &v.state.initial.camera, aspect));
        update_title(&v);
        run_loop(&v);
        result = v.fatal;
    }
    if (out_report) {
        *out_report = v.report;
    }
    release(&v);
    return result;
}
