/* Internal: what the renderer assumes where a view leaves a field zero, for code that needs the
 * value itself (the viewer starts dragging the light from it). */
#ifndef BV_RENDER_DEFAULTS_H
#define BV_RENDER_DEFAULTS_H

/* Toward the key light, world space, not normalized: from the upper left, in front. */
extern const float bvi_default_light_direction[3];
/* The vertical field of view of a camera that gives none. */
#define BVI_DEFAULT_FOV_DEG 45.0f

#endif
