#include "cmd_diff.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/arena.h"
#include "base/cli.h"
#include "base/diag.h"
#include "diff/povcompare.h"
#include "diff/povread.h"

enum { DIFF_SAME = 0, DIFF_CHANGED = 1, DIFF_TROUBLE = 2 };

/* A scene file larger than this is refused: 4,000,000 drawn bones' text. */
#define DIFF_MAX_FILE (1024L * 1024 * 1024)

static const char diff_usage[] =
	"usage: choreo diff [--tolerance T] A B\n"
	"  A and B are two .pov files, or two folders of frames (NAME_NNNN.pov)\n"
	"  matched by name. Prints what moved by more than T between them, the\n"
	"  frames and the bones present in one only, and a summary line.\n"
	"      --tolerance T     scene units, degrees for the camera's angle\n"
	"                        (default 1e-6)\n"
	"  -h, --help            this text\n"
	"Exit status: 0 nothing moved, 1 something did, 2 trouble.\n";

enum { OPT_TOLERANCE = 256 };

static const struct option long_options[] = {
	{"tolerance", required_argument, NULL, OPT_TOLERANCE},
	{"help", no_argument, NULL, 'h'},
	{NULL, 0, NULL, 0},
};

/* A command-line mistake is status 2, DIFF_TROUBLE, as in cli. */
static const cli_command command = {.who = "choreo diff",
				    .command = "choreo diff",
				    .help = diff_usage,
				    .longs = long_options,
				    .output_status = DIFF_TROUBLE};

static int trouble(const char *what, const char *path)
{
	cli_error("choreo diff", "%s '%s'%s%s", what, path, errno ? ": " : "",
		  errno ? strerror(errno) : "");
	return DIFF_TROUBLE;
}

/* What the run has counted, for the summary line. */
typedef struct {
	double tolerance;
	long compared, differ, moved, only_one, frames_only_one;
	double largest;
} tally;

/* The whole file, when it is a regular file that can be read (a FIFO or a
 * device is never opened). NULL after the message. */
static char *read_scene_file(const char *path, size_t *length)
{
	struct stat st;
	errno = 0;
	if (stat(path, &st) != 0) {
		trouble("cannot read", path);
		return NULL;
	}
	errno = 0;
	if (!S_ISREG(st.st_mode) || st.st_size > DIFF_MAX_FILE) {
		trouble(S_ISREG(st.st_mode) ? "larger than 1 GiB:"
					    : "not a regular file:",
			path);
		return NULL;
	}
	FILE *f = fopen(path, "rb");
	if (!f) {
		trouble("cannot read", path);
		return NULL;
	}
	char *text = xmalloc((size_t)st.st_size + 1);
	size_t n = text ? fread(text, 1, (size_t)st.st_size, f) : 0;
	int saved = errno;
	bool failed = text && ferror(f);
	fclose(f);
	if (!text) {
		cli_out_of_memory(&command);
	} else if (failed) {
		free(text);
		text = NULL;
		errno = saved;
		trouble("cannot read", path);
	}
	*length = n;
	return text;
}

static pov_scene *read_scene(const char *path, int *status)
{
	size_t length;
	char *text = read_scene_file(path, &length);
	*status = text ? 0 : DIFF_TROUBLE;
	if (!text)
		return NULL;
	diag_list *d = diag_new();
	pov_scene *s = d ? pov_scene_read(path, text, length, d) : NULL;
	free(text);
	if (!s) {
		if (d)
			diag_print(d, stderr);
		else
			cli_out_of_memory(&command);
		*status = DIFF_TROUBLE;
	}
	diag_free(d);
	return s;
}

static void print_subject(const pov_scene *s, const pov_change *c)
{
	if (c->subject == POV_CAMERA)
		fputs("camera", stdout);
	else if (c->subject == POV_LIGHT)
		printf("light/%zu", c->index + 1);
	else
		fputs(s->bones[c->index].path, stdout);
}

static void print_changes(const char *frame, const pov_scene *a, const pov_scene *b,
			  const pov_changes *c, tally *t)
{
	for (size_t i = 0; i < c->count; i++) {
		const pov_change *ch = &c->items[i];
		printf("%s ", frame);
		print_subject(ch->kind == POV_ONLY_B ? b : a, ch);
		if (ch->kind == POV_MOVED) {
			printf(" moved %.6g\n", ch->amount);
			t->moved++;
		} else {
			printf(" only in %s\n", ch->kind == POV_ONLY_A ? "A" : "B");
			t->only_one++;
		}
	}
	if (c->count)
		t->differ++;
	if (c->largest > t->largest)
		t->largest = c->largest;
	t->compared++;
}

/* One pair of frames, printed under the name `frame`. */
static int diff_frame(const char *frame, const char *path_a, const char *path_b, tally *t)
{
	int status;
	pov_scene *a = read_scene(path_a, &status);
	pov_scene *b = a ? read_scene(path_b, &status) : NULL;
	pov_changes changes = {NULL, 0, 0, 0};
	if (b) {
		if (pov_compare(a, b, t->tolerance, &changes))
			print_changes(frame, a, b, &changes, t);
		else
			status = cli_out_of_memory(&command);
	}
	pov_changes_free(&changes);
	pov_scene_free(a);
	pov_scene_free(b);
	return status;
}

/* NAME_NNNN.pov: an underscore, at least 4 digits, .pov (choreo(1) "DESCRIPTION"). */
static bool is_frame_name(const char *name)
{
	size_t n = strlen(name);
	if (n < 9 || strcmp(name + n - 4, ".pov") != 0)
		return false;
	size_t digits = 0;
	while (digits < n - 4 && name[n - 5 - digits] >= '0' &&
	       name[n - 5 - digits] <= '9')
		digits++;
	return digits >= 4 && digits < n - 4 && name[n - 5 - digits] == '_';
}

typedef struct {
	char **names;
	size_t count, cap;
} name_list;

static void names_free(name_list *l)
{
	for (size_t i = 0; i < l->count; i++)
		free(l->names[i]);
	free(l->names);
}

static bool names_add(name_list *l, const char *name)
{
	if (l->count == l->cap) {
		size_t cap = l->cap ? l->cap * 2 : 64;
		char **grown = xrealloc(l->names, cap * sizeof(*grown));
		if (!grown)
			return false;
		l->names = grown;
		l->cap = cap;
	}
	size_t n = strlen(name) + 1;
	char *copy = xmalloc(n);
	if (!copy)
		return false;
	memcpy(copy, name, n);
	l->names[l->count++] = copy;
	return true;
}

static int by_name(const void *x, const void *y)
{
	return strcmp(*(char *const *)x, *(char *const *)y);
}

/* The folder's frame names, sorted. */
static int list_frames(const char *folder, name_list *l)
{
	errno = 0;
	DIR *dir = opendir(folder);
	if (!dir)
		return trouble("cannot read folder", folder);
	int status = 0;
	struct dirent *e;
	while (status == 0 && (errno = 0, e = readdir(dir)) != NULL)
		if (is_frame_name(e->d_name) && !names_add(l, e->d_name))
			status = cli_out_of_memory(&command);
	if (status == 0 && errno)
		status = trouble("cannot read folder", folder);
	closedir(dir);
	if (status == 0)
		qsort(l->names, l->count, sizeof(*l->names), by_name);
	return status;
}

static char *join(const char *folder, const char *name)
{
	size_t n = strlen(folder) + strlen(name) + 2;
	char *s = xmalloc(n);
	if (s)
		snprintf(s, n, "%s/%s", folder, name);
	return s;
}

static int diff_named_frame(const char *folder_a, const char *folder_b, const char *name,
			    tally *t)
{
	char *a = join(folder_a, name), *b = join(folder_b, name);
	int status = a && b ? diff_frame(name, a, b, t) : cli_out_of_memory(&command);
	free(a);
	free(b);
	return status;
}

static void frame_only_in(const char *name, const char *side, tally *t)
{
	printf("%s only in %s\n", name, side);
	t->frames_only_one++;
}

/* Both folders' frames, merged by name. */
static int diff_folders(const char *folder_a, const char *folder_b, tally *t)
{
	name_list a = {NULL, 0, 0}, b = {NULL, 0, 0};
	int status = list_frames(folder_a, &a);
	if (status == 0)
		status = list_frames(folder_b, &b);
	size_t i = 0, j = 0;
	while (status == 0 && (i < a.count || j < b.count)) {
		int order = i == a.count   ? 1
			    : j == b.count ? -1
					   : strcmp(a.names[i], b.names[j]);
		if (order < 0) {
			frame_only_in(a.names[i++], "A", t);
		} else if (order > 0) {
			frame_only_in(b.names[j++], "B", t);
		} else {
			status = diff_named_frame(folder_a, folder_b, a.names[i], t);
			i++;
			j++;
		}
	}
	names_free(&a);
	names_free(&b);
	return status;
}

static int on_option(void *ctx, int option, const char *value)
{
	double *tolerance = ctx;
	if (option == OPT_TOLERANCE && !cli_number(value, 0, HUGE_VAL, tolerance))
		return cli_usage_error(&command,
				       "bad tolerance '%s': a number, 0 or more", value);
	return 0;
}

static int parse_diff_options(int argc, char **argv, double *tolerance)
{
	int status = cli_parse(&command, argc, argv, on_option, tolerance);
	if (status)
		return status;
	if (argc - optind != 2)
		return cli_usage_error(&command, "two scenes to compare, A and B, not %s",
				       argc - optind < 2 ? "fewer" : "more");
	return 0;
}

static void print_summary(const tally *t)
{
	printf("summary: %ld frames compared, %ld differ, %ld moved past %.6g, "
	       "largest %.6g, %ld only in one, %ld frames only in one\n",
	       t->compared, t->differ, t->moved, t->tolerance, t->largest, t->only_one,
	       t->frames_only_one);
}

int diff_command(int argc, char **argv)
{
	tally t = {.tolerance = 1e-6};
	int status = parse_diff_options(argc, argv, &t.tolerance);
	if (status)
		return status == CLI_DONE ? DIFF_SAME : status;
	const char *a = argv[optind], *b = argv[optind + 1];
	bool folder_a = cli_is_folder(a), folder_b = cli_is_folder(b);
	if (folder_a != folder_b)
		return cli_usage_error(&command,
				       "'%s' and the other are not both folders or "
				       "both files",
				       folder_a ? a : b);
	status = folder_a ? diff_folders(a, b, &t)
			  : diff_frame(cli_base_name(a), a, b, &t);
	if (status)
		return status;
	print_summary(&t);
	if (fflush(stdout) != 0)
		return trouble("cannot write to", "standard output");
	return t.moved || t.only_one || t.frames_only_one ? DIFF_CHANGED : DIFF_SAME;
}
