/*
 * base/cli: the command line's shared reading (every command's options go
 * through cli_parse) and the checks of an option's value.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/cli.h"

enum { LONG_ONLY = 300 }; /* a val of 256 or more: no short form */

static const struct option longs[] = {
	{"value", required_argument, NULL, 'x'},
	{"flag", no_argument, NULL, 'f'},
	{"help", no_argument, NULL, 'h'},
	{"long-only", no_argument, NULL, LONG_ONLY},
	{NULL, 0, NULL, 0},
};

static const cli_command test_command = {
	.who = "test",
	.command = "test",
	.help = "",
	.longs = longs,
	.output_status = EXIT_OUTPUT,
};

/* What the parse handed on, in order. */
typedef struct {
	char seen[8];
	const char *value;
	int stop_at; /* the option that returns a status, or 0 */
} record;

static int on_option(void *ctx, int option, const char *value)
{
	record *r = ctx;
	size_t n = strlen(r->seen);
	r->seen[n] = option == LONG_ONLY ? 'L' : (char)option;
	if (option == 'x')
		r->value = value;
	return option == r->stop_at ? 42 : 0;
}

static int parse(record *r, int argc, const char **args)
{
	char *argv[8];
	for (int i = 0; i < argc; i++)
		argv[i] = (char *)args[i];
	argv[argc] = NULL;
	return cli_parse(&test_command, argc, argv, on_option, r);
}

static void options_in_order_then_operands(void **state)
{
	(void)state;
	record r = {{0}, NULL, 0};
	const char *args[] = {"test", "-f", "--value", "v", "file", "-x", "w"};
	assert_int_equal(parse(&r, 7, args), 0);
	assert_string_equal(r.seen, "fxx");
	assert_string_equal(r.value, "w");
	assert_int_equal(optind, 6); /* getopt moved the operand last */
}

static void a_status_stops_the_parse(void **state)
{
	(void)state;
	record r = {{0}, NULL, 'f'};
	const char *args[] = {"test", "-x", "1", "--flag", "-x", "2"};
	assert_int_equal(parse(&r, 6, args), 42);
	assert_string_equal(r.seen, "xf");
	assert_string_equal(r.value, "1");
}

/* The short options are the table's letters, ':' after those that take a
 * value; a val of 256 or more is a long option only. */
static void short_forms_come_from_the_table(void **state)
{
	(void)state;
	record r = {{0}, NULL, 0};
	const char *cluster[] = {"test", "-fxv", "--long-only"};
	assert_int_equal(parse(&r, 3, cluster), 0);
	assert_string_equal(r.seen, "fxL");
	assert_string_equal(r.value, "v");
	record s = {{0}, NULL, 0};
	const char *no_short[] = {"test", "-L"};
	assert_int_equal(parse(&s, 2, no_short), EXIT_USAGE);
	const char *flag_value[] = {"test", "-x"};
	assert_int_equal(parse(&s, 2, flag_value), EXIT_USAGE);
	assert_string_equal(s.seen, "");
}

static void mistakes_are_usage_errors(void **state)
{
	(void)state;
	record r = {{0}, NULL, 0};
	const char *unknown[] = {"test", "--nope"};
	assert_int_equal(parse(&r, 2, unknown), EXIT_USAGE);
	const char *missing[] = {"test", "-f", "--value"};
	assert_int_equal(parse(&r, 3, missing), EXIT_USAGE);
	assert_string_equal(r.seen, "f");
	const char *help[] = {"test", "--help", "--nope"};
	assert_int_equal(parse(&r, 3, help), CLI_DONE);
}

static void numbers(void **state)
{
	(void)state;
	double v = -1;
	assert_true(cli_number("0.5", 0, 1, &v));
	assert_true(v == 0.5);
	assert_true(cli_number("1e9", 1e-9, 1e9, &v));
	assert_true(v == 1e9);
	assert_true(cli_number("0", 0, HUGE_VAL, &v));
	assert_true(v == 0);
	v = 7;
	assert_false(cli_number("1e9x", 0, 2e9, &v));
	assert_false(cli_number("", 0, 1, &v));
	assert_false(cli_number(" ", 0, 1, &v));
	assert_false(cli_number("1.0000001", 0, 1, &v));
	assert_false(cli_number("-0.1", 0, 1, &v));
	assert_false(cli_number("inf", 0, HUGE_VAL, &v));
	assert_false(cli_number("nan", 0, HUGE_VAL, &v));
	assert_false(cli_number("1e400", 0, HUGE_VAL, &v)); /* ERANGE */
	assert_false(cli_number("0x10", 0, HUGE_VAL, &v));  /* hex is not decimal */
	assert_false(cli_number("0X1p4", 0, HUGE_VAL, &v));
	assert_true(v == 7);			     /* untouched when refused */
	assert_true(cli_number("1e-400", 0, 1, &v)); /* underflows: 0 */
	assert_true(v == 0);
	assert_false(cli_number("1e-400", 1e-9, 1, &v)); /* 0 is below 1e-9 */
}

static void base_names(void **state)
{
	(void)state;
	assert_string_equal(cli_base_name("walk.yaml"), "walk.yaml");
	assert_string_equal(cli_base_name("a/b/walk.yaml"), "walk.yaml");
	assert_string_equal(cli_base_name("/walk"), "walk");
	assert_string_equal(cli_base_name("out/"), "");
}

static void folders(void **state)
{
	(void)state;
	assert_true(cli_is_folder("."));
	assert_true(cli_is_folder("/"));
	assert_false(cli_is_folder("/dev/null"));
	assert_false(cli_is_folder("/nonexistent/folder"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(options_in_order_then_operands),
		cmocka_unit_test(a_status_stops_the_parse),
		cmocka_unit_test(short_forms_come_from_the_table),
		cmocka_unit_test(mistakes_are_usage_errors),
		cmocka_unit_test(numbers),
		cmocka_unit_test(base_names),
		cmocka_unit_test(folders),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
