// Surface-space (tangent-space) bump mapping, vertex stage.
// Builds the TBN basis per vertex and moves the light and eye vectors into surface space, where
// the unperturbed normal is (0, 0, 1): the columns are T, B, N, so that N lands on z (the lecture
// slide's mat3(T, N, cross(N, T)) would put it on y).
// With DERIVATIVE_TBN the frame is built per pixel instead (bump.frag), and the vectors stay in
// world space.
// The #version line and the feature #defines are prepended by the renderer.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent; // xyz, w = handedness (+1 or -1), as glTF stores it
layout(location = 3) in vec2 a_uv0;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of u_model's 3x3
uniform mat4 u_view_projection;
uniform vec3 u_light_direction; // world space, toward the light
uniform vec3 u_eye_position;    // world space

out vec3 v_light_surface;
out vec3 v_eye_surface;
out vec2 v_uv0;
#ifdef DERIVATIVE_TBN
out vec3 v_world_position;
out vec3 v_world_normal;
#endif

void main()
{
    vec4 world_position = u_model * vec4(a_position, 1.0);
    gl_Position = u_view_projection * world_position;
    vec3 n = normalize(u_normal_matrix * a_normal);
    v_uv0 = a_uv0;
#ifdef DERIVATIVE_TBN
    v_world_position = world_position.xyz;
    v_world_normal = n;
    v_light_surface = u_light_direction;
    v_eye_surface = u_eye_position - world_position.xyz;
#else
    vec3 t = mat3(u_model) * a_tangent.xyz;
    // Gram-Schmidt: interpolated or transformed tangents drift off perpendicular.
    t = normalize(t - n * dot(n, t));
    // glTF 3.7.2.1: bitangent = cross(normal, tangent.xyz) * tangent.w
    vec3 b = cross(n, t) * a_tangent.w;
    mat3 tbn = mat3(t, b, n);

    // v * M = transpose(M) * v: the inverse of the orthonormal TBN, world to surface space.
    v_light_surface = u_light_direction * tbn;
    v_eye_surface = (u_eye_position - world_position.xyz) * tbn;
#endif
}
