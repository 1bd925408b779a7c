#include "layer_uniforms_coat.h"

uint64_t bvi_coat_features(const bvi_material *material, const bv_view_desc *desc)
{
    if (desc->shading != BV_SHADING_PBR || material->unlit) {
        return 0;
    }
    /* A layer that cannot change a pixel costs no variant: an ior of 1.5 is the base's own
     * 0.04, a clearcoat factor of 0 and a black sheen colour add nothing (their textures only
     * multiply the factors). */
    uint64_t features = 0;
    features |= material->has_ior && material->ior != 1.5f ? BVI_FEATURE_IOR : 0;
    features |= material->has_specular ? BVI_FEATURE_SPECULAR : 0;
    features |= material->has_clearcoat && material->clearcoat_factor > 0.0f ? BVI_FEATURE_CLEARCOAT : 0;
    const float *sheen = material->sheen_color_factor;
    bool sheen_colour = sheen[0] > 0.0f || sheen[1] > 0.0f || sheen[2] > 0.0f;
    features |= material->has_sheen && sheen_colour ? BVI_FEATURE_SHEEN : 0;
    return features;
}

void bvi_coat_set_uniforms(const bvi_program *p, const bvi_material *m)
{
    if (p->features & BVI_FEATURE_IOR) {
        glUniform1f(p->u_ior, m->ior);
    }
    if (p->features & BVI_FEATURE_SPECULAR) {
        glUniform1f(p->u_specular_factor, m->specular_factor);
        glUniform3fv(p->u_specular_color_factor, 1, m->specular_color_factor);
    }
    if (p->features & BVI_FEATURE_CLEARCOAT) {
        glUniform1f(p->u_clearcoat_factor, m->clearcoat_factor);
        glUniform1f(p->u_clearcoat_roughness, m->clearcoat_roughness_factor);
        glUniform1f(p->u_clearcoat_normal_scale, m->clearcoat_normal_scale);
    }
    if (p->features & BVI_FEATURE_SHEEN) {
        glUniform3fv(p->u_sheen_color, 1, m->sheen_color_factor);
        glUniform1f(p->u_sheen_roughness, m->sheen_roughness_factor);
    }
}
