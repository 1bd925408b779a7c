/* Memory in transparent huge pages for the whole process, the GL driver's included.
 *
 * On the machines we measure on, faulting in a fresh 4 KiB page costs about 16 us (4 ms per MiB
 * against 0.065 ms per MiB in huge pages: tests/bench/page_bench), and Mesa's llvmpipe allocates
 * and clears every texture level and framebuffer through malloc: on DamagedHelmet that is most
 * of a screenshot's time. glibc gives its large (mmap'd) blocks huge pages when its tunable
 * glibc.malloc.hugetlb=1 is set, and reads tunables only when a process starts, so the command
 * starts itself again once with it set (a few milliseconds). */
#define _GNU_SOURCE
#include "huge_pages.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TUNABLE "glibc.malloc.hugetlb=1"

void bvc_use_huge_pages(char **argv)
{
    const char *tunables = getenv("GLIBC_TUNABLES");
    if (tunables && strstr(tunables, "glibc.malloc.hugetlb")) {
        return; /* set already: by us before this start, or by the caller, whose choice stands */
    }
    char value[1024];
    int length = tunables && *tunables ? snprintf(value, sizeof value, "%s:%s", tunables, TUNABLE)
                                       : snprintf(value, sizeof value, "%s", TUNABLE);
    if (length < 0 || (size_t)length >= sizeof value || setenv("GLIBC_TUNABLES", value, 1) != 0) {
        return;
    }
    execv("/proc/self/exe", argv);
    /* No exec (no /proc): go on with 4 KiB pages, slower but the same. Leave no trace in the
     * environment that would stop a later attempt. */
    if (tunables) {
        setenv("GLIBC_TUNABLES", tunables, 1);
    } else {
        unsetenv("GLIBC_TUNABLES");
    }
}
