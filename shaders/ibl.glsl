// Image-based lighting: the environment's light as the BRDF sees it, by the split-sum
// approximation (Karis 2013). Specular from a GGX-prefiltered cube-map chain whose level i holds
// perceptual roughness i / (levels - 1), sheen from a Charlie-prefiltered chain, diffuse from the
// irradiance in 9 spherical-harmonic coefficients, and the directional albedo of both lobes from
// one lookup table. Without ENVIRONMENT the same functions return the uniform ambient, so that the
// material layers light the same way with or without an environment.

uniform float u_ambient;      // the uniform sky without an environment (and Phong's ambient)
uniform sampler2D u_brdf_lut;  // R, G: GGX scale and bias of F0; B: Charlie albedo (N.V, roughness)

#ifdef ENVIRONMENT
uniform samplerCube u_environment_specular;
uniform samplerCube u_environment_sheen;
uniform float u_environment_specular_lod; // levels - 1 of each chain
uniform float u_environment_sheen_lod;
uniform vec3 u_environment_sh[9];         // irradiance / pi, times the intensity
uniform float u_environment_intensity;
uniform mat3 u_environment_rotation;      // world direction -> the environment's own
#endif

#ifdef ENVIRONMENT
// A prefiltered chain's radiance along r at a roughness (level roughness x (levels - 1)).
vec3 bv_ibl_chain(samplerCube chain, float lod_max, vec3 r, float roughness)
{
    float lod = clamp(roughness, 0.0, 1.0) * lod_max;
    return u_environment_intensity * textureLod(chain, u_environment_rotation * r, lod).rgb;
}
#endif

vec3 bv_ibl_specular(vec3 r, float perceptual_roughness)
{
#ifdef ENVIRONMENT
    return bv_ibl_chain(u_environment_specular, u_environment_specular_lod, r, perceptual_roughness);
#else
    return vec3(u_ambient);
#endif
}

vec3 bv_ibl_sheen(vec3 r, float sheen_roughness)
{
#ifdef ENVIRONMENT
    return bv_ibl_chain(u_environment_sheen, u_environment_sheen_lod, r, sheen_roughness);
#else
    return vec3(u_ambient);
#endif
}

// The light a Lambertian surface of albedo 1 facing n reflects (irradiance / pi).
vec3 bv_ibl_irradiance(vec3 n)
{
#ifdef ENVIRONMENT
    vec3 d = u_environment_rotation * n;
    vec3 e = u_environment_sh[0] * 0.282095
           + u_environment_sh[1] * (0.488603 * d.y)
           + u_environment_sh[2] * (0.488603 * d.z)
           + u_environment_sh[3] * (0.488603 * d.x)
           + u_environment_sh[4] * (1.092548 * d.x * d.y)
           + u_environment_sh[5] * (1.092548 * d.y * d.z)
           + u_environment_sh[6] * (0.315392 * (3.0 * d.z * d.z - 1.0))
           + u_environment_sh[7] * (1.092548 * d.x * d.z)
           + u_environment_sh[8] * (0.546274 * (d.x * d.x - d.y * d.y));
    return max(e, vec3(0.0));
#else
    return vec3(u_ambient);
#endif
}

// The lookup table is sampled at texel centres over [0, 1] in both axes.
vec3 bv_brdf_lut(float n_dot_v, float roughness)
{
    vec2 size = vec2(textureSize(u_brdf_lut, 0));
    vec2 uv = clamp(vec2(n_dot_v, roughness), 0.0, 1.0);
    return texture(u_brdf_lut, (uv * (size - 1.0) + 0.5) / size).rgb;
}

vec2 bv_brdf_lut_ggx(float n_dot_v, float perceptual_roughness)
{
    return bv_brdf_lut(n_dot_v, perceptual_roughness).rg;
}

float bv_brdf_lut_charlie(float n_dot_v, float sheen_roughness)
{
    return bv_brdf_lut(n_dot_v, sheen_roughness).b;
}

// The share of the environment's light that a GGX lobe of this F0 reflects toward the eye, with
// the energy lost to multiple scattering added back (Fdez-Aguera, "A Multiple-Scattering
// Microfacet Model for Real-Time Image-based Lighting", 2019), so that rough metals keep their
// brightness: in a white furnace a white metal reflects 1 at every roughness. F90 is 1; Fresnel's
// rise toward grazing angles is limited by the roughness (the paper's Fr term).
vec3 bv_ibl_ggx_fresnel(float n_dot_v, float perceptual_roughness, vec3 f0, float specular_weight)
{
    vec2 ab = bv_brdf_lut_ggx(n_dot_v, perceptual_roughness);
    vec3 fr = max(vec3(1.0 - perceptual_roughness), f0) - f0;
    vec3 k_s = f0 + fr * pow(1.0 - n_dot_v, 5.0);
    vec3 single = specular_weight * (k_s * ab.x + ab.y);
    float multiple_energy = 1.0 - (ab.x + ab.y);
    vec3 f_average = specular_weight * (f0 + (1.0 - f0) / 21.0);
    vec3 multiple = multiple_energy * single * f_average / (1.0 - f_average * multiple_energy);
    return single + multiple;
}
