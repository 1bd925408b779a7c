// The decode check's full-screen triangle (viewer/src/normal_gpu_check.c; the MSAA resolve of
// viewer/src/target_resolve.c draws it too): three vertices from
// gl_VertexID alone, so no vertex buffer is needed; it covers the viewport with one primitive,
// whose pixel centres are then exactly the texel centres of the level being checked.
void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); // (0,0) (2,0) (0,2)
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
