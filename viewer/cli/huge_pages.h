/* Transparent huge pages for the process's large allocations (huge_pages.c). */
#ifndef BV_CLI_HUGE_PAGES_H
#define BV_CLI_HUGE_PAGES_H

/* Restarts the command with glibc's huge-page tunable set, unless it is set already; returns
 * only when no restart happened. */
void bvc_use_huge_pages(char **argv);

#endif
