/* "bumpview inspect": what is in a glTF file and what is wrong with it (bv_inspect_file). */
#ifndef BV_CLI_INSPECT_COMMAND_H
#define BV_CLI_INSPECT_COMMAND_H

/* Runs the command on the arguments after "inspect"; returns the exit code. */
int run_inspect(int argc, char **argv);

#endif
