/* What the bumpview command's parts share: the commands, exit codes, error reporting, what is
 * printed on stderr as a command goes, image comparison and the context made on a thread. */
#ifndef BV_CLI_H
#define BV_CLI_H

#include "bumpview.h"

#include <pthread.h>
#include <stdbool.h>

enum bvc_exit_code {
    EXIT_OK = 0,
    EXIT_DIFFERENT = 1, /* a comparison found the images further apart than the threshold */
    EXIT_USAGE = 2,
    EXIT_BAD_INPUT = 3,
    EXIT_SYSTEM = 4,
    BVC_PARSED = -1, /* no exit code: the arguments are parsed, the command goes on */
};

/* ---- the commands, one file each ------------------------------------------------------------- */

typedef struct bvc_command {
    const char *name;
    const char *summary; /* its line in the top-level help */
    int (*run)(int argc, char **argv); /* on the arguments after the command's name */
} bvc_command;

extern const bvc_command bvc_shot_command;
extern const bvc_command bvc_view_command;
extern const bvc_command bvc_batch_command;
extern const bvc_command bvc_diff_command;
extern const bvc_command bvc_export_command;
extern const bvc_command bvc_encode_command;
extern const bvc_command bvc_inspect_command;

/* Whether `bumpview ARG ...` means `bumpview view ARG ...`: ARG is no command but a file that
 * exists or is named .gltf / .glb. */
bool bvc_is_view_shortcut(const char *arg);

/* ---- help.c ---------------------------------------------------------------------------------- */

/* Every command's usage in brief: after a usage error of the commands without a usage of their
 * own, and when no command is given. */
extern const char bvc_usage_text[];
/* The exit codes of the commands that render or compare. */
extern const char bvc_exit_codes_text[];
/* `bumpview --help`: every command with its summary. */
void bvc_print_help(const bvc_command *const *commands, int count);
/* Prints "bumpview: ERROR" and the usage on stderr; returns EXIT_USAGE. */
int bvc_usage_failure(const char *error, const char *usage);
/* A command's arguments parsed by its table (arg_parser.h): BVC_PARSED to go on, EXIT_OK once
 * --help is printed, or the usage failure, `usage` after the message (NULL: the message alone). */
struct bvc_command_line;
int bvc_parse_arguments(const struct bvc_command_line *line, int argc, char **argv,
                        const char *usage);

/* ---- cli.c ----------------------------------------------------------------------------------- */

/* The exit code for an API result. */
int bvc_exit_code_for(bv_result result);
/* Prints bv_last_error() and returns its exit code. */
int bvc_fail(bv_result result);
/* The same for an error about `file` (the input a view of was drawn, ...): the message is put
 * after the file's name unless it names the file already, as the library's messages about the
 * files it reads do. */
int bvc_fail_about(bv_result result, const char *file);
/* Restarts the command with glibc's huge-page tunable set, unless it is set already; returns
 * only when no restart happened. */
void bvc_use_huge_pages(char **argv);

/* ---- cli.c: what the commands say on stderr as they go --------------------------------------- */

/* A bv_log_fn: warnings always, the rest when *(const bool *)user_data (--verbose). */
void bvc_print_log(bv_log_level level, const char *message, void *user_data);
/* The EGL platform, the OpenGL version and the renderer. */
void bvc_print_context(const bv_context *context);
/* What was drawn and what was loaded and skipped; `input` NULL: the built-in sample. */
void bvc_print_scene(const bv_scene *scene, const char *input);

/* ---- compare.c: `bumpview diff A B` and `shot --reference` ----------------------------------- */

typedef struct bvc_compare_options {
    const char *reference;   /* NULL: no comparison */
    const char *diff_output; /* NULL: no diff image */
    double threshold_db;     /* 0: BV_COMPARE_DEFAULT_THRESHOLD_DB */
} bvc_compare_options;

/* Compares `image` (named `name` in messages) with the reference file; prints the metric and
 * the verdict on stdout; writes the diff image when asked. Returns the exit code: 0 within the
 * threshold, 1 beyond it, 3 when the reference cannot be read or differs in size. */
int bvc_compare_with_reference(const bv_image *image, const char *name,
                               const bvc_compare_options *options);

/* ---- context_start.c ------------------------------------------------------------------------- */

/* The command's OpenGL context and render target, made on a thread of its own while the main
 * thread loads the scene: creating a context loads the driver and LLVM, and a target allocates
 * its multisampled buffers, tens of milliseconds that a shot would otherwise wait for. */
typedef struct bvc_context_start {
    bv_context_desc desc;
    bv_target_desc target_desc;
    pthread_t thread;
    bool threaded;       /* false: made on the calling thread, in bvc_context_start_begin */
    bv_context *context; /* the rest is the thread's until bvc_context_start_finish */
    bv_target *target;
    bv_result result;
    double ms, target_ms; /* how long the making of each took */
    char error[1024];    /* bv_last_error() of the thread that made it, on failure */
} bvc_context_start;

/* Starts making a context for `desc` and a target for `target_desc` in it; `start` must stay
 * where it is until finished. */
void bvc_context_start_begin(bvc_context_start *start, const bv_context_desc *desc,
                             const bv_target_desc *target_desc);
/* Waits for them. On success *out_context is the context, current on no thread (the first call
 * that uses it takes it), and *out_target the target; on failure start->error says why, and
 * whatever was made is destroyed. */
bv_result bvc_context_start_finish(bvc_context_start *start, bv_context **out_context,
                                   bv_target **out_target);

#endif
