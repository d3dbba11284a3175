#include "cli.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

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

int cli_usage_error(const cli_command *c, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	cli_verror(c->who, fmt, ap);
	va_end(ap);
	fprintf(stderr, "try '%s --help'\n", c->command);
	return EXIT_USAGE;
}

int cli_out_of_memory(const cli_command *c)
{
	cli_error(c->who, "out of memory");
	return c->output_status;
}

int cli_print(const cli_command *c, const char *text)
{
	if (fputs(text, stdout) == EOF || fflush(stdout) != 0 || ferror(stdout)) {
		cli_error(c->who, "cannot write to 'standard output': %s",
			  strerror(errno));
		return c->output_status;
	}
	return CLI_DONE;
}

/* getopt_long's short options, ':' first: the letter of each option of the
 * table that has one (a val below 256), with ':' after it when it takes a
 * value. */
static void short_options(const struct option *longs, char out[CLI_SHORTS_MAX])
{
	size_t n = 0;
	out[n++] = ':';
	for (const struct option *o = longs; o->name; o++) {
		if (o->val <= 0 || o->val >= 256)
			continue;
		assert(n + 2 < CLI_SHORTS_MAX); /* a command's own table */
		out[n++] = (char)o->val;
		if (o->has_arg == required_argument)
			out[n++] = ':';
	}
	out[n] = '\0';
}

/* An unknown short option is named by its letter: inside a cluster
 * (`-arm.yaml`, `-qx`) getopt has not moved on from the word, and the word
 * before it may be another option or the program. An unknown long option, or
 * a long one given a value it does not take, is its whole word. */
static int unknown_option(const cli_command *c, const char *shorts, char **argv)
{
	bool short_option = optopt > 0 && optopt < 256 &&
			    (optopt == ':' || !strchr(shorts, optopt));
	if (short_option)
		return cli_usage_error(c, "unknown option '-%c'", optopt);
	return cli_usage_error(c, "unknown option '%s'", argv[optind - 1]);
}

int cli_parse(const cli_command *c, int argc, char **argv,
	      int (*on_option)(void *ctx, int option, const char *value), void *ctx)
{
	char shorts[CLI_SHORTS_MAX];
	short_options(c->longs, shorts);
	opterr = 0;
	optind = 1;
	int option, status = 0;
	while (status == 0 &&
	       (option = getopt_long(argc, argv, shorts, c->longs, NULL)) != -1) {
		if (option == 'h')
			status = cli_print(c, c->help);
		else if (option == ':')
			status = cli_usage_error(c, "option '%s' needs a value",
						 argv[optind - 1]);
		else if (option == '?')
			status = unknown_option(c, shorts, argv);
		else
			status = on_option(ctx, option, optarg);
	}
	return status;
}

int cli_diagnostics(const diag_list *d)
{
	diag_print(d, stderr);
	return diag_ran_out_of_memory(d) ? EXIT_OUTPUT : EXIT_INPUT;
}

bool cli_is_folder(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

bool cli_number(const char *text, double lo, double hi, double *out)
{
	if (strspn(text, "0123456789.eE+-") != strlen(text))
		return false; /* no hex, no inf or nan */
	char *end;
	double v = strtod(text, &end);
	/* too large is not finite; too small rounds to 0 or near it, and stands */
	if (end == text || *end || !isfinite(v) || v < lo || v > hi)
		return false;
	*out = v;
	return true;
}

const char *cli_base_name(const char *path)
{
	const char *slash = strrchr(path, '/');
	return slash ? slash + 1 : path;
}
