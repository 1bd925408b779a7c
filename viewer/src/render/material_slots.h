/* Internal: a material's textures as a table, one row per shader slot (SLOT_* in bump.frag, and
 * the index into u_uv_set and u_uv_transform): where the reference sits in bvi_material, the
 * colour space it is sampled in, its texture unit and the variant feature that samples it. The
 * layers of the material extensions add their rows here; the renderer binds, selects features
 * and sets texture-coordinate uniforms from the table alone. */
#ifndef BV_MATERIAL_SLOTS_H
#define BV_MATERIAL_SLOTS_H

#include "gpu/programs.h"
#include "model/scene_data.h"

#include <stddef.h>

/* As in bump.frag: enough for every layer's textures. */
#define BVI_MAX_MATERIAL_SLOTS 17

typedef struct bvi_material_slot {
    int slot;                /* SLOT_* in bump.frag: the index into u_uv_set and u_uv_transform */
    size_t offset;           /* offsetof(bvi_material, <the bvi_texture_ref>) */
    bvi_color_space space;
    int unit;                /* BVI_UNIT_* */
    uint64_t feature;        /* set when the texture can be sampled */
    /* Sampled only when the variant has this feature too (the layer's own bit; 0: always). */
    uint64_t needs;
    bool normal_map;         /* bound through the normal-map path (storage formats, Toksvig) */
} bvi_material_slot;

/* The rows, in any order (each names its slot). */
const bvi_material_slot *bvi_material_slots(int *out_count);

static inline const bvi_texture_ref *bvi_material_slot_ref(const bvi_material *m,
                                                           const bvi_material_slot *slot)
{
    return (const bvi_texture_ref *)((const char *)m + slot->offset);
}

#endif
