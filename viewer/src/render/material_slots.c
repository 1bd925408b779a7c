#include "material_slots.h"

/* The base layer's five; each layer adds its own rows. */
static const bvi_material_slot slots[] = {
    {0, offsetof(bvi_material, base_color_texture), BVI_SRGB, BVI_UNIT_BASE_COLOR,
     BVI_FEATURE_BASE_COLOR_TEXTURE, 0, false},
    {1, offsetof(bvi_material, metallic_roughness_texture), BVI_LINEAR, BVI_UNIT_METALLIC_ROUGHNESS,
     BVI_FEATURE_METALLIC_ROUGHNESS_TEXTURE, BVI_FEATURE_SHADING_PBR, false},
    {2, offsetof(bvi_material, normal_texture), BVI_LINEAR, BVI_UNIT_NORMAL, BVI_FEATURE_NORMAL_MAP, 0,
     true},
    {3, offsetof(bvi_material, occlusion_texture), BVI_LINEAR, BVI_UNIT_OCCLUSION,
     BVI_FEATURE_OCCLUSION_TEXTURE, 0, false},
    {4, offsetof(bvi_material, emissive_texture), BVI_SRGB, BVI_UNIT_EMISSIVE,
     BVI_FEATURE_EMISSIVE_TEXTURE, 0, false},
    /* The light-path layers. */
    {12, offsetof(bvi_material, transmission_texture), BVI_LINEAR, BVI_UNIT_TRANSMISSION,
     BVI_FEATURE_TRANSMISSION_TEXTURE, BVI_FEATURE_TRANSMISSION, false},
    {13, offsetof(bvi_material, thickness_texture), BVI_LINEAR, BVI_UNIT_THICKNESS,
     BVI_FEATURE_THICKNESS_TEXTURE, BVI_FEATURE_VOLUME, false},
    {14, offsetof(bvi_material, iridescence_texture), BVI_LINEAR, BVI_UNIT_IRIDESCENCE,
     BVI_FEATURE_IRIDESCENCE_TEXTURE, BVI_FEATURE_IRIDESCENCE, false},
    {15, offsetof(bvi_material, iridescence_thickness_texture), BVI_LINEAR, BVI_UNIT_IRIDESCENCE_THICKNESS,
     BVI_FEATURE_IRIDESCENCE_THICKNESS_TEXTURE, BVI_FEATURE_IRIDESCENCE, false},
    {16, offsetof(bvi_material, anisotropy_texture), BVI_LINEAR, BVI_UNIT_ANISOTROPY,
     BVI_FEATURE_ANISOTROPY_TEXTURE, BVI_FEATURE_ANISOTROPY, false},
    /* The coat layers (KHR_materials_specular, _clearcoat, _sheen). */
    {5, offsetof(bvi_material, specular_texture), BVI_LINEAR, BVI_UNIT_SPECULAR,
     BVI_FEATURE_SPECULAR_TEXTURE, BVI_FEATURE_SPECULAR, false},
    {6, offsetof(bvi_material, specular_color_texture), BVI_SRGB, BVI_UNIT_SPECULAR_COLOR,
     BVI_FEATURE_SPECULAR_COLOR_TEXTURE, BVI_FEATURE_SPECULAR, false},
    {7, offsetof(bvi_material, clearcoat_texture), BVI_LINEAR, BVI_UNIT_CLEARCOAT,
     BVI_FEATURE_CLEARCOAT_TEXTURE, BVI_FEATURE_CLEARCOAT, false},
    {8, offsetof(bvi_material, clearcoat_roughness_texture), BVI_LINEAR, BVI_UNIT_CLEARCOAT_ROUGHNESS,
     BVI_FEATURE_CLEARCOAT_ROUGHNESS_TEXTURE, BVI_FEATURE_CLEARCOAT, false},
    {9, offsetof(bvi_material, clearcoat_normal_texture), BVI_LINEAR, BVI_UNIT_CLEARCOAT_NORMAL,
     BVI_FEATURE_CLEARCOAT_NORMAL_MAP, BVI_FEATURE_CLEARCOAT, true},
    {10, offsetof(bvi_material, sheen_color_texture), BVI_SRGB, BVI_UNIT_SHEEN_COLOR,
     BVI_FEATURE_SHEEN_COLOR_TEXTURE, BVI_FEATURE_SHEEN, false},
    {11, offsetof(bvi_material, sheen_roughness_texture), BVI_LINEAR, BVI_UNIT_SHEEN_ROUGHNESS,
     BVI_FEATURE_SHEEN_ROUGHNESS_TEXTURE, BVI_FEATURE_SHEEN, false},
};

_Static_assert(sizeof slots / sizeof slots[0] <= BVI_MAX_MATERIAL_SLOTS, "bump.frag's slot arrays");

const bvi_material_slot *bvi_material_slots(int *out_count)
{
    *out_count = (int)(sizeof slots / sizeof slots[0]);
    return slots;
}
