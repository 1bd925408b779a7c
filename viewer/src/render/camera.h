/* Internal: the view and projection of a render, from the orbit camera or a file's camera. */
#ifndef BV_CAMERA_H
#define BV_CAMERA_H

#include "load/scene.h"

typedef struct bvi_view_matrices {
    float view[16], view_projection[16]; /* column-major */
    float eye[3];                        /* world space */
} bvi_view_matrices;

/* The orbit of `camera` about the drawn scene's bounds (bv_camera), for a viewport of `aspect` =
 * width / height; a distance of 0 frames every corner of the bounds. */
void bvi_camera_orbit(const bv_scene *scene, const bv_camera *camera, float aspect,
                      bvi_view_matrices *out);
/* glTF 3.10: the camera looks down its node's -Z; a zero aspect ratio follows the viewport. */
void bvi_camera_from_file(const bvi_camera *camera, float aspect, bvi_view_matrices *out);

#endif
