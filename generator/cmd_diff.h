/*
 * cmd_diff: the `choreo diff [--tolerance T] A B` subcommand (choreo(1) "CHOREO DIFF").
 *
 * A and B are two .pov files or two folders of frames, matched by name. It
 * prints to standard output, per frame, what moved by more than T between A
 * and B (povcompare), the frames and the bones present in one only, and a
 * summary line last; errors go to standard error. main.c hands it argv from
 * the word `diff` on. Returns the exit status: 0 nothing moved past T and
 * nothing is present in one only, 1 something is, 2 a usage error or input
 * that cannot be read (a malformed scene is named FILE:LINE:COLUMN).
 */
#ifndef CHOREO_CMD_DIFF_H
#define CHOREO_CMD_DIFF_H

int diff_command(int argc, char **argv);

#endif
