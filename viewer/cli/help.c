/* The help texts: `bumpview --help` from the table of commands, each command's --help from its
 * option tables (the ones that parse its arguments), and the usage printed after a usage error. */
#include "arg_parser.h"
#include "cli.h"

#include <stdio.h>
#include <string.h>

/* Help lines are wrapped to fit this many columns. */
#define HELP_WIDTH 96

const char bvc_usage_text[] =
    "usage: bumpview shot [FILE] --output PATH [options] [--reference REF.png [--threshold DB]\n"
    "                     [--diff DIFF.png]]\n"
    "       bumpview diff A.png B.png [--diff DIFF.png] [--threshold DB]\n"
    "       bumpview batch JOBS.json [--summary SUMMARY.json] [--output-dir DIR] [-v]\n"
    "       bumpview export FILE --output OUT.glb [--generate-tangents] [loading options]\n"
    "       bumpview encode IMAGE --format F [--output OUT.dds] [--json] [--threads N]\n"
    "       bumpview inspect FILE [--json] [--strict] [loading options]\n"
    "       bumpview view [FILE] [options]   (or bumpview FILE): an interactive window\n"
    "       bumpview --help | --version\n";

const char bvc_exit_codes_text[] =
    "exit codes:\n"
    "  0  success (and within the threshold)\n"
    "  1  the images differ beyond the threshold\n"
    "  2  usage error\n"
    "  3  bad input file\n"
    "  4  rendering or system error (no EGL/OpenGL, output not writable, ...)\n";

int bvc_usage_failure(const char *error, const char *usage)
{
    fprintf(stderr, "bumpview: %s\n%s", error, usage ? usage : "");
    return EXIT_USAGE;
}

void bvc_print_help(const bvc_command *const *commands, int count)
{
    int width = 0;
    for (int i = 0; i < count; i++) {
        int length = (int)strlen(commands[i]->name);
        width = length > width ? length : width;
    }
    printf("bumpview " BV_VERSION_STRING ": a glTF 2.0 viewer for normal mapping\n\n"
           "usage: bumpview COMMAND [ARGUMENTS]   ('bumpview COMMAND --help': its options)\n"
           "       bumpview FILE [view options]   (the same as 'bumpview view FILE')\n"
           "       bumpview --help | --version\n\n"
           "commands:\n");
    for (int i = 0; i < count; i++) {
        printf("  %-*s  %s\n", width, commands[i]->name, commands[i]->summary);
    }
    printf("\n%s", bvc_exit_codes_text);
}

/* ---- a command's --help, from its tables ----------------------------------------------------- */

static const bvc_option help_option = {.name = "--help", .short_name = 'h',
                                       .help = "print this help and exit"};

/* "-o, --output PATH" */
static int label_of(const bvc_option *option, char *out, size_t size)
{
    char short_name[8] = "";
    if (option->short_name) {
        snprintf(short_name, sizeof short_name, "-%c, ", option->short_name);
    }
    int length = snprintf(out, size, "%s%s%s%s", short_name, option->name,
                          option->value ? " " : "", option->value ? option->value : "");
    return length < 0 ? 0 : length;
}

/* Whether an entry before option i of group g has the same name: the parser takes that one, so
 * the help tells of that one alone. */
static bool shadowed(const bvc_command_line *line, int g, int i)
{
    const char *name = line->groups[g].options[i].name;
    for (int h = 0; h <= g; h++) {
        int before = h < g ? line->groups[h].count : i;
        for (int j = 0; j < before; j++) {
            if (strcmp(line->groups[h].options[j].name, name) == 0) {
                return true;
            }
        }
    }
    return false;
}

/* Where the help lines begin: past the longest label of the listed options. */
static int help_column(const bvc_command_line *line)
{
    char label[128];
    int widest = label_of(&help_option, label, sizeof label);
    for (int g = 0; g < line->group_count; g++) {
        const bvc_option_group *group = &line->groups[g];
        for (int i = 0; group->style == BVC_LISTED && i < group->count; i++) {
            int length = label_of(&group->options[i], label, sizeof label);
            widest = length > widest ? length : widest;
        }
    }
    return 2 + widest + 2;
}

/* Prints `text` from column `at`, words wrapped to HELP_WIDTH with the lines after the first
 * starting at column `indent`. */
static void print_wrapped(const char *text, int indent, int at)
{
    bool line_start = true;
    while (*text) {
        int length = (int)strcspn(text, " ");
        if (!line_start && at + 1 + length > HELP_WIDTH) {
            printf("\n%*s", indent, "");
            at = indent;
            line_start = true;
        }
        printf("%s%.*s", line_start ? "" : " ", length, text);
        at += (line_start ? 0 : 1) + length;
        line_start = false;
        text += length;
        text += strspn(text, " ");
    }
    putchar('\n');
}

static void print_listed(const bvc_option *option, int column)
{
    char label[128];
    int length = label_of(option, label, sizeof label);
    printf("  %s%*s", label, column - 2 - length, "");
    print_wrapped(option->help, column, column);
}

/* The labels one after another, wrapped: options another help explains. */
static void print_brief(const bvc_command_line *line, int g)
{
    const bvc_option_group *group = &line->groups[g];
    int at = 0;
    for (int i = 0; i < group->count; i++) {
        char label[128];
        int length = shadowed(line, g, i) ? 0 : label_of(&group->options[i], label, sizeof label);
        if (length == 0) {
            continue;
        }
        bool first = at == 0;
        if (!first && at + 2 + length > HELP_WIDTH) {
            printf(",\n");
            at = 0;
            first = true;
        }
        at += printf("%s%s", first ? "  " : ", ", label);
    }
    if (at > 0) {
        putchar('\n');
    }
}

static void print_group(const bvc_command_line *line, int g, int column)
{
    const bvc_option_group *group = &line->groups[g];
    if (group->title) {
        printf("%s", g > 0 ? "\n" : "");
        print_wrapped(group->title, 0, 0);
    }
    if (group->style == BVC_BRIEF) {
        print_brief(line, g);
        return;
    }
    for (int i = 0; i < group->count; i++) {
        if (!shadowed(line, g, i)) {
            print_listed(&group->options[i], column);
        }
    }
    if (g == 0) {
        print_listed(&help_option, column);
    }
}

void bvc_print_command_help(const bvc_command_line *line)
{
    int column = help_column(line);
    printf("%s\n", line->usage);
    if (line->about) {
        printf("%s\n", line->about);
    }
    for (int g = 0; g < line->group_count; g++) {
        if (line->groups[g].style != BVC_REFUSED) {
            print_group(line, g, column);
        }
    }
    if (line->epilog) {
        printf("\n%s", line->epilog);
    }
}
