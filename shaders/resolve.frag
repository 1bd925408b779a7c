// The MSAA resolve on llvmpipe (viewer/src/target_resolve.c), after a "#define SAMPLES n" line:
// each pixel the mean of its samples, summed from zero in sample order and scaled by 1/n, which
// is the arithmetic of the resolve shader Mesa's blitter builds for glBlitFramebuffer, so the
// bytes are the blit's. The source is sRGB (texelFetch decodes it) and the target sRGB with
// GL_FRAMEBUFFER_SRGB on (the store encodes), so the mean is taken in linear space, as the blit's.
// Being GLSL, the program lands in Mesa's shader cache, which the blitter's TGSI one does not.
uniform sampler2DMS u_source;
out vec4 out_color;

void main()
{
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < SAMPLES; i++) {
        sum += texelFetch(u_source, texel, i);
    }
    out_color = sum * (1.0 / float(SAMPLES));
}
