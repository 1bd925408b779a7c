/* bv_normal_map_encode: the image read, the float chain, the encoding, the GPU round trip and
 * the measures, in that order, each timed. */
#include "bumpview.h"

#include "util/clock.h"
#include "context.h"
#include "normalmap/dds_write.h"
#include "util/error.h"
#include "image/image_file.h"
#include "util/large_alloc.h"
#include "normalmap/normal_formats.h"
#include "normal_gpu_check.h"
#include "normalmap/normal_map_measure.h"
#include "normal_upload.h"
#include "util/output_file.h"
#include "util/parallel.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

/* Messages from the layers below that do not know the file (upload, GL) get the image's name in
 * front, so that every failure of bv_normal_map_encode names the file it was about. */
static bv_result name_the_file(bv_result result, const char *path)
{
    const char *message = bv_last_error();
    size_t length = strlen(path);
    if (result == BV_SUCCESS || (strncmp(message, path, length) == 0 && message[length] == ':')) {
        return result;
    }
    char copy[1024];
    snprintf(copy, sizeof copy, "%s", message);
    return bvi_fail(result, "%s: %s", path, copy);
}

static bv_result check_desc(const bv_normal_map_desc *desc)
{
    const char *path = desc->image_path;
    if (!path || !*path) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_normal_map_encode: no image_path");
    }
    if ((unsigned)desc->format >= BV_NORMAL_FORMAT_COUNT || desc->format == BV_NORMAL_FORMAT_NONE) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "%s: format %d is not a normal-map storage format (rgb8, rg8, bc5, "
                        "bc5-driver, oct8, rgb16f)", path, (int)desc->format);
    }
    if (desc->format == BV_NORMAL_FORMAT_BC5_DRIVER && !desc->context) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "%s: bc5-driver needs a bv_context: the OpenGL driver does the encoding",
                        path);
    }
    if (desc->threads < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: threads is %d", path, desc->threads);
    }
    if (desc->dds_path) {
        if (!*desc->dds_path) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: dds_path is empty", path);
        }
        /* An output that cannot be written is reported before the work, not after it. */
        char temp_path[4096];
        bv_result result = bvi_output_begin(desc->dds_path, temp_path, sizeof temp_path);
        if (result != BV_SUCCESS) {
            return result;
        }
        bvi_output_discard(temp_path);
    }
    return BV_SUCCESS;
}

/* Upload (timed), read-back of the driver's blocks for bc5-driver, and the decode check. On
 * success `driver_blocks` holds the read-back (bc5-driver only). */
static bv_result gpu_round_trip(const bv_normal_map_desc *desc, const bvi_encoded_map *encoded,
                                int threads, bvi_encoded_map *driver_blocks,
                                bv_normal_map_report *out)
{
    bv_result result = bvi_context_make_current(desc->context);
    if (result != BV_SUCCESS) {
        return result;
    }
    GLuint texture = 0;
    result = bvi_normal_map_upload(encoded, bvi_context_caps(desc->context)->texture_storage, &texture, &out->upload_ms);
    if (result != BV_SUCCESS) {
        return result;
    }
    const bvi_encoded_map *on_gpu = encoded;
    if (desc->format == BV_NORMAL_FORMAT_BC5_DRIVER) {
        result = bvi_normal_map_read_back_bc5(texture, encoded, driver_blocks);
        on_gpu = driver_blocks;
    }
    if (result == BV_SUCCESS) {
        double started = bvi_now_ms();
        result = bvi_normal_gpu_check(desc->context, texture, on_gpu, threads,
                                      &out->gpu_check_max_deg);
        out->gpu_check_ms = bvi_now_ms() - started;
    }
    glDeleteTextures(1, &texture);
    out->gpu_measured = result == BV_SUCCESS;
    return result;
}

static void copy_source_stats(const bvi_normal_source_stats *stats, bv_normal_map_source *out)
{
    *out = (bv_normal_map_source){
        .texels = stats->texels,
        .below_horizon = stats->below_horizon,
        .far_from_unit = stats->far_from_unit,
        .grey = stats->grey,
    };
}

static bv_result encode_and_measure(const bv_normal_map_desc *desc, const bvi_image *image,
                                    bv_normal_map_report *out)
{
    int threads = out->threads;
    bvi_normal_chain chain = {0};
    bvi_normal_source_stats stats = {0};
    bvi_encoded_map encoded = {0}, driver_blocks = {0};

    double started = bvi_now_ms();
    bv_result result = bvi_normal_chain_build(image, threads, &chain, &stats);
    out->chain_ms = bvi_now_ms() - started;
    if (result == BV_SUCCESS) {
        copy_source_stats(&stats, &out->source);
        started = bvi_now_ms();
        result = bvi_normal_map_encode(image, &chain, desc->format, threads, &encoded);
        out->encode_ms = bvi_now_ms() - started;
    }
    if (result == BV_SUCCESS && desc->context) {
        result = gpu_round_trip(desc, &encoded, threads, &driver_blocks, out);
    }
    /* What is measured and written is what the GPU holds. */
    const bvi_encoded_map *stored =
        desc->format == BV_NORMAL_FORMAT_BC5_DRIVER ? &driver_blocks : &encoded;
    if (result == BV_SUCCESS) {
        started = bvi_now_ms();
        result = bvi_normal_map_measure(&chain, stored, threads, out);
        out->measure_ms = bvi_now_ms() - started;
    }
    if (result == BV_SUCCESS) {
        out->level_count = stored->level_count;
        for (int i = 0; i < stored->level_count; i++) {
            bv_normal_map_level *level = &out->levels[i];
            level->width = stored->levels[i].width;
            level->height = stored->levels[i].height;
            level->gpu_bytes = bvi_normal_level_gpu_bytes(desc->format, level->width, level->height);
            out->gpu_bytes += level->gpu_bytes;
        }
    }
    result = name_the_file(result, desc->image_path);
    if (result == BV_SUCCESS && desc->dds_path) {
        started = bvi_now_ms();
        result = bvi_dds_write(desc->dds_path, stored, &out->dds_bytes);
        out->write_ms = bvi_now_ms() - started;
    }
    bvi_encoded_map_free(&driver_blocks);
    bvi_encoded_map_free(&encoded);
    bvi_normal_chain_free(&chain);
    return result;
}

bv_result bv_normal_map_encode(const bv_normal_map_desc *desc, bv_normal_map_report *out)
{
    if (!desc || !out) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_normal_map_encode: NULL argument");
    }
    *out = (bv_normal_map_report){.format = desc->format};
    bv_result result = check_desc(desc);
    if (result != BV_SUCCESS) {
        return result;
    }
    out->threads = desc->threads ? desc->threads : bvi_core_count();

    bvi_image image = {0};
    double started = bvi_now_ms();
    result = bvi_image_read_file(desc->image_path, &image);
    out->decode_ms = bvi_now_ms() - started;
    if (result != BV_SUCCESS) {
        return result;
    }
    out->width = image.width;
    out->height = image.height;
    out->channels = image.channels;
    result = encode_and_measure(desc, &image, out);
    bvi_large_free(image.pixels);
    if (result != BV_SUCCESS) {
        bv_normal_format format = out->format;
        *out = (bv_normal_map_report){.format = format};
    }
    return result;
}
