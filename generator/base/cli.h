/*
 * cli: the messages of the command line itself, on standard error.
 *
 * Errors in the input carry their position and come from diag; these are the
 * others: a command-line mistake, a file that cannot be written, out of
 * memory. Each is one line, `WHO: error: MESSAGE`, WHO being the command
 * ("choreo", "choreo diff") or a file. Only the floor that prints uses it:
 * main.c and the subcommand modules (cmd_*.c).
 */
#ifndef CHOREO_CLI_H
#define CHOREO_CLI_H

#include <stdarg.h>

/* The exit statuses of choreo and choreo import (SPEC 5). */
enum { EXIT_INPUT = 1, EXIT_USAGE = 2, EXIT_OUTPUT = 3 };

void cli_error(const char *who, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void cli_verror(const char *who, const char *fmt, va_list ap)
	__attribute__((format(printf, 2, 0)));

/* cli_error, then `try 'COMMAND --help'`; returns `status`. */
int cli_usage_error(const char *who, const char *command, int status, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif
