/* The bumpview command: a client of the thin C API (bumpview.h) and nothing else. main finds the
 * command; each command is a file of its own (its name_command.c). */
#include "cli.h"

#include <stdio.h>
#include <string.h>

static const bvc_command *const commands[] = {
    &bvc_shot_command, &bvc_view_command, &bvc_batch_command, &bvc_diff_command,
    &bvc_export_command, &bvc_encode_command, &bvc_inspect_command,
};

static const bvc_command *find_command(const char *name)
{
    for (int i = 0; i < (int)(sizeof commands / sizeof commands[0]); i++) {
        if (strcmp(commands[i]->name, name) == 0) {
            return commands[i];
        }
    }
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "%s", bvc_usage_text);
        return EXIT_USAGE;
    }
    const char *name = argv[1];
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 || strcmp(name, "help") == 0) {
        bvc_print_help(commands, (int)(sizeof commands / sizeof commands[0]));
        return EXIT_OK;
    }
    if (strcmp(name, "--version") == 0) {
        printf("bumpview %s\n", BV_VERSION_STRING);
        return EXIT_OK;
    }
    bvc_use_huge_pages(argv);
    const bvc_command *command = find_command(name);
    if (command) {
        return command->run(argc - 2, argv + 2);
    }
    if (bvc_is_view_shortcut(name)) {
        return bvc_view_command.run(argc - 1, argv + 1);
    }
    fprintf(stderr, "bumpview: unknown command '%s'\n%s", name, bvc_usage_text);
    return EXIT_USAGE;
}
