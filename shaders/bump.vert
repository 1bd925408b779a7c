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

#ifdef SKIN
// glTF 3.7.3.3: JOINTS_0/WEIGHTS_0 and, when the file gives it, a second set (else zero weights).
layout(location = 6) in uvec4 a_joints0;
layout(location = 7) in uvec4 a_joints1;
layout(location = 8) in vec4 a_weights0;
layout(location = 9) in vec4 a_weights1;
// The skin's joint matrices relative to the mesh node (pose/skin.h), four RGBA32F texels (the
// columns) per joint, so that the joint count is bounded by GL_MAX_TEXTURE_BUFFER_SIZE / 4.
uniform samplerBuffer u_joints;
#endif
#ifdef MORPH
// glTF 3.7.2.2: per target and vertex three RGB32F texels, the POSITION, NORMAL and TANGENT
// deltas (zero where the target has none), at 3 * (target * vertex count + vertex).
uniform samplerBuffer u_morph_targets;
uniform float u_morph_weights[64]; // BVI_GPU_MAX_MORPH_TARGETS
uniform int u_morph_target_count;
uniform int u_morph_vertex_count;
#endif

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of u_model's 3x3
uniform mat4 u_view_projection;

out vec3 v_world_position;
out vec3 v_world_normal;
out vec4 v_world_tangent;
out vec2 v_uv0;
out vec2 v_uv1;
out vec4 v_color;

#if defined(SKIN) || defined(MORPH)
// The same math as the CPU's (pose/deform.c), step for step, so that a bake and a GPU pose of
// the same moment draw the same normals.
vec3 unit_or_zero(vec3 v)
{
    float length_v = length(v);
    return length_v > 0.0 ? v / length_v : v;
}

// After morphing: the normal unit, the tangent made orthogonal to it (Gram-Schmidt), and a
// tangent along its normal replaced by the cross with the axis least along the normal.
void orthonormalize(inout vec3 normal, inout vec3 tangent)
{
    normal = unit_or_zero(normal);
    tangent -= dot(normal, tangent) * normal;
    if (dot(tangent, tangent) < 1e-12) {
        vec3 a = abs(normal);
        int axis = a.x < a.y ? (a.x < a.z ? 0 : 2) : (a.y < a.z ? 1 : 2);
        tangent = cross(normal, vec3(axis == 0, axis == 1, axis == 2));
    }
    tangent = unit_or_zero(tangent);
}
#endif

#ifdef SKIN
mat4 joint_matrix(uint joint)
{
    int texel = 4 * int(joint);
    return mat4(texelFetch(u_joints, texel), texelFetch(u_joints, texel + 1), texelFetch(u_joints, texel + 2),
                texelFetch(u_joints, texel + 3));
}

// Positions by the blended matrix M, normals by its inverse transpose (the cofactor matrix,
// columns c1 x c2, c2 x c0, c0 x c1, over det M, whose sign alone survives normalizing), tangents'
// xyz by M with w negated where M mirrors.
void skin(inout vec3 position, inout vec3 normal, inout vec4 tangent)
{
    mat4 m = mat4(0.0);
    for (int k = 0; k < 4; k++) {
        if (a_weights0[k] != 0.0) m += a_weights0[k] * joint_matrix(a_joints0[k]);
        if (a_weights1[k] != 0.0) m += a_weights1[k] * joint_matrix(a_joints1[k]);
    }
    position = (m * vec4(position, 1.0)).xyz;
    vec3 c0 = m[0].xyz, c1 = m[1].xyz, c2 = m[2].xyz;
    mat3 cofactor = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
    float sign_det = dot(c0, cofactor[0]) < 0.0 ? -1.0 : 1.0;
    normal = unit_or_zero(sign_det * (cofactor * normal));
    tangent = vec4(unit_or_zero(mat3(m) * tangent.xyz), tangent.w * sign_det);
}
#endif

void main()
{
    vec3 position = a_position;
    vec3 normal = a_normal;
    vec4 tangent = a_tangent;
#ifdef MORPH
    for (int t = 0; t < u_morph_target_count; t++) {
        float w = u_morph_weights[t];
        if (w != 0.0) {
            int texel = 3 * (t * u_morph_vertex_count + gl_VertexID);
            position += w * texelFetch(u_morph_targets, texel).xyz;
            normal += w * texelFetch(u_morph_targets, texel + 1).xyz;
            tangent.xyz += w * texelFetch(u_morph_targets, texel + 2).xyz;
        }
    }
#endif
#if defined(SKIN) || defined(MORPH)
    orthonormalize(normal, tangent.xyz);
#endif
#ifdef SKIN
    skin(position, normal, tangent);
#endif
    vec4 world_position = u_model * vec4(position, 1.0);
    gl_Position = u_view_projection * world_position;
    v_world_position = world_position.xyz;
    v_world_normal = u_normal_matrix * normal;
    // Tangents transform with the model matrix (they lie in the surface). Under a mirroring
    // transform cross(N', T') is the mirrored bitangent reversed, so w takes the sign of det.
    float handedness = determinant(mat3(u_model)) < 0.0 ? -1.0 : 1.0;
    v_world_tangent = vec4(mat3(u_model) * tangent.xyz, tangent.w * handedness);
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
}
