/* Internal: the viewer's animation playback (play and pause, step, scrub, the animation, the
 * speed), apart from any window: viewer_run.c advances it by the frame's time and poses the scene
 * at what it says (bv_scene_pose); tests drive it directly. */
#ifndef BV_VIEWER_PLAYBACK_H
#define BV_VIEWER_PLAYBACK_H

#include "bumpview.h"

#include <stddef.h>

/* The step of ',' and '.': one frame at 30 frames a second. */
#define BVI_PLAYBACK_STEP_S (1.0f / 30.0f)
#define BVI_PLAYBACK_MIN_SPEED (1.0f / 16.0f)
#define BVI_PLAYBACK_MAX_SPEED 16.0f

typedef struct bvi_playback {
    uint32_t animation_count; /* the scene's (0: nothing to play, the keys do nothing) */
    float start, end;         /* seconds: the first and last key of all animations */
    int animation;            /* -1: all at once, else the index */
    float time, speed;
    bool playing;
    bool posed;               /* a key or play moved the time: the scene is posed at it */
} bvi_playback;

/* What the scene has (bv_scene_info's animation_count, start and end); the time is kept within. */
void bvi_playback_set_scene(bvi_playback *playback, uint32_t animation_count, float start, float end);
/* A typed character: space play/pause, ',' '.' a frame back/forward, '[' ']' a tenth of the
 * length back/forward, 'a' 'A' the next/previous animation (all, 0, 1, ...), '+' '-' double/halve
 * the speed, '0' back to the start. Returns true when it changed the pose or the title. */
bool bvi_playback_key(bvi_playback *playback, uint32_t codepoint);
/* Playing: the time moves on by `seconds` of wall time times the speed, wrapping past the end.
 * Returns whether it moved. */
bool bvi_playback_advance(bvi_playback *playback, double seconds);
/* The pose to draw (`name` holds the animation's index). */
void bvi_playback_pose(const bvi_playback *playback, bv_pose_desc *out, char name[16]);
/* "anim all 1.23/2.00 s x1 playing" for the title; "" when the scene has no animation. */
void bvi_playback_describe(const bvi_playback *playback, char *out, size_t size);

#endif
