/* Internal: the light-path layers' part of a draw (transmission, volume, dispersion,
 * iridescence, anisotropy): which of their variant features a material's draw uses, and their
 * uniforms. */
#ifndef BV_LAYER_UNIFORMS_LIGHTPATH_H
#define BV_LAYER_UNIFORMS_LIGHTPATH_H

#include "gpu/programs.h"
#include "model/scene_data.h"

#include <stdbool.h>

/* Whether the material lets light through (KHR_materials_transmission), so that the scene
 * behind it is drawn first (transmission_pass.c). */
bool bvi_lightpath_transmissive(const bvi_material *material);
/* The layers' feature bits of a PBR draw of `material` (0 for unlit ones or Blinn-Phong); with
 * `linear_output` the draw is of the opaque scene behind transmissive surfaces. */
uint64_t bvi_lightpath_features(const bvi_material *material, bool pbr, bool linear_output);
/* The layers' uniforms of the bound program. */
void bvi_lightpath_set_uniforms(const bvi_program *program, const bvi_material *material);

#endif
