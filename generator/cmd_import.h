/*
 * cmd_import: `choreo import` (choreo(1) "CHOREO IMPORT"), the subcommand main.c
 * dispatches to.
 *
 * import_command() takes the arguments after `choreo` (argv[0] is "import"),
 * prints its own messages to standard error and returns the exit status:
 * 0 written; 1 the BVH file is wrong; 2 the command line is wrong; 3 a file
 * could not be written or is there already (without --force), or memory ran
 * out. Nothing is
 * written unless the whole file read and the four texts were made.
 */
#ifndef CHOREO_CMD_IMPORT_H
#define CHOREO_CMD_IMPORT_H

int import_command(int argc, char **argv);

#endif
