#include "math3d.h"

#include <math.h>
#include <string.h>

void bvi_vec3_normalize(float v[3])
{
    float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length > 0.0f) {
        v[0] /= length;
        v[1] /= length;
        v[2] /= length;
    }
}

void bvi_vec3_cross(const float a[3], const float b[3], float out[3])
{
    float x = a[1] * b[2] - a[2] * b[1];
    float y = a[2] * b[0] - a[0] * b[2];
    float z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

float bvi_vec3_dot(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void bvi_mat4_identity(float out[16])
{
    memset(out, 0, 16 * sizeof(float));
    out[0] = out[5] = out[10] = out[15] = 1.0f;
}

void bvi_mat4_multiply(const float a[16], const float b[16], float out[16])
{
    float result[16];
    for (int column = 0; column < 4; column++) {
        for (int row = 0; row < 4; row++) {
            float sum = 0.0f;
            for (int k = 0; k < 4; k++) {
                sum += a[k * 4 + row] * b[column * 4 + k];
            }
            result[column * 4 + row] = sum;
        }
    }
    memcpy(out, result, sizeof result);
}

void bvi_mat4_transform_point(const float m[16], const float p[3], float out[3])
{
    float result[3];
    for (int row = 0; row < 3; row++) {
        result[row] = m[row] * p[0] + m[4 + row] * p[1] + m[8 + row] * p[2] + m[12 + row];
    }
    memcpy(out, result, sizeof result);
}

void bvi_mat4_perspective(float fov_y_rad, float aspect, float near_z, float far_z, float out[16])
{
    float f = 1.0f / tanf(fov_y_rad * 0.5f);
    memset(out, 0, 16 * sizeof(float));
    out[0] = f / aspect;
    out[5] = f;
    out[10] = (far_z + near_z) / (near_z - far_z);
    out[11] = -1.0f;
    out[14] = 2.0f * far_z * near_z / (near_z - far_z);
}

void bvi_mat4_look_at(const float eye[3], const float target[3], const float up[3], float out[16])
{
    float forward[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
    bvi_vec3_normalize(forward);
    float side[3];
    bvi_vec3_cross(forward, up, side);
    bvi_vec3_normalize(side);
    float true_up[3];
    bvi_vec3_cross(side, forward, true_up);

    bvi_mat4_identity(out);
    for (int i = 0; i < 3; i++) {
        out[i * 4 + 0] = side[i];
        out[i * 4 + 1] = true_up[i];
        out[i * 4 + 2] = -forward[i];
    }
    out[12] = -bvi_vec3_dot(side, eye);
    out[13] = -bvi_vec3_dot(true_up, eye);
    out[14] = bvi_vec3_dot(forward, eye);
}

void bvi_mat4_normal_matrix(const float m[16], float out[9])
{
    /* inverse(A)^T = cofactor(A) / det(A); the columns of the cofactor matrix are cross products
     * of A's columns. */
    const float *c0 = &m[0], *c1 = &m[4], *c2 = &m[8];
    float cof0[3], cof1[3], cof2[3];
    bvi_vec3_cross(c1, c2, cof0);
    bvi_vec3_cross(c2, c0, cof1);
    bvi_vec3_cross(c0, c1, cof2);
    float det = bvi_vec3_dot(c0, cof0);
    float scale = (det != 0.0f) ? 1.0f / det : 1.0f;
    for (int i = 0; i < 3; i++) {
        out[0 + i] = cof0[i] * scale;
        out[3 + i] = cof1[i] * scale;
        out[6 + i] = cof2[i] * scale;
    }
}

float bvi_mat4_determinant3(const float m[16])
{
    float cof0[3];
    bvi_vec3_cross(&m[4], &m[8], cof0);
    return bvi_vec3_dot(&m[0], cof0);
}

void bvi_mat4_affine_inverse(const float m[16], float out[16])
{
    /* The inverse of the 3x3 part is the transpose of its inverse transpose. */
    float inverse_transpose[9];
    bvi_mat4_normal_matrix(m, inverse_transpose);
    bvi_mat4_identity(out);
    for (int column = 0; column < 3; column++) {
        for (int row = 0; row < 3; row++) {
            out[column * 4 + row] = inverse_transpose[row * 3 + column];
        }
    }
    for (int row = 0; row < 3; row++) {
        out[12 + row] = -(out[row] * m[12] + out[4 + row] * m[13] + out[8 + row] * m[14]);
    }
}

void bvi_mat4_orthographic(float half_width, float half_height, float near_z, float far_z, float out[16])
{
    memset(out, 0, 16 * sizeof(float));
    out[0] = 1.0f / half_width;
    out[5] = 1.0f / half_height;
    out[10] = 2.0f / (near_z - far_z);
    out[14] = (far_z + near_z) / (near_z - far_z);
    out[15] = 1.0f;
}

/* Cramer's rule by 2x2 sub-determinants (the expansion of the Laplace theorem on row pairs). */
bool bvi_mat4_inverse(const float m[16], float out[16])
{
    float s0 = m[0] * m[5] - m[4] * m[1], s1 = m[0] * m[6] - m[4] * m[2];
    float s2 = m[0] * m[7] - m[4] * m[3], s3 = m[1] * m[6] - m[5] * m[2];
    float s4 = m[1] * m[7] - m[5] * m[3], s5 = m[2] * m[7] - m[6] * m[3];
    float c5 = m[10] * m[15] - m[14] * m[11], c4 = m[9] * m[15] - m[13] * m[11];
    float c3 = m[9] * m[14] - m[13] * m[10], c2 = m[8] * m[15] - m[12] * m[11];
    float c1 = m[8] * m[14] - m[12] * m[10], c0 = m[8] * m[13] - m[12] * m[9];
    float det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
    if (det == 0.0f || !isfinite(det)) {
        return false;
    }
    float k = 1.0f / det;
    out[0] = (m[5] * c5 - m[6] * c4 + m[7] * c3) * k;
    out[1] = (-m[1] * c5 + m[2] * c4 - m[3] * c3) * k;
    out[2] = (m[13] * s5 - m[14] * s4 + m[15] * s3) * k;
    out[3] = (-m[9] * s5 + m[10] * s4 - m[11] * s3) * k;
    out[4] = (-m[4] * c5 + m[6] * c2 - m[7] * c1) * k;
    out[5] = (m[0] * c5 - m[2] * c2 + m[3] * c1) * k;
    out[6] = (-m[12] * s5 + m[14] * s2 - m[15] * s1) * k;
    out[7] = (m[8] * s5 - m[10] * s2 + m[11] * s1) * k;
    out[8] = (m[4] * c4 - m[5] * c2 + m[7] * c0) * k;
    out[9] = (-m[0] * c4 + m[1] * c2 - m[3] * c0) * k;
    out[10] = (m[12] * s4 - m[13] * s2 + m[15] * s0) * k;
    out[11] = (-m[8] * s4 + m[9] * s2 - m[11] * s0) * k;
    out[12] = (-m[4] * c3 + m[5] * c1 - m[6] * c0) * k;
    out[13] = (m[0] * c3 - m[1] * c1 + m[2] * c0) * k;
    out[14] = (-m[12] * s3 + m[13] * s1 - m[14] * s0) * k;
    out[15] = (m[8] * s3 - m[9] * s1 + m[10] * s0) * k;
    return true;
}
