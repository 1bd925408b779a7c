#include "layer_uniforms_lightpath.h"

#include <math.h>

bool bvi_lightpath_transmissive(const bvi_material *m)
{
    return !m->unlit && m->transmission_factor > 0.0f;
}

/* A layer is drawn only where it changes something: a zero factor or strength is the
 * extension's "off" (its default), and volume and dispersion act only on transmitted light. */
uint64_t bvi_lightpath_features(const bvi_material *m, bool pbr, bool linear_output)
{
    if (!pbr || m->unlit) {
        return 0;
    }
    uint64_t features = linear_output ? BVI_FEATURE_LINEAR_OUTPUT : 0;
    bool transmission = bvi_lightpath_transmissive(m) && !linear_output;
    bool volume = transmission && (m->thickness_factor > 0.0f || isfinite(m->attenuation_distance));
    features |= transmission ? BVI_FEATURE_TRANSMISSION : 0;
    features |= volume ? BVI_FEATURE_VOLUME : 0;
    features |= volume && m->thickness_factor > 0.0f && m->dispersion > 0.0f ? BVI_FEATURE_DISPERSION : 0;
    features |= m->iridescence_factor > 0.0f ? BVI_FEATURE_IRIDESCENCE : 0;
    features |= m->anisotropy_strength > 0.0f ? BVI_FEATURE_ANISOTROPY : 0;
    return features;
}

void bvi_lightpath_set_uniforms(const bvi_program *p, const bvi_material *m)
{
    if (p->features & BVI_FEATURE_TRANSMISSION) {
        glUniform1f(p->u_transmission_factor, m->transmission_factor);
    }
    if (p->features & BVI_FEATURE_VOLUME) {
        glUniform1f(p->u_thickness_factor, m->thickness_factor);
        glUniform3fv(p->u_attenuation_color, 1, m->attenuation_color);
        /* The shader's 0 is the spec's infinity (no attenuation). */
        glUniform1f(p->u_attenuation_distance, isfinite(m->attenuation_distance) ? m->attenuation_distance : 0.0f);
    }
    if (p->features & BVI_FEATURE_DISPERSION) {
        glUniform1f(p->u_dispersion, m->dispersion);
    }
    if (p->features & BVI_FEATURE_IRIDESCENCE) {
        glUniform1f(p->u_iridescence_factor, m->iridescence_factor);
        glUniform1f(p->u_iridescence_ior, m->iridescence_ior);
        glUniform2f(p->u_iridescence_thickness, m->iridescence_thickness_min, m->iridescence_thickness_max);
    }
    if (p->features & BVI_FEATURE_ANISOTROPY) {
        glUniform1f(p->u_anisotropy_strength, m->anisotropy_strength);
        glUniform2f(p->u_anisotropy_rotation, cosf(m->anisotropy_rotation), sinf(m->anisotropy_rotation));
    }
}
