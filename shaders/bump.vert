// Vertex stage of both shading models: world-space position, normal and tangent frame, texture
// coordinates and vertex colour. The fragment stage builds the TBN basis (surface_frame.glsl)
// and lights in world space; with an orthonormal basis that is the same as moving the light and
// eye into surface space, the lecture's formulation, and it lets many lights share one frame.
// The #version line and the feature #defines are prepended by the renderer.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent; // xyz, w = handedness (+1 or -1), as glTF stores it
layout(location = 3) in vec2 a_uv0;
layout(location = 4) in vec2 a_uv1;
layout(location = 5) in vec4 a_color;   // COLOR_0, linear

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of u_model's 3x3
uniform mat4 u_view_projection;

out vec3 v_world_position;
out vec3 v_world_normal;
out vec4 v_world_tangent;
out vec2 v_uv0;
out vec2 v_uv1;
out vec4 v_color;

void main()
{
    vec4 world_position = u_model * vec4(a_position, 1.0);
    gl_Position = u_view_projection * world_position;
    v_world_position = world_position.xyz;
    v_world_normal = u_normal_matrix * a_normal;
    // Tangents transform with the model matrix (they lie in the surface). Under a mirroring
    // transform cross(N', T') is the mirrored bitangent reversed, so w takes the sign of det.
    float handedness = determinant(mat3(u_model)) < 0.0 ? -1.0 : 1.0;
    v_world_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w * handedness);
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
}
