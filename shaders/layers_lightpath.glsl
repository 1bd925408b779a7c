// The light-path material layers (KHR_materials_anisotropy, _iridescence, _transmission, _volume,
// _dispersion), each compiled only into the variants whose feature #define it is under. The
// formulas are the extensions' (github.com/KhronosGroup/glTF, extensions/2.0/Khronos); where a
// spec leaves a choice, the Khronos Sample Viewer's is followed. bump.frag calls these at its
// hooks; directions are world space.

#ifdef ANISOTROPY
uniform float u_anisotropy_strength;
uniform vec2 u_anisotropy_rotation; // cos and sin of anisotropyRotation
#ifdef HAS_ANISOTROPY_TEXTURE
uniform sampler2D u_anisotropy_texture; // linear: RG direction in [-1, 1], B strength
#endif

struct bv_anisotropy {
    vec3 t, b;      // the direction of the longer (rougher) lobe, and across it
    float strength; // in [0, 1]
};

// The extension's direction: the texture's RG (default +X of tangent space) rotated
// counter-clockwise by anisotropyRotation, through the TBN; strength times the texture's B.
bv_anisotropy bv_anisotropy_at(bv_frame frame, vec2 uv)
{
    vec2 direction = vec2(1.0, 0.0);
    float strength = u_anisotropy_strength;
#ifdef HAS_ANISOTROPY_TEXTURE
    vec3 texel = texture(u_anisotropy_texture, uv).rgb;
    vec2 stored = texel.rg * 2.0 - 1.0;
    direction = dot(stored, stored) > 1e-8 ? normalize(stored) : direction;
    strength *= texel.b;
#endif
    vec2 c = u_anisotropy_rotation;
    direction = vec2(c.x * direction.x - c.y * direction.y, c.y * direction.x + c.x * direction.y);
    bv_anisotropy a;
    a.t = normalize(mat3(frame.t, frame.b, frame.n) * vec3(direction, 0.0));
    a.b = normalize(cross(frame.n, a.t));
    a.strength = clamp(strength, 0.0, 1.0);
    return a;
}

// The spec's alpha along the direction: mix(alpha, 1, strength^2); across it alpha itself.
float bv_anisotropy_alpha_t(bv_anisotropy a, float alpha)
{
    return mix(alpha, 1.0, a.strength * a.strength);
}

// Anisotropic GGX (the spec, after Filament): D = 1 / (pi at ab ((T.H/at)^2 + (B.H/ab)^2 + N.H^2)^2)
// and the height-correlated Smith visibility with each direction's alpha.
vec3 bv_anisotropic_specular(bv_anisotropy a, vec3 n, vec3 v, vec3 l, float alpha, vec3 f)
{
    vec3 h = normalize(l + v);
    float at = max(bv_anisotropy_alpha_t(a, alpha), 1e-3), ab = max(alpha, 1e-3);
    float n_dot_l = clamp(dot(n, l), 0.0, 1.0), n_dot_v = clamp(abs(dot(n, v)), 1e-4, 1.0);
    vec3 hs = vec3(dot(a.t, h) / at, dot(a.b, h) / ab, clamp(dot(n, h), 0.0, 1.0));
    float s = dot(hs, hs);
    float d = 1.0 / (BV_PI * at * ab * s * s);
    float gv = n_dot_l * length(vec3(at * dot(a.t, v), ab * dot(a.b, v), n_dot_v));
    float gl = n_dot_v * length(vec3(at * dot(a.t, l), ab * dot(a.b, l), n_dot_l));
    float visibility = clamp(0.5 / max(gv + gl, 1e-8), 0.0, 1.0);
    return f * d * visibility;
}

// The environment's lookup direction for an anisotropic lobe (Filament's bent normal, which
// the Sample Viewer uses): the normal bent toward the plane across the grain, the more the
// stronger the anisotropy and the smoother the surface.
vec3 bv_anisotropic_reflection(bv_anisotropy a, vec3 n, vec3 v, float perceptual_roughness)
{
    vec3 grain_tangent = cross(a.b, v);
    vec3 grain_normal = cross(grain_tangent, a.b);
    float bend = 1.0 - a.strength * (1.0 - perceptual_roughness);
    bend *= bend;
    vec3 bent = normalize(mix(grain_normal, n, bend * bend));
    return reflect(-v, bent);
}
#endif

#ifdef IRIDESCENCE
uniform float u_iridescence_factor;
uniform float u_iridescence_ior;
uniform vec2 u_iridescence_thickness; // minimum and maximum, nanometres
#ifdef HAS_IRIDESCENCE_TEXTURE
uniform sampler2D u_iridescence_texture;           // linear, R
#endif
#ifdef HAS_IRIDESCENCE_THICKNESS_TEXTURE
uniform sampler2D u_iridescence_thickness_texture; // linear, G
#endif

float bv_iridescence_factor_at(vec2 uv)
{
    float factor = u_iridescence_factor;
#ifdef HAS_IRIDESCENCE_TEXTURE
    factor *= texture(u_iridescence_texture, uv).r;
#endif
    return factor;
}

// The film's thickness: between the minimum and maximum by the texture's G, the maximum
// without a texture (the extension's rule).
float bv_iridescence_thickness_at(vec2 uv)
{
#ifdef HAS_IRIDESCENCE_THICKNESS_TEXTURE
    return mix(u_iridescence_thickness.x, u_iridescence_thickness.y,
               texture(u_iridescence_thickness_texture, uv).g);
#else
    return u_iridescence_thickness.y;
#endif
}

// Belcour and Barla 2017, "A Practical Extension to Microfacet Theory for the Modeling of Varying
// Iridescence", section 4: a Fourier term of the film's phase, integrated against the CIE 1931
// matching functions (their Gaussian fit, the paper's supplement), then XYZ to linear sRGB.
vec3 bv_film_sensitivity(float opd_nm, vec3 shift)
{
    float phase = 2.0 * BV_PI * opd_nm * 1.0e-9;
    const vec3 amplitude = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
    const vec3 centre = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
    const vec3 variance = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
    vec3 xyz = amplitude * sqrt(2.0 * BV_PI * variance) * cos(centre * phase + shift) *
               exp(-phase * phase * variance);
    xyz.x += 9.7470e-14 * sqrt(2.0 * BV_PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) *
             exp(-4.5282e+09 * phase * phase);
    xyz /= 1.0685e-7;
    const mat3 xyz_to_srgb = mat3(3.2404542, -0.9692660, 0.0556434,
                                  -1.5371385, 1.8760108, -0.2040259,
                                  -0.4985314, 0.0415560, 1.0572252);
    return xyz_to_srgb * xyz;
}

float bv_schlick1(float f0, float cos_theta)
{
    return f0 + (1.0 - f0) * pow(clamp(1.0 - cos_theta, 0.0, 1.0), 5.0);
}

vec3 bv_schlick3(vec3 f0, float cos_theta)
{
    return f0 + (1.0 - f0) * pow(clamp(1.0 - cos_theta, 0.0, 1.0), 5.0);
}

// The Fresnel reflectance of air (ior 1), a film of `film_ior` and `thickness_nm`, and the base
// whose normal-incidence reflectance is f0, at cos_theta: the Airy series to its second order
// (the paper's eq. 11), each interface by Schlick as the Sample Viewer does. The film fades out
// below 30 nm so that a zero thickness is the base alone.
vec3 bv_thin_film_fresnel(float film_ior, float thickness_nm, float cos_theta, vec3 f0)
{
    float film = mix(1.0, film_ior, smoothstep(0.0, 0.03, thickness_nm));
    float sin2_sq = (1.0 - cos_theta * cos_theta) / (film * film);
    if (sin2_sq >= 1.0) {
        return vec3(1.0); // total internal reflection in the film
    }
    float cos2 = sqrt(1.0 - sin2_sq);
    float r0 = (film - 1.0) / (film + 1.0);
    float r12 = bv_schlick1(r0 * r0, cos_theta);
    float t121 = 1.0 - r12;
    float phi21 = film < 1.0 ? 0.0 : BV_PI; // a reflection inside the film on its way back out
    vec3 root_f0 = sqrt(clamp(f0, 0.0, 0.9999));
    vec3 base_ior = (1.0 + root_f0) / (1.0 - root_f0);
    vec3 r1 = (base_ior - film) / (base_ior + film);
    vec3 r23 = bv_schlick3(r1 * r1, cos2);
    vec3 phi23 = mix(vec3(0.0), vec3(BV_PI), lessThan(base_ior, vec3(film)));
    float opd = 2.0 * film * thickness_nm * cos2;
    vec3 phi = vec3(phi21) + phi23;
    vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
    vec3 rs = t121 * t121 * r23 / (1.0 - r123);
    vec3 reflectance = r12 + rs;
    vec3 cm = rs - t121;
    for (int m = 1; m <= 2; m++) {
        cm *= sqrt(r123);
        reflectance += cm * 2.0 * bv_film_sensitivity(float(m) * opd, float(m) * phi);
    }
    return max(reflectance, vec3(0.0));
}
#endif

#ifdef TRANSMISSION
uniform float u_transmission_factor;
#ifdef HAS_TRANSMISSION_TEXTURE
uniform sampler2D u_transmission_texture; // linear, R
#endif
uniform sampler2D u_transmission_framebuffer; // the opaque scene behind, linear, mipmapped
uniform float u_transmission_levels;          // log2 of the framebuffer's width
uniform mat4 u_model;
uniform mat4 u_view_projection;

float bv_transmission_at(vec2 uv)
{
    float factor = u_transmission_factor;
#ifdef HAS_TRANSMISSION_TEXTURE
    factor *= texture(u_transmission_texture, uv).r;
#endif
    return factor;
}

#ifdef VOLUME
uniform float u_thickness_factor;
uniform vec3 u_attenuation_color;
uniform float u_attenuation_distance; // 0: infinite (no attenuation)
#ifdef HAS_THICKNESS_TEXTURE
uniform sampler2D u_thickness_texture; // linear, G
#endif
#endif
#ifdef DISPERSION
uniform float u_dispersion; // 20 / Abbe number
#endif

// The Sample Viewer's blur of the refracted scene: ior 1 does not blur (light passes straight),
// from ior 1.5 on the full roughness does.
float bv_ior_roughness(float perceptual_roughness, float ior)
{
    return perceptual_roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0);
}

// The opaque scene at world point p, as the framebuffer holds it, blurred by roughness.
vec3 bv_transmitted_at(vec3 p, float perceptual_roughness, float ior)
{
    vec4 clip = u_view_projection * vec4(p, 1.0);
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    float lod = u_transmission_levels * bv_ior_roughness(perceptual_roughness, ior);
    return textureLod(u_transmission_framebuffer, uv, lod).rgb;
}

// KHR_materials_volume: the refracted ray through a volume of the material's thickness (in the
// mesh's units: scaled by the model matrix's axes) leaves it at p + the returned offset. A
// thin-walled material (thickness 0) does not displace the ray.
vec3 bv_volume_ray(vec3 n, vec3 v, float thickness, float ior)
{
    vec3 refracted = normalize(refract(-v, n, 1.0 / ior));
    vec3 scale = vec3(length(u_model[0].xyz), length(u_model[1].xyz), length(u_model[2].xyz));
    return refracted * thickness * scale;
}

// Beer-Lambert: transmittance exp(-sigma d) with sigma = -ln(attenuationColor) / attenuationDistance,
// so that light that travels attenuationDistance keeps attenuationColor.
vec3 bv_volume_attenuation(float distance)
{
#ifdef VOLUME
    if (u_attenuation_distance > 0.0) {
        vec3 sigma = -log(max(u_attenuation_color, vec3(1e-6))) / u_attenuation_distance;
        return exp(-sigma * distance);
    }
#endif
    return vec3(1.0);
}

float bv_volume_thickness_at(vec2 uv)
{
#ifdef VOLUME
    float thickness = u_thickness_factor;
#ifdef HAS_THICKNESS_TEXTURE
    thickness *= texture(u_thickness_texture, uv).g;
#endif
    return thickness;
#else
    return 0.0;
#endif
}

// The light that comes through the surface toward the eye, before the base colour and the
// surface's Fresnel: the opaque scene along the refracted ray, attenuated by the volume; with
// dispersion, one ray per channel at the spec's iors (ior -+ (ior - 1) 0.025 dispersion).
vec3 bv_refracted_light(vec3 p, vec3 n, vec3 v, float perceptual_roughness, float ior, float thickness)
{
    vec3 iors = vec3(ior);
#ifdef DISPERSION
    float half_spread = (ior - 1.0) * 0.025 * u_dispersion;
    iors = vec3(max(ior - half_spread, 1.0), ior, ior + half_spread);
#endif
    vec3 light;
    vec3 ray = bv_volume_ray(n, v, thickness, iors.g);
    light = bv_transmitted_at(p + ray, perceptual_roughness, iors.g);
#ifdef DISPERSION
    vec3 ray_r = bv_volume_ray(n, v, thickness, iors.r), ray_b = bv_volume_ray(n, v, thickness, iors.b);
    light.r = bv_transmitted_at(p + ray_r, perceptual_roughness, iors.r).r;
    light.b = bv_transmitted_at(p + ray_b, perceptual_roughness, iors.b).b;
#endif
    return light * bv_volume_attenuation(length(ray));
}

// A light's transmission lobe (the Sample Viewer's): GGX around the light mirrored through the
// surface, so that a light behind a thin rough panel shines through it.
vec3 bv_punctual_transmission(vec3 n, vec3 v, vec3 l, float alpha, float ior, vec3 base)
{
    float a = bv_ior_roughness(alpha, ior);
    vec3 mirrored = normalize(l - 2.0 * n * dot(l, n));
    vec3 h = normalize(mirrored + v);
    float d = bv_ggx_distribution(clamp(dot(n, h), 0.0, 1.0), max(a, 1e-3));
    float vis = bv_smith_visibility(clamp(dot(n, mirrored), 0.0, 1.0), clamp(dot(n, v), 1e-4, 1.0), max(a, 1e-3));
    return base * d * vis;
}
#endif

#if defined(TRANSMISSION) || defined(IRIDESCENCE) || defined(ANISOTROPY)
#define BV_LIGHTPATH 1
// The layers' state at the fragment, gathered once (bump.frag's hook) and used by every light
// and the environment or ambient term.
struct bv_lightpath {
    float ior;                   // KHR_materials_ior's (1.5 without it)
    float transmission;          // the share of the dielectric's diffuse that is transmitted
    vec3 transmitted;            // the refracted scene, attenuated, before base colour and Fresnel
    float iridescence;
    vec3 iridescence_dielectric; // the film's Fresnel at N.V over the dielectric base
    vec3 iridescence_metal;      // and over the metal
#ifdef ANISOTROPY
    bv_anisotropy anisotropy;
#endif
};

// bv_pbr_light with the layers: anisotropic GGX; the film's Fresnel in place of Schlick's (the
// Sample Viewer evaluates the film once, at N.V, and mixes by the factor); and light from
// behind a transmissive surface through its mirrored lobe, in place of the diffuse it transmits.
vec3 bv_lightpath_light(bv_pbr_surface s, bv_lightpath lp, vec3 geometric_n, vec3 l, vec3 radiance)
{
    vec3 h = normalize(l + s.v);
    float n_dot_l = clamp(dot(s.n, l), 0.0, 1.0);
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
    vec3 f0 = mix(s.f0_dielectric, s.base, s.metallic);
    vec3 f = bv_fresnel(f0, clamp(dot(s.v, h), 0.0, 1.0));
#ifdef IRIDESCENCE
    f = mix(f, mix(lp.iridescence_dielectric, lp.iridescence_metal, s.metallic), lp.iridescence);
#endif
    float facing = step(0.0, dot(geometric_n, l));
    vec3 c_diff = mix(s.base, vec3(0.0), s.metallic);
    vec3 diffuse = facing * c_diff / BV_PI * n_dot_l;
#ifdef TRANSMISSION
    vec3 through = (1.0 - facing) * (1.0 - s.metallic) *
                   bv_punctual_transmission(s.n, s.v, l, s.alpha, lp.ior, s.base);
    diffuse = mix(diffuse, through, lp.transmission);
#endif
#ifdef ANISOTROPY
    vec3 specular = bv_anisotropic_specular(lp.anisotropy, s.n, s.v, l, s.alpha, f) * n_dot_l;
#else
    float n_dot_h = clamp(dot(s.n, h), 0.0, 1.0);
    vec3 specular = f * bv_ggx_distribution(n_dot_h, s.alpha) * bv_smith_visibility(n_dot_l, n_dot_v, s.alpha) *
                    n_dot_l;
#endif
    return ((1.0 - f) * diffuse + facing * specular) * radiance;
}

// The light from all around with the layers: bv_pbr_environment's mix of the lobes (or
// bv_pbr_ambient's uniform sky without an environment) with the transmitted scene in place of
// the diffuse it replaces, the film's Fresnel, and the anisotropic lobe's bent reflection.
vec3 bv_lightpath_surround(bv_pbr_surface s, bv_lightpath lp)
{
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
#ifdef ENVIRONMENT
    vec3 r = reflect(-s.v, s.n);
#ifdef ANISOTROPY
    r = bv_anisotropic_reflection(lp.anisotropy, s.n, s.v, s.perceptual_roughness);
#endif
    vec3 specular = bv_ibl_specular(r, s.perceptual_roughness);
    vec3 diffuse = bv_ibl_irradiance(s.n) * s.base;
    vec3 f_dielectric = bv_ibl_ggx_fresnel(n_dot_v, s.perceptual_roughness, s.f0_dielectric, s.specular_weight);
    vec3 f_metal = bv_ibl_ggx_fresnel(n_dot_v, s.perceptual_roughness, s.base, 1.0);
#else
    vec3 specular = vec3(u_ambient * (1.0 - 0.7 * s.alpha));
    vec3 diffuse = u_ambient * s.base;
    vec3 f_dielectric = bv_fresnel(s.f0_dielectric, n_dot_v);
    vec3 f_metal = bv_fresnel(s.base, n_dot_v);
#endif
#ifdef IRIDESCENCE
    f_dielectric = mix(f_dielectric, lp.iridescence_dielectric, lp.iridescence);
    f_metal = mix(f_metal, lp.iridescence_metal, lp.iridescence);
#endif
#ifdef TRANSMISSION
    diffuse = mix(diffuse, lp.transmitted * s.base, lp.transmission);
#endif
    vec3 dielectric = mix(diffuse, specular, f_dielectric);
    return mix(dielectric, specular * f_metal, s.metallic);
}
#endif
