/* Internal: the coat layers' part of a draw (KHR_materials_ior, _specular, _clearcoat, _sheen):
 * which of their variant features a material selects, and their uniforms. Their textures are
 * rows of material_slots.c, sampled only in variants with the layer's own bit. */
#ifndef BV_LAYER_UNIFORMS_COAT_H
#define BV_LAYER_UNIFORMS_COAT_H

#include "gpu/programs.h"
#include "model/scene_data.h"

/* The layers' bits for a material in a view: only PBR draws them, and unlit materials none. */
uint64_t bvi_coat_features(const bvi_material *material, const bv_view_desc *desc);
/* The layers' factors, for the program in use (a uniform the variant lacks is -1, ignored). */
void bvi_coat_set_uniforms(const bvi_program *program, const bvi_material *material);

#endif
