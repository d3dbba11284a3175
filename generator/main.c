/*
 * choreo: the command line (SPEC section 5). The only place that prints and
 * decides the exit status: 0 done, 1 bad input, 2 bad command line, 3 output
 * could not be written.
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "base/cli.h"
#include "base/frames.h"
#include "base/output.h"
#include "cmd_diff.h"
#include "cmd_import.h"
#include "emit/animation.h"
#include "emit/info.h"
#include "emit/povtext.h"
#include "emit/runlist.h"
#include "emit/staging.h"
#include "eval/pose.h"
#include "eval/view.h"
#include "load/choreo.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif
#ifndef CHOREO_SHAPES_DIR
#define CHOREO_SHAPES_DIR "/usr/local/share/choreo/shapes"
#endif

enum { MAX_LIBRARIES = 64 };

typedef enum { MODE_WRITE, MODE_STDOUT, MODE_CHECK, MODE_INFO, MODE_POSES, MODE_LIST } mode;

typedef struct {
	const char *choreography;
	const char *output;
	const char *libraries[MAX_LIBRARIES];
	size_t library_count;
	frame_list frames; /* count 0: every frame */
	mode mode;
	bool no_substitute, quiet, verbose;
	bool stick, has_view, inline_includes;
	view_side view;
} options;

static const char usage_text[] =
	"usage: choreo [options] CHOREOGRAPHY.yaml\n"
	"       choreo diff [--tolerance T] A B   (choreo diff --help)\n"
	"       choreo import [options] FILE.bvh   (choreo import --help)\n"
	"  -o, --output DIR      where frames go (default: out/NAME)\n"
	"  -L, --library DIR     library folder searched first; may repeat\n"
	"  -f, --frames LIST     frames to write: 12 | 0-95 | 0-95/4 | 0,12,37\n"
	"      --stdout          write the one frame asked for to standard output\n"
	"      --check           load and validate everything, write nothing\n"
	"      --poses           print one line per drawn bone and frame instead\n"
	"      --info            print a JSON summary\n"
	"      --list            print what a run would write, one a line: name,\n"
	"                        fps, image, frames, folder, then each include file,\n"
	"                        animation file and frame (number and file name)\n"
	"      --inline          write each frame with its include files in it\n"
	"      --no-substitute   turn figure substitution off\n"
	"      --view VIEW       check rendering from front, back, left, right, top\n"
	"                        or bottom: an orthographic camera framing every bone\n"
	"                        over the whole choreography\n"
	"      --stick           check rendering as stick figures\n"
	"  -q, --quiet           print nothing but errors\n"
	"  -v, --verbose         say what was written\n"
	"  -h, --help            this text\n"
	"      --version         choreo's version\n";

/* `choreo: error: MESSAGE` on standard error: every error that is not the
 * input's (those come from diag, with their position). */
static void error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	cli_verror("choreo", fmt, ap);
	va_end(ap);
}

/* A command-line mistake: the error, a pointer to --help, status 2. */
#define usage_error(...) cli_usage_error("choreo", "choreo", EXIT_USAGE, __VA_ARGS__)

/* Out of memory, wherever it happens: one message, one status. */
static int out_of_memory(void)
{
	error("out of memory");
	return EXIT_OUTPUT;
}

static bool is_folder(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* --help and --version: the text, and status 3 when it cannot be written
 * (a full disk, a closed pipe), as GNU's close_stdout does; -1 otherwise. */
static int print_and_leave(const char *text)
{
	if (fputs(text, stdout) == EOF || fflush(stdout) != 0 || ferror(stdout)) {
		error("cannot write to 'standard output': %s", strerror(errno));
		return EXIT_OUTPUT;
	}
	return -1;
}

static int parse_options(int argc, char **argv, options *o)
{
	enum { OPT_STDOUT = 256, OPT_CHECK, OPT_POSES, OPT_INFO, OPT_NOSUB, OPT_VERSION,
	       OPT_VIEW, OPT_STICK, OPT_LIST, OPT_INLINE };
	static const struct option longs[] = {
		{"output", required_argument, NULL, 'o'},
		{"library", required_argument, NULL, 'L'},
		{"frames", required_argument, NULL, 'f'},
		{"stdout", no_argument, NULL, OPT_STDOUT},
		{"check", no_argument, NULL, OPT_CHECK},
		{"poses", no_argument, NULL, OPT_POSES},
		{"info", no_argument, NULL, OPT_INFO},
		{"no-substitute", no_argument, NULL, OPT_NOSUB},
		{"view", required_argument, NULL, OPT_VIEW},
		{"stick", no_argument, NULL, OPT_STICK},
		{"list", no_argument, NULL, OPT_LIST},
		{"inline", no_argument, NULL, OPT_INLINE},
		{"quiet", no_argument, NULL, 'q'},
		{"verbose", no_argument, NULL, 'v'},
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, OPT_VERSION},
		{NULL, 0, NULL, 0},
	};
	opterr = 0;
	int c;
	while ((c = getopt_long(argc, argv, ":o:L:f:qvh", longs, NULL)) != -1) {
		switch (c) {
		case 'o':
			if (!*optarg)
				return usage_error("empty folder name for -o");
			o->output = optarg;
			break;
		case 'L':
			if (o->library_count == MAX_LIBRARIES)
				return usage_error("more than 64 -L folders");
			if (!is_folder(optarg))
				return usage_error("library folder '%s' does not exist%s", optarg,
						   optarg[0] == '/' ? ""
						   : " (relative to the current folder)");
			o->libraries[o->library_count++] = optarg;
			break;
		case 'f': {
			const char *why = frame_list_parse(&o->frames, optarg);
			if (why)
				return usage_error("bad frame list '%s': %s", optarg, why);
			break;
		}
		case OPT_STDOUT: o->mode = MODE_STDOUT; break;
		case OPT_CHECK: o->mode = MODE_CHECK; break;
		case OPT_POSES: o->mode = MODE_POSES; break;
		case OPT_INFO: o->mode = MODE_INFO; break;
		case OPT_NOSUB: o->no_substitute = true; break;
		case OPT_VIEW:
			if (!view_side_named(optarg, &o->view))
				return usage_error("unknown view '%s' (front, back, left, right, "
						   "top, bottom)", optarg);
			o->has_view = true;
			break;
		case OPT_STICK: o->stick = true; break;
		case OPT_LIST: o->mode = MODE_LIST; break;
		case OPT_INLINE: o->inline_includes = true; break;
		case 'q': o->quiet = true; break;
		case 'v': o->verbose = true; break;
		case 'h': return print_and_leave(usage_text);
		case OPT_VERSION: return print_and_leave("choreo " CHOREO_VERSION "\n");
		case ':': return usage_error("option '%s' needs a value", argv[optind - 1]);
		default: return usage_error("unknown option '%s'", argv[optind - 1]);
		}
	}
	if (optind == argc)
		return usage_error("no choreography file given");
	if (optind != argc - 1)
		return usage_error("one choreography file at a time, not '%s'",
				   argv[optind + 1]);
	o->choreography = argv[optind];
	return 0;
}

static bool has_shapes(const char *folder)
{
	char path[2 * PATH_MAX];
	struct stat st;
	snprintf(path, sizeof(path), "%s/choreo_shapes.inc", folder);
	return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* choreo's own include files: $CHOREO_SHAPES when set, beside an installed
 * binary (../share/choreo/shapes), beside a built one in the source tree
 * (../shapes), or where `make install` put them. */
static const char *shapes_folder(char *buf, size_t n)
{
	const char *env = getenv("CHOREO_SHAPES");
	if (env && *env)
		return env;
	char exe[PATH_MAX];
	ssize_t len = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
	if (len > 0) {
		exe[len] = '\0';
		char *slash = strrchr(exe, '/');
		if (slash)
			*slash = '\0';
		const char *tries[] = {"../share/choreo/shapes", "../shapes"};
		for (size_t i = 0; i < 2; i++) {
			snprintf(buf, n, "%s/%s", exe, tries[i]);
			if (has_shapes(buf))
				return buf;
		}
	}
	return CHOREO_SHAPES_DIR;
}

static int check_frames(const options *o, const model *m)
{
	for (size_t i = 0; i < o->frames.count; i++) {
		if (o->frames.ranges[i].last >= m->frames) {
			error("frame %ld is past the last frame %ld of '%s'",
			      o->frames.ranges[i].last, m->frames - 1, o->choreography);
			return EXIT_USAGE;
		}
	}
	if (o->mode == MODE_STDOUT &&
	    (o->frames.count ? frame_list_count(&o->frames) : m->frames) != 1) {
		error("--stdout writes exactly one frame; choose it with -f");
		return EXIT_USAGE;
	}
	return 0;
}

static int write_error(const char *what, const char *where)
{
	error("cannot write %s '%s': %s", what, where, strerror(errno));
	return EXIT_OUTPUT;
}

static int emit_stdout(const textbuf *b)
{
	if (fwrite(b->data, 1, b->length, stdout) != b->length || fflush(stdout) != 0)
		return write_error("to", "standard output");
	return 0;
}

/* Frames written of total on standard error, when it is a terminal. */
typedef struct {
	double last; /* seconds, when the line was last drawn */
	bool on, drawn;
} progress;

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static void progress_start(progress *p, bool wanted)
{
	p->on = wanted && isatty(STDERR_FILENO);
	p->drawn = false;
	p->last = now();
}

static void progress_tick(progress *p, long done, long total)
{
	if (!p->on || (done < total && now() - p->last < 0.1))
		return;
	p->last = now();
	p->drawn = true;
	fprintf(stderr, "\rchoreo: %ld of %ld frames written", done, total);
}

static void progress_end(progress *p)
{
	if (p->drawn)
		fputs("\n", stderr);
}

typedef struct {
	const options *o;
	const model *m;
	pose *pose;
	textbuf text;
	const char *folder;
	int digits;
	long written, total;
	povtext *writer;
	progress progress;
} run;

static int one_frame(run *r, long frame)
{
	pose_frame(r->pose, (double)frame);
	bool ok = r->o->mode == MODE_POSES
			  ? povtext_poses(r->writer, &r->text, r->pose, frame)
			  : povtext_frame(r->writer, &r->text, r->pose, frame);
	const unwritable *bad = ok ? NULL : povtext_unwritable(r->writer);
	if (bad) {
		error("frame %ld: %s %s; nothing written from this frame on", frame,
		      bad->what, bad->why);
		return EXIT_INPUT;
	}
	if (!ok)
		return out_of_memory();
	if (r->o->mode != MODE_WRITE)
		return emit_stdout(&r->text);
	char name[512];
	frame_file_name(name, sizeof(name), r->m->basename, frame, r->digits);
	if (!output_write(r->folder, name, r->text.data, r->text.length))
		return write_error("frame", name);
	r->written++;
	progress_tick(&r->progress, r->written, r->total);
	return 0;
}

static int all_frames(run *r)
{
	const options *o = r->o;
	if (o->frames.count == 0) {
		for (long f = 0; f < r->m->frames; f++) {
			int status = one_frame(r, f);
			if (status)
				return status;
		}
		return 0;
	}
	for (size_t i = 0; i < o->frames.count; i++) {
		const frame_range *fr = &o->frames.ranges[i];
		for (long k = 0, n = frame_range_count(fr); k < n; k++) {
			int status = one_frame(r, frame_range_at(fr, k));
			if (status)
				return status;
		}
	}
	return 0;
}

/* The longest file name the file system of `folder` (or of its nearest
 * existing parent, when it does not exist yet) allows. */
static long name_max(const char *folder)
{
	char path[PATH_MAX];
	snprintf(path, sizeof(path), "%s", folder);
	for (;;) {
		errno = 0;
		long n = pathconf(path, _PC_NAME_MAX);
		if (n > 0)
			return n;
		char *slash = strrchr(path, '/');
		if (!slash || slash == path)
			break;
		*slash = '\0';
	}
	long n = pathconf(folder[0] == '/' ? "/" : ".", _PC_NAME_MAX);
	return n > 0 ? n : NAME_MAX;
}

/* Before the folder is made: the default folder stays inside out/, and the
 * frames' names fit the file system. */
static int check_output(const options *o, const model *m, const char *folder,
			int digits)
{
	if (!o->output && (strcmp(m->basename, ".") == 0 ||
			   strcmp(m->basename, "..") == 0)) {
		error("the default output folder '%s' would not be inside 'out/'; "
		      "choose a folder with -o",
		      folder);
		return EXIT_USAGE;
	}
	size_t length = strlen(m->basename) + 1 + (size_t)digits + 4;
	if ((long)length > name_max(folder)) {
		error("cannot write frame '%s_%0*d.pov' in '%s': %s", m->basename,
		      digits, 0, folder, strerror(ENAMETOOLONG));
		return EXIT_OUTPUT;
	}
	return 0;
}

static char *default_output(const model *m)
{
	size_t n = strlen(m->basename) + 8;
	char *s = malloc(n);
	if (s)
		snprintf(s, n, "out/%s", m->basename);
	return s;
}

/* The check rendering's style: the box of the whole choreography frames the
 * view and sizes the sticks. */
static check_style check_rendering(const options *o, pose *p, ortho_camera *view)
{
	check_style style = {NULL, o->stick, 0.01};
	box b = view_bounds(p);
	if (!b.empty)
		style.stick_radius = 0.004 * vec3_length(vec3_sub(b.hi, b.lo));
	if (o->has_view) {
		*view = view_camera(o->view, b);
		style.view = view;
	}
	return style;
}

/* NAME.ini and the master scene NAME.pov, once every frame is written. */
static int write_animation(const options *o, const model *m, const char *folder)
{
	frame_set set;
	textbuf b = {0};
	char name[512];
	int status = 0;
	if (!frame_set_make(&set, &o->frames, m->frames))
		return out_of_memory();
	animation_ini_name(name, sizeof(name), m->basename);
	if (!animation_ini(&b, m, &set))
		status = out_of_memory();
	else if (!output_write(folder, name, b.data, b.length))
		status = write_error("file", name);
	animation_scene_name(name, sizeof(name), m->basename);
	if (status == 0 && !animation_scene(&b, m, &set))
		status = out_of_memory();
	else if (status == 0 && !output_write(folder, name, b.data, b.length))
		status = write_error("file", name);
	textbuf_free(&b);
	frame_set_free(&set);
	return status;
}

static int write_frames(const options *o, const model *m)
{
	run r = {o, m, pose_new(m), {0}, o->output, frame_digits(m->frames - 1),
		 0, o->frames.count ? frame_list_count(&o->frames) : m->frames, NULL,
		 {0, false, false}};
	char *folder = NULL;
	check_style style;
	ortho_camera view;
	if (r.pose && (o->stick || o->has_view))
		style = check_rendering(o, r.pose, &view);
	r.writer = r.pose ? povtext_new(m, o->stick || o->has_view ? &style : NULL)
			  : NULL;
	if (r.writer && o->inline_includes)
		povtext_inline_includes(r.writer);
	progress_start(&r.progress, o->mode == MODE_WRITE && !o->quiet);
	if (!r.folder)
		r.folder = folder = default_output(m);
	int status = 0;
	const char *failed;
	if (!r.pose || !r.folder || !r.writer) {
		status = out_of_memory();
	} else if (o->mode == MODE_WRITE &&
		   (status = check_output(o, m, r.folder, r.digits)) != 0) {
		/* said */
	} else if (o->mode == MODE_WRITE && !output_make_folder(r.folder)) {
		status = write_error("folder", r.folder);
	} else if (o->mode == MODE_WRITE &&
		   !stage_includes(r.folder, m, &failed)) {
		status = write_error("include file", failed);
	} else {
		status = all_frames(&r);
		if (status == 0 && o->mode == MODE_WRITE)
			status = write_animation(o, m, r.folder);
	}
	progress_end(&r.progress);
	if (status == 0 && o->verbose && o->mode == MODE_WRITE)
		fprintf(stderr, "choreo: wrote %ld frames to %s\n", r.written, r.folder);
	textbuf_free(&r.text);
	povtext_free(r.writer);
	pose_free(r.pose);
	free(folder);
	return status;
}

static int print_list(const options *o, const model *m)
{
	frame_set set;
	textbuf b = {0};
	char *folder = o->output ? NULL : default_output(m);
	int status = (o->output || folder) && frame_set_make(&set, &o->frames, m->frames)
			     ? 0 : out_of_memory();
	if (status == 0) {
		runlist_check check = {o->stick, o->has_view, o->view};
		status = runlist_text(&b, m, &set, o->output ? o->output : folder,
				      o->stick || o->has_view ? &check : NULL)
				 ? emit_stdout(&b) : out_of_memory();
		frame_set_free(&set);
	}
	textbuf_free(&b);
	free(folder);
	return status;
}

static int print_info(const model *m)
{
	textbuf b = {0};
	int status = info_json(&b, m) ? emit_stdout(&b) : out_of_memory();
	textbuf_free(&b);
	return status;
}

int main(int argc, char **argv)
{
	if (argc > 1 && strcmp(argv[1], "diff") == 0)
		return diff_command(argc - 1, argv + 1);
	if (argc > 1 && strcmp(argv[1], "import") == 0)
		return import_command(argc - 1, argv + 1);
	options o;
	memset(&o, 0, sizeof(o));
	int status = parse_options(argc, argv, &o);
	if (status)
		return status < 0 ? 0 : status;
	char shapes[PATH_MAX + 32];
	load_options lo = {o.libraries, o.library_count,
			   shapes_folder(shapes, sizeof(shapes)), o.no_substitute};
	diag_list *d = diag_new();
	if (!d)
		return out_of_memory();
	model *m = choreo_load(o.choreography, &lo, d);
	if (!m) {
		diag_print(d, stderr);
		status = diag_ran_out_of_memory(d) ? EXIT_OUTPUT : EXIT_INPUT;
		diag_free(d);
		return status;
	}
	diag_free(d);
	status = check_frames(&o, m);
	if (status == 0) {
		output_catch_signals();
		if (o.mode == MODE_INFO)
			status = print_info(m);
		else if (o.mode == MODE_LIST)
			status = print_list(&o, m);
		else if (o.mode != MODE_CHECK)
			status = write_frames(&o, m);
	}
	model_free(m);
	return status;
}
