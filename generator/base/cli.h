/*
 * cli: what the three commands (cmd_write.c, cmd_import.c, cmd_diff.c) share
 * of the command line: reading the options, the messages that are not the
 * input's, and the small checks of an option's value.
 *
 * Errors in the input carry their position and come from diag; these are the
 * others: a command-line mistake, a file that cannot be written, out of
 * memory. Each is one line on standard error, `WHO: error: MESSAGE`, WHO being
 * the command ("choreo", "choreo diff") or a file. Only the floor that prints
 * uses this module: the commands (cmd_*.c) and main.c.
 */
#ifndef CHOREO_CLI_H
#define CHOREO_CLI_H

#include <getopt.h>
#include <stdarg.h>
#include <stdbool.h>

#include "diag.h"

/* The exit statuses of choreo and choreo import (choreo(1) "EXIT STATUS"); choreo diff
 * has its own, but a command-line mistake is 2 in all three. */
enum { EXIT_INPUT = 1, EXIT_USAGE = 2, EXIT_OUTPUT = 3 };

/* The room for a command's short options: 20 letters with their ':'s. */
enum { CLI_SHORTS_MAX = 64 };

/* What a parse returns after --help or --version printed: the command ends
 * with status 0. */
enum { CLI_DONE = -1 };

/* One command, as its command line and its messages name it. */
typedef struct {
	const char *who;     /* the first word of its messages: "choreo", "choreo diff" */
	const char *command; /* in `try 'COMMAND --help'`: "choreo import" */
	const char *help;    /* what -h and --help print */
	/* getopt_long's table; an option whose val is below 256 has that
	 * letter for its short form too (-o), one of 256 or more has none */
	const struct option *longs;
	int output_status; /* when standard output cannot be written, or memory runs out */
} cli_command;

/*
 * Reads the options of argv (argv[0] the command's word) with getopt_long,
 * in order, and hands each to on_option(ctx, OPTION, VALUE) (VALUE NULL for
 * an option without one), which returns 0 to go on or a status to stop with
 * (CLI_DONE, or a mistake it has said). -h and --help (the table's 'h') are
 * read here: the help text, then CLI_DONE. An unknown option or one without
 * its value is said here, with `try '... --help'`, and is EXIT_USAGE.
 * Returns 0 when every option was read: optind is then the first operand.
 */
int cli_parse(const cli_command *c, int argc, char **argv,
	      int (*on_option)(void *ctx, int option, const char *value), void *ctx);

/* `text` on standard output, checked to the end as GNU's close_stdout does
 * (a full disk, a closed pipe): CLI_DONE, or the command's output_status
 * after the message. For --help and --version. */
int cli_print(const cli_command *c, const char *text);

void cli_error(const char *who, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void cli_verror(const char *who, const char *fmt, va_list ap)
	__attribute__((format(printf, 2, 0)));

/* The command's error, then `try 'COMMAND --help'`; returns EXIT_USAGE. */
int cli_usage_error(const cli_command *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* `WHO: error: out of memory`; returns the command's output_status. */
int cli_out_of_memory(const cli_command *c);

/* A load or a read that failed: every diagnostic recorded, then the status,
 * EXIT_OUTPUT when memory ran out (not the input's fault), else EXIT_INPUT. */
int cli_diagnostics(const diag_list *d);

/* Whether `path` is a folder (or a symbolic link to one). */
bool cli_is_folder(const char *path);

/* `text` as a whole-string finite number in [lo, hi], written in decimal
 * (digits, a point, an exponent: not hex, inf or nan); one too small for a
 * double is what strtod rounds it to (1e-400 is 0). */
bool cli_number(const char *text, double lo, double hi, double *out);

/* The part of `path` after its last '/' (all of it when there is none). */
const char *cli_base_name(const char *path);

#endif
