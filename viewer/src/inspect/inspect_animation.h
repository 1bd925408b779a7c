/* Internal: what `inspect` reports of a file's animations, skins and morph targets, and the
 * findings about them. */
#ifndef BV_INSPECT_ANIMATION_H
#define BV_INSPECT_ANIMATION_H

#include "inspect_report.h"
#include "model/scene_data.h"

/* Fills the report's animations and skins and its primitives' morph and skin fields (the
 * primitives are listed already), and adds their findings. */
bv_result bvi_inspect_animation_data(bvi_inspect_owner *owner, const bvi_scene_data *data);

#endif
