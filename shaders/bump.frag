// Fragment stage of both shading models. SHADING_PBR: the glTF metallic-roughness BRDF (pbr.glsl)
// with punctual lights, the environment (ibl.glsl) or a uniform ambient, and tone mapping
// (tone_map.glsl); otherwise the lecture's surface-space Blinn-Phong. Both
// share one normal-map decode (normal_decode.glsl) and one TBN construction (surface_frame.glsl).
// Only the features the primitive uses are compiled in (the renderer prepends their #defines);
// VIEW_* replaces the lit colour by a debug view.

in vec3 v_world_position;
in vec3 v_world_normal;
in vec4 v_world_tangent;
in vec2 v_uv0;
in vec2 v_uv1;
in vec4 v_color;

// Texture slots, in this order in u_uv_set and u_uv_transform (render/material_slots.c).
#define SLOT_BASE 0
#define SLOT_METALLIC_ROUGHNESS 1
#define SLOT_NORMAL 2
#define SLOT_OCCLUSION 3
#define SLOT_EMISSIVE 4
#define SLOT_SPECULAR 5
#define SLOT_SPECULAR_COLOR 6
#define SLOT_CLEARCOAT 7
#define SLOT_CLEARCOAT_ROUGHNESS 8
#define SLOT_CLEARCOAT_NORMAL 9
#define SLOT_SHEEN_COLOR 10
#define SLOT_SHEEN_ROUGHNESS 11
#define SLOT_TRANSMISSION 12
#define SLOT_THICKNESS 13
#define SLOT_IRIDESCENCE 14
#define SLOT_IRIDESCENCE_THICKNESS 15
#define SLOT_ANISOTROPY 16
#define SLOT_COUNT 17

uniform vec4 u_base_color;        // linear
uniform float u_metallic;
uniform float u_roughness;
uniform float u_normal_scale;     // glTF normalTexture.scale, applied to x and y
uniform float u_occlusion_strength;
uniform vec3 u_emissive;          // factor times KHR_materials_emissive_strength
uniform float u_alpha_cutoff;
uniform float u_shininess;        // Blinn-Phong exponent
uniform float u_exposure;          // 2^EV, PBR only
uniform vec3 u_eye_position;      // world space
uniform float u_error_scale;      // degrees at the top of the error view's scale
uniform float u_green_sign;       // -1 flips the map's green channel (the other convention)

#define MAX_LIGHTS 8
uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];          // 0 directional, 1 point, 2 spot
uniform vec3 u_light_position[MAX_LIGHTS];     // world space
uniform vec3 u_light_direction[MAX_LIGHTS];    // world space, toward the light (directional, spot)
uniform vec3 u_light_radiance[MAX_LIGHTS];     // colour times intensity
uniform float u_light_range[MAX_LIGHTS];       // 0: infinite
uniform vec2 u_light_cone[MAX_LIGHTS];         // spot: scale and offset of cos(angle)

uniform sampler2D u_base_color_texture;         // sRGB, decoded by the sampler
uniform sampler2D u_metallic_roughness_texture; // linear: G roughness, B metallic
uniform sampler2D u_normal_texture;             // linear, in the storage format of the variant
uniform sampler2D u_occlusion_texture;          // linear, R
uniform sampler2D u_emissive_texture;           // sRGB
#ifdef TOKSVIG
uniform sampler2D u_toksvig_texture;            // |mean of the covered normals|, per texel and level
#endif
#ifdef VIEW_ERROR
uniform sampler2D u_reference_normal_texture;   // rgb16f: the float reference
#endif
#ifdef HAS_UV1
uniform int u_uv_set[SLOT_COUNT];
#endif
#ifdef HAS_TEXTURE_TRANSFORM
uniform mat3 u_uv_transform[SLOT_COUNT];                 // KHR_texture_transform, identity where absent
#endif

out vec4 o_color;

vec2 slot_uv(int slot)
{
#ifdef HAS_UV1
    vec2 uv = u_uv_set[slot] == 1 ? v_uv1 : v_uv0;
#else
    vec2 uv = v_uv0;
#endif
#ifdef HAS_TEXTURE_TRANSFORM
    uv = (u_uv_transform[slot] * vec3(uv, 1.0)).xy;
#endif
    return uv;
}

// The map's normal in surface space (z along the surface normal).
vec3 map_normal(vec2 uv)
{
#ifdef HAS_NORMAL_MAP
    vec3 n = bv_decode_normal(texture(u_normal_texture, uv), u_normal_scale);
    return vec3(n.x, n.y * u_green_sign, n.z);
#else
    return vec3(0.0, 0.0, 1.0);
#endif
}

// Debug colours are meant as stored values: undo the framebuffer's sRGB encoding.
vec3 srgb_to_linear(vec3 c)
{
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}

// A heat ramp from black through red and yellow to white, readable at a glance.
vec3 heat(float x)
{
    x = clamp(x, 0.0, 1.0);
    return clamp(vec3(3.0 * x, 3.0 * x - 1.0, 3.0 * x - 2.0), 0.0, 1.0);
}

// Light arriving at `p` from light i: direction toward it and radiance (KHR_lights_punctual).
void light_at(int i, vec3 p, out vec3 l, out vec3 radiance)
{
    radiance = u_light_radiance[i];
    if (u_light_type[i] == 0) {
        l = u_light_direction[i];
        return;
    }
    vec3 to_light = u_light_position[i] - p;
    float d2 = max(dot(to_light, to_light), 1e-8);
    l = to_light * inversesqrt(d2);
    // The extension's range falloff: inverse square, windowed to zero at the range.
    float attenuation = 1.0 / d2;
    if (u_light_range[i] > 0.0) {
        float r = sqrt(d2) / u_light_range[i];
        attenuation *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    if (u_light_type[i] == 2) {
        float t = clamp(dot(u_light_direction[i], l) * u_light_cone[i].x + u_light_cone[i].y, 0.0, 1.0);
        attenuation *= t * t;
    }
    radiance *= attenuation;
}

#ifdef BV_LIGHTPATH
// The light-path layers at this fragment (layers_lightpath.glsl), gathered once for all lights.
bv_lightpath bv_lightpath_at(bv_pbr_surface s, bv_frame frame)
{
    bv_lightpath lp;
#ifdef MATERIAL_IOR
    lp.ior = u_ior; // KHR_materials_ior (layers_coat.glsl)
#else
    lp.ior = 1.5;
#endif
    lp.transmission = 0.0;
    lp.transmitted = vec3(0.0);
    lp.iridescence = 0.0;
    lp.iridescence_dielectric = lp.iridescence_metal = vec3(0.0);
#ifdef TRANSMISSION
    lp.transmission = bv_transmission_at(slot_uv(SLOT_TRANSMISSION));
    float thickness = bv_volume_thickness_at(slot_uv(SLOT_THICKNESS));
    lp.transmitted = bv_refracted_light(v_world_position, s.n, s.v, s.perceptual_roughness, lp.ior, thickness);
#endif
#ifdef IRIDESCENCE
    lp.iridescence = bv_iridescence_factor_at(slot_uv(SLOT_IRIDESCENCE));
    float film = bv_iridescence_thickness_at(slot_uv(SLOT_IRIDESCENCE_THICKNESS));
    float n_dot_v = clamp(dot(s.n, s.v), 0.0, 1.0);
    lp.iridescence_dielectric = bv_thin_film_fresnel(u_iridescence_ior, film, n_dot_v, s.f0_dielectric);
    lp.iridescence_metal = bv_thin_film_fresnel(u_iridescence_ior, film, n_dot_v, s.base);
#endif
#ifdef ANISOTROPY
    lp.anisotropy = bv_anisotropy_at(frame, slot_uv(SLOT_ANISOTROPY));
#endif
    return lp;
}
#endif

void main()
{
    vec4 base = u_base_color;
#ifdef HAS_BASE_COLOR_TEXTURE
    base *= texture(u_base_color_texture, slot_uv(SLOT_BASE));
#endif
#ifdef HAS_VERTEX_COLOR
    base *= v_color;
#endif
#ifdef ALPHA_MASK
    if (base.a < u_alpha_cutoff) {
        discard;
    }
    base.a = 1.0;
#elif !defined(ALPHA_BLEND)
    base.a = 1.0;
#endif

    vec2 normal_uv = slot_uv(SLOT_NORMAL);
    vec3 surface_normal = map_normal(normal_uv);
    bv_frame frame = bv_build_frame(v_world_position, v_world_normal, v_world_tangent, normal_uv,
                                    surface_normal);
    vec3 n = frame.shading;
    vec3 v = normalize(u_eye_position - v_world_position);

#if defined(VIEW_NORMAL)
    o_color = vec4(srgb_to_linear(n * 0.5 + 0.5), 1.0);
#elif defined(VIEW_TANGENT)
    o_color = vec4(srgb_to_linear(frame.t * 0.5 + 0.5), 1.0);
#elif defined(VIEW_BITANGENT)
    o_color = vec4(srgb_to_linear(frame.b * 0.5 + 0.5), 1.0);
#elif defined(VIEW_UV0)
    o_color = vec4(srgb_to_linear(vec3(fract(v_uv0), 0.0)), 1.0);
#elif defined(VIEW_NORMAL_TEXEL)
#ifdef HAS_NORMAL_MAP
    o_color = vec4(srgb_to_linear(texture(u_normal_texture, normal_uv).rgb), 1.0);
#else
    o_color = vec4(srgb_to_linear(vec3(0.5, 0.5, 1.0)), 1.0);
#endif
#elif defined(VIEW_TANGENT_NORMAL)
    o_color = vec4(srgb_to_linear(surface_normal * 0.5 + 0.5), 1.0);
#elif defined(VIEW_ERROR)
#ifdef HAS_NORMAL_MAP
    vec3 stored = bv_decode_normal(texture(u_normal_texture, normal_uv), 1.0);
    vec3 reference = normalize(texture(u_reference_normal_texture, normal_uv).rgb);
    float angle = degrees(acos(clamp(dot(stored, reference), -1.0, 1.0)));
    o_color = vec4(srgb_to_linear(heat(angle / u_error_scale)), 1.0);
#else
    o_color = vec4(0.0, 0.0, 0.0, 1.0);
#endif
#elif defined(VIEW_ANISOTROPY)
    // KHR_materials_anisotropy's direction in world space; grey where the material has none.
#ifdef ANISOTROPY
    o_color = vec4(srgb_to_linear(bv_anisotropy_at(frame, slot_uv(SLOT_ANISOTROPY)).t * 0.5 + 0.5), 1.0);
#else
    o_color = vec4(srgb_to_linear(vec3(0.5)), 1.0);
#endif
#elif defined(UNLIT)
    // KHR_materials_unlit: the base colour is the output.
    o_color = base;
#else
    float occlusion = 1.0;
#ifdef HAS_OCCLUSION_TEXTURE
    occlusion = 1.0 + u_occlusion_strength * (texture(u_occlusion_texture, slot_uv(SLOT_OCCLUSION)).r - 1.0);
#endif
    vec3 emissive = u_emissive;
#ifdef HAS_EMISSIVE_TEXTURE
    emissive *= texture(u_emissive_texture, slot_uv(SLOT_EMISSIVE)).rgb;
#endif

#ifdef SHADING_PBR
    float metallic = u_metallic, roughness = u_roughness;
#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
    vec4 mr = texture(u_metallic_roughness_texture, slot_uv(SLOT_METALLIC_ROUGHNESS));
    roughness *= mr.g;
    metallic *= mr.b;
#endif
    roughness = clamp(roughness, 0.03, 1.0);
#ifdef TOKSVIG
    // Toksvig's spread as extra roughness: the exponent's ratio ft maps to alpha^2 / ft.
    float na = clamp(texture(u_toksvig_texture, normal_uv).r, 1e-3, 1.0);
    float alpha_toksvig = sqrt(roughness * roughness * roughness * roughness + (1.0 - na) / na);
    roughness = sqrt(min(alpha_toksvig, 1.0));
#endif
    bv_pbr_surface s = bv_pbr_surface_make(base.rgb, clamp(metallic, 0.0, 1.0), roughness, n, v);
#ifdef COAT_LAYERS
    vec2 coat_uv[COAT_UV_COUNT];
    for (int i = 0; i < COAT_UV_COUNT; i++) {
        coat_uv[i] = slot_uv(SLOT_SPECULAR + i); // layers_coat.glsl's order is the slots'
    }
    bv_coat coat = bv_coat_make(s, frame, coat_uv, u_green_sign);
    bv_coat_environment(coat, s, occlusion);
#endif
    // Occlusion darkens the light from all around (environment or ambient), not the punctual
    // lights, as in the Sample Viewer.
#if defined(BV_LIGHTPATH)
    bv_lightpath lp = bv_lightpath_at(s, frame);
    vec3 color = bv_lightpath_surround(s, lp) * occlusion;
#elif defined(ENVIRONMENT)
    vec3 color = bv_pbr_environment(s) * occlusion;
#else
    vec3 color = bv_pbr_ambient(s, u_ambient) * occlusion;
#endif
    for (int i = 0; i < u_light_count; i++) {
        vec3 l, radiance;
        light_at(i, v_world_position, l, radiance);
#ifdef BV_LIGHTPATH
        color += bv_lightpath_light(s, lp, frame.n, l, radiance);
#else
        // Light from behind the geometric surface is stopped even where the map tilts toward it.
        color += step(0.0, dot(frame.n, l)) * bv_pbr_light(s, l, radiance);
#endif
#ifdef COAT_LAYERS
        bv_coat_light(coat, s, l, step(0.0, dot(frame.n, l)) * radiance);
#endif
    }
#ifdef COAT_LAYERS
    color = bv_coat_combine(coat, color, emissive);
#else
    color += emissive;
#endif
#ifdef LINEAR_OUTPUT
    // The opaque scene behind transmissive surfaces: radiance, exposed and tone mapped with them.
    o_color = vec4(color, 1.0);
    return;
#endif
    color *= u_exposure;
    o_color = vec4(bv_tone_map(color), base.a);
#else
    // The lecture's Blinn-Phong, with the key light (light 0). step(0, N.L) with the geometric
    // normal kills light from behind the surface, which a perturbed normal alone would let
    // through; the perturbed N.L is clamped as usual.
    vec3 l, radiance;
    light_at(0, v_world_position, l, radiance);
    vec3 h = normalize(l + v);
    float shininess = u_shininess, energy = 1.0;
#ifdef TOKSVIG
    // Toksvig, "Mipmapping Normal Maps" (2005): where the filtered normals spread, their mean is
    // shorter; the exponent that matches that spread is ft * s, ft = |Na| / (|Na| + s (1 - |Na|)),
    // and the lobe widened so keeps its energy: scaled by (1 + ft s) / (1 + s).
    float na = clamp(texture(u_toksvig_texture, normal_uv).r, 1e-3, 1.0);
    float ft = na / (na + u_shininess * (1.0 - na));
    shininess *= ft;
    energy = (1.0 + shininess) / (1.0 + u_shininess);
#endif
    float facing = step(0.0, dot(frame.n, l));
    float n_dot_l = max(dot(n, l), 0.0);
    float specular = (n_dot_l > 0.0) ? energy * pow(max(dot(n, h), 0.0), shininess) : 0.0;
    vec3 direct = facing * radiance * (base.rgb * n_dot_l + vec3(0.25 * specular));
    o_color = vec4(base.rgb * u_ambient * occlusion + direct + emissive, base.a);
#endif
#endif
}
