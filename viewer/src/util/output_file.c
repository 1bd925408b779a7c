#include "output_file.h"

#include "error.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

bv_result bvi_output_begin(const char *path, char *temp_path, size_t temp_path_size)
{
    struct stat info;
    if (stat(path, &info) == 0 && S_ISDIR(info.st_mode)) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: it is a directory", path);
    }
    int length = snprintf(temp_path, temp_path_size, "%s.tmp-XXXXXX", path);
    if (length < 0 || (size_t)length >= temp_path_size) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: path too long", path);
    }
    int fd = mkstemp(temp_path);
    if (fd < 0) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, strerror(errno));
    }
    close(fd);
    return BV_SUCCESS;
}

bv_result bvi_output_commit(const char *temp_path, const char *path)
{
    /* mkstemp makes the file 0600; an output should get the usual umask-derived mode. */
    mode_t mask = umask(0);
    umask(mask);
    chmod(temp_path, 0666 & ~mask);
    if (rename(temp_path, path) != 0) {
        int error = errno;
        unlink(temp_path);
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, strerror(error));
    }
    return BV_SUCCESS;
}

void bvi_output_discard(const char *temp_path)
{
    unlink(temp_path);
}
