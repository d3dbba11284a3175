#include "cli.h"

#include <stdio.h>

void cli_verror(const char *who, const char *fmt, va_list ap)
{
	fprintf(stderr, "%s: error: ", who);
	vfprintf(stderr, fmt, ap);
	fputs("\n", stderr);
}

void cli_error(const char *who, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	cli_verror(who, fmt, ap);
	va_end(ap);
}

int cli_usage_error(const char *who, const char *command, int status, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	cli_verror(who, fmt, ap);
	va_end(ap);
	fprintf(stderr, "try '%s --help'\n", command);
	return status;
}
