/* The one argument parser of the bumpview commands. Each command describes its options in tables
 * (bvc_option, in groups): the same entries parse the command line and print its --help
 * (bvc_print_command_help, help.c), so that the two cannot drift apart. Options are
 * `--name value`, `--name=value` or `-x value`; flags take no value; -h and --help are every
 * command's. */
#ifndef BV_CLI_ARG_PARSER_H
#define BV_CLI_ARG_PARSER_H

#include "bumpview.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct bvc_option bvc_option;
typedef struct bvc_command_line bvc_command_line;

typedef struct bvc_parser {
    const bvc_command_line *line;
    int argc;
    char **argv;
    int next;
    char *error;
    size_t error_size;
    bool help; /* -h or --help was given */
} bvc_parser;

/* Stores an option's value into `field` (the entry's offset into its group's target); false,
 * after bvc_usage_error, when the value is not one it takes. `value` is NULL for a flag. */
typedef bool bvc_option_fn(bvc_parser *p, const bvc_option *option, const char *value, void *field);
/* Takes an argument that is no option (an input file); false after bvc_usage_error. */
typedef bool bvc_positional_fn(bvc_parser *p, const char *arg, void *target);

struct bvc_option {
    const char *name;     /* "--size" */
    char short_name;      /* 'o': -o too; 0: none */
    const char *value;    /* the value's placeholder in the help ("WxH"); NULL: a flag */
    const char *help;     /* one or two sentences, wrapped by the help printer */
    bvc_option_fn *parse; /* NULL: a flag that sets the bool at `offset` */
    size_t offset;        /* of the field in the group's target */
    /* bvc_store_int: the range, both ends included. bvc_store_float with a `limit`: above min,
     * and when max is not 0 below it (or at it with max_included); `limit` is the message
     * when outside. */
    int min, max;
    bool max_included;
    const char *limit;
};

typedef enum bvc_group_style {
    BVC_LISTED,  /* each option on a line of its own, with its help */
    BVC_BRIEF,   /* the names on a line, then the group's note: options another help explains */
    BVC_REFUSED, /* not in the help; each is refused, the note the message (%s: its name) */
} bvc_group_style;

typedef struct bvc_option_group {
    const char *title; /* heading in the help ("loading options:"); NULL: none */
    const bvc_option *options;
    int count;
    void *target; /* the struct that the options' offsets are into */
    bvc_group_style style;
    const char *note;
} bvc_option_group;

/* A command's arguments. Where two groups name the same option the first wins, in the parse
 * and in the help alike. */
struct bvc_command_line {
    const char *usage;  /* "usage: bumpview ..." lines, first in the help */
    const char *about;  /* the help's text between the usage and the options; NULL: none */
    const char *epilog; /* the help's text after the options (exit codes); NULL: none */
    const bvc_option_group *groups;
    int group_count;
    bvc_positional_fn *positional;
    void *positional_target;
    /* Messages with the argument as %s; NULL: "unknown option '%s'", "%s needs a value". */
    const char *unknown_option;
    const char *missing_value;
};

#define BVC_COUNT_OF(array) ((int)(sizeof(array) / sizeof((array)[0])))

/* Parses the arguments against the command line's tables. On a usage error returns false with
 * the message in `error`; *help is whether -h or --help was given. */
bool bvc_parse_command_line(const bvc_command_line *line, int argc, char **argv, char *error,
                            size_t error_size, bool *help);
/* Prints the command's help from the same tables (help.c). */
void bvc_print_command_help(const bvc_command_line *line);

/* Formats the message into the parser's error and returns false. */
bool bvc_usage_error(bvc_parser *p, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
bool bvc_parse_float(bvc_parser *p, const char *name, const char *text, float *out);
bool bvc_parse_int(bvc_parser *p, const char *name, const char *text, int min, int max, int *out);

/* The option handlers of the common kinds. */
bvc_option_fn bvc_store_string; /* const char *: the value as given */
bvc_option_fn bvc_store_int;    /* int, from min to max */
bvc_option_fn bvc_store_float;  /* float, within the limit */
/* A double field read at float precision, as these options always were: the same value to the
 * bit, and so the same verdicts. */
bvc_option_fn bvc_store_float_as_double;

/* The name of an enum's value; NULL for none. */
typedef const char *bvc_name_fn(int value);
/* "a, b, c": the names of the values 0 to count - 1 but `skip` (-1: none), then `last` (NULL:
 * none), into `out`. */
void bvc_name_list(char *out, size_t size, bvc_name_fn *name_of, int count, int skip,
                   const char *last);
/* "NAME: 'TEXT' is not one of a, b, c" (the list as bvc_name_list makes it); returns false. */
bool bvc_not_one_of(bvc_parser *p, const char *name, const char *text, bvc_name_fn *name_of,
                    int count, int skip, const char *last);

#endif
