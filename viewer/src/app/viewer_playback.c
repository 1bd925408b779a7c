/* The viewer's animation playback: a time within the animations' keys, moved by the keys and
 * by the frame clock, for bv_scene_pose. */
#include "viewer_playback.h"

#include <math.h>
#include <stdio.h>

static void clamp_time(bvi_playback *p)
{
    p->time = p->time < p->start ? p->start : p->time > p->end ? p->end : p->time;
}

void bvi_playback_set_scene(bvi_playback *p, uint32_t animation_count, float start, float end)
{
    p->animation_count = animation_count;
    p->start = start;
    p->end = end > start ? end : start;
    if (!(p->speed > 0.0f)) {
        p->speed = 1.0f;
    }
    if (p->animation >= (int)animation_count) {
        p->animation = -1;
    }
    clamp_time(p);
    p->playing = p->playing && animation_count > 0;
}

/* Moves the time by `delta`, wrapping when it runs past either end (playing loops). */
static void move_time(bvi_playback *p, double delta, bool wrap)
{
    double length = p->end - p->start;
    double t = p->time + delta;
    if (wrap && length > 0.0) {
        t = p->start + fmod(fmod(t - p->start, length) + length, length);
    }
    p->time = (float)t;
    clamp_time(p);
    p->posed = true;
}

bool bvi_playback_key(bvi_playback *p, uint32_t codepoint)
{
    if (p->animation_count == 0) {
        return false;
    }
    float tenth = 0.1f * (p->end - p->start);
    switch (codepoint) {
    case ' ': p->playing = !p->playing; p->posed = true; return true;
    case '.': p->playing = false; move_time(p, BVI_PLAYBACK_STEP_S, false); return true;
    case ',': p->playing = false; move_time(p, -BVI_PLAYBACK_STEP_S, false); return true;
    case ']': move_time(p, tenth, false); return true;
    case '[': move_time(p, -tenth, false); return true;
    case '0': p->time = p->start; p->posed = true; return true;
    case 'a': p->animation = p->animation + 1 >= (int)p->animation_count ? -1 : p->animation + 1; break;
    case 'A': p->animation = p->animation < 0 ? (int)p->animation_count - 1 : p->animation - 1; break;
    case '+': p->speed = fminf(BVI_PLAYBACK_MAX_SPEED, p->speed * 2.0f); return true;
    case '-': p->speed = fmaxf(BVI_PLAYBACK_MIN_SPEED, p->speed * 0.5f); return true;
    default: return false;
    }
    p->posed = true; /* another animation: posed at the same time */
    return true;
}

bool bvi_playback_advance(bvi_playback *p, double seconds)
{
    if (!p->playing || p->animation_count == 0 || !(seconds > 0.0)) {
        return false;
    }
    move_time(p, seconds * p->speed, true);
    return true;
}

void bvi_playback_pose(const bvi_playback *p, bv_pose_desc *out, char name[16])
{
    snprintf(name, 16, "%d", p->animation);
    *out = (bv_pose_desc){.time = p->time, .animation = p->animation < 0 ? "all" : name};
}

void bvi_playback_describe(const bvi_playback *p, char *out, size_t size)
{
    if (p->animation_count == 0 || size == 0) {
        if (size) out[0] = '\0';
        return;
    }
    char which[16] = "all";
    if (p->animation >= 0) {
        snprintf(which, sizeof which, "%d", p->animation);
    }
    snprintf(out, size, "anim %s %.2f/%.2f s x%g%s", which, p->time, p->end, p->speed,
             p->playing ? " playing" : p->posed ? " paused" : "");
}
