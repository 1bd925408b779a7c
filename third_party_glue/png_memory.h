// Glue-internal (C++): PNG encoding into memory, for images embedded in binary glTF.
#ifndef BV_PNG_MEMORY_H
#define BV_PNG_MEMORY_H

#include <cstdint>
#include <string>
#include <vector>

// Appends the PNG encoding of the pixels to `out`; on failure returns false and sets `error`.
bool bvi_png_encode_append(int width, int height, int channels, const uint8_t *pixels,
                           std::vector<unsigned char> &out, std::string &error);

#endif
