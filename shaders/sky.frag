// The environment behind the scene, as the Sample Viewer draws it: the specular chain's sharp
// level (or, blurred, the level of perceptual roughness u_lod / levels), times the intensity,
// exposed and tone mapped as the scene is.

in vec2 v_ndc;

uniform samplerCube u_environment_specular;
uniform mat3 u_environment_rotation;
uniform float u_environment_intensity;
uniform mat4 u_inverse_view_projection;
uniform float u_lod;
uniform float u_exposure;

out vec4 o_color;

void main()
{
    // The pixel's ray: from its point on the near plane to its point on the far plane (this
    // serves orthographic views as well as perspective ones).
    vec4 near = u_inverse_view_projection * vec4(v_ndc, -1.0, 1.0);
    vec4 far = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
    vec3 direction = normalize(far.xyz / far.w - near.xyz / near.w);
    vec3 color = u_environment_intensity *
                 textureLod(u_environment_specular, u_environment_rotation * direction, u_lod).rgb;
    color *= u_exposure;
    o_color = vec4(bv_tone_map(color), 1.0);
}
