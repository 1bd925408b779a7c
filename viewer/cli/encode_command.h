/* "bumpview encode": a normal map in a storage format, measured, and written as DDS. */
#ifndef BV_CLI_ENCODE_COMMAND_H
#define BV_CLI_ENCODE_COMMAND_H

/* Runs the command on the arguments after "encode"; returns the exit code. */
int run_encode(int argc, char **argv);

#endif
