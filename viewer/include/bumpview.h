/*
 * bumpview: the thin C API.
 *
 * Shape (after sokol_gfx and cgltf):
 *  - opaque handles made by bv_*_create and freed by bv_*_destroy;
 *  - descriptor structs that the caller zero-initialises; zero always means the default, so
 *    `bv_context_create(&(bv_context_desc){0}, &ctx)` is a complete call;
 *  - every call that can fail returns a bv_result, and bv_last_error() then gives a message that
 *    names the file and the problem (thread-local, valid until the next failing call);
 *  - plain structs owned by the library are freed by one call (bv_image_free).
 *
 * A context owns an OpenGL context (headless through EGL, or a window's: bv_window). Scenes are CPU data until their first
 * render, which uploads them to that context. Destroy targets and scenes before their context.
 */
#ifndef BUMPVIEW_H
#define BUMPVIEW_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BV_VERSION_STRING "0.1.0"

typedef enum bv_result {
    BV_SUCCESS = 0,
    BV_ERROR_INVALID_ARGUMENT,  /* a descriptor field or argument is out of range */
    BV_ERROR_INVALID_FILE,      /* an input file is missing, unreadable or malformed */
    BV_ERROR_UNSUPPORTED,       /* valid input that this build cannot handle */
    BV_ERROR_IO,                /* an output file could not be written */
    BV_ERROR_NO_DISPLAY,        /* no EGL display or OpenGL context could be had */
    BV_ERROR_GL,                /* an OpenGL call failed */
    BV_ERROR_OUT_OF_MEMORY,
} bv_result;

/* A short constant name for a result, e.g. "invalid file". */
const char *bv_result_string(bv_result result);

/* The message of the last call on this thread that failed; "" if none has. */
const char *bv_last_error(void);

/* ---- logging ------------------------------------------------------------------------------ */

typedef enum bv_log_level {
    BV_LOG_WARNING = 0,
    BV_LOG_INFO,
} bv_log_level;

/* Warnings go to stderr unless a log callback is given; info messages only to the callback. */
typedef void (*bv_log_fn)(bv_log_level level, const char *message, void *user_data);

/* ---- context -------------------------------------------------------------------------------- */

typedef enum bv_platform {
    BV_PLATFORM_AUTO = 0,    /* the BV_EGL_PLATFORM variable if set, else device when a hardware
                                device is present, else surfaceless */
    BV_PLATFORM_DEVICE,      /* EGL_EXT_platform_device (NVIDIA and other hardware) */
    BV_PLATFORM_SURFACELESS, /* EGL_MESA_platform_surfaceless (llvmpipe without a GPU) */
} bv_platform;

typedef struct bv_context_desc {
    bv_platform platform;
    bv_log_fn log;   /* NULL: warnings to stderr */
    void *log_user_data;
} bv_context_desc;

typedef struct bv_context bv_context;

typedef struct bv_context_info {
    const char *platform;    /* "device", "surfaceless" or "window" */
    const char *egl_vendor;
    const char *gl_version;  /* GL_VERSION */
    const char *gl_renderer; /* GL_RENDERER */
    int gl_major, gl_minor;
    int max_samples;
} bv_context_info;

bv_result bv_context_create(const bv_context_desc *desc, bv_context **out_context);
void bv_context_destroy(bv_context *context);
/* Strings stay valid while the context lives. */
void bv_context_get_info(const bv_context *context, bv_context_info *out_info);

/* ---- scene ---------------------------------------------------------------------------------- */

typedef struct bv_scene bv_scene;

typedef struct bv_scene_desc {
    const char *path;          /* a .gltf or .glb file; NULL: the built-in sample */
    bool override_scene;       /* draw `scene` instead of the file's default scene */
    int scene;
    bool allow_outside_uris;   /* let URIs reach files outside the asset's own folder */
    bool generate_tangents;    /* MikkTSpace tangents even where the file supplies TANGENT */
    uint64_t max_buffer_bytes; /* per buffer, data: URI or image file; 0: 1 GiB */
    uint32_t max_image_side;   /* pixels; 0: 16384 */
    bv_log_fn log;             /* warnings while loading; NULL: to stderr */
    void *log_user_data;
} bv_scene_desc;

/* What loading converted and what it skipped because the drawn scene does not reach it. */
typedef struct bv_load_counts {
    uint32_t loaded, skipped;
    uint64_t loaded_bytes, skipped_bytes;
} bv_load_counts;

typedef struct bv_load_report {
    bv_load_counts nodes;      /* bytes: 0 */
    bv_load_counts primitives; /* bytes: the vertex and index data converted */
    bv_load_counts accessors;  /* bytes: as stored in the file */
    bv_load_counts images;     /* bytes: decoded pixels (loaded) or encoded file bytes (skipped) */
    bv_load_counts buffers;    /* bytes: read from the buffer's file or the GLB's BIN chunk
                                * (loaded), or never read (skipped); skipped: buffers of which
                                * nothing was needed.
                                * A buffer with much that the drawn scene does not need is read
                                * only in the needed ranges; a smaller one is read whole. */
    uint32_t warnings;
    double parse_ms;           /* checks, JSON and buffers (tinygltf) */
    double convert_ms;         /* to the plain C scene, Draco decoding included */
    double draco_ms;           /* Draco decoding alone (reached meshes only) */
    uint32_t draco_primitives; /* Draco primitives decoded */
    double image_decode_ms;    /* wall time of the (parallel) image decoding */
    int image_threads;
    double tangents_ms;        /* MikkTSpace generation, over all primitives that needed it */
    uint32_t tangent_primitives;    /* primitives whose tangents were generated */
    uint32_t tangent_fallback_corners; /* corners without a defined tangent (see README) */
} bv_load_report;

typedef struct bv_scene_info {
    uint32_t draw_count;      /* node/primitive pairs drawn */
    uint32_t primitive_count;
    uint32_t triangle_count;  /* over all draws */
    uint32_t material_count;
    uint32_t image_count;
    uint32_t camera_count;
    uint32_t light_count;
    float bounds_min[3], bounds_max[3]; /* world-space bounds of what is drawn */
    bv_load_report load;      /* all zero for the built-in sample */
} bv_scene_info;

/* Loads the file (or builds the sample) into CPU data; nothing touches OpenGL until the first
 * render. Only what the drawn scene reaches is converted and only the images its materials use
 * are decoded. */
bv_result bv_scene_create(const bv_scene_desc *desc, bv_scene **out_scene);
void bv_scene_destroy(bv_scene *scene);
void bv_scene_get_info(const bv_scene *scene, bv_scene_info *out_info);
typedef struct bv_export_desc {
    /* Write the TANGENTs we generated too (else only those the source supplied). */
    bool generated_tangents;
} bv_export_desc;

/* Writes the drawn scene as binary glTF through tinygltf: a mesh per primitive, a node per draw
 * with its world matrix, materials with their textures (images embedded as PNG). Animations,
 * skins, cameras and lights are not written. `desc` may be NULL for the defaults. */
bv_result bv_scene_write_glb(const bv_scene *scene, const char *path, const bv_export_desc *desc);

/* ---- offscreen render target ---------------------------------------------------------------- */

typedef struct bv_target bv_target;

typedef struct bv_target_desc {
    int width, height; /* 0: 640 x 480 */
    int samples;       /* MSAA samples; 0: 4, clamped to what the context supports; 1: none */
} bv_target_desc;

bv_result bv_target_create(bv_context *context, const bv_target_desc *desc, bv_target **out_target);
void bv_target_destroy(bv_target *target);

/* ---- rendering -------------------------------------------------------------------------------- */

/* How normal maps are stored on the GPU. Every format decodes 2c - 1, applies the glTF scale to
 * x and y and normalizes; the two-channel ones rebuild z = sqrt(max(0, 1 - x^2 - y^2)) first,
 * from the unscaled x and y. Mip chains are built on the CPU from renormalized averages. */
typedef enum bv_normal_format {
    BV_NORMAL_FORMAT_RGB8 = 0,   /* RGB8 as stored */
    BV_NORMAL_FORMAT_NONE,       /* normal mapping off: the interpolated normal */
    BV_NORMAL_FORMAT_RG8,        /* red and green only, z rebuilt */
    BV_NORMAL_FORMAT_BC5,        /* RGTC2 / BC5 blocks from bumpview's own encoder, z rebuilt */
    BV_NORMAL_FORMAT_BC5_DRIVER, /* RG8 data uploaded into RGTC2: the driver encodes, z rebuilt */
    BV_NORMAL_FORMAT_OCT8,       /* hemi-octahedral encoding in RG8 */
    BV_NORMAL_FORMAT_RGB16F,     /* half floats decoded from the source: the error baseline */
    BV_NORMAL_FORMAT_COUNT
} bv_normal_format;

/* The format's name as the command line spells it ("rgb8", "bc5-driver", ...); NULL if none. */
const char *bv_normal_format_name(bv_normal_format format);

typedef struct bv_camera {
    float yaw_deg;    /* orbit about +Y, 0: looking from +Z toward -Z (glTF's front) */
    float pitch_deg;  /* orbit elevation, positive looks down from above */
    float distance;   /* from the target; 0: framed on the drawn scene's bounds */
    float fov_deg;    /* vertical field of view; 0: 45 */
    bool orthographic; /* orbit with an orthographic projection, framed on the bounds */
    /* The file's camera number `file_camera - 1` (as placed in the drawn scene) instead of the
     * orbit: 0 orbits. */
    int file_camera;
    /* Where the orbit's centre is, from the centre of the drawn scene's bounds, in world units
     * (panning); all zero: the bounds' centre. */
    float center_offset[3];
} bv_camera;

/* The distance that bv_render uses for this orbit camera when its distance is 0: every corner of
 * the drawn scene's bounds inside the view, for a viewport of `aspect` = width / height. Ignores
 * `distance` and `file_camera`; 1 for an empty scene. */
float bv_camera_framing_distance(const bv_scene *scene, const bv_camera *camera, float aspect);

typedef enum bv_shading {
    BV_SHADING_PBR = 0, /* glTF metallic-roughness (spec Appendix B), punctual lights, tone mapped */
    BV_SHADING_PHONG,   /* the lecture's surface-space Blinn-Phong with the key light */
} bv_shading;

/* What the pixels show. Views other than lit write their values unencoded: (v + 1) / 2 for
 * unit vectors, the texel as the GPU samples it for normal-texel. */
typedef enum bv_debug_view {
    BV_VIEW_LIT = 0,
    BV_VIEW_NORMAL,         /* world-space shading normal */
    BV_VIEW_TANGENT,        /* world-space tangent of the frame */
    BV_VIEW_BITANGENT,
    BV_VIEW_UV0,            /* fract(TEXCOORD_0) in red and green */
    BV_VIEW_NORMAL_TEXEL,   /* the normal map's texel, as stored in the format in use */
    BV_VIEW_TANGENT_NORMAL, /* the map's decoded surface-space normal */
    BV_VIEW_ERROR,          /* angle between the format's normal and the float reference, heat map */
    BV_VIEW_COUNT
} bv_debug_view;

/* The view's name as the command line spells it ("tangent-normal", ...); NULL if none. */
const char *bv_debug_view_name(bv_debug_view view);

typedef struct bv_view_desc {
    bv_camera camera;
    /* Direction toward the key light, in world space; all zero: from the upper left front. */
    float light_direction[3];
    bv_normal_format normal_format;
    bv_shading shading;
    bv_debug_view view;
    float error_scale_deg; /* the error view's scale: black 0, white this many degrees; 0: 2 */
    float shininess; /* Blinn-Phong exponent; 0: 16 (the lecture's) */
    /* Build the tangent frame per pixel from screen-space derivatives of position and UV instead
     * of the vertex tangents (what viewers without MikkTSpace do), for comparison. */
    bool derivative_tangents;
    /* Toksvig's factor: where a minified normal map's normals spread (their mean is short), the
     * specular exponent drops (the roughness rises) to match, instead of aliasing into sparkles. */
    bool toksvig;
    /* Deliberate mistakes, to see what they do to an asset (and to prove tests catch them):
     * the normal map's green channel flipped (a map made for the other convention), and the
     * vertex tangents ignored (a constant tangent instead). */
    bool flip_green;
    bool ignore_tangents;
    bool custom_background;
    float background[3]; /* sRGB, 0 to 1, with custom_background; else a dark grey */
} bv_view_desc;

/* Uploads the scene on first use, draws it into the target (multisampled) and waits for the GPU. */
bv_result bv_render(bv_target *target, bv_scene *scene, const bv_view_desc *desc);
/* The GPU time of the last bv_render's draws (a GL_TIME_ELAPSED query: uploads and shader
 * compilation outside the draws are not in it), in milliseconds. On llvmpipe the query sees only
 * the binning (it rasterizes at the glFinish, even one inside the query: measured 4 ms against
 * 56 ms of wall time), so there the wall time of bv_render is the measure to use. */
bv_result bv_target_get_frame_time(const bv_target *target, double *out_ms);

/* ---- images ------------------------------------------------------------------------------------ */

/* 8-bit pixels, top row first, channels interleaved; owned by the library. */
typedef struct bv_image {
    int width, height, channels;
    uint8_t *pixels;
} bv_image;

/* Resolves the target and reads it back as sRGB-encoded RGB. */
bv_result bv_target_read_image(bv_target *target, bv_image *out_image);
/* Writes through OpenImageIO, the format chosen by the extension (.png, .jpg, .tif, .exr, ...).
 * The file appears whole or not at all: a temporary beside it is renamed into place. */
bv_result bv_image_write(const bv_image *image, const char *path);
/* Reads an image file as 8 bits per channel, keeping its channel count. */
bv_result bv_image_read(const char *path, bv_image *out_image);
void bv_image_free(bv_image *image);

/* ---- window ------------------------------------------------------------------------------------ */

/* A window on the desktop (GLFW, OpenGL 3.3+ core) with a context of its own: the same
 * bv_target, bv_scene and bv_render calls draw for it, and bv_window_present shows a target in
 * it. GLFW wants its windows made, polled and destroyed on the main thread. Destroy the scenes
 * and targets rendered in the window's context before the window. GLFW stays initialised after
 * the last window (it is the whole process's, as an EGL display is): never glfwTerminate'd here. */
typedef struct bv_window bv_window;

typedef struct bv_window_desc {
    int width, height;  /* client area in screen coordinates; 0: 960 x 720 */
    const char *title;  /* NULL: "bumpview" */
    bool no_vsync;      /* swap without waiting for the display's refresh */
    bool hidden;        /* never shown (a window to read back from) */
    bv_log_fn log;      /* warnings of the context; NULL: to stderr */
    void *log_user_data;
} bv_window_desc;

/* BV_ERROR_NO_DISPLAY when there is no display to open a window on (DISPLAY unset, ...). */
bv_result bv_window_create(const bv_window_desc *desc, bv_window **out_window);
void bv_window_destroy(bv_window *window);
/* The window's context: targets and renders for the window are made in it. The window owns it
 * (bv_window_destroy frees it): never bv_context_destroy it. */
bv_context *bv_window_get_context(bv_window *window);
/* The size of the window's framebuffer in pixels (the size a target for it should have). */
void bv_window_get_framebuffer_size(const bv_window *window, int *out_width, int *out_height);
/* The GLFWwindow, for a caller that handles the window's events itself. */
void *bv_window_get_glfw_window(bv_window *window);
/* Resolves the target into the window's back buffer (scaled if the sizes differ), byte for byte
 * the pixels bv_target_read_image gives, and swaps it to the screen. With `out_shown`, also
 * reads back what was put in the window before the swap (free it with bv_image_free). */
bv_result bv_window_present(bv_window *window, bv_target *target, bv_image *out_shown);

/* ---- interactive viewer ------------------------------------------------------------------------ */

/* `bumpview view`: a window on a scene, orbited, panned and zoomed with the mouse, its normal
 * format, shading, debug view and tangent source switched with keys (bv_viewer_help_text), the
 * scene reloaded when its files change on disk (keeping the camera; a broken file keeps the last
 * good scene and shows the error), a dropped file opened. Nothing is drawn while nothing
 * changes. Returns when the window is closed. */
typedef struct bv_viewer_desc {
    bv_scene_desc scene;        /* the first scene (path NULL: the built-in sample) */
    bv_view_desc view;          /* the first view; the keys change it from there */
    bv_window_desc window;
    /* Input from a file instead of (before) the user's (README, "Viewing"): each line one key,
     * drag, scroll, drop, shot, sleep or quit, run in order; the window closes at its end.
     * Read whole before the window opens: a bad line fails with the window never shown. */
    const char *script_path;
    const char *screenshot_dir; /* where the screenshot key saves; NULL: "." */
    int poll_ms;                /* how often the scene's files are checked; 0: 250 */
    int samples;                /* MSAA samples of each frame; 0: 4 (as bv_target_desc) */
    bool print_frame_times;     /* each frame's render and present times, as info messages */
    bv_log_fn log;              /* info (saved screenshots, reloads, the key table) and warnings
                                 * (failed reloads); NULL: info to stdout, warnings to stderr */
    void *log_user_data;
} bv_viewer_desc;

typedef struct bv_viewer_report {
    uint32_t frames;            /* frames drawn */
    uint32_t reloads, failed_reloads;
    uint32_t screenshots;
    double last_frame_ms;       /* render and present of the last frame */
} bv_viewer_report;

/* Fails (before any window opens) for a bad first scene or script, or when no window can be had;
 * `out_report` may be NULL. */
bv_result bv_viewer_run(const bv_viewer_desc *desc, bv_viewer_report *out_report);
/* The keys and mouse actions of the viewer, one per line: what `?` prints. */
const char *bv_viewer_help_text(void);

/* ---- image comparison ---------------------------------------------------------------------------- */

/* How far two images are apart, in the perceptual YIQ colour difference of Kotsarenko and Ramos
 * (2010), pixelmatch's metric: per pixel 0.5053 dY^2 + 0.299 dI^2 + 0.1957 dQ^2 on 8-bit values
 * (alpha blended onto white), whose largest value is 35215 (black against white). */
typedef struct bv_compare_report {
    /* 10 log10(35215 / mean difference): infinite for identical images. Above 50 dB no
     * difference shows; 40 to 50 dB is a small one (another normal-map format, another
     * driver's rasterization); below 40 dB the images differ (README, "Comparing images"). */
    double psnr_db;
    double max_difference;     /* sqrt of the largest pixel difference over 35215: 0 to 1 */
    uint64_t differing_pixels; /* pixels over pixelmatch's default threshold (0.1) */
    uint64_t pixels;
} bv_compare_report;

#define BV_COMPARE_DEFAULT_THRESHOLD_DB 40.0

/* Compares two images of the same size; with `out_diff`, also makes the diff image (free it with
 * bv_image_free): `a` faded to light grey where they agree, a heat ramp from red to white where
 * they differ. Images of different sizes are an error (BV_ERROR_INVALID_ARGUMENT). */
bv_result bv_image_compare(const bv_image *a, const bv_image *b, bv_compare_report *out_report,
                           bv_image *out_diff);

/* ---- batch ----------------------------------------------------------------------------------------- */

/* Runs a jobs file (README, "Batch runs"): every job rendered in `context`, each asset loaded
 * once, PNG encoding and comparison overlapped with the next render. BV_SUCCESS when the batch
 * ran, whatever its jobs' outcomes (see the report); an error for an unreadable jobs file or
 * summary. */
typedef struct bv_batch_desc {
    const char *jobs_path;
    const char *summary_path; /* JSON summary of every job; NULL: none */
    const char *output_dir;   /* where outputs go, instead of the jobs file's "output_dir" */
    bv_context *context;
    bv_log_fn log;            /* loading warnings and each job that is not ok */
    void *log_user_data;
} bv_batch_desc;

typedef struct bv_batch_report {
    uint32_t jobs, passed, different, failed; /* passed: written, and within any reference */
    double total_ms;
} bv_batch_report;

bv_result bv_batch_run(const bv_batch_desc *desc, bv_batch_report *out_report);

/* ---- normal maps ------------------------------------------------------------------------------- */

/* Encoding a normal map in one storage format and measuring what that costs: the float reference
 * mip chain is built from the image (averaged and renormalized per level), every level encoded,
 * and the CPU decode of exactly what the GPU holds (for bc5-driver, the blocks read back from
 * the driver) compared with the chain. With a context the map is also uploaded, timed, and
 * decoded by the GPU texel for texel, to check that the driver decodes as the CPU does. */

/* 16 levels cover every side up to 32768 texels. */
#define BV_NORMAL_MAP_MAX_LEVELS 16

typedef struct bv_normal_map_desc {
    const char *image_path;  /* the normal map: any image file OpenImageIO reads, 1 to 4 channels */
    bv_normal_format format; /* 0: rgb8; not BV_NORMAL_FORMAT_NONE */
    const char *dds_path;    /* NULL: write nothing; else a DDS file (DX10 header, every level),
                                written whole or not at all */
    bv_context *context;     /* NULL: no upload and no GPU check (bc5-driver then fails) */
    int threads;             /* 0: one per core */
} bv_normal_map_desc;

/* Angles in degrees between decoded normals and the float chain's. */
typedef struct bv_angle_error {
    double mean_deg, p99_deg, max_deg; /* p99: the 99th percentile */
} bv_angle_error;

typedef struct bv_normal_map_level {
    int width, height;
    bv_angle_error error;
    uint64_t gpu_bytes; /* the level's texture as its format stores it */
} bv_normal_map_level;

/* What the source image looked like. Many of these texels suggest a map that is not a
 * tangent-space normal map (or not 2c - 1 encoded). */
typedef struct bv_normal_map_source {
    uint64_t texels;
    uint64_t below_horizon; /* z < 0 */
    uint64_t far_from_unit; /* | |2c - 1| - 1 | > 0.1 */
    bool grey;              /* r == g == b everywhere: a height map, suspected */
} bv_normal_map_source;

typedef struct bv_normal_map_report {
    int width, height, channels; /* of the image file */
    bv_normal_format format;
    int level_count;
    bv_normal_map_level levels[BV_NORMAL_MAP_MAX_LEVELS];
    bv_angle_error chain_error; /* over every texel of every level together */
    uint64_t gpu_bytes;         /* all levels */
    uint64_t dds_bytes;         /* the file written; 0 without dds_path */
    double decode_ms;           /* reading and decoding the image file */
    double chain_ms;            /* the float mip chain */
    double encode_ms;           /* every level in the format (for bc5-driver: to RG8) */
    double measure_ms;          /* the CPU decode and the error statistics */
    double write_ms;            /* the DDS file */
    bool gpu_measured;          /* a context was given: the figures below are set */
    double upload_ms;           /* the whole chain to the GPU, finished (driver encoding included) */
    double gpu_check_max_deg;   /* the largest angle between the GPU's and the CPU's decode of
                                   the same texel, over all texels and levels */
    double gpu_check_ms;
    bv_normal_map_source source;
    int threads;                /* threads used */
} bv_normal_map_report;

/* Encodes and measures `desc->image_path` in `desc->format`; `out` is filled on success. */
bv_result bv_normal_map_encode(const bv_normal_map_desc *desc, bv_normal_map_report *out);

/* The format named as the command line spells it (bv_normal_format_name's inverse); false for an
 * unknown name. */
bool bv_normal_format_from_name(const char *name, bv_normal_format *out_format);

#ifdef __cplusplus
}
#endif

#endif /* BUMPVIEW_H */
