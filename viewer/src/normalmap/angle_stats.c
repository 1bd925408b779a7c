#include "angle_stats.h"

#include "util/parallel.h"

#include <math.h>

#define RAD_TO_DEG 57.29577951308232

double bvi_angle_deg(const float *a, const float *b)
{
    double ax = a[0], ay = a[1], az = a[2], bx = b[0], by = b[1], bz = b[2];
    double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz) * RAD_TO_DEG;
}

typedef struct angles_job {
    const float *a, *b;
    float *out;
} angles_job;

static void angles_range(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)worker;
    const angles_job *job = user;
    for (size_t i = begin; i < end; i++) {
        job->out[i] = (float)bvi_angle_deg(job->a + 3 * i, job->b + 3 * i);
    }
}

void bvi_angles_deg(const float *a, const float *b, size_t count, int threads, float *out_deg)
{
    angles_job job = {a, b, out_deg};
    /* Below a few thousand texels a thread costs more than it saves. */
    bvi_parallel_for((uint32_t)count, count < 16384 ? 1 : threads, angles_range, &job);
}

/* The k-th smallest (0-based) of values[0, count): Hoare's selection with a median-of-three
 * pivot, linear on average; sorting millions of angles for one percentile would cost ten times
 * as much. */
static float select_kth(float *values, size_t count, size_t k)
{
    size_t low = 0, high = count - 1;
    while (low < high) {
        size_t mid = low + (high - low) / 2;
        float a = values[low], b = values[mid], c = values[high];
        float pivot = (a < b) ? ((b < c) ? b : (a < c ? c : a)) : ((a < c) ? a : (b < c ? c : b));
        size_t i = low, j = high;
        while (i <= j) {
            while (values[i] < pivot) {
                i++;
            }
            while (values[j] > pivot) {
                j--;
            }
            if (i <= j) {
                float t = values[i];
                values[i] = values[j];
                values[j] = t;
                i++;
                if (j == 0) {
                    break;
                }
                j--;
            }
        }
        /* Now values[low, j] <= pivot <= values[i, high], and the gap between holds pivots. */
        if (k <= j && j != (size_t)-1 && j >= low) {
            high = j;
        } else if (k >= i) {
            low = i;
        } else {
            return values[k];
        }
    }
    return values[k];
}

bv_angle_error bvi_angle_summary(float *angles_deg, size_t count)
{
    bv_angle_error error = {0};
    if (count == 0) {
        return error;
    }
    double sum = 0.0;
    float max = 0.0f;
    for (size_t i = 0; i < count; i++) {
        sum += angles_deg[i];
        max = angles_deg[i] > max ? angles_deg[i] : max;
    }
    size_t rank = (size_t)ceil(0.99 * (double)count); /* nearest rank, 1-based */
    error.mean_deg = sum / (double)count;
    error.p99_deg = select_kth(angles_deg, count, rank - 1);
    error.max_deg = max;
    return error;
}
