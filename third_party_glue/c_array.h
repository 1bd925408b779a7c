// A std::vector handed to the C side as a malloc'd array (the C side frees it): NULL for an
// empty vector, or when out of memory (the caller tells the two apart by the size).
#ifndef BV_GLUE_C_ARRAY_H
#define BV_GLUE_C_ARRAY_H

#include <cstdlib>
#include <cstring>
#include <vector>

template <typename T> T *bvi_copy_to_c(const std::vector<T> &values)
{
    if (values.empty()) {
        return nullptr;
    }
    T *copy = static_cast<T *>(std::malloc(values.size() * sizeof(T)));
    if (copy) {
        std::memcpy(copy, values.data(), values.size() * sizeof(T));
    }
    return copy;
}

#endif
