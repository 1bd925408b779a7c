/* Internal: noticing that an asset's files changed on disk, by their stat() alone (a few system
 * calls a poll: nothing is read while nothing changes). */
#ifndef BV_VIEWER_WATCH_H
#define BV_VIEWER_WATCH_H

#include "asset_files.h"

#include <stdbool.h>
#include <stdint.h>

/* What stat() says of a file; any field changing is a change (an editor that saves by renaming
 * a new file into place changes the inode, one that writes in place the time and size). */
typedef struct bvi_file_stamp {
    bool exists;
    int64_t mtime_ns, ctime_ns, size;
    uint64_t inode, device;
} bvi_file_stamp;

typedef struct bvi_watch {
    bvi_file_list files;
    bvi_file_stamp *stamps; /* files.count */
} bvi_watch;

/* The asset at `path` and its files (asset_files.h), stamped now. */
bv_result bvi_watch_start(bvi_watch *watch, const char *path);
/* Whether any file differs from its stamp. */
bool bvi_watch_changed(const bvi_watch *watch);
/* Takes the stamps again (after a reload that failed: the next change retries). */
void bvi_watch_restamp(bvi_watch *watch);
void bvi_watch_free(bvi_watch *watch);

#endif
