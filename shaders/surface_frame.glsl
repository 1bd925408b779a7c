// The shading frame, shared by both shading models: the TBN basis from the vertex tangents (or
// per pixel from screen-space derivatives) and the normal-mapped shading normal in world space.

struct bv_frame {
    vec3 t, b, n;      // world space, unit; n is the interpolated (geometric) normal
    vec3 shading;      // the normal that lights: n perturbed by the normal map
};

#ifdef DERIVATIVE_TBN
// The tangent frame from screen-space derivatives (the cotangent frame of Schueler, "Normal
// Mapping Without Precomputed Tangents", 2006): T and B solve dP = T du + B dv on the pixel's
// footprint, projected into the plane of N. glTF's v runs down the image while the map's green
// points up it, so the bitangent is -dP/dv.
void bv_derivative_tangents(vec3 position, vec2 uv, vec3 n, out vec3 t, out vec3 b)
{
    vec3 dp1 = dFdx(position), dp2 = dFdy(position);
    vec2 duv1 = dFdx(uv), duv2 = dFdy(uv);
    vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
    vec3 tt = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 bb = dp2perp * duv1.y + dp1perp * duv2.y;
    float scale = inversesqrt(max(max(dot(tt, tt), dot(bb, bb)), 1e-30));
    t = tt * scale;
    b = -bb * scale;
}
#endif

// `map_normal`: the map's normal in surface space, (0, 0, 1) without a map. `uv`: the normal
// texture's coordinates (for the derivative frame).
bv_frame bv_build_frame(vec3 position, vec3 normal, vec4 tangent, vec2 uv, vec3 map_normal)
{
    bv_frame f;
    f.n = normalize(normal);
#ifdef DOUBLE_SIDED
    // glTF 3.9.5: back faces are lit with the normal reversed, and their tangent frame with it.
    float side = gl_FrontFacing ? 1.0 : -1.0;
#else
    float side = 1.0;
#endif
#ifdef DERIVATIVE_TBN
    f.n *= side;
    bv_derivative_tangents(position, uv, f.n, f.t, f.b);
#else
    // Gram-Schmidt: interpolated or transformed tangents drift off perpendicular.
    vec3 t = tangent.xyz - f.n * dot(f.n, tangent.xyz);
    f.t = dot(t, t) > 1e-20 ? normalize(t) : vec3(1.0, 0.0, 0.0);
    // glTF 3.7.2.1: bitangent = cross(normal, tangent.xyz) * tangent.w
    f.b = cross(f.n, f.t) * (tangent.w < 0.0 ? -1.0 : 1.0);
    f.n *= side;
    f.t *= side;
    f.b *= side;
#endif
    f.shading = normalize(mat3(f.t, f.b, f.n) * map_normal);
    return f;
}
