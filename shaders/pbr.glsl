// The glTF 2.0 metallic-roughness BRDF (specification, Appendix B): Lambertian diffuse, GGX
// microfacet distribution, the height-correlated Smith visibility term and Schlick's Fresnel,
// mixed between dielectric (F0 = 0.04) and metal (F0 = base colour) by metallic.

const float BV_PI = 3.14159265358979;

struct bv_pbr_surface {
    vec3 base;        // linear base colour
    float metallic;
    float alpha;      // roughness squared (the "perceptual" roughness, squared: Appendix B)
    vec3 n, v;        // shading normal and direction toward the eye, unit
    float perceptual_roughness;
    // The dielectric's reflectance at normal incidence and its specular weight (the defaults:
    // 0.04 and 1, i.e. ior 1.5; KHR_materials_ior and _specular change them).
    vec3 f0_dielectric;
    float specular_weight;
};

bv_pbr_surface bv_pbr_surface_make(vec3 base, float metallic, float perceptual_roughness, vec3 n, vec3 v)
{
    return bv_pbr_surface(base, metallic, perceptual_roughness * perceptual_roughness, n, v,
                          perceptual_roughness, vec3(0.04), 1.0);
}

// Appendix B.3.2: F = F0 + (1 - F0) (1 - |V.H|)^5
vec3 bv_fresnel(vec3 f0, float v_dot_h)
{
    return f0 + (1.0 - f0) * pow(clamp(1.0 - v_dot_h, 0.0, 1.0), 5.0);
}

// Appendix B.3.2: D = a^2 / (pi ((N.H)^2 (a^2 - 1) + 1)^2)
float bv_ggx_distribution(float n_dot_h, float alpha)
{
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (BV_PI * d * d);
}

// Appendix B.3.2: the height-correlated Smith term folded with the 4 N.L N.V denominator.
float bv_smith_visibility(float n_dot_l, float n_dot_v, float alpha)
{
    float a2 = alpha * alpha;
    float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    float sum = gv + gl;
    return sum > 0.0 ? 0.5 / sum : 0.0;
}

// Radiance reflected toward the eye from light arriving along `l` with `radiance`.
vec3 bv_pbr_light(bv_pbr_surface s, vec3 l, vec3 radiance)
{
    vec3 h = normalize(l + s.v);
    float n_dot_l = clamp(dot(s.n, l), 0.0, 1.0);
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
    float n_dot_h = clamp(dot(s.n, h), 0.0, 1.0);
    float v_dot_h = clamp(dot(s.v, h), 0.0, 1.0);
    // Schlick's Fresnel is linear in F0, so mixing the lobes' Fresnels by metallic is mixing
    // their F0s; the dielectric's is scaled by its specular weight (KHR_materials_specular).
    vec3 f = mix(s.specular_weight * bv_fresnel(s.f0_dielectric, v_dot_h), bv_fresnel(s.base, v_dot_h),
                 s.metallic);
    vec3 c_diff = mix(s.base, vec3(0.0), s.metallic);
    vec3 diffuse = (1.0 - f) * c_diff / BV_PI;
    vec3 specular = f * bv_ggx_distribution(n_dot_h, s.alpha) *
                    bv_smith_visibility(n_dot_l, n_dot_v, s.alpha);
    return (diffuse + specular) * radiance * n_dot_l;
}

// The ambient term when the view has no environment: a uniform sky of `level`, diffuse from
// c_diff and specular from the Fresnel at normal incidence blended toward 1 at grazing angles.
vec3 bv_pbr_ambient(bv_pbr_surface s, float level)
{
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 0.0, 1.0);
    vec3 f = mix(s.specular_weight * bv_fresnel(s.f0_dielectric, n_dot_v), bv_fresnel(s.base, n_dot_v),
                 s.metallic);
    vec3 c_diff = mix(s.base, vec3(0.0), s.metallic);
    return level * ((1.0 - f) * c_diff + f * (1.0 - 0.7 * s.alpha));
}

// Light from the environment (ibl.glsl) reflected toward the eye, as glTF's Appendix B mixes
// the lobes: the dielectric's diffuse and specular blended by its Fresnel (the light a lobe does
// not reflect goes to the other, so energy is conserved), mixed with the metal's by metallic.
vec3 bv_pbr_environment(bv_pbr_surface s)
{
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
    vec3 r = reflect(-s.v, s.n);
    vec3 specular = bv_ibl_specular(r, s.perceptual_roughness);
    vec3 diffuse = bv_ibl_irradiance(s.n) * s.base;
    vec3 f_dielectric = bv_ibl_ggx_fresnel(n_dot_v, s.perceptual_roughness, s.f0_dielectric,
                                           s.specular_weight);
    vec3 f_metal = bv_ibl_ggx_fresnel(n_dot_v, s.perceptual_roughness, s.base, 1.0);
    vec3 dielectric = mix(diffuse, specular, f_dielectric);
    return mix(dielectric, specular * f_metal, s.metallic);
}
