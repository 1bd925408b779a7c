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

/* Milliseconds on the monotonic clock that every time the API reports is measured with, so that
 * a caller's own phases add up with bv_render_stats and the load report. */
double bv_now_ms(void);

/* ---- logging ------------------------------------------------------------------------------ */

typedef enum bv_log_level {
    BV_LOG_WARNING = 0,
    BV_LOG_INFO,
} bv_log_level;

/* Receives a report's text (bv_inspect_report_write, bv_normal_map_reports_write_json) in pieces,
 * in order. */
typedef void (*bv_write_fn)(const char *bytes, size_t length, void *user_data);

/* Warnings go to stderr unless a log callback is given; info messages only to the callback. */
typedef void (*bv_log_fn)(bv_log_level level, const char *message, void *user_data);

/* ---- context -------------------------------------------------------------------------------- */

typedef enum bv_platform {
    BV_PLATFORM_AUTO = 0,    /* the BV_EGL_PLATFORM variable if set, else device when a hardware
                                device is present, else surfaceless */
    BV_PLATFORM_DEVICE,      /* EGL_EXT_platform_device (NVIDIA and other hardware) */
    BV_PLATFORM_SURFACELESS, /* EGL_MESA_platform_surfaceless (llvmpipe without a GPU) */
    BV_PLATFORM_COUNT
} bv_platform;

/* Every enum's names as the command line, the JSON reports and the logs spell them, in one place
 * (viewer/src/util/names.c): `bv_X_name` gives NULL for a value outside the enum, and
 * `bv_X_from_name` false for an unknown name (leaving *out as it was). For platforms: "auto",
 * "device", "surfaceless". */
const char *bv_platform_name(bv_platform platform);
bool bv_platform_from_name(const char *name, bv_platform *out_platform);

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
/* A context is current on one thread at a time; each call that uses it makes it current on the
 * calling thread, which fails while another thread still holds it. This lets the calling thread
 * go, so that the next call may come from another: create the context on one thread (it takes
 * tens of milliseconds) while another loads a scene, then detach it and join. */
void bv_context_detach(bv_context *context);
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
    /* Free each decoded image once it is uploaded, keeping its file's bytes to decode it again
     * if a later render needs it: for a scene rendered once (the shot command) this saves the
     * memory of every decoded image, and a re-upload costs a decode. */
    bool drop_decoded_images;
    /* KHR_materials_variants: the variant whose materials the primitives take, by name or
     * index ("0"); NULL: each primitive's default material. A name the file lacks is
     * BV_ERROR_INVALID_ARGUMENT, its message listing the file's variants. */
    const char *variant;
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
    uint32_t tangent_fallback_corners; /* corners without a defined tangent (docs/tangents.md) */
} bv_load_report;

typedef struct bv_scene_info {
    uint32_t draw_count;      /* node/primitive pairs drawn */
    uint32_t primitive_count;
    uint32_t triangle_count;  /* over all draws */
    uint32_t material_count;
    uint32_t image_count;
    uint32_t camera_count;
    uint32_t light_count;
    float bounds_min[3], bounds_max[3]; /* world-space bounds of what is drawn, as posed */
    bv_load_report load;      /* all zero for the built-in sample */
    uint32_t animation_count;
    uint32_t skin_count;
    uint32_t morphed_primitive_count; /* primitives with morph targets */
    float animation_start, animation_end; /* seconds: the first and last key of all animations */
} bv_scene_info;

/* Loads the file (or builds the sample) into CPU data; nothing touches OpenGL until the first
 * render. Only what the drawn scene reaches is converted and only the images its materials use
 * are decoded. */
bv_result bv_scene_create(const bv_scene_desc *desc, bv_scene **out_scene);
void bv_scene_destroy(bv_scene *scene);
void bv_scene_get_info(const bv_scene *scene, bv_scene_info *out_info);

/* A moment of the scene's animations (glTF 2.0 section 3.11), for bv_scene_pose. */
typedef struct bv_pose_desc {
    float time;            /* seconds; before the first key or after the last, clamped */
    const char *animation; /* NULL or "all": every animation at once; a decimal index; a name */
} bv_pose_desc;

/* Poses the scene: `desc` NULL is the scene as authored (static node transforms, default morph
 * weights, skins at their joints' static transforms), which is how bv_scene_create leaves it;
 * else the chosen animations at desc->time. Draw transforms, skinned and morphed vertices and so
 * the bounds (bv_scene_get_info, framing) follow, and the next render uploads the vertices that
 * moved. Every pose starts again from the file's values: poses do not accumulate. */
bv_result bv_scene_pose(bv_scene *scene, const bv_pose_desc *desc);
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

/* ---- environments (image-based lighting) ------------------------------------------------------ */

/* An environment map prefiltered for lighting: a GGX-prefiltered cube-map mip chain for specular
 * (filtered importance sampling), a Charlie-prefiltered one for sheen, and the irradiance as
 * 9 spherical-harmonic coefficients for diffuse. Made on the CPU, independent of any context:
 * one environment lights renders in any number of contexts (each uploads it on first use). */
typedef struct bv_environment bv_environment;

typedef struct bv_environment_desc {
    /* An equirectangular Radiance .hdr or OpenEXR .exr (read through OpenImageIO), oriented as
     * the Khronos Sample Viewer orients it; NULL: the built-in neutral studio (prefiltered at
     * build time and embedded, so it costs no prefilter). */
    const char *path;
    /* Where prefiltered environments are kept, keyed by the file's content and the prefilter's
     * settings, so that later loads of the same file skip the prefilter. NULL: $BUMPVIEW_CACHE,
     * else $XDG_CACHE_HOME/bumpview (~/.cache/bumpview); "": no cache. */
    const char *cache_dir;
    int specular_size; /* edge of the specular cube's finest level; 0: 256 */
    bv_log_fn log;     /* warnings (a cache that cannot be written); NULL: to stderr */
    void *log_user_data;
} bv_environment_desc;

bv_result bv_environment_load(const bv_environment_desc *desc, bv_environment **out_environment);
void bv_environment_destroy(bv_environment *environment);

/* Where the last bv_environment_load's time went, and whether the cache served it. */
typedef struct bv_environment_stats {
    double read_ms;      /* reading and decoding the file */
    double prefilter_ms; /* specular, sheen and irradiance (0 when served from the cache) */
    double cache_ms;     /* reading or writing the cache entry */
    bool from_cache;
    int source_width, source_height;
    size_t bytes;        /* the prefiltered data, as uploaded (half floats) */
} bv_environment_stats;
bv_result bv_environment_get_stats(const bv_environment *environment, bv_environment_stats *out_stats);

/* What is drawn behind the scene (bv_view_desc.sky). */
typedef enum bv_sky {
    BV_SKY_NONE = 0,      /* the background colour (or transparency) */
    BV_SKY_ENVIRONMENT,   /* the environment itself, sharp */
    BV_SKY_BLURRED,       /* the environment as its rough specular level shows it */
    BV_SKY_COUNT
} bv_sky;

/* "none", "environment", "blurred" (see bv_platform_name). */
const char *bv_sky_name(bv_sky sky);
bool bv_sky_from_name(const char *name, bv_sky *out_sky);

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

/* "rgb8", "none", "rg8", "bc5", "bc5-driver", "oct8", "rgb16f" (see bv_platform_name). */
const char *bv_normal_format_name(bv_normal_format format);
bool bv_normal_format_from_name(const char *name, bv_normal_format *out_format);

/* What the renderer takes where a view leaves a field zero, for code that needs the value
 * itself (the viewer starts dragging the light from it): the vertical field of view, and the
 * direction toward the key light (world space, not normalized: from the upper left, in front). */
#define BV_DEFAULT_FOV_DEG 45.0f
#define BV_DEFAULT_LIGHT_DIRECTION {-0.45f, 0.55f, 0.70f}

typedef struct bv_camera {
    float yaw_deg;    /* orbit about +Y, 0: looking from +Z toward -Z (glTF's front) */
    float pitch_deg;  /* orbit elevation, positive looks down from above */
    float distance;   /* from the target; 0: framed on the drawn scene's bounds */
    float fov_deg;    /* vertical field of view; 0: BV_DEFAULT_FOV_DEG */
    bool orthographic; /* orbit with an orthographic projection, framed on the bounds */
    /* The file's camera number `file_camera - 1` (as placed in the drawn scene) instead of the
     * orbit: 0 orbits. */
    int file_camera;
    /* Where the orbit's centre is, from the centre of the drawn scene's bounds (or from `target`),
     * in world units (panning); all zero: the bounds' centre. */
    float center_offset[3];
    /* With has_target, the orbit turns about `target` (world units) instead of the bounds'
     * centre: model-viewer's and three.js's camera target. Their spherical orbit (theta, phi,
     * radius), with the camera at target + radius * (sin phi sin theta, cos phi,
     * sin phi cos theta), is yaw_deg = theta, pitch_deg = 90 - phi, distance = radius. */
    bool has_target;
    float target[3];
} bv_camera;

/* The distance that bv_render uses for this orbit camera when its distance is 0: every corner of
 * the drawn scene's bounds inside the view, for a viewport of `aspect` = width / height. Ignores
 * `distance` and `file_camera`; 1 for an empty scene. */
float bv_camera_framing_distance(const bv_scene *scene, const bv_camera *camera, float aspect);

typedef enum bv_shading {
    BV_SHADING_PBR = 0, /* glTF metallic-roughness (spec Appendix B), punctual lights, tone mapped */
    BV_SHADING_PHONG,   /* the lecture's surface-space Blinn-Phong with the key light */
    BV_SHADING_COUNT
} bv_shading;

/* "pbr", "phong" (see bv_platform_name). */
const char *bv_shading_name(bv_shading shading);
bool bv_shading_from_name(const char *name, bv_shading *out_shading);

/* How PBR shading maps scene-referred colour to the display, after the exposure. */
typedef enum bv_tone_map {
    BV_TONE_MAP_PBR_NEUTRAL = 0, /* Khronos PBR Neutral (the default): base colours as authored */
    BV_TONE_MAP_ACES,            /* ACES filmic, Stephen Hill's fit, as the Sample Viewer has it */
    BV_TONE_MAP_AGX,             /* AgX (Troy Sobotka's), the Sample Viewer's fit, base look */
    BV_TONE_MAP_NONE,            /* clamped at 1 */
    BV_TONE_MAP_COUNT
} bv_tone_map;

/* "pbr-neutral", "aces", "agx", "none" (see bv_platform_name). */
const char *bv_tone_map_name(bv_tone_map tone_map);
bool bv_tone_map_from_name(const char *name, bv_tone_map *out_tone_map);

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
    BV_VIEW_ANISOTROPY,     /* world-space KHR_materials_anisotropy direction, (d + 1) / 2 */
    BV_VIEW_COUNT
} bv_debug_view;

/* "lit", "normal", "tangent", "bitangent", "uv0", "normal-texel", "tangent-normal", "error"
 * (see bv_platform_name). */
const char *bv_debug_view_name(bv_debug_view view);
bool bv_debug_view_from_name(const char *name, bv_debug_view *out_view);

typedef struct bv_view_desc {
    bv_camera camera;
    /* Direction toward the key light, in world space; all zero: from the upper left front. */
    float light_direction[3];
    bv_normal_format normal_format;
    bv_shading shading;
    bv_debug_view view;
    /* PBR only: colour is scaled by 2^exposure_ev (0: as lit), then tone mapped. */
    bv_tone_map tone_map;
    float exposure_ev;
    /* PBR only: image-based lighting from this environment (NULL: the uniform ambient of 0.25
     * instead, the lighting before environments), its radiance scaled by environment_intensity
     * (0: 1) and turned by environment_rotation_deg about +Y (positive: counter-clockwise seen
     * from above, as the Sample Viewer's rotation). */
    const bv_environment *environment;
    float environment_intensity;
    float environment_rotation_deg;
    bv_sky sky; /* needs an environment */
    /* No key light: only the environment (or the ambient) and the scene's own lights. */
    bool no_key_light;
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
    /* No background: the target is cleared to no coverage, and bv_target_read_image gives RGBA
     * whose alpha is the scene's coverage and whose colour is straight (the resolved,
     * premultiplied edges divided by their alpha in linear space), as other renderers' transparent
     * screenshots are. */
    bool transparent_background;
    /* Upload only the mip levels of each texture that this view at this target's size can
     * sample (a conservative bound from the projected triangles): the same pixels for far less
     * upload and memory. A later render that needs finer levels uploads them. Off by default,
     * since an interactive view would pay for the bound every frame; `shot` and `batch` use it. */
    bool visible_texture_detail;
} bv_view_desc;

/* Uploads the scene on first use, draws it into the target (multisampled) and waits for the GPU. */
bv_result bv_render(bv_target *target, bv_scene *scene, const bv_view_desc *desc);
/* The GPU time of the last bv_render's draws (a GL_TIME_ELAPSED query: uploads and shader
 * compilation outside the draws are not in it), in milliseconds. On llvmpipe the query sees only
 * the binning (it rasterizes at the glFinish, even one inside the query: measured 4 ms against
 * 56 ms of wall time), so there the wall time of bv_render is the measure to use. */
bv_result bv_target_get_frame_time(const bv_target *target, double *out_ms);

/* Where the last bv_render's wall time went, in milliseconds. Uploads happen on first use, so a
 * first render pays for them and later ones mostly draw. */
typedef struct bv_render_stats {
    double total_ms;
    double texture_prepare_ms; /* on the CPU: colour mip chains, normal maps decoded and encoded */
    double texture_upload_ms;  /* handing texture levels to the driver */
    double geometry_upload_ms; /* vertex and index buffers */
    double program_ms;         /* shader variants compiled and linked */
    double draw_ms;            /* the draws and the wait for them (llvmpipe compiles its
                                * rasterizer code for a new shader here, at the first draw) */
    uint32_t texture_levels_uploaded, texture_levels_left_out; /* visible_texture_detail */
    uint32_t primitives_uploaded; /* vertex buffers made: a pose skinned on the GPU makes none */
} bv_render_stats;
bv_result bv_target_get_render_stats(const bv_target *target, bv_render_stats *out_stats);

/* ---- images ------------------------------------------------------------------------------------ */

/* 8-bit pixels, top row first, channels interleaved; owned by the library. */
typedef struct bv_image {
    int width, height, channels;
    uint8_t *pixels;
} bv_image;

/* Resolves the target and reads it back as sRGB-encoded RGB. */
bv_result bv_target_read_image(bv_target *target, bv_image *out_image);
/* Writes the format the extension names: .png through libpng, others (.jpg, .tif, .exr, ...)
 * through OpenImageIO, loaded on first use.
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
    /* Input from a file instead of (before) the user's (docs/commands.md, "Viewing"): each line one key,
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
     * driver's rasterization); below 40 dB the images differ (docs/commands.md, "Comparing images"). */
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

/* Runs a jobs file (docs/commands.md, "Batch runs"): every job rendered in `context`, each asset loaded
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
    /* Instead of jobs_path: the scenarios of a Khronos Render Fidelity config (the
     * comparison/results/config.json of glTF-Render-Fidelity-Generator), one job each, its image
     * output_dir/NAME.png (docs/commands.md, "Render Fidelity scenarios"). Models are found
     * under models_dir, environment files under environments_dir; a scenario whose model or
     * environment is not there is skipped (listed in the report and the summary), or with
     * `strict` fails. */
    const char *scenarios_path;
    const char *models_dir;
    const char *environments_dir;
    /* Every scenario's lighting instead of its own: "none", "neutral" or a file; NULL: its own. */
    const char *environment_override;
    /* A folder of reference images: a scenario's is NAME.png or NAME/gltf-sample-viewer-golden.png
     * there, compared as a job's reference; NULL: none. */
    const char *compare_with;
    bool strict;
} bv_batch_desc;

typedef struct bv_batch_report {
    uint32_t jobs, passed, different, failed; /* passed: written, and within any reference */
    uint32_t skipped; /* scenarios not run: their model or environment is not at hand */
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
    const char *image_path;  /* the normal map: PNG, JPEG or any file OpenImageIO reads, 1 to 4 channels */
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

/* The reports of one image encoded in `count` formats as one JSON object, what
 * `bumpview encode --json` prints (docs/commands.md, "Encoding normal maps"): the image, its size
 * and source, then per format its bytes, each level's error, the chain's, and the timings.
 * `outputs[i]` names the DDS file written for reports[i] (NULL, or `outputs` NULL: none). */
bv_result bv_normal_map_reports_write_json(const char *image, const bv_normal_map_report *reports,
                                           const char *const *outputs, int count,
                                           bv_write_fn write, void *user_data);


/* ---- inspection ---------------------------------------------------------------------------------- */

/* What is in a glTF file and what is wrong with it, for artists (docs/commands.md, "Inspecting an asset"):
 * counts and sizes, each normal-mapped primitive's UVs, normals and tangents (against MikkTSpace
 * computed on the same mesh), each normal map's texels, colour tags and green-channel
 * convention, and the extensions the renderer ignores. Problems are findings in the report, not
 * failures: bv_inspect_file fails only when the file cannot be loaded at all. */

typedef enum bv_green_convention {
    BV_GREEN_UNDETERMINED = 0, /* the measurement does not decide (or the map is no normal map) */
    BV_GREEN_OPENGL,           /* +Y: green points up the image (glTF's convention) */
    BV_GREEN_DIRECTX,          /* -Y: green points down the image */
} bv_green_convention;

/* "undetermined", "opengl", "directx" (see bv_platform_name). */
const char *bv_green_convention_name(bv_green_convention green);

typedef enum bv_finding_severity {
    BV_FINDING_NOTE = 0, /* worth knowing; renders as the file intends */
    BV_FINDING_WARNING,  /* renders wrong, or breaks a rule of glTF */
} bv_finding_severity;

typedef enum bv_finding_code {
    BV_FINDING_UNSUPPORTED_EXTENSION = 0, /* in extensionsUsed, ignored by the renderer */
    BV_FINDING_IGNORED_CONTENT,      /* content not drawn (none is any more: kept for the numbering) */
    BV_FINDING_MISSING_NORMALS,      /* no NORMAL: flat normals are drawn, TANGENT ignored */
    BV_FINDING_BAD_NORMALS,          /* zero or not unit length */
    BV_FINDING_DEGENERATE_TRIANGLES, /* no area in position space */
    BV_FINDING_ZERO_UV_AREA,         /* area in space, none in the normal map's UVs */
    BV_FINDING_MISSING_UVS,          /* normal-mapped without the coordinates the map needs */
    BV_FINDING_MIRRORED_UV_ISLANDS,  /* islands laid out mirrored (tangent w = -1) */
    BV_FINDING_TANGENTS_NOT_PERPENDICULAR,
    BV_FINDING_TANGENTS_DISAGREE,    /* supplied tangents away from MikkTSpace's */
    BV_FINDING_TANGENT_HANDEDNESS,   /* supplied w against the UV orientation */
    BV_FINDING_BELOW_HORIZON,        /* normal-map texels with z < 0 */
    BV_FINDING_NOT_UNIT_TEXELS,      /* normal-map texels whose 2c - 1 is far from unit length */
    BV_FINDING_HEIGHT_MAP,           /* a grey image used as a normal map */
    BV_FINDING_SRGB_TAGGED,          /* a normal map whose file claims a colour space */
    BV_FINDING_GREEN_CONVENTION,     /* -Y (warning) or undetermined (note) */
    BV_FINDING_SKIN_WEIGHTS,         /* skin weights that do not sum to one (normalized) */
    BV_FINDING_UNUSED_JOINTS,        /* joints that no drawn vertex weighs */
    BV_FINDING_MORPH_WITHOUT_NORMALS,  /* targets move positions without NORMAL deltas (note) */
    BV_FINDING_MORPH_WITHOUT_TANGENTS, /* NORMAL deltas without TANGENT deltas, normal-mapped */
    BV_FINDING_CODE_COUNT
} bv_finding_code;

/* The code's name as the JSON spells it ("missing-normals", ...; see bv_platform_name). */
const char *bv_finding_code_name(bv_finding_code code);

typedef struct bv_finding {
    bv_finding_severity severity;
    bv_finding_code code;
    const char *subject; /* where: "meshes[0].primitives[1]", "images[3]", "extensionsUsed" */
    const char *message; /* one line: what it is and what it means for the render */
} bv_finding;

/* How many the file has, and how many the drawn scene reaches (the rest is skipped). */
typedef struct bv_inspect_count {
    uint64_t in_file, used;
} bv_inspect_count;

typedef struct bv_inspect_counts {
    bv_inspect_count scenes, nodes, meshes, primitives, triangles, materials, textures, images;
    uint32_t draws;           /* node/primitive pairs drawn */
    uint64_t triangles_drawn; /* over all draws: a mesh drawn twice counts twice */
    uint32_t samplers, accessors, animations, skins, cameras, lights;
} bv_inspect_counts;

/* How the drawn scene's materials use an image. */
typedef enum bv_image_use {
    BV_IMAGE_USE_BASE_COLOR = 1u << 0,
    BV_IMAGE_USE_METALLIC_ROUGHNESS = 1u << 1,
    BV_IMAGE_USE_NORMAL = 1u << 2,
    BV_IMAGE_USE_OCCLUSION = 1u << 3,
    BV_IMAGE_USE_EMISSIVE = 1u << 4,
} bv_image_use;

/* One use's name: "base-color", "metallic-roughness", "normal", "occlusion", "emissive"; NULL for
 * anything but a single bit of bv_image_use. */
const char *bv_image_use_name(bv_image_use use);

typedef struct bv_inspect_image {
    int index;           /* images[index] of the file */
    const char *name;    /* its URI, "bufferView N" or "data: URI" */
    const char *format;  /* "PNG" or "JPEG" by its bytes; "" when not decoded */
    bool used;           /* by the drawn scene (only those are decoded) */
    uint32_t uses;       /* bv_image_use bits */
    uint32_t textures;   /* textures of the file that sample it */
    int width, height, channels; /* 0 when not decoded */
    uint64_t file_bytes; /* encoded, as stored */
    /* GPU memory with the whole mip chain: as a colour texture (8 bits per channel as decoded;
     * 0 when no colour slot uses it), and as a normal map in each storage format (0 when it is
     * no normal map, and for BV_NORMAL_FORMAT_NONE). */
    uint64_t color_gpu_bytes;
    uint64_t normal_gpu_bytes[BV_NORMAL_FORMAT_COUNT];
    int normal_map;      /* its entry in bv_inspect_report.normal_maps, -1 if none */
} bv_inspect_image;

typedef struct bv_inspect_primitive {
    int mesh, primitive;   /* meshes[mesh].primitives[primitive] */
    int material;          /* the file's material, -1: the default material */
    uint32_t draws;        /* how often the drawn scene places it */
    uint32_t vertices, triangles;
    bool normal_mapped;    /* its material has a normalTexture (the fields below marked * are
                              measured only then) */
    bool normals_supplied; /* NORMAL in the file (else flat normals are drawn) */
    bool tangents_supplied;/* TANGENT in the file */
    bool tangents_used;    /* the renderer draws the supplied ones (else MikkTSpace's) */
    bool uvs_present;      /* * the texture coordinates the normal map samples */
    uint32_t degenerate_triangles;   /* no area in position space, or a repeated index */
    uint32_t zero_uv_area_triangles; /* * of the others, no area in the normal map's UVs */
    uint32_t uv_islands;             /* * edge-connected triangles of one UV orientation */
    uint32_t mirrored_uv_islands;    /* * of those, laid out mirrored: negative UV area with
                                      * v up (positive in glTF's v-down), tangent w = -1 */
    uint32_t zero_normals, non_unit_normals;   /* vertices; non-unit: | |n| - 1 | > 1e-3 */
    uint32_t non_perpendicular_tangents;       /* * vertices: supplied tangent over 5 degrees
                                                * from perpendicular to the normal */
    /* * Supplied tangents against MikkTSpace computed on the same mesh, corner by corner (only
     * corners where MikkTSpace defines a tangent are compared). */
    uint32_t compared_corners;
    uint32_t tangent_angle_corners;  /* over bv_inspect_report.tangent_threshold_deg apart */
    uint32_t tangent_w_corners;      /* w opposite to the UV orientation (MikkTSpace's w) */
    float tangent_max_angle_deg;
    /* Morph targets and skin influences (glTF 3.7.2.2, 3.7.3.3). */
    uint32_t morph_targets;            /* of them, with POSITION, NORMAL, TANGENT deltas: */
    uint32_t morph_position_targets, morph_normal_targets, morph_tangent_targets;
    uint32_t default_weight_count;     /* of the first node that draws it (node, else mesh) */
    const float *default_weights;
    uint32_t influences;               /* joint slots per vertex: 4 per JOINTS_n set */
    uint32_t max_influences;           /* the most non-zero weights on one vertex */
    uint32_t weights_normalized;       /* vertices whose weights did not sum to one */
} bv_inspect_primitive;

typedef struct bv_inspect_animation {
    const char *name;               /* "" when the file gives none */
    uint32_t channels, samplers;    /* the channels played, the samplers they use */
    uint32_t translation, rotation, scale, weights; /* channels by target path */
    uint32_t linear, step, cubic_spline;           /* samplers used, by interpolation */
    float start, end;               /* seconds: the first and last key */
} bv_inspect_animation;

typedef struct bv_inspect_skin {
    uint32_t joints;
    uint32_t skinned_primitives;    /* drawn primitives it deforms */
    uint32_t unused_joints;         /* joints that no vertex of those weighs */
    uint32_t max_influences;        /* the most non-zero weights on one vertex */
} bv_inspect_skin;

typedef struct bv_inspect_normal_map {
    int image;                 /* images[image] of the file */
    int width, height, channels;
    uint64_t texels;
    uint64_t below_horizon;    /* z < 0 */
    uint64_t far_from_unit;    /* | |2c - 1| - 1 | > 0.1 */
    uint64_t unit_as_unsigned_z; /* of those, the texels of unit length (within 0.1) with blue
                                  * read as z = b / 255: a map written with unsigned z */
    bool grey;                 /* r = g = b everywhere (or one channel) */
    uint64_t near_grey;        /* texels whose channels are within 8 of each other */
    bool height_map;           /* grey everywhere or nearly: a height map used by mistake */
    uint32_t color_tags;       /* BV_COLOR_TAG_* bits: what its file claims */
    const char *color_tag;     /* in words ("sRGB chunk", "gAMA 0.45455", ...); "" if none */
    /* The green-channel convention by the curl of the implied gradient field (-x/z, -y/z): a map
     * made from a height field integrates (has no curl) in its own convention only. */
    bv_green_convention green;
    double curl_as_stored;     /* curl energy read as +Y, relative to the gradient energy */
    double curl_flipped;       /* the same with green flipped (read as -Y) */
    double green_confidence;   /* |flipped - stored| / (flipped + stored), 0 to 1 */
} bv_inspect_normal_map;

#define BV_COLOR_TAG_SRGB 1u  /* PNG sRGB chunk */
#define BV_COLOR_TAG_GAMMA 2u /* PNG gAMA chunk with a gamma other than 1 */
#define BV_COLOR_TAG_ICC 4u   /* an ICC profile (PNG iCCP, JPEG APP2) */

typedef struct bv_inspect_extension {
    const char *name;
    bool required, supported;
    const char *effect;        /* what ignoring it means for the render; "" when supported */
} bv_inspect_extension;

/* A KHR_materials_variants variant and the primitives whose material it sets. */
typedef struct bv_inspect_variant_mapping {
    int mesh, primitive, material; /* the file's indices */
} bv_inspect_variant_mapping;

typedef struct bv_inspect_variant {
    const char *name;
    bv_inspect_variant_mapping *primitives;
    uint32_t primitive_count;
} bv_inspect_variant;

typedef struct bv_inspect_report {
    const char *path;
    const char *version, *generator; /* the file's asset.version and asset.generator */
    bool binary;                     /* GLB */
    int scene;                       /* the scene drawn */
    bv_inspect_counts counts;
    bv_load_report load;             /* what loading took and skipped (bytes, times) */
    bv_inspect_image *images;        /* every image of the file */
    uint32_t image_count;
    bv_inspect_primitive *primitives; /* every primitive the drawn scene reaches */
    uint32_t primitive_count;
    bv_inspect_normal_map *normal_maps; /* every image the drawn scene uses as a normal map */
    uint32_t normal_map_count;
    bv_inspect_animation *animations;   /* every animation of the file */
    uint32_t animation_count;
    bv_inspect_skin *skins;             /* every skin of the file */
    uint32_t skin_count;
    bv_inspect_extension *extensions;   /* extensionsUsed and extensionsRequired */
    uint32_t extension_count;
    bv_inspect_variant *variants;       /* KHR_materials_variants (--variant), in file order */
    uint32_t variant_count;
    bv_finding *findings;               /* warnings first, then notes, each in file order */
    uint32_t finding_count, warning_count, note_count;
    const char **load_messages;         /* the loader's own warnings, as it logged them */
    uint32_t load_message_count;
    float tangent_threshold_deg;        /* as used */
    double green_min_confidence;        /* as used */
    double inspect_ms;                  /* the whole of bv_inspect_file, loading included */
} bv_inspect_report;

typedef struct bv_inspect_desc {
    /* The file and how to load it, as for bv_scene_create: path (required), scene, URI and size
     * limits. generate_tangents and log are not used: loader warnings go into the report. */
    bv_scene_desc scene;
    float tangent_threshold_deg;  /* supplied against MikkTSpace tangents; 0: 10 degrees */
    double green_min_confidence;  /* below it the green convention is undetermined; 0: 0.25 */
    int threads;                  /* 0: one per core */
} bv_inspect_desc;

/* Loads and inspects the file. On success *out_report is the library's until
 * bv_inspect_report_free; on failure it is NULL and bv_last_error() names the file. */
bv_result bv_inspect_file(const bv_inspect_desc *desc, bv_inspect_report **out_report);
void bv_inspect_report_free(bv_inspect_report *report);

typedef enum bv_inspect_style {
    BV_INSPECT_TEXT = 0, /* for people: what `bumpview inspect` prints */
    BV_INSPECT_JSON,     /* one JSON object (docs/commands.md, "Inspecting an asset") */
} bv_inspect_style;

/* Writes the report in `style` through `write`. */
bv_result bv_inspect_report_write(const bv_inspect_report *report, bv_inspect_style style,
                                  bv_write_fn write, void *user_data);

#ifdef __cplusplus
}
#endif

#endif /* BUMPVIEW_H */
