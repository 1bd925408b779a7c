// Decoding a normal-map texel into a surface-space normal (z along the surface normal), for the
// one storage format the variant is built with (at most one NORMAL_FORMAT_* is defined; none
// means RGB8). glTF 2.0, 3.9.3: n = 2c - 1, x and y scaled by normalTexture.scale, normalized.
// The two-channel formats rebuild z from the unscaled x and y, before the scale.
// viewer/src/normal_formats.c decodes the same way on the CPU, to measure each format's error.
vec3 bv_decode_normal(vec4 texel, float scale)
{
#if defined(NORMAL_FORMAT_RG)
    // rg8, bc5 and bc5-driver: red and green only.
    vec2 xy = texel.rg * 2.0 - 1.0;
    vec3 n = vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
#elif defined(NORMAL_FORMAT_OCT)
    // Hemi-octahedral: the upper hemisphere's octahedron, rotated 45 degrees to fill the square
    // (Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors",
    // JCGT 2014, section 3.2).
    vec2 e = texel.rg * 2.0 - 1.0;
    vec2 p = vec2(e.x + e.y, e.x - e.y) * 0.5;
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
#elif defined(NORMAL_FORMAT_FLOAT)
    // rgb16f stores the vector itself.
    vec3 n = texel.rgb;
#else
    vec3 n = texel.rgb * 2.0 - 1.0;
#endif
    return normalize(vec3(n.xy * scale, n.z));
}
