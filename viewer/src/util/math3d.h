/* Internal: the little linear algebra the renderer needs. Matrices are column-major float[16]
 * (OpenGL's layout), vectors float[3]. */
#ifndef BV_MATH3D_H
#define BV_MATH3D_H

#include <stdbool.h>

void bvi_vec3_normalize(float v[3]);
void bvi_vec3_cross(const float a[3], const float b[3], float out[3]);
float bvi_vec3_dot(const float a[3], const float b[3]);

void bvi_mat4_identity(float out[16]);
void bvi_mat4_multiply(const float a[16], const float b[16], float out[16]); /* out = a * b */
void bvi_mat4_transform_point(const float m[16], const float p[3], float out[3]);
void bvi_mat4_perspective(float fov_y_rad, float aspect, float near_z, float far_z, float out[16]);
void bvi_mat4_look_at(const float eye[3], const float target[3], const float up[3], float out[16]);
/* The inverse transpose of m's upper 3x3, column-major float[9]: transforms normals correctly
 * under non-uniform scale. A singular matrix gives its transpose of cofactors unscaled. */
void bvi_mat4_normal_matrix(const float m[16], float out[9]);
/* The determinant of m's upper 3x3: negative for a mirroring transform. */
float bvi_mat4_determinant3(const float m[16]);
/* The inverse of an affine matrix (a camera's world matrix to its view matrix). */
void bvi_mat4_affine_inverse(const float m[16], float out[16]);
/* The inverse of any invertible matrix (a view-projection, for the sky's rays); false if singular. */
bool bvi_mat4_inverse(const float m[16], float out[16]);
/* OpenGL's orthographic projection of the box |x| <= half_width, |y| <= half_height. */
void bvi_mat4_orthographic(float half_width, float half_height, float near_z, float far_z, float out[16]);

#endif
