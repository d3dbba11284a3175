/*
 * cmd_write: `choreo [options] CHOREOGRAPHY.yaml` (choreo(1) "OPTIONS"), the command that
 * loads a choreography and writes its frames: into a folder (the frames, the
 * include files they need, NAME.ini and the master scene NAME.pov), or with
 * --stdout, --poses, --info or --list to standard output; --check writes
 * nothing.
 *
 * write_command() takes main's arguments whole (argv[0] the program), prints
 * its own messages to standard error and returns the exit status: 0 done,
 * 1 the input is wrong (or a frame holds a number past 1e9), 2 the command
 * line is wrong, 3 output could not be written or memory ran out. Nothing is
 * written unless everything loaded.
 */
#ifndef CHOREO_CMD_WRITE_H
#define CHOREO_CMD_WRITE_H

int write_command(int argc, char **argv);

#endif
