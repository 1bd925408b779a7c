/* The names of the public enums, as the command line, the JSON reports and the logs spell them:
 * the one place they are written, so that a parser, a help text and a report cannot disagree. */
#include "bumpview.h"

#include <string.h>

static const char *const platform_names[BV_PLATFORM_COUNT] = {
    [BV_PLATFORM_AUTO] = "auto",
    [BV_PLATFORM_DEVICE] = "device",
    [BV_PLATFORM_SURFACELESS] = "surfaceless",
};

static const char *const normal_format_names[BV_NORMAL_FORMAT_COUNT] = {
    [BV_NORMAL_FORMAT_RGB8] = "rgb8",
    [BV_NORMAL_FORMAT_NONE] = "none",
    [BV_NORMAL_FORMAT_RG8] = "rg8",
    [BV_NORMAL_FORMAT_BC5] = "bc5",
    [BV_NORMAL_FORMAT_BC5_DRIVER] = "bc5-driver",
    [BV_NORMAL_FORMAT_OCT8] = "oct8",
    [BV_NORMAL_FORMAT_RGB16F] = "rgb16f",
};

static const char *const shading_names[BV_SHADING_COUNT] = {
    [BV_SHADING_PBR] = "pbr",
    [BV_SHADING_PHONG] = "phong",
};

static const char *const tone_map_names[BV_TONE_MAP_COUNT] = {
    [BV_TONE_MAP_PBR_NEUTRAL] = "pbr-neutral",
    [BV_TONE_MAP_ACES] = "aces",
    [BV_TONE_MAP_AGX] = "agx",
    [BV_TONE_MAP_NONE] = "none",
};

static const char *const sky_names[BV_SKY_COUNT] = {
    [BV_SKY_NONE] = "none",
    [BV_SKY_ENVIRONMENT] = "environment",
    [BV_SKY_BLURRED] = "blurred",
};

static const char *const debug_view_names[BV_VIEW_COUNT] = {
    [BV_VIEW_LIT] = "lit",
    [BV_VIEW_NORMAL] = "normal",
    [BV_VIEW_TANGENT] = "tangent",
    [BV_VIEW_BITANGENT] = "bitangent",
    [BV_VIEW_UV0] = "uv0",
    [BV_VIEW_NORMAL_TEXEL] = "normal-texel",
    [BV_VIEW_TANGENT_NORMAL] = "tangent-normal",
    [BV_VIEW_ERROR] = "error",
    [BV_VIEW_ANISOTROPY] = "anisotropy",
};

static const char *const green_convention_names[] = {
    [BV_GREEN_UNDETERMINED] = "undetermined",
    [BV_GREEN_OPENGL] = "opengl",
    [BV_GREEN_DIRECTX] = "directx",
};

static const char *const finding_code_names[BV_FINDING_CODE_COUNT] = {
    [BV_FINDING_UNSUPPORTED_EXTENSION] = "unsupported-extension",
    [BV_FINDING_IGNORED_CONTENT] = "ignored-content",
    [BV_FINDING_MISSING_NORMALS] = "missing-normals",
    [BV_FINDING_BAD_NORMALS] = "bad-normals",
    [BV_FINDING_DEGENERATE_TRIANGLES] = "degenerate-triangles",
    [BV_FINDING_ZERO_UV_AREA] = "zero-uv-area",
    [BV_FINDING_MISSING_UVS] = "missing-uvs",
    [BV_FINDING_MIRRORED_UV_ISLANDS] = "mirrored-uv-islands",
    [BV_FINDING_TANGENTS_NOT_PERPENDICULAR] = "tangents-not-perpendicular",
    [BV_FINDING_TANGENTS_DISAGREE] = "tangents-disagree",
    [BV_FINDING_TANGENT_HANDEDNESS] = "tangent-handedness",
    [BV_FINDING_BELOW_HORIZON] = "below-horizon",
    [BV_FINDING_NOT_UNIT_TEXELS] = "not-unit-texels",
    [BV_FINDING_HEIGHT_MAP] = "height-map",
    [BV_FINDING_SRGB_TAGGED] = "srgb-tagged",
    [BV_FINDING_GREEN_CONVENTION] = "green-convention",
    [BV_FINDING_SKIN_WEIGHTS] = "skin-weights",
    [BV_FINDING_UNUSED_JOINTS] = "unused-joints",
    [BV_FINDING_MORPH_WITHOUT_NORMALS] = "morph-without-normals",
    [BV_FINDING_MORPH_WITHOUT_TANGENTS] = "morph-without-tangents",
};

#define COUNT_OF(array) ((int)(sizeof(array) / sizeof((array)[0])))

static const char *name_at(const char *const *names, int count, int value)
{
    return value >= 0 && value < count ? names[value] : NULL;
}

static bool value_of(const char *const *names, int count, const char *name, int *out_value)
{
    for (int i = 0; name && i < count; i++) {
        if (names[i] && strcmp(names[i], name) == 0) {
            *out_value = i;
            return true;
        }
    }
    return false;
}

/* The pair of functions of one enum, both read from its table: bv_X_name and bv_X_from_name. */
#define NAMES_OF(type, prefix, table)                                                              \
    const char *prefix##_name(type value)                                                          \
    {                                                                                              \
        return name_at(table, COUNT_OF(table), (int)value);                                        \
    }                                                                                              \
    bool prefix##_from_name(const char *name, type *out_value)                                     \
    {                                                                                              \
        int value = 0;                                                                             \
        bool known = value_of(table, COUNT_OF(table), name, &value);                               \
        if (known) {                                                                               \
            *out_value = (type)value;                                                              \
        }                                                                                          \
        return known;                                                                              \
    }

NAMES_OF(bv_platform, bv_platform, platform_names)
NAMES_OF(bv_normal_format, bv_normal_format, normal_format_names)
NAMES_OF(bv_shading, bv_shading, shading_names)
NAMES_OF(bv_debug_view, bv_debug_view, debug_view_names)
NAMES_OF(bv_tone_map, bv_tone_map, tone_map_names)
NAMES_OF(bv_sky, bv_sky, sky_names)

const char *bv_green_convention_name(bv_green_convention green)
{
    return name_at(green_convention_names, COUNT_OF(green_convention_names), (int)green);
}

const char *bv_finding_code_name(bv_finding_code code)
{
    return name_at(finding_code_names, COUNT_OF(finding_code_names), (int)code);
}

const char *bv_image_use_name(bv_image_use use)
{
    switch (use) {
    case BV_IMAGE_USE_BASE_COLOR: return "base-color";
    case BV_IMAGE_USE_METALLIC_ROUGHNESS: return "metallic-roughness";
    case BV_IMAGE_USE_NORMAL: return "normal";
    case BV_IMAGE_USE_OCCLUSION: return "occlusion";
    case BV_IMAGE_USE_EMISSIVE: return "emissive";
    }
    return NULL;
}
