// The sky: one triangle over the whole target, at the far plane, carrying each pixel's position in
// normalized device coordinates so that the fragment stage can turn it into a view direction.

out vec2 v_ndc;

void main()
{
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    v_ndc = corner;
    gl_Position = vec4(corner, 1.0, 1.0);
}
