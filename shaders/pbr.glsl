// The glTF 2.0 metallic-roughness BRDF (specification, Appendix B): Lambertian diffuse, GGX
// microfacet distribution, the height-correlated Smith visibility term and Schlick's Fresnel,
// mixed between dielectric (F0 = 0.04) and metal (F0 = base colour) by metallic.

const float BV_PI = 3.14159265358979;

struct bv_pbr_surface {
    vec3 base;        // linear base colour
    float metallic;
    float alpha;      // roughness squared (the "perceptual" roughness, squared: Appendix B)
    vec3 n, v;        // shading normal and direction toward the eye, unit
};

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
    vec3 f0 = mix(vec3(0.04), s.base, s.metallic);
    vec3 f = bv_fresnel(f0, v_dot_h);
    vec3 c_diff = mix(s.base, vec3(0.0), s.metallic);
    vec3 diffuse = (1.0 - f) * c_diff / BV_PI;
    vec3 specular = f * bv_ggx_distribution(n_dot_h, s.alpha) *
                    bv_smith_visibility(n_dot_l, n_dot_v, s.alpha);
    return (diffuse + specular) * radiance * n_dot_l;
}

// The ambient term when the scene brings no environment: a uniform sky of `level`, diffuse from
// c_diff and specular from the Fresnel at normal incidence blended toward 1 at grazing angles.
vec3 bv_pbr_ambient(bv_pbr_surface s, float level)
{
    vec3 f0 = mix(vec3(0.04), s.base, s.metallic);
    vec3 f = bv_fresnel(f0, clamp(abs(dot(s.n, s.v)), 0.0, 1.0));
    vec3 c_diff = mix(s.base, vec3(0.0), s.metallic);
    return level * ((1.0 - f) * c_diff + f * (1.0 - 0.7 * s.alpha));
}

// ACES filmic, Stephen Hill's fit of the RRT and ODT (the Khronos Sample Viewer's TONEMAP_ACES):
// into ACES's AP1 space with the RRT's saturation, the fitted curve, back to linear sRGB.
vec3 bv_tone_map_aces(vec3 color)
{
    const mat3 to_ap1 = mat3(0.59719, 0.07600, 0.02840,
                             0.35458, 0.90834, 0.13383,
                             0.04823, 0.01566, 0.83777);
    const mat3 from_ap1 = mat3(1.60475, -0.10208, -0.00327,
                               -0.53108, 1.10813, -0.07276,
                               -0.07367, -0.00605, 1.07602);
    vec3 v = to_ap1 * color;
    v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
    return clamp(from_ap1 * v, 0.0, 1.0);
}

// Khronos PBR Neutral tone mapping (Khronos 3D Commerce, 2024): colours up to 0.76 pass
// unchanged, so base colours render as authored; brighter ones roll off toward white.
vec3 bv_tone_map_neutral(vec3 color)
{
    const float start = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start) {
        return color;
    }
    const float d = 1.0 - start;
    float new_peak = 1.0 - d * d / (peak + d - start);
    color *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(color, vec3(new_peak), g);
}
