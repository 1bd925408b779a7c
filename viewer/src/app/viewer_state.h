/* Internal: what the viewer shows and how its keys and mouse change it, apart from any window
 * (viewer_run.c feeds it GLFW's events and the script's; tests/window feed it directly). */
#ifndef BV_VIEWER_STATE_H
#define BV_VIEWER_STATE_H

#include "bumpview.h"
#include "viewer_playback.h"

/* Where the tangent frame comes from, in the order the tangent key cycles through. */
typedef enum bvi_tangent_source {
    BVI_TANGENTS_FILE = 0,   /* the file's TANGENT where present, else MikkTSpace */
    BVI_TANGENTS_GENERATE,   /* MikkTSpace always (a reload of the scene) */
    BVI_TANGENTS_DERIVATIVE, /* per pixel from screen-space derivatives */
    BVI_TANGENTS_IGNORED,    /* a constant tangent: the deliberate mistake */
    BVI_TANGENT_SOURCE_COUNT
} bvi_tangent_source;

const char *bvi_tangent_source_name(bvi_tangent_source source);

typedef enum bvi_drag {
    BVI_DRAG_NONE = 0,
    BVI_DRAG_ORBIT,
    BVI_DRAG_PAN,
    BVI_DRAG_LIGHT,
} bvi_drag;

/* What an input asks of the loop, as bits. */
enum {
    BVI_INPUT_REDRAW = 1u << 0,
    BVI_INPUT_RELOAD = 1u << 1, /* the scene must be loaded again (generate_tangents changed) */
    BVI_INPUT_SCREENSHOT = 1u << 2,
    BVI_INPUT_HELP = 1u << 3,
    BVI_INPUT_QUIT = 1u << 4,
    BVI_INPUT_POSE = 1u << 5, /* the playback moved: the scene is posed again (bv_scene_pose) */
};

typedef struct bvi_viewer_state {
    bv_view_desc view;           /* what is drawn */
    bv_view_desc initial;        /* as the viewer started: the reset keys go back to it */
    bv_normal_format map_format; /* the format to use while the normal map is switched on */
    bvi_tangent_source tangents;
    bool generate_tangents;      /* what the scene must be loaded with */
    float framed_distance;       /* the orbit distance that frames the scene (reset) */
    float light_azimuth_deg, light_elevation_deg;
    bvi_playback playback;       /* the animation's time (viewer_playback.h) */
} bvi_viewer_state;

void bvi_viewer_state_init(bvi_viewer_state *state, const bv_view_desc *view, bool generate_tangents);
/* The initial camera again, at `framed_distance` if it gives no distance of its own. */
void bvi_viewer_reset_camera(bvi_viewer_state *state, float framed_distance);
/* A typed character (the key table is bv_viewer_help_text's). */
unsigned bvi_viewer_key(bvi_viewer_state *state, uint32_t codepoint);
/* A drag of (dx, dy) pixels, y down, in a viewport `viewport_height` pixels high. */
unsigned bvi_viewer_drag(bvi_viewer_state *state, bvi_drag drag, float dx, float dy,
                         int viewport_height);
/* Wheel clicks, positive away from the user: zoom in. */
unsigned bvi_viewer_scroll(bvi_viewer_state *state, float clicks);
/* "rgb8 | pbr | lit" and what else is not the default, for the title. */
void bvi_viewer_describe(const bvi_viewer_state *state, char *out, size_t size);

#endif
