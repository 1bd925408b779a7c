/* The split-sum table (Karis, "Real Shading in Unreal Engine 4", 2013):
 * R, G: the GGX specular's integral over the hemisphere with Schlick's Fresnel split into
 * F0 * R + G, with the height-correlated Smith visibility (Heitz 2014; the Sample Viewer's
 * V_SmithGGXCorrelated), half vectors importance-sampled from D.
 * B: the Charlie sheen's directional albedo, the integral of D_Charlie V_Ashikhmin N.L (the
 * Sample Viewer's choice of visibility for its LUT_Charlie), half vectors importance-sampled
 * from D_Charlie, whose pdf D cos(theta_H) is inverted by sin(theta_H) = u^(alpha / (2 alpha + 1)).
 * The Sample Viewer's ibl_filtering.frag samples those half vectors but weighs them as if they
 * were uniform (it multiplies D in again and scales by 2pi); this divides by the pdf it sampled
 * from, so B is the albedo itself. */
#include "brdf_lut.h"

#include "normalmap/half_float.h"
#include "util/parallel.h"

#include <math.h>

#define PI 3.14159265358979323846
#define SAMPLES 1024

static void hammersley(uint32_t i, double *x, double *y)
{
    uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    *x = (double)i / SAMPLES;
    *y = (double)bits * 2.3283064365386963e-10;
}

static double smith_ggx_correlated(double n_dot_v, double n_dot_l, double alpha)
{
    double a2 = alpha * alpha;
    double ggx_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    double ggx_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / (ggx_v + ggx_l);
}

static double ashikhmin(double n_dot_l, double n_dot_v)
{
    double v = 1.0 / (4.0 * (n_dot_l + n_dot_v - n_dot_l * n_dot_v));
    return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

/* With V in the xz plane and N = z: L reflected about H = (sin cos phi, sin sin phi, cos). */
static void reflect_about(const double v[3], double cos_h, double phi, double *n_dot_l,
                          double *v_dot_h)
{
    double sin_h = sqrt(fmax(0.0, 1.0 - cos_h * cos_h));
    double h[3] = {sin_h * cos(phi), sin_h * sin(phi), cos_h};
    *v_dot_h = v[0] * h[0] + v[2] * h[2];
    *n_dot_l = 2.0 * *v_dot_h * h[2] - v[2];
}

void bvi_brdf_lut_texel(double n_dot_v, double roughness, float out[3])
{
    double alpha = roughness * roughness, a2 = alpha * alpha;
    double v[3] = {sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v};
    double scale = 0.0, bias = 0.0, sheen = 0.0;
    double sheen_alpha = alpha < 1e-7 ? 1e-7 : alpha;
    for (uint32_t i = 0; i < SAMPLES; i++) {
        double x, y, n_dot_l, v_dot_h;
        hammersley(i, &x, &y);
        double cos_h = sqrt((1.0 - y) / (1.0 + (a2 - 1.0) * y));
        reflect_about(v, cos_h, 2.0 * PI * x, &n_dot_l, &v_dot_h);
        if (n_dot_l > 0.0 && v_dot_h > 0.0) {
            double g = smith_ggx_correlated(n_dot_v, n_dot_l, alpha) * v_dot_h * n_dot_l / cos_h;
            double fc = pow(1.0 - v_dot_h, 5.0);
            scale += (1.0 - fc) * g;
            bias += fc * g;
        }
        double sin_c = pow(y, sheen_alpha / (2.0 * sheen_alpha + 1.0));
        double cos_c = sqrt(fmax(0.0, 1.0 - sin_c * sin_c));
        reflect_about(v, cos_c, 2.0 * PI * x, &n_dot_l, &v_dot_h);
        if (n_dot_l > 0.0 && v_dot_h > 0.0 && cos_c > 0.0) {
            sheen += ashikhmin(n_dot_l, n_dot_v) * n_dot_l * v_dot_h / cos_c;
        }
    }
    out[0] = (float)(4.0 * scale / SAMPLES);
    out[1] = (float)(4.0 * bias / SAMPLES);
    out[2] = (float)(4.0 * sheen / SAMPLES);
}

typedef struct lut_job {
    int size;
    uint16_t *out;
} lut_job;

static void lut_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const lut_job *job = user;
    for (uint32_t j = begin; j < end; j++) {
        for (int i = 0; i < job->size; i++) {
            float texel[3];
            bvi_brdf_lut_texel((i + 0.5) / job->size, (j + 0.5) / job->size, texel);
            for (int c = 0; c < 3; c++) {
                job->out[((size_t)j * job->size + i) * 3 + c] = bvi_half_from_float(texel[c]);
            }
        }
    }
}

void bvi_brdf_lut_compute(int size, uint16_t *out)
{
    lut_job job = {size, out};
    bvi_parallel_chunks((uint32_t)size, 4, 0, lut_rows, &job);
}
