#include "inspect_extensions.h"

#include <string.h>

typedef struct known_extension {
    const char *name, *effect;
} known_extension;

/* The ratified Khronos extensions and the common EXT ones (github.com/KhronosGroup/glTF,
 * extensions/), as far as a renderer without them draws differently. */
static const known_extension known[] = {
    {"KHR_materials_diffuse_transmission", "diffuse transmission is not drawn: thin leaves and "
                                           "paper render opaque"},
    {"KHR_materials_pbrSpecularGlossiness", "drawn with the material's metallic-roughness values "
                                            "(or glTF's defaults), not its specular-glossiness ones"},
    {"KHR_texture_basisu", "KTX2 textures are not read: materials use the fallback image, if any"},
    {"EXT_texture_webp", "WebP textures are not read: materials use the fallback image, if any"},
    {"EXT_texture_avif", "AVIF textures are not read: materials use the fallback image, if any"},
    {"EXT_meshopt_compression", "meshopt-compressed buffers are not decoded: only the fallback "
                                "data, if any, is drawn"},
    {"KHR_animation_pointer", "animations are not played (bumpview draws no animation)"},
    {"KHR_xmp_json_ld", "metadata only: no effect on the render"},
    {"KHR_xmp", "metadata only: no effect on the render"},
};

const char *bvi_extension_effect(const char *name)
{
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++) {
        if (strcmp(known[i].name, name) == 0) {
            return known[i].effect;
        }
    }
    return "unknown to bumpview: whatever it adds is not drawn";
}
