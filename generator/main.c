/*
 * choreo: the command line's entry (choreo(1) "SYNOPSIS"). The first word picks the
 * command: `choreo diff` (cmd_diff.c), `choreo import` (cmd_import.c), and
 * without either, writing a choreography's frames (cmd_write.c). Each command
 * reads its own options, prints its own messages and returns the exit status:
 * 0 done, 1 bad input, 2 bad command line, 3 output could not be written
 * (choreo diff: 0 the same, 1 different, 2 trouble).
 *
 * main.c is the top floor of generator/: which folder may include which is
 * drawn in README.md, section Layout.
 */
#include <stddef.h>
#include <string.h>

#include "cmd_diff.h"
#include "cmd_import.h"
#include "cmd_write.h"

typedef struct {
	const char *word;
	int (*run)(int argc, char **argv); /* argv from the word on */
} subcommand;

static const subcommand subcommands[] = {
	{"diff", diff_command},
	{"import", import_command},
};

int main(int argc, char **argv)
{
	for (size_t i = 0; argc > 1 && i < sizeof(subcommands) / sizeof(*subcommands);
	     i++)
		if (strcmp(argv[1], subcommands[i].word) == 0)
			return subcommands[i].run(argc - 1, argv + 1);
	return write_command(argc, argv);
}
