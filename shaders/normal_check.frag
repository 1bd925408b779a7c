// The decode check (viewer/src/normal_gpu_check.c): each fragment decodes the texel under it, at
// the level asked for, through the same bv_decode_normal as bump.frag (shaders/normal_decode.glsl
// is compiled in front of this file), with scale 1. No filtering: texelFetch reads one texel.
uniform sampler2D u_map;
uniform int u_level;
out vec4 o_normal;

void main()
{
    vec4 texel = texelFetch(u_map, ivec2(gl_FragCoord.xy), u_level);
    o_normal = vec4(bv_decode_normal(texel, 1.0), 1.0);
}
