/* The samples/ program's output: a well-formed binary glTF 2.0 of the built-in scene, with
 * normal textures, embedded PNG images and no TANGENT attribute (the scene has none of its own). */
#include "check.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint32_t read_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static int count(const char *text, const char *word)
{
    int n = 0;
    for (const char *at = text; (at = strstr(at, word)) != NULL; at += strlen(word)) {
        n++;
    }
    return n;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_sample_glb FILE.glb\n");
        return 2;
    }
    FILE *file = fopen(argv[1], "rb");
    CHECK(file != NULL, "cannot open %s", argv[1]);
    if (!file) {
        return check_exit_code();
    }
    fseek(file, 0, SEEK_END);
    long size = ftell(file);
    fseek(file, 0, SEEK_SET);
    unsigned char *bytes = malloc((size_t)size + 1);
    CHECK(fread(bytes, 1, (size_t)size, file) == (size_t)size, "short read");
    fclose(file);

    /* glTF 2.0, 4.4.3: 12-byte header, then a JSON chunk and a BIN chunk. */
    CHECK(size > 28 && memcmp(bytes, "glTF", 4) == 0, "no glTF magic");
    CHECK(read_u32(bytes + 4) == 2, "container version %u", read_u32(bytes + 4));
    CHECK(read_u32(bytes + 8) == (uint32_t)size, "header length %u, file %ld", read_u32(bytes + 8), size);
    uint32_t json_length = read_u32(bytes + 12);
    CHECK(memcmp(bytes + 16, "JSON", 4) == 0, "first chunk is not JSON");
    CHECK(20 + json_length + 8 <= (uint32_t)size, "JSON chunk overruns the file");
    if (20 + json_length + 8 <= (uint32_t)size) {
        char *json = malloc(json_length + 1);
        memcpy(json, bytes + 20, json_length);
        json[json_length] = '\0';
        const unsigned char *bin = bytes + 20 + json_length;
        CHECK(memcmp(bin + 4, "BIN", 4) == 0, "second chunk is not BIN");
        CHECK(count(json, "\"normalTexture\"") == 2, "normalTexture %d times", count(json, "\"normalTexture\""));
        CHECK(count(json, "\"image/png\"") == 3, "%d PNG images", count(json, "\"image/png\""));
        CHECK(count(json, "TANGENT") == 0, "TANGENT present");
        CHECK(count(json, "\"POSITION\"") == 2, "%d POSITION attributes", count(json, "\"POSITION\""));
        /* Each embedded PNG starts with its signature inside the BIN chunk. */
        const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        int pngs = 0;
        uint32_t bin_length = read_u32(bin);
        for (uint32_t i = 0; i + 8 <= bin_length; i++) {
            pngs += memcmp(bin + 8 + i, signature, 8) == 0;
        }
        CHECK(pngs == 3, "%d PNG signatures in the BIN chunk", pngs);
        free(json);
    }
    free(bytes);
    return check_exit_code();
}
