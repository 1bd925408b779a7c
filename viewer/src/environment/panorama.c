/* The one place that says how an equirectangular file maps to world directions.
 *
 * The Khronos Sample Viewer (KhronosGroup/glTF-Sample-Viewer, read for issue 15):
 * - source/libs/hdrpng.js decodes a .hdr in file order, top row first, and ibl_sampler.js
 *   uploads it with texImage2D and no UNPACK_FLIP_Y, so the file's top row is at t = 0;
 * - src/shaders/panorama_to_cubemap.frag writes into cube face f at (s, t) the panorama at
 *   dirToUV(uvToXYZ(f, 2 (s, t) - 1)), dirToUV(d) = (0.5 + atan(d.z, d.x) / 2pi,
 *   1 - acos(d.y) / pi); its uvToXYZ is OpenGL's cube-map table with y negated (its
 *   ibl_filtering.frag undoes that with `direction.y = -direction.y`), so the cube's texel for
 *   OpenGL direction d holds the panorama at dirToUV((d.x, -d.y, d.z)): u = 0.5 +
 *   atan2(d.z, d.x) / 2pi and, from the top, v = acos(d.y) / pi;
 * - source/Renderer/shaders/ibl.glsl looks the cube up at u_EnvRotation * direction, and
 *   renderer.js makes u_EnvRotation mat4.rotateY(environmentRotation), whose default in
 *   source/GltfState/gltf_state.js is 90 degrees ("the front face of the environment is +Z").
 *   rotateY(90) takes world r to (r.z, r.y, -r.x).
 * Together, with the Sample Viewer's default rotation built in: u = 0.5 + atan2(-r.x, r.z) / 2pi,
 * v = acos(r.y) / pi. The panorama's centre is seen toward +Z (behind the default camera, so a
 * mirror ball facing the camera shows it), +X at u = 1/4, -X at 3/4, -Z at the seam, the top
 * row straight up. bv_view_desc.environment_rotation_deg turns on top of this, so our 0 is the
 * Sample Viewer's 90. */
#include "panorama.h"

#include "util/large_alloc.h"

#include <math.h>

#define PI 3.14159265358979323846f

void bvi_panorama_uv(const float d[3], float *u, float *v)
{
    float length = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    float y = length > 0.0f ? d[1] / length : 1.0f;
    y = y > 1.0f ? 1.0f : y < -1.0f ? -1.0f : y;
    *u = 0.5f + atan2f(-d[0], d[2]) / (2.0f * PI);
    *v = acosf(y) / PI;
}

void bvi_panorama_direction(float u, float v, float out[3])
{
    float phi = (u - 0.5f) * 2.0f * PI, theta = v * PI;
    out[0] = -sinf(theta) * sinf(phi);
    out[1] = cosf(theta);
    out[2] = sinf(theta) * cosf(phi);
}

void bvi_panorama_sample(const bvi_panorama *panorama, float u, float v, float out[3])
{
    int w = panorama->width, h = panorama->height;
    float x = u * (float)w - 0.5f, y = v * (float)h - 0.5f;
    float fx = floorf(x), fy = floorf(y);
    float ax = x - fx, ay = y - fy;
    int x0 = (int)fx % w, y0 = (int)fy;
    x0 = x0 < 0 ? x0 + w : x0;
    int x1 = x0 + 1 == w ? 0 : x0 + 1;
    int y1 = y0 + 1 > h - 1 ? h - 1 : y0 + 1;
    y0 = y0 < 0 ? 0 : y0 > h - 1 ? h - 1 : y0;
    y1 = y1 < 0 ? 0 : y1;
    const float *r0 = panorama->rgb + (size_t)y0 * (size_t)w * 3;
    const float *r1 = panorama->rgb + (size_t)y1 * (size_t)w * 3;
    for (int c = 0; c < 3; c++) {
        float top = r0[x0 * 3 + c] + (r0[x1 * 3 + c] - r0[x0 * 3 + c]) * ax;
        float bottom = r1[x0 * 3 + c] + (r1[x1 * 3 + c] - r1[x0 * 3 + c]) * ax;
        out[c] = top + (bottom - top) * ay;
    }
}

void bvi_panorama_free(bvi_panorama *panorama)
{
    bvi_large_free(panorama->rgb);
    panorama->rgb = NULL;
}
