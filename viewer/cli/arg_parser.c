#include "arg_parser.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool bvc_usage_error(bvc_parser *p, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(p->error, p->error_size, format, args);
    va_end(args);
    return false;
}

bool bvc_parse_float(bvc_parser *p, const char *name, const char *text, float *out)
{
    char *end = NULL;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !isfinite(value)) {
        return bvc_usage_error(p, "%s: '%s' is not a number", name, text);
    }
    *out = (float)value;
    return true;
}

bool bvc_parse_int(bvc_parser *p, const char *name, const char *text, int min, int max, int *out)
{
    char *end = NULL;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0 || value < min || value > max) {
        return bvc_usage_error(p, "%s: '%s' is not a whole number from %d to %d", name, text, min, max);
    }
    *out = (int)value;
    return true;
}

bool bvc_store_string(bvc_parser *p, const bvc_option *option, const char *value, void *field)
{
    (void)p;
    (void)option;
    *(const char **)field = value;
    return true;
}

bool bvc_store_int(bvc_parser *p, const bvc_option *option, const char *value, void *field)
{
    return bvc_parse_int(p, option->name, value, option->min, option->max, field);
}

static bool within_limit(const bvc_option *option, float value)
{
    if (!option->limit) {
        return true;
    }
    if (!(value > (float)option->min)) {
        return false;
    }
    float max = (float)option->max;
    return option->max == 0 || (option->max_included ? value <= max : value < max);
}

bool bvc_store_float(bvc_parser *p, const bvc_option *option, const char *value, void *field)
{
    float *out = field;
    return bvc_parse_float(p, option->name, value, out) &&
           (within_limit(option, *out) || bvc_usage_error(p, "%s: %s", option->name, option->limit));
}

bool bvc_store_float_as_double(bvc_parser *p, const bvc_option *option, const char *value,
                               void *field)
{
    float number = 0.0f;
    if (!bvc_store_float(p, option, value, &number)) {
        return false;
    }
    *(double *)field = number;
    return true;
}

void bvc_name_list(char *out, size_t size, bvc_name_fn *name_of, int count, int skip,
                   const char *last)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i <= count; i++) {
        const char *name = i < count ? (i == skip ? NULL : name_of(i)) : last;
        if (name && used < size) {
            int n = snprintf(out + used, size - used, "%s%s", used ? ", " : "", name);
            used += n > 0 ? (size_t)n : 0;
        }
    }
}

bool bvc_not_one_of(bvc_parser *p, const char *name, const char *text, bvc_name_fn *name_of,
                    int count, int skip, const char *last)
{
    char names[256];
    bvc_name_list(names, sizeof names, name_of, count, skip, last);
    return bvc_usage_error(p, "%s: '%s' is not one of %s", name, text, names);
}

/* Whether `arg` is the option: -x, --name, or --name=value for one that takes a value (*inline
 * then points at the value). */
static bool matches(const bvc_option *option, const char *arg, const char **inline_value)
{
    *inline_value = NULL;
    if (option->short_name && arg[0] == '-' && arg[1] == option->short_name && arg[2] == '\0') {
        return true;
    }
    size_t length = strlen(option->name);
    if (strncmp(arg, option->name, length) != 0) {
        return false;
    }
    if (arg[length] == '=' && option->value) {
        *inline_value = arg + length + 1;
        return true;
    }
    return arg[length] == '\0';
}

/* The first entry that `arg` is, in the order of the groups; NULL: none. */
static const bvc_option *find_option(const bvc_command_line *line, const char *arg,
                                     const bvc_option_group **out_group, const char **inline_value)
{
    for (int g = 0; g < line->group_count; g++) {
        const bvc_option_group *group = &line->groups[g];
        for (int i = 0; i < group->count; i++) {
            if (matches(&group->options[i], arg, inline_value)) {
                *out_group = group;
                return &group->options[i];
            }
        }
    }
    return NULL;
}

/* The command's own message for an argument, else the common one. The formats come from the
 * command's tables, never from the command line. */
static bool argument_error(bvc_parser *p, const char *format, const char *fallback, const char *arg)
{
    return bvc_usage_error(p, format ? format : fallback, arg);
}

static bool parse_option(bvc_parser *p, const bvc_option_group *group, const bvc_option *option,
                         const char *arg, const char *value)
{
    if (group->style == BVC_REFUSED) {
        return argument_error(p, group->note, "%s is not taken here", option->name);
    }
    void *field = (char *)group->target + option->offset;
    if (!option->value && !option->parse) {
        *(bool *)field = true;
        return true;
    }
    if (!option->value) {
        return option->parse(p, option, NULL, field);
    }
    if (!value) {
        if (p->next >= p->argc) {
            return argument_error(p, p->line->missing_value, "%s needs a value", arg);
        }
        value = p->argv[p->next++];
    }
    return option->parse(p, option, value, field);
}

static bool parse_argument(bvc_parser *p, const char *arg)
{
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        p->help = true;
        return true;
    }
    const bvc_option_group *group = NULL;
    const char *value = NULL;
    const bvc_option *option = find_option(p->line, arg, &group, &value);
    if (option) {
        return parse_option(p, group, option, arg, value);
    }
    /* "-" alone is a file name by convention (standard input), for the command to judge. */
    if ((arg[0] == '-' && arg[1] != '\0') || !p->line->positional) {
        return argument_error(p, p->line->unknown_option, "unknown option '%s'", arg);
    }
    return p->line->positional(p, arg, p->line->positional_target);
}

bool bvc_parse_command_line(const bvc_command_line *line, int argc, char **argv, char *error,
                            size_t error_size, bool *help)
{
    bvc_parser p = {.line = line, .argc = argc, .argv = argv, .error = error, .error_size = error_size};
    bool ok = true;
    while (ok && p.next < argc) {
        ok = parse_argument(&p, argv[p.next++]);
    }
    *help = p.help;
    return ok;
}
