/* Internal: the irradiance of a cube map as 9 spherical-harmonic coefficients (Ramamoorthi and
 * Hanrahan, "An Efficient Representation for Irradiance Environment Maps", 2001), in the order
 * and scale environment_data.h documents. */
#ifndef BV_SPHERICAL_HARMONICS_H
#define BV_SPHERICAL_HARMONICS_H

#include "cube_map.h"

/* Projects level 0 of `cube` (each texel weighted by its exact solid angle), convolves with the
 * clamped cosine (A0 = pi, A1 = 2pi/3, A2 = pi/4) and divides by pi. */
void bvi_sh_irradiance(const bvi_cube_float *cube, float sh[9][3]);
/* sum_k sh[k] Y_k(n) for unit n: the diffuse light a white Lambertian surface reflects. */
void bvi_sh_evaluate(const float sh[9][3], const float n[3], float out[3]);

#endif
