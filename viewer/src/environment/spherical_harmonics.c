#include "spherical_harmonics.h"

#include <stddef.h>

static void basis(const float n[3], double y[9])
{
    double x = n[0], yy = n[1], z = n[2];
    y[0] = 0.282095;
    y[1] = 0.488603 * yy;
    y[2] = 0.488603 * z;
    y[3] = 0.488603 * x;
    y[4] = 1.092548 * x * yy;
    y[5] = 1.092548 * yy * z;
    y[6] = 0.315392 * (3.0 * z * z - 1.0);
    y[7] = 1.092548 * x * z;
    y[8] = 0.546274 * (x * x - yy * yy);
}

/* One face's projection, summed in a fixed order (the result must not depend on threads). */
static void project_face(const bvi_cube_float *cube, int face, double sum[9][3])
{
    int e = cube->edge;
    const float *texels = cube->level[0] + (size_t)face * e * e * 3;
    for (int j = 0; j < e; j++) {
        for (int i = 0; i < e; i++) {
            float n[3];
            double y[9];
            bvi_cube_direction(face, ((float)i + 0.5f) / (float)e, ((float)j + 0.5f) / (float)e, n);
            basis(n, y);
            double omega = bvi_cube_texel_solid_angle(e, i, j);
            const float *rgb = texels + ((size_t)j * e + i) * 3;
            for (int k = 0; k < 9; k++) {
                for (int c = 0; c < 3; c++) {
                    sum[k][c] += y[k] * omega * rgb[c];
                }
            }
        }
    }
}

void bvi_sh_irradiance(const bvi_cube_float *cube, float sh[9][3])
{
    double sum[9][3] = {{0.0}};
    for (int face = 0; face < 6; face++) {
        project_face(cube, face, sum);
    }
    /* A_l / pi for bands 0, 1, 2. */
    static const double band[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};
    for (int k = 0; k < 9; k++) {
        for (int c = 0; c < 3; c++) {
            sh[k][c] = (float)(sum[k][c] * band[k]);
        }
    }
}

void bvi_sh_evaluate(const float sh[9][3], const float n[3], float out[3])
{
    double y[9];
    basis(n, y);
    for (int c = 0; c < 3; c++) {
        double v = 0.0;
        for (int k = 0; k < 9; k++) {
            v += sh[k][c] * y[k];
        }
        out[c] = (float)v;
    }
}
