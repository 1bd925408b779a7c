#include "deform.h"

#include "util/error.h"
#include "util/parallel.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Below this many vertices a second thread costs more than it saves. */
#define PARALLEL_MIN_VERTICES 8192u

typedef struct deform_job {
    bvi_primitive *p;
    const bvi_deform *d;
    bool morph_tangents;
} deform_job;

static float *copy_floats(const float *values, size_t count)
{
    float *copy = values ? malloc(count * sizeof(float)) : NULL;
    if (copy) {
        memcpy(copy, values, count * sizeof(float));
    }
    return copy;
}

bv_result bvi_primitive_keep_rest(bvi_primitive *p)
{
    if (p->rest_positions) {
        return BV_SUCCESS;
    }
    size_t n = p->vertex_count;
    p->rest_positions = copy_floats(p->positions, 3 * n);
    p->rest_normals = copy_floats(p->normals, 3 * n);
    p->rest_tangents = copy_floats(p->tangents, 4 * n);
    if ((p->positions && !p->rest_positions) || (p->normals && !p->rest_normals) ||
        (p->tangents && !p->rest_tangents)) {
        free(p->rest_positions), free(p->rest_normals), free(p->rest_tangents);
        p->rest_positions = p->rest_normals = p->rest_tangents = NULL;
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "posing: out of memory");
    }
    return BV_SUCCESS;
}

static void add_delta(float *out, const float *delta, uint32_t v, float w)
{
    if (delta) {
        out[0] += w * delta[3 * v], out[1] += w * delta[3 * v + 1], out[2] += w * delta[3 * v + 2];
    }
}

static void normalize3(float *v)
{
    float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length > 0.0f) {
        v[0] /= length, v[1] /= length, v[2] /= length;
    }
}

static void morph_vertex(const deform_job *job, uint32_t v, float *pos, float *nrm, float *tan)
{
    const bvi_primitive *p = job->p;
    for (uint32_t t = 0; t < p->target_count; t++) {
        float w = job->d->morph_weights[t];
        if (w != 0.0f) {
            add_delta(pos, p->targets[t].positions, v, w);
            add_delta(nrm, p->targets[t].normals, v, w);
            if (job->morph_tangents) {
                add_delta(tan, p->targets[t].tangents, v, w);
            }
        }
    }
}

/* The weighted sum of the vertex's joint matrices, upper 3x4 (columns 0..3, rows 0..2). */
static void blend_joints(const bvi_primitive *p, const float *joints, uint32_t v, float m[12])
{
    memset(m, 0, 12 * sizeof(float));
    const uint16_t *index = &p->joints[(size_t)v * p->influence_count];
    const float *weight = &p->weights[(size_t)v * p->influence_count];
    for (uint32_t k = 0; k < p->influence_count; k++) {
        if (weight[k] == 0.0f) {
            continue;
        }
        const float *j = &joints[16 * (size_t)index[k]];
        for (int c = 0; c < 4; c++) {
            m[3 * c] += weight[k] * j[4 * c], m[3 * c + 1] += weight[k] * j[4 * c + 1], m[3 * c + 2] += weight[k] * j[4 * c + 2];
        }
    }
}

static void cross(const float *a, const float *b, float *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1], out[1] = a[2] * b[0] - a[0] * b[2], out[2] = a[0] * b[1] - a[1] * b[0];
}

/* M's inverse transpose is (c1 x c2 | c2 x c0 | c0 x c1) / det for columns c0, c1, c2. */
static void skin_vertex(const float m[12], float *pos, float *nrm, float *tan)
{
    float p[3] = {pos[0], pos[1], pos[2]};
    for (int r = 0; r < 3; r++) {
        pos[r] = m[r] * p[0] + m[3 + r] * p[1] + m[6 + r] * p[2] + m[9 + r];
    }
    float c12[3], c20[3], c01[3];
    cross(&m[3], &m[6], c12), cross(&m[6], &m[0], c20), cross(&m[0], &m[3], c01);
    float det = m[0] * c12[0] + m[1] * c12[1] + m[2] * c12[2];
    float sign = det < 0.0f ? -1.0f : 1.0f;
    if (nrm) {
        float n[3] = {nrm[0], nrm[1], nrm[2]};
        for (int r = 0; r < 3; r++) {
            nrm[r] = sign * (c12[r] * n[0] + c20[r] * n[1] + c01[r] * n[2]);
        }
        normalize3(nrm);
    }
    if (tan) {
        float t[3] = {tan[0], tan[1], tan[2]};
        for (int r = 0; r < 3; r++) {
            tan[r] = m[r] * t[0] + m[3 + r] * t[1] + m[6 + r] * t[2];
        }
        normalize3(tan);
        tan[3] *= sign;
    }
}

/* After morphing, the normal made unit and the tangent orthogonal to it (Gram-Schmidt), so that
 * the frame the skin then transforms is orthonormal. */
static void orthonormalize(float *nrm, float *tan)
{
    normalize3(nrm);
    if (!tan) {
        return;
    }
    float d = nrm[0] * tan[0] + nrm[1] * tan[1] + nrm[2] * tan[2];
    tan[0] -= d * nrm[0], tan[1] -= d * nrm[1], tan[2] -= d * nrm[2];
    if (tan[0] * tan[0] + tan[1] * tan[1] + tan[2] * tan[2] < 1e-12f) {
        /* A tangent along its normal (AnimatedMorphCube has some): any perpendicular direction is
         * as good as none, and keeps the frame orthonormal. The axis least along n is crossed. */
        int axis = fabsf(nrm[0]) < fabsf(nrm[1]) ? (fabsf(nrm[0]) < fabsf(nrm[2]) ? 0 : 2)
                                                 : (fabsf(nrm[1]) < fabsf(nrm[2]) ? 1 : 2);
        float e[3] = {axis == 0, axis == 1, axis == 2};
        cross(nrm, e, tan);
    }
    normalize3(tan);
}

static void deform_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const deform_job *job = user;
    bvi_primitive *p = job->p;
    for (uint32_t v = begin; v < end; v++) {
        float *pos = &p->positions[3 * (size_t)v];
        float *nrm = p->normals ? &p->normals[3 * (size_t)v] : NULL;
        float *tan = p->tangents ? &p->tangents[4 * (size_t)v] : NULL;
        memcpy(pos, &p->rest_positions[3 * (size_t)v], 3 * sizeof(float));
        if (nrm) memcpy(nrm, &p->rest_normals[3 * (size_t)v], 3 * sizeof(float));
        if (tan) memcpy(tan, &p->rest_tangents[4 * (size_t)v], 4 * sizeof(float));
        if (job->d->morph_weights && p->target_count) {
            float scratch[3] = {0, 0, 0}; /* tangent deltas land here when there is no tangent */
            morph_vertex(job, v, pos, nrm ? nrm : scratch, tan ? tan : scratch);
        }
        if (nrm) {
            orthonormalize(nrm, tan);
        }
        if (job->d->joint_matrices && p->influence_count) {
            float m[12];
            blend_joints(p, job->d->joint_matrices, v, m);
            skin_vertex(m, pos, nrm, tan);
        }
    }
}

void bvi_primitive_deform(bvi_primitive *p, const bvi_deform *d)
{
    deform_job job = {.p = p, .d = d, .morph_tangents = p->tangents && !p->tangents_generated};
    if (p->vertex_count >= PARALLEL_MIN_VERTICES) {
        bvi_parallel_for(p->vertex_count, 0, deform_range, &job);
    } else {
        deform_range(0, p->vertex_count, 0, &job);
    }
    bvi_primitive_compute_bounds(p);
    p->revision++;
}

/* The posed position of vertex v from the rest arrays: the same morph and blend as
 * deform_range, without the normal and tangent. */
static void posed_position(const bvi_primitive *p, const bvi_deform *d, uint32_t v, float out[3])
{
    const float *rest = p->rest_positions ? p->rest_positions : p->positions;
    memcpy(out, &rest[3 * (size_t)v], 3 * sizeof(float));
    for (uint32_t t = 0; d->morph_weights && t < p->target_count; t++) {
        if (d->morph_weights[t] != 0.0f) {
            add_delta(out, p->targets[t].positions, v, d->morph_weights[t]);
        }
    }
    if (d->joint_matrices && p->influence_count) {
        float m[12], q[3] = {out[0], out[1], out[2]};
        blend_joints(p, d->joint_matrices, v, m);
        for (int r = 0; r < 3; r++) {
            out[r] = m[r] * q[0] + m[3 + r] * q[1] + m[6 + r] * q[2] + m[9 + r];
        }
    }
}

void bvi_primitive_posed_bounds(bvi_primitive *p, const bvi_deform *d)
{
    for (int axis = 0; axis < 3; axis++) {
        p->bounds_min[axis] = FLT_MAX, p->bounds_max[axis] = -FLT_MAX;
    }
    for (uint32_t v = 0; v < p->vertex_count; v++) {
        float pos[3];
        posed_position(p, d, v, pos);
        for (int axis = 0; axis < 3; axis++) {
            p->bounds_min[axis] = pos[axis] < p->bounds_min[axis] ? pos[axis] : p->bounds_min[axis];
            p->bounds_max[axis] = pos[axis] > p->bounds_max[axis] ? pos[axis] : p->bounds_max[axis];
        }
    }
}
