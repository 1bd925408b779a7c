#include "mip_taps.h"

#include <math.h>

void bvi_mip_taps(int source_size, int size, bvi_axis_taps *taps)
{
    double scale = (double)source_size / (double)size;
    for (int i = 0; i < size; i++) {
        double start = i * scale, end = (i + 1) * scale;
        int first = (int)floor(start);
        int last = (int)ceil(end) - 1;
        last = last >= source_size ? source_size - 1 : last;
        taps[i].first = (uint32_t)first;
        taps[i].count = last - first + 1;
        for (int j = first; j <= last; j++) {
            double covered = fmin(end, j + 1.0) - fmax(start, (double)j);
            taps[i].weight[j - first] = (float)(covered / scale);
        }
    }
}

int bvi_mip_level_count(int width, int height)
{
    int levels = 1;
    for (int side = width > height ? width : height; side > 1; side /= 2) {
        levels++;
    }
    return levels;
}
