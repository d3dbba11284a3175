#include "cmd_write.h"

#include <assert.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "base/arena.h"
#include "base/cli.h"
#include "base/frames.h"
#include "base/output.h"
#include "base/workers.h"
#include "check/check.h"
#include "emit/animation.h"
#include "emit/batches.h"
#include "emit/info.h"
#include "emit/povtext.h"
#include "emit/runlist.h"
#include "emit/staging.h"
#include "eval/pose.h"
#include "eval/shutter.h"
#include "eval/view.h"
#include "load/choreo.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif
#ifndef CHOREO_SHAPES_DIR
#define CHOREO_SHAPES_DIR "/usr/local/share/choreo/shapes"
#endif

enum { MAX_LIBRARIES = 64 };

typedef enum {
	MODE_WRITE,
	MODE_STDOUT,
	MODE_CHECK,
	MODE_INFO,
	MODE_POSES,
	MODE_LIST,
	MODE_BATCHES
} mode;

typedef struct {
	const char *choreography;
	const char *output;
	const char *batches; /* --batches FILE ("-": standard input) */
	const char *libraries[MAX_LIBRARIES];
	size_t library_count;
	frame_list frames; /* count 0: every frame */
	mode mode;
	const char *mode_option; /* the option that chose it; NULL: none */
	bool no_substitute, quiet, verbose;
	bool stick, has_view, inline_includes;
	view_side view;
	int blur_samples; /* --motion-blur: load_options' */
	double blur_shutter;
	int jobs; /* -j; 0: workers_default() */
} options;

static const char usage_text[] =
	"usage: choreo [options] CHOREOGRAPHY.yaml\n"
	"       choreo diff [--tolerance T] A B   (choreo diff --help)\n"
	"       choreo import [options] FILE.bvh   (choreo import --help)\n"
	"  -o, --output DIR      where frames go (default: out/NAME)\n"
	"  -L, --library DIR     library folder searched first; may repeat\n"
	"  -f, --frames LIST     frames to write: 12 | 0-95 | 0-95/4 | 0,12,37\n"
	"  -j, --jobs N          processes writing frames at once (1..64; default:\n"
	"                        the processors, at most 8)\n"
	"      --stdout          write the one frame asked for to standard output\n"
	"      --check           load and validate everything, write nothing\n"
	"      --poses           print one line per drawn bone and frame instead\n"
	"      --info            print a JSON summary\n"
	"      --list            print what a run would write, one a line: name,\n"
	"                        fps, image, frames, folder, then each include file,\n"
	"                        animation file and frame (number and file name)\n"
	"      --inline          write each frame with its include files in it\n"
	"      --batches FILE    write only the master scene of each batch of FILE\n"
	"                        (a frame list a line, as -f) and print `batch N NAME`\n"
	"      --no-substitute   turn figure substitution off\n"
	"      --motion-blur N[,S]  N samples a frame (2..64), shutter S (0..1,\n"
	"                        default 0.5), in place of the file's motion_blur;\n"
	"                        --motion-blur off: none\n"
	"      --view VIEW       check rendering from front, back, left, right, top\n"
	"                        or bottom: an orthographic camera framing every bone\n"
	"                        over the whole choreography\n"
	"      --stick           check rendering as stick figures\n"
	"  -q, --quiet           print nothing but errors\n"
	"  -v, --verbose         say what was written\n"
	"  -h, --help            this text\n"
	"      --version         choreo's version\n";

enum {
	OPT_STDOUT = 256,
	OPT_CHECK,
	OPT_POSES,
	OPT_INFO,
	OPT_NOSUB,
	OPT_VERSION,
	OPT_VIEW,
	OPT_STICK,
	OPT_LIST,
	OPT_INLINE,
	OPT_BATCHES,
	OPT_BLUR
};

static const struct option long_options[] = {
	{"output", required_argument, NULL, 'o'},
	{"library", required_argument, NULL, 'L'},
	{"frames", required_argument, NULL, 'f'},
	{"jobs", required_argument, NULL, 'j'},
	{"stdout", no_argument, NULL, OPT_STDOUT},
	{"check", no_argument, NULL, OPT_CHECK},
	{"poses", no_argument, NULL, OPT_POSES},
	{"info", no_argument, NULL, OPT_INFO},
	{"no-substitute", no_argument, NULL, OPT_NOSUB},
	{"view", required_argument, NULL, OPT_VIEW},
	{"stick", no_argument, NULL, OPT_STICK},
	{"list", no_argument, NULL, OPT_LIST},
	{"inline", no_argument, NULL, OPT_INLINE},
	{"batches", required_argument, NULL, OPT_BATCHES},
	{"motion-blur", required_argument, NULL, OPT_BLUR},
	{"quiet", no_argument, NULL, 'q'},
	{"verbose", no_argument, NULL, 'v'},
	{"help", no_argument, NULL, 'h'},
	{"version", no_argument, NULL, OPT_VERSION},
	{NULL, 0, NULL, 0},
};

static const cli_command command = {.who = "choreo",
				    .command = "choreo",
				    .help = usage_text,
				    .longs = long_options,
				    .output_status = EXIT_OUTPUT};

static int add_library(options *o, const char *folder)
{
	if (o->library_count == MAX_LIBRARIES)
		return cli_usage_error(&command, "more than 64 -L folders");
	if (!cli_is_folder(folder))
		return cli_usage_error(
			&command, "library folder '%s' does not exist%s", folder,
			folder[0] == '/' ? "" : " (relative to the current folder)");
	o->libraries[o->library_count++] = folder;
	return 0;
}

/* --motion-blur SAMPLES[,SHUTTER] (the ranges of choreo(1) "OPTIONS"), or off. */
static int blur_option(options *o, const char *value)
{
	if (strcmp(value, "off") == 0) {
		o->blur_samples = -1;
		return 0;
	}
	char samples[32];
	const char *comma = strchr(value, ',');
	size_t n = comma ? (size_t)(comma - value) : strlen(value);
	double count = 0, shutter = 0.5;
	bool ok = n < sizeof(samples);
	if (ok) {
		memcpy(samples, value, n);
		samples[n] = '\0';
		ok = strspn(samples, "0123456789") == n &&
		     cli_number(samples, 2, 64, &count);
	}
	if (ok && comma)
		ok = cli_number(comma + 1, 0, 1, &shutter) && shutter > 0;
	if (!ok)
		return cli_usage_error(&command,
				       "bad motion blur '%s': write SAMPLES[,SHUTTER], "
				       "2 to 64 samples and a shutter above 0, at most 1 "
				       "(like 8,0.5), or off",
				       value);
	o->blur_samples = (int)count;
	o->blur_shutter = shutter;
	return 0;
}

/* -j N: processes that write the frames, 1 to WORKERS_MAX. */
static int jobs_option(options *o, const char *value)
{
	double n;
	if (strspn(value, "0123456789") != strlen(value) ||
	    !cli_number(value, 1, WORKERS_MAX, &n))
		return cli_usage_error(
			&command, "bad job count '%s': write a whole number, 1 to %d",
			value, WORKERS_MAX);
	o->jobs = (int)n;
	return 0;
}

/* The options that each choose what the run does instead of writing the
 * frames: one of them, or one given again. */
static const struct {
	int option;
	mode mode;
	const char *name;
} mode_options[] = {
	{OPT_STDOUT, MODE_STDOUT, "--stdout"}, {OPT_CHECK, MODE_CHECK, "--check"},
	{OPT_POSES, MODE_POSES, "--poses"},    {OPT_INFO, MODE_INFO, "--info"},
	{OPT_LIST, MODE_LIST, "--list"},       {OPT_BATCHES, MODE_BATCHES, "--batches"},
};

/* The mode of a mode option; another mode chosen before it is a mistake. */
static int choose_mode(options *o, int option)
{
	size_t i = 0, n = sizeof(mode_options) / sizeof(mode_options[0]);
	while (i < n && mode_options[i].option != option)
		i++;
	assert(i < n); /* every option of long_options is a case or a mode */
	if (i == n)
		return 0;
	if (o->mode_option && o->mode != mode_options[i].mode)
		return cli_usage_error(&command,
				       "%s and %s choose two different outputs; give one",
				       o->mode_option, mode_options[i].name);
	o->mode = mode_options[i].mode;
	o->mode_option = mode_options[i].name;
	return 0;
}

static int on_option(void *ctx, int option, const char *value)
{
	options *o = ctx;
	const char *why;
	switch (option) {
	case 'o':
		if (!*value)
			return cli_usage_error(&command, "empty folder name for -o");
		o->output = value;
		break;
	case 'L':
		return add_library(o, value);
	case 'f':
		if ((why = frame_list_parse(&o->frames, value)) != NULL)
			return cli_usage_error(&command, "bad frame list '%s': %s", value,
					       why);
		break;
	case 'j':
		return jobs_option(o, value);
	case OPT_NOSUB:
		o->no_substitute = true;
		break;
	case OPT_VIEW:
		if (!view_side_named(value, &o->view))
			return cli_usage_error(&command,
					       "unknown view '%s' (front, back, left, "
					       "right, top, bottom)",
					       value);
		o->has_view = true;
		break;
	case OPT_STICK:
		o->stick = true;
		break;
	case OPT_INLINE:
		o->inline_includes = true;
		break;
	case OPT_BATCHES:
		o->batches = value;
		return choose_mode(o, option);
	case OPT_BLUR:
		return blur_option(o, value);
	case 'q':
		o->quiet = true;
		break;
	case 'v':
		o->verbose = true;
		break;
	case OPT_VERSION:
		return cli_print(&command, "choreo " CHOREO_VERSION "\n");
	default:
		return choose_mode(o, option);
	}
	return 0;
}

static int parse_options(int argc, char **argv, options *o)
{
	int status = cli_parse(&command, argc, argv, on_option, o);
	if (status)
		return status;
	if (optind == argc)
		return cli_usage_error(&command, "no choreography file given");
	if (optind != argc - 1)
		return cli_usage_error(&command,
				       "one choreography file at a time, not '%s'",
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
			cli_error(
				"choreo", "frame %ld is past the last frame %ld of '%s'",
				o->frames.ranges[i].last, m->frames - 1, o->choreography);
			return EXIT_USAGE;
		}
	}
	if (o->mode == MODE_STDOUT &&
	    (o->frames.count ? frame_list_count(&o->frames) : m->frames) != 1) {
		cli_error("choreo",
			  "--stdout writes exactly one frame; choose it with -f");
		return EXIT_USAGE;
	}
	return 0;
}

static int write_error(const char *what, const char *where)
{
	cli_error("choreo", "cannot write %s '%s': %s", what, where, strerror(errno));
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

static void progress_end(const progress *p)
{
	if (p->drawn)
		fputs("\n", stderr);
}

/* One run over the frames asked for: what every scene of it shares. */
typedef struct {
	const options *o;
	const model *m;
	pose *pose;
	povtext *writer;
	textbuf text;	     /* the scene being written, reused */
	const char *folder;  /* -o, or the default folder */
	int digits;	     /* of the frame numbers in file names */
	long files;	     /* of the run so far: a frame's, then its samples' */
	long written, total; /* frames */
	progress progress;
} run;

/* The scene (or the --poses lines) of frame `frame` into r->text: the frame
 * itself (sample < 0), or under motion blur its sample `sample`, posed at
 * the sample's fractional time. False when it cannot be written (said by
 * unmade()). */
static bool scene_text(run *r, long frame, int sample)
{
	double time = sample < 0 ? (double)frame
				 : shutter_sample_time(r->m, frame, sample);
	pose_frame(r->pose, time);
	return r->o->mode == MODE_POSES
		       ? povtext_poses(r->writer, &r->text, r->pose, frame)
	       : sample < 0 ? povtext_frame(r->writer, &r->text, r->pose, frame)
			    : povtext_sample(r->writer, &r->text, r->pose, frame, sample,
					     time);
}

/* Why scene_text() failed: a number it cannot write, or no memory. */
static int unmade(run *r, long frame, int sample)
{
	const unwritable *bad = povtext_unwritable(r->writer);
	if (!bad)
		return cli_out_of_memory(&command);
	char which[64] = "";
	if (sample >= 0)
		snprintf(which, sizeof(which), " (sample %d)", sample);
	cli_error("choreo", "frame %ld%s: %s %s; nothing written from this frame on",
		  frame, which, bad->what, bad->why);
	return EXIT_INPUT;
}

/* Puts the run's next file in place: a frame's NAME_0037.pov (sample < 0),
 * or a sample's NAME_0037_s3.pov, when it is this process's (workers). Its
 * text is made and written beside the other workers'; it is renamed into
 * place, or its failure said, in its turn. */
static int write_file(run *r, long frame, int sample)
{
	long index = r->files++;
	if (!workers_mine(index))
		return 0;
	char name[512];
	if (sample < 0)
		frame_file_name(name, sizeof(name), r->m->basename, frame, r->digits);
	else
		sample_file_name(name, sizeof(name), r->m->basename, frame, r->digits,
				 sample);
	output_staged staged;
	bool made = scene_text(r, frame, sample);
	bool stage_ok = made && output_stage(&staged, r->folder, name, r->text.data,
					     r->text.length);
	int stage_errno = errno;
	int status = workers_turn(index);
	if (status) { /* an earlier file failed */
		if (stage_ok)
			output_discard(&staged);
		return status;
	}
	errno = stage_errno;
	status = !made			   ? unmade(r, frame, sample)
		 : !stage_ok		   ? write_error("frame", name)
		 : !output_commit(&staged) ? write_error("frame", name)
					   : 0;
	if (status == 0 && sample == r->m->blur_samples - 1) /* its frame's last */
		progress_tick(&r->progress, index / (1 + r->m->blur_samples) + 1,
			      r->total);
	workers_done(index, status);
	return status;
}

/* A frame of the run: to standard output (--stdout, --poses: the frame
 * alone, never its samples) or its file, then under motion blur the files of
 * its samples (choreo(1) "MOTION BLUR"). */
static int write_frame(run *r, long frame)
{
	if (r->o->mode != MODE_WRITE) {
		if (!scene_text(r, frame, -1))
			return unmade(r, frame, -1);
		return emit_stdout(&r->text);
	}
	int status = 0;
	for (int j = -1; status == 0 && j < r->m->blur_samples; j++)
		status = write_file(r, frame, j);
	return status;
}

/* Every frame asked for, in the order asked. */
static int all_frames(run *r)
{
	const options *o = r->o;
	if (o->frames.count == 0) {
		for (long f = 0; f < r->m->frames; f++) {
			int status = write_frame(r, f);
			if (status)
				return status;
		}
		return 0;
	}
	for (size_t i = 0; i < o->frames.count; i++) {
		const frame_range *fr = &o->frames.ranges[i];
		for (long k = 0, n = frame_range_count(fr); k < n; k++) {
			int status = write_frame(r, frame_range_at(fr, k));
			if (status)
				return status;
		}
	}
	return 0;
}

/* The frames' files written by -j processes at once (workers), renamed into
 * place in order: the folder is at every moment what one process would
 * have left. */
static int all_files(run *r)
{
	long files = r->total * (1 + r->m->blur_samples);
	int jobs = r->o->jobs ? r->o->jobs : workers_default(files);
	if (jobs > files)
		jobs = (int)(files > 0 ? files : 1);
	if (!workers_start(jobs, files))
		workers_start(1, files); /* no fork: one process does it all */
	int status = workers_end(all_frames(r));
	if (status == 0) {
		r->written = r->total;
		progress_tick(&r->progress, r->written, r->total);
	}
	return status;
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
static int check_output(const run *r)
{
	const char *base = r->m->basename;
	if (!r->o->output && (strcmp(base, ".") == 0 || strcmp(base, "..") == 0)) {
		cli_error("choreo",
			  "the default output folder '%s' would not be inside 'out/'; "
			  "choose a folder with -o",
			  r->folder);
		return EXIT_USAGE;
	}
	size_t length = strlen(base) + 1 + (size_t)r->digits + 4;
	if (r->m->blur_samples) /* _s63 */
		length += r->m->blur_samples > 10 ? 4 : 3;
	if ((long)length > name_max(r->folder)) {
		char name[512];
		if (r->m->blur_samples)
			sample_file_name(name, sizeof(name), base, 0, r->digits,
					 r->m->blur_samples - 1);
		else
			frame_file_name(name, sizeof(name), base, 0, r->digits);
		cli_error("choreo", "cannot write frame '%s' in '%s': %s", name,
			  r->folder, strerror(ENAMETOOLONG));
		return EXIT_OUTPUT;
	}
	return 0;
}

static char *default_output(const model *m)
{
	size_t n = strlen(m->basename) + 8;
	char *s = xmalloc(n);
	if (s)
		snprintf(s, n, "out/%s", m->basename);
	return s;
}

/* The check rendering's style: the box of the whole choreography frames the
 * view and sizes the sticks. */
static check_style check_rendering(const options *o, pose *p, ortho_camera *view)
{
	check_style style = {.view = NULL, .stick = o->stick, .stick_radius = 0.01};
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
		return cli_out_of_memory(&command);
	animation_ini_name(name, sizeof(name), m->basename);
	if (!animation_ini(&b, m, &set))
		status = cli_out_of_memory(&command);
	else if (!output_write(folder, name, b.data, b.length))
		status = write_error("file", name);
	animation_scene_name(name, sizeof(name), m->basename);
	if (status == 0 && !animation_scene(&b, m, &set))
		status = cli_out_of_memory(&command);
	else if (status == 0 && !output_write(folder, name, b.data, b.length))
		status = write_error("file", name);
	textbuf_free(&b);
	frame_set_free(&set);
	return status;
}

/* The folder checked and made, the include files staged, every frame, then
 * the animation files. */
static int write_folder(run *r)
{
	const char *failed;
	int status = check_output(r);
	if (status)
		return status;
	if (!output_make_folder(r->folder))
		return write_error("folder", r->folder);
	if (!stage_includes(r->folder, r->m, &failed))
		return write_error("include file", failed);
	status = all_files(r);
	return status || workers_forked() ? status
					  : write_animation(r->o, r->m, r->folder);
}

/* The run's last words, once its frames are written (a forked worker says
 * none): the progress line ended, and with -v what was written. */
static void say_written(const run *r, int status)
{
	if (workers_forked())
		return;
	progress_end(&r->progress);
	const model *m = r->m;
	if (status != 0 || !r->o->verbose || r->o->mode != MODE_WRITE)
		return;
	if (m->blur_samples)
		fprintf(stderr, "choreo: wrote %ld frames and their %ld samples to %s\n",
			r->written, r->written * m->blur_samples, r->folder);
	else
		fprintf(stderr, "choreo: wrote %ld frames to %s\n", r->written,
			r->folder);
}

static int write_frames(const options *o, const model *m)
{
	run r = {
		.o = o,
		.m = m,
		.pose = pose_new(m),
		.folder = o->output,
		.digits = frame_digits(m->frames - 1),
		.total = o->frames.count ? frame_list_count(&o->frames) : m->frames,
	};
	check_style style;
	ortho_camera view;
	bool check = o->stick || o->has_view;
	if (r.pose && check)
		style = check_rendering(o, r.pose, &view);
	r.writer = r.pose ? povtext_new(m, check ? &style : NULL) : NULL;
	if (r.writer && o->inline_includes)
		povtext_inline_includes(r.writer);
	progress_start(&r.progress, o->mode == MODE_WRITE && !o->quiet);
	char *folder = r.folder ? NULL : default_output(m);
	if (!r.folder)
		r.folder = folder;
	int status;
	if (!r.pose || !r.folder || !r.writer)
		status = cli_out_of_memory(&command);
	else
		status = o->mode == MODE_WRITE ? write_folder(&r) : all_frames(&r);
	say_written(&r, status);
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
			     ? 0
			     : cli_out_of_memory(&command);
	if (status == 0) {
		runlist_check check = {
			.stick = o->stick, .has_view = o->has_view, .view = o->view};
		status = runlist_text(&b, m, &set, o->output ? o->output : folder,
				      o->stick || o->has_view ? &check : NULL)
				 ? emit_stdout(&b)
				 : cli_out_of_memory(&command);
		frame_set_free(&set);
	}
	textbuf_free(&b);
	free(folder);
	return status;
}

/* --batches: each batch's master scene into the folder, a line said for each. */
static int write_batches(const options *o, const model *m)
{
	bool from_stdin = strcmp(o->batches, "-") == 0;
	const char *path = from_stdin ? "standard input" : o->batches;
	FILE *in = from_stdin ? stdin : fopen(o->batches, "r");
	if (!in)
		return cli_usage_error(&command, "cannot read '%s': %s", path,
				       strerror(errno));
	char *folder = o->output ? NULL : default_output(m);
	const char *where = o->output ? o->output : folder;
	textbuf said = {0};
	batches_failure why = {0};
	int status = 0;
	batches_result r = !where ? BATCHES_OUT_OF_MEMORY
			   : !output_make_folder(where)
				   ? BATCHES_CANNOT_WRITE
				   : batches_write(in, m, where, &said, &why);
	if (r == BATCHES_DONE)
		status = emit_stdout(&said);
	else if (r == BATCHES_BAD_LINE)
		status = cli_usage_error(&command, "%s:%ld: bad batch '%s': %s", path,
					 why.line, why.text, why.why);
	else if (r == BATCHES_CANNOT_READ)
		status = cli_usage_error(&command, "cannot read '%s': %s", path,
					 strerror(errno));
	else if (r == BATCHES_CANNOT_WRITE)
		status = write_error(why.name[0] ? "batch scene" : "folder",
				     why.name[0] ? why.name : where);
	else
		status = cli_out_of_memory(&command);
	if (!from_stdin)
		fclose(in);
	textbuf_free(&said);
	free(folder);
	return status;
}

static int print_info(const model *m)
{
	textbuf b = {0};
	int status = info_json(&b, m) ? emit_stdout(&b) : cli_out_of_memory(&command);
	textbuf_free(&b);
	return status;
}

/* What the mode asks of a loaded model. */
static int run_mode(const options *o, const model *m)
{
	int status = check_frames(o, m);
	if (status)
		return status;
	output_catch_signals();
	switch (o->mode) {
	case MODE_INFO:
		return print_info(m);
	case MODE_LIST:
		return print_list(o, m);
	case MODE_BATCHES:
		return write_batches(o, m);
	case MODE_CHECK:
		return 0;
	case MODE_WRITE:
	case MODE_STDOUT:
	case MODE_POSES:
		return write_frames(o, m);
	}
	return 0;
}

int write_command(int argc, char **argv)
{
	options o = {0};
	int status = parse_options(argc, argv, &o);
	if (status)
		return status == CLI_DONE ? 0 : status;
	char shapes[PATH_MAX + 32];
	load_options lo = {
		.library_folders = o.libraries,
		.library_count = o.library_count,
		.shapes_folder = shapes_folder(shapes, sizeof(shapes)),
		.no_substitute = o.no_substitute,
		.blur_samples = o.blur_samples,
		.blur_shutter = o.blur_shutter,
	};
	diag_list *d = diag_new();
	if (!d)
		return cli_out_of_memory(&command);
	model *m = check_load(o.choreography, &lo, &o.frames, d);
	status = m ? 0 : cli_diagnostics(d);
	diag_free(d);
	if (m)
		status = run_mode(&o, m);
	model_free(m);
	return status;
}
