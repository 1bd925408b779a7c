// The coat layers of glTF's material extensions, as their specs define them (the Khronos Sample
// Viewer where they leave a choice): KHR_materials_ior and KHR_materials_specular change the base
// layer's dielectric Fresnel; KHR_materials_sheen adds a Charlie-distribution lobe over the base,
// which it darkens by the sheen's directional albedo; KHR_materials_clearcoat puts a GGX lobe
// with its own roughness and normal (F0 0.04) over everything. Each layer's code exists only in
// variants with its MATERIAL_* define. bump.frag calls bv_coat_make once, bv_coat_light per
// light, bv_coat_environment once and bv_coat_combine last.

#if defined(MATERIAL_IOR) || defined(MATERIAL_SPECULAR) || defined(MATERIAL_CLEARCOAT) || defined(MATERIAL_SHEEN)
#define COAT_LAYERS 1

// bump.frag passes the texture coordinates of its slots SLOT_SPECULAR..SLOT_SHEEN_ROUGHNESS
// (consecutive) in this order.
#define COAT_UV_SPECULAR 0
#define COAT_UV_SPECULAR_COLOR 1
#define COAT_UV_CLEARCOAT 2
#define COAT_UV_CLEARCOAT_ROUGHNESS 3
#define COAT_UV_CLEARCOAT_NORMAL 4
#define COAT_UV_SHEEN_COLOR 5
#define COAT_UV_SHEEN_ROUGHNESS 6
#define COAT_UV_COUNT 7

#ifdef MATERIAL_IOR
uniform float u_ior;
#endif
#ifdef MATERIAL_SPECULAR
uniform float u_specular_factor;
uniform vec3 u_specular_color_factor;          // linear
uniform sampler2D u_specular_texture;          // linear, A
uniform sampler2D u_specular_color_texture;    // sRGB, RGB
#endif
#ifdef MATERIAL_CLEARCOAT
uniform float u_clearcoat_factor;
uniform float u_clearcoat_roughness;
uniform float u_clearcoat_normal_scale;
uniform sampler2D u_clearcoat_texture;           // linear, R
uniform sampler2D u_clearcoat_roughness_texture; // linear, G
uniform sampler2D u_clearcoat_normal_texture;    // in the variant's normal storage format
#endif
#ifdef MATERIAL_SHEEN
uniform vec3 u_sheen_color;                    // linear
uniform float u_sheen_roughness;
uniform sampler2D u_sheen_color_texture;       // sRGB, RGB
uniform sampler2D u_sheen_roughness_texture;   // linear, A
#endif

struct bv_coat {
    float clearcoat;           // the coat's weight (factor times texture), 0 without the layer
    float clearcoat_roughness; // perceptual
    vec3 clearcoat_n;          // the coat's normal: the geometric one, or its own map's
    float clearcoat_fresnel;   // Schlick at N.V with F0 0.04, F90 1
    vec3 sheen_color;
    float sheen_roughness;
    float sheen_scaling;       // 1 - max(sheen colour) E(N.V): what the sheen leaves the base
    vec3 sheen;                // radiance the sheen reflects, gathered from every light
    vec3 coat;                 // radiance the coat's lobe reflects (before its Fresnel weight)
};

float bv_max3(vec3 c)
{
    return max(c.r, max(c.g, c.b));
}

// KHR_materials_ior: F0 = ((ior - 1) / (ior + 1))^2 (outside ior 1). KHR_materials_specular:
// F0 times the specular colour (at most 1), the dielectric lobe weighted by the specular factor
// (the Sample Viewer's f0_dielectric and specularWeight; metals are not affected).
void bv_coat_base(inout bv_pbr_surface s, vec2 uv[COAT_UV_COUNT])
{
#ifdef MATERIAL_IOR
    float r = (u_ior - 1.0) / (u_ior + 1.0);
    s.f0_dielectric = vec3(r * r);
#endif
#ifdef MATERIAL_SPECULAR
    vec3 color = u_specular_color_factor;
    float weight = u_specular_factor;
#ifdef HAS_SPECULAR_COLOR_TEXTURE
    color *= texture(u_specular_color_texture, uv[COAT_UV_SPECULAR_COLOR]).rgb;
#endif
#ifdef HAS_SPECULAR_TEXTURE
    weight *= texture(u_specular_texture, uv[COAT_UV_SPECULAR]).a;
#endif
    s.f0_dielectric = min(s.f0_dielectric * color, vec3(1.0));
    s.specular_weight = weight;
#endif
}

#ifdef MATERIAL_CLEARCOAT
// The coat's normal through the base layer's tangent frame: the geometric normal where the coat
// has no map (the spec: the coat does not follow the base's normal map).
vec3 bv_clearcoat_normal(bv_frame frame, vec2 uv, float green_sign)
{
#ifdef HAS_CLEARCOAT_NORMAL_MAP
    vec3 m = bv_decode_normal(texture(u_clearcoat_normal_texture, uv), u_clearcoat_normal_scale);
    return normalize(mat3(frame.t, frame.b, frame.n) * vec3(m.x, m.y * green_sign, m.z));
#else
    return frame.n;
#endif
}
#endif

// Charlie sheen distribution (Estevez and Kulla, "Production Friendly Microfacet Sheen BRDF",
// 2017): D = (2 + 1/a) sin(theta_h)^(1/a) / (2 pi), a = roughness^2.
float bv_sheen_distribution(float n_dot_h, float alpha)
{
    float inv = 1.0 / alpha;
    float sin2 = max(1.0 - n_dot_h * n_dot_h, 0.0);
    return (2.0 + inv) * pow(sin2, 0.5 * inv) / (2.0 * BV_PI);
}

// The paper's fitted Lambda of the Charlie distribution, interpolated between its fits for
// a = 0 and a = 1 by (1 - a)^2, extended past cos 0.5 by symmetry (the paper's section 3).
float bv_sheen_lambda_fit(float x, float alpha)
{
    float t = (1.0 - alpha) * (1.0 - alpha);
    float a = mix(21.5473, 25.3245, t), b = mix(3.82987, 3.32435, t), c = mix(0.19823, 0.16801, t);
    float d = mix(-1.97760, -1.27393, t), e = mix(-4.32054, -4.85967, t);
    return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float bv_sheen_lambda(float cos_theta, float alpha)
{
    return abs(cos_theta) < 0.5 ? exp(bv_sheen_lambda_fit(cos_theta, alpha))
                                : exp(2.0 * bv_sheen_lambda_fit(0.5, alpha) - bv_sheen_lambda_fit(1.0 - cos_theta, alpha));
}

// The sheen visibility with the 4 N.L N.V denominator folded in (the Sample Viewer's V_Sheen,
// the paper's shadowing, not Ashikhmin's approximation).
float bv_sheen_visibility(float n_dot_l, float n_dot_v, float alpha)
{
    float lambda = bv_sheen_lambda(n_dot_v, alpha) + bv_sheen_lambda(n_dot_l, alpha);
    return clamp(1.0 / ((1.0 + lambda) * 4.0 * n_dot_v * n_dot_l), 0.0, 1.0);
}

// The layers' parameters for this pixel, and the base layer's F0 and specular weight changed.
bv_coat bv_coat_make(inout bv_pbr_surface s, bv_frame frame, vec2 uv[COAT_UV_COUNT], float green_sign)
{
    bv_coat c = bv_coat(0.0, 0.0, frame.n, 0.0, vec3(0.0), 0.0, 1.0, vec3(0.0), vec3(0.0));
    bv_coat_base(s, uv);
#ifdef MATERIAL_CLEARCOAT
    c.clearcoat = u_clearcoat_factor;
    c.clearcoat_roughness = u_clearcoat_roughness;
#ifdef HAS_CLEARCOAT_TEXTURE
    c.clearcoat *= texture(u_clearcoat_texture, uv[COAT_UV_CLEARCOAT]).r;
#endif
#ifdef HAS_CLEARCOAT_ROUGHNESS_TEXTURE
    c.clearcoat_roughness *= texture(u_clearcoat_roughness_texture, uv[COAT_UV_CLEARCOAT_ROUGHNESS]).g;
#endif
    c.clearcoat_roughness = clamp(c.clearcoat_roughness, 0.03, 1.0); // as the base's, no singular lobe
    c.clearcoat_n = bv_clearcoat_normal(frame, uv[COAT_UV_CLEARCOAT_NORMAL], green_sign);
    c.clearcoat_fresnel = bv_fresnel(vec3(0.04), clamp(abs(dot(c.clearcoat_n, s.v)), 0.0, 1.0)).r;
#endif
#ifdef MATERIAL_SHEEN
    c.sheen_color = u_sheen_color;
    c.sheen_roughness = u_sheen_roughness;
#ifdef HAS_SHEEN_COLOR_TEXTURE
    c.sheen_color *= texture(u_sheen_color_texture, uv[COAT_UV_SHEEN_COLOR]).rgb;
#endif
#ifdef HAS_SHEEN_ROUGHNESS_TEXTURE
    c.sheen_roughness *= texture(u_sheen_roughness_texture, uv[COAT_UV_SHEEN_ROUGHNESS]).a;
#endif
    c.sheen_roughness = clamp(c.sheen_roughness, 1e-3, 1.0); // as the Sample Viewer: 1/a stays finite
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
    c.sheen_scaling = 1.0 - bv_max3(c.sheen_color) * bv_brdf_lut_charlie(n_dot_v, c.sheen_roughness);
#endif
    return c;
}

// One punctual light's share of the sheen and coat lobes (`radiance` already stopped where the
// light is behind the geometric surface).
void bv_coat_light(inout bv_coat c, bv_pbr_surface s, vec3 l, vec3 radiance)
{
    vec3 h = normalize(l + s.v);
#ifdef MATERIAL_SHEEN
    float n_dot_l = clamp(dot(s.n, l), 0.0, 1.0);
    if (n_dot_l > 0.0) {
        float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
        float alpha = c.sheen_roughness * c.sheen_roughness;
        c.sheen += radiance * n_dot_l * c.sheen_color * bv_sheen_distribution(clamp(dot(s.n, h), 0.0, 1.0), alpha) *
                   bv_sheen_visibility(n_dot_l, n_dot_v, alpha);
    }
#endif
#ifdef MATERIAL_CLEARCOAT
    float coat_n_dot_l = clamp(dot(c.clearcoat_n, l), 0.0, 1.0);
    float coat_n_dot_v = clamp(abs(dot(c.clearcoat_n, s.v)), 1e-4, 1.0);
    float alpha_c = c.clearcoat_roughness * c.clearcoat_roughness;
    c.coat += radiance * coat_n_dot_l * bv_ggx_distribution(clamp(dot(c.clearcoat_n, h), 0.0, 1.0), alpha_c) *
              bv_smith_visibility(coat_n_dot_l, coat_n_dot_v, alpha_c);
#endif
}

// The environment's (or the uniform ambient's) share of the sheen and coat lobes, darkened by
// the material's occlusion as the base's is: sheen from the Charlie-prefiltered chain times the
// Charlie albedo, the coat from the GGX chain along the coat normal's reflection.
void bv_coat_environment(inout bv_coat c, bv_pbr_surface s, float occlusion)
{
#ifdef MATERIAL_SHEEN
    float n_dot_v = clamp(abs(dot(s.n, s.v)), 1e-4, 1.0);
    c.sheen += occlusion * c.sheen_color * bv_ibl_sheen(reflect(-s.v, s.n), c.sheen_roughness) *
               bv_brdf_lut_charlie(n_dot_v, c.sheen_roughness);
#endif
#ifdef MATERIAL_CLEARCOAT
    c.coat += occlusion * bv_ibl_specular(reflect(-s.v, c.clearcoat_n), c.clearcoat_roughness);
#endif
}

// The layers over the base's light: the sheen over the base it darkens, then the coat over both
// (and over the emission, which it dims by the same Fresnel): color (1 - coat Fc) + coat Fc L_coat.
vec3 bv_coat_combine(bv_coat c, vec3 base, vec3 emissive)
{
    vec3 color = c.sheen + base * c.sheen_scaling;
    float coat = c.clearcoat * c.clearcoat_fresnel;
    return (color + emissive) * (1.0 - coat) + coat * c.coat;
}

#endif
