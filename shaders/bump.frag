// Surface-space (tangent-space) bump mapping, fragment stage: per-fragment Blinn-Phong with the
// surface normal read from the normal map.

in vec3 v_light_surface;
in vec3 v_eye_surface;
in vec2 v_uv0;
#ifdef DERIVATIVE_TBN
in vec3 v_world_position;
in vec3 v_world_normal;
#endif

uniform vec4 u_base_color;     // linear
uniform vec3 u_light_color;    // linear
uniform float u_normal_scale;  // glTF normalTexture.scale, applied to x and y
uniform float u_shininess;     // Blinn-Phong exponent
uniform float u_ambient;
uniform sampler2D u_base_color_texture; // sRGB, decoded by the sampler
uniform sampler2D u_normal_texture;     // linear, in the storage format of the variant
#ifdef TOKSVIG
uniform sampler2D u_toksvig_texture;    // |mean of the covered normals|, per texel and level
#endif

out vec4 o_color;

// The map's normal in surface space (z along the surface normal).
vec3 map_normal()
{
#ifdef HAS_NORMAL_MAP
    return bv_decode_normal(texture(u_normal_texture, v_uv0), u_normal_scale);
#else
    return vec3(0.0, 0.0, 1.0);
#endif
}

#ifdef DERIVATIVE_TBN
// The tangent frame from screen-space derivatives (the cotangent frame of Schueler, "Normal
// Mapping Without Precomputed Tangents", 2006): T and B solve dP = T du + B dv on the pixel's
// footprint, projected into the plane of N. glTF's v runs down the image while the map's green
// points up it, so the bitangent is -dP/dv.
mat3 derivative_frame(vec3 n)
{
    vec3 dp1 = dFdx(v_world_position), dp2 = dFdy(v_world_position);
    vec2 duv1 = dFdx(v_uv0), duv2 = dFdy(v_uv0);
    vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
    vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
    float scale = inversesqrt(max(max(dot(t, t), dot(b, b)), 1e-30));
    return mat3(t * scale, -b * scale, n);
}
#endif

void main()
{
    vec3 l = normalize(v_light_surface);
    vec3 v = normalize(v_eye_surface);
#ifdef DERIVATIVE_TBN
    vec3 geometric = normalize(v_world_normal);
    vec3 n = normalize(derivative_frame(geometric) * map_normal());
#else
    vec3 geometric = vec3(0.0, 0.0, 1.0); // surface space
    vec3 n = map_normal();
#endif
    vec3 h = normalize(l + v);

    vec4 base = u_base_color;
#ifdef HAS_BASE_COLOR_TEXTURE
    base *= texture(u_base_color_texture, v_uv0);
#endif

    // step(0, N.L) with the geometric normal kills light from behind the surface, which a
    // perturbed normal alone would let through; the perturbed N.L is clamped as usual.
    float facing = step(0.0, dot(geometric, l));
    float n_dot_l = max(dot(n, l), 0.0);
    float shininess = u_shininess, energy = 1.0;
#ifdef TOKSVIG
    // Toksvig, "Mipmapping Normal Maps" (2005): where the filtered normals spread, their mean is
    // shorter; the exponent that matches that spread is ft * s, ft = |Na| / (|Na| + s (1 - |Na|)),
    // and the lobe widened so keeps its energy: scaled by (1 + ft s) / (1 + s).
    float na = clamp(texture(u_toksvig_texture, v_uv0).r, 1e-3, 1.0);
    float ft = na / (na + u_shininess * (1.0 - na));
    shininess *= ft;
    energy = (1.0 + shininess) / (1.0 + u_shininess);
#endif
    float specular = (n_dot_l > 0.0) ? energy * pow(max(dot(n, h), 0.0), shininess) : 0.0;
    vec3 direct = facing * u_light_color * (base.rgb * n_dot_l + vec3(0.25 * specular));
    o_color = vec4(base.rgb * u_ambient + direct, base.a);
}
