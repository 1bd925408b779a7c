#include "viewer_watch.h"

#include "util/error.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static bvi_file_stamp stamp_file(const char *path)
{
    struct stat info;
    if (stat(path, &info) != 0) {
        return (bvi_file_stamp){0};
    }
    return (bvi_file_stamp){
        .exists = true,
        .mtime_ns = (int64_t)info.st_mtim.tv_sec * 1000000000 + info.st_mtim.tv_nsec,
        .ctime_ns = (int64_t)info.st_ctim.tv_sec * 1000000000 + info.st_ctim.tv_nsec,
        .size = (int64_t)info.st_size,
        .inode = (uint64_t)info.st_ino,
        .device = (uint64_t)info.st_dev,
    };
}

static bool same_stamp(const bvi_file_stamp *a, const bvi_file_stamp *b)
{
    return a->exists == b->exists && a->mtime_ns == b->mtime_ns && a->ctime_ns == b->ctime_ns &&
           a->size == b->size && a->inode == b->inode && a->device == b->device;
}

bv_result bvi_watch_start(bvi_watch *watch, const char *path)
{
    *watch = (bvi_watch){0};
    bv_result result = bvi_asset_files_list(path, &watch->files);
    if (result != BV_SUCCESS) {
        return result;
    }
    watch->stamps = calloc(watch->files.count, sizeof *watch->stamps);
    if (!watch->stamps) {
        bvi_file_list_free(&watch->files);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: watching its files: out of memory", path);
    }
    bvi_watch_restamp(watch);
    return BV_SUCCESS;
}

bool bvi_watch_changed(const bvi_watch *watch)
{
    for (uint32_t i = 0; i < watch->files.count; i++) {
        bvi_file_stamp now = stamp_file(watch->files.paths[i]);
        if (!same_stamp(&now, &watch->stamps[i])) {
            return true;
        }
    }
    return false;
}

void bvi_watch_restamp(bvi_watch *watch)
{
    for (uint32_t i = 0; i < watch->files.count; i++) {
        watch->stamps[i] = stamp_file(watch->files.paths[i]);
    }
}

void bvi_watch_free(bvi_watch *watch)
{
    bvi_file_list_free(&watch->files);
    free(watch->stamps);
    *watch = (bvi_watch){0};
}
