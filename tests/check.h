/* A minimal test harness: CHECK records a failure with its location and goes on, so that one run
 * reports every broken expectation; check_exit_code() ends main with the verdict. */
#ifndef BV_TEST_CHECK_H
#define BV_TEST_CHECK_H

#include <stdio.h>

static int check_failures = 0;
static int check_count = 0;

#define CHECK(condition, ...)                                                                  \
    do {                                                                                       \
        check_count++;                                                                         \
        if (!(condition)) {                                                                    \
            check_failures++;                                                                  \
            fprintf(stderr, "%s:%d: CHECK(%s) failed: ", __FILE__, __LINE__, #condition);       \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fputc('\n', stderr);                                                               \
        }                                                                                      \
    } while (0)

static int check_exit_code(void)
{
    printf("%d checks, %d failed\n", check_count, check_failures);
    return check_failures ? 1 : 0;
}

#endif
