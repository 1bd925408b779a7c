/* The finest mip level a draw can sample (texture_detail.h).
 *
 * Per triangle, the screen-to-texel map is taken as affine from its three projected corners:
 * J = T E^-1, E the screen edges, T the texel edges. Its columns are the derivatives along x and
 * y, and rho the longer one, as OpenGL computes per pixel. Perspective bends the map inside the
 * triangle: the derivatives there scale with the square of the depth w, so the affine rho is
 * scaled by (w_min / w_max)^2, the most that bending can shrink it. One more level of margin
 * covers the rasterizer's own approximations (llvmpipe's log2, its per-quad differences). */
#include "texture_detail.h"

#include "util/math3d.h"
#include "mip_taps.h"

#include <math.h>
#include <stddef.h>

/* Safety margin in mip levels (see above). */
#define MARGIN_LEVELS 1.0f

static bool uses_mipmaps(int min_filter)
{
    /* glTF's (= OpenGL's) NEAREST and LINEAR read level 0 only; 0 means our trilinear default. */
    return min_filter != 0x2600 && min_filter != 0x2601;
}

/* The texture transform's linear part (KHR_texture_transform): rotation and scale. */
static void transform_linear(const bvi_texture_transform *t, float m[4])
{
    if (!t->present) {
        m[0] = 1.0f, m[1] = 0.0f, m[2] = 0.0f, m[3] = 1.0f;
        return;
    }
    float c = cosf(t->rotation), s = sinf(t->rotation);
    /* Columns as the shader applies them: u' = c su u + s sv v, v' = -s su u + c sv v. */
    m[0] = c * t->scale[0], m[1] = -s * t->scale[0];
    m[2] = s * t->scale[1], m[3] = c * t->scale[1];
}

/* Whether all three corners are beyond one side of the viewport (x or y outside [-w, w]). */
static bool outside_viewport(const float cx[3], const float cy[3], const float w[3])
{
    bool left = true, right = true, below = true, above = true;
    for (int k = 0; k < 3; k++) {
        left = left && cx[k] < -w[k];
        right = right && cx[k] > w[k];
        below = below && cy[k] < -w[k];
        above = above && cy[k] > w[k];
    }
    return left || right || below || above;
}

int bvi_texture_finest_level(const bvi_primitive *primitive, const float world[16],
                             bvi_detail_faces faces, const bvi_detail_view *view,
                             const bvi_texture_ref *ref, int width, int height)
{
    const float *uv = ref->texcoord == 1 ? primitive->uv1 : primitive->uv0;
    int levels = bvi_mip_level_count(width, height);
    if (!uv || !uses_mipmaps(ref->min_filter) || levels == 1 || primitive->index_count < 3) {
        return 0;
    }
    float clip_from_object[16];
    bvi_mat4_multiply(view->view_projection, world, clip_from_object);
    const float *m = clip_from_object;
    float linear[4];
    transform_linear(&ref->transform, linear);
    float half_w = 0.5f * (float)view->width, half_h = 0.5f * (float)view->height;
    float lowest = INFINITY; /* log2 of the smallest rho */
    for (uint32_t t = 0; t + 2 < primitive->index_count; t += 3) {
        float sx[3], sy[3], cx[3], cy[3], w[3], tu[3], tv[3];
        for (int k = 0; k < 3; k++) {
            uint32_t v = primitive->indices[t + (uint32_t)k];
            const float *p = &primitive->positions[3 * (size_t)v];
            cx[k] = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
            cy[k] = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
            w[k] = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
            if (!(w[k] > 1e-6f)) {
                return 0; /* at or behind the eye: no bound */
            }
            sx[k] = cx[k] / w[k] * half_w;
            sy[k] = cy[k] / w[k] * half_h;
            float u = uv[2 * (size_t)v], vv = uv[2 * (size_t)v + 1];
            tu[k] = (linear[0] * u + linear[2] * vv) * (float)width;
            tv[k] = (linear[1] * u + linear[3] * vv) * (float)height;
        }
        float e1x = sx[1] - sx[0], e1y = sy[1] - sy[0], e2x = sx[2] - sx[0], e2y = sy[2] - sy[0];
        float det = e1x * e2y - e2x * e1y; /* > 0: counter-clockwise in window coordinates */
        if (!(fabsf(det) > 1e-12f) || (faces == BVI_DETAIL_CCW_FACES && det < 0.0f) ||
            (faces == BVI_DETAIL_CW_FACES && det > 0.0f) || outside_viewport(cx, cy, w)) {
            continue; /* no pixels: edge-on, a point, culled or off screen */
        }
        float t1u = tu[1] - tu[0], t1v = tv[1] - tv[0], t2u = tu[2] - tu[0], t2v = tv[2] - tv[0];
        /* J = T E^-1; E^-1 = [e2y, -e2x; -e1y, e1x] / det. */
        float dudx = (t1u * e2y - t2u * e1y) / det, dvdx = (t1v * e2y - t2v * e1y) / det;
        float dudy = (t2u * e1x - t1u * e2x) / det, dvdy = (t2v * e1x - t1v * e2x) / det;
        float rho2 = fmaxf(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy);
        float w_min = fminf(w[0], fminf(w[1], w[2])), w_max = fmaxf(w[0], fmaxf(w[1], w[2]));
        float bend = (w_min / w_max) * (w_min / w_max);
        float lod = 0.5f * log2f(rho2) + log2f(bend);
        if (isnan(lod)) {
            return 0; /* non-finite input: no bound */
        }
        lowest = fminf(lowest, lod);
    }
    float level = floorf(lowest - MARGIN_LEVELS);
    if (!(level > 0.0f)) {
        return 0;
    }
    return level >= (float)(levels - 1) ? levels - 1 : (int)level;
}
