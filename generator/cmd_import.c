#include "cmd_import.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/cli.h"
#include "base/limits.h"
#include "base/names.h"
#include "base/output.h"
#include "import/plan.h"
#include "import/taken.h"
#include "import/write.h"

static const char usage_text[] =
	"usage: choreo import [options] FILE.bvh\n"
	"  -o DIR            the library folder written (default: .): "
	"classes/CLASS.yaml,\n"
	"                    figures/NAME.yaml, actions/NAME.yaml and NAME.yaml\n"
	"      --name NAME   figure, action and choreography (default: the file's name)\n"
	"      --class CLASS the class (default: NAME)\n"
	"      --scale S     lengths times S (default 1)\n"
	"      --fps N       the choreography's frame rate (default: 1 / Frame Time)\n"
	"      --in-place    the ROOT's x and z travel left to a path that follows\n"
	"                    the contacts\n"
	"      --contacts A,B  the bones the path follows (default: the lowest End\n"
	"                    Site on each side of the ROOT)\n"
	"      --force       write over files that are there\n"
	"  -v, --verbose     say what was written\n"
	"  -h, --help        this text\n";

typedef struct {
	const char *file, *libdir, *name, *klass, *contacts;
	double scale, fps;
	bool in_place, force, verbose;
} import_options;

enum {
	OPT_NAME = 256,
	OPT_CLASS,
	OPT_SCALE,
	OPT_FPS,
	OPT_IN_PLACE,
	OPT_CONTACTS,
	OPT_FORCE
};

static const struct option long_options[] = {
	{"output", required_argument, NULL, 'o'},
	{"name", required_argument, NULL, OPT_NAME},
	{"class", required_argument, NULL, OPT_CLASS},
	{"scale", required_argument, NULL, OPT_SCALE},
	{"fps", required_argument, NULL, OPT_FPS},
	{"in-place", no_argument, NULL, OPT_IN_PLACE},
	{"contacts", required_argument, NULL, OPT_CONTACTS},
	{"force", no_argument, NULL, OPT_FORCE},
	{"verbose", no_argument, NULL, 'v'},
	{"help", no_argument, NULL, 'h'},
	{NULL, 0, NULL, 0},
};

static const cli_command command = {.who = "choreo",
				    .command = "choreo import",
				    .help = usage_text,
				    .longs = long_options,
				    .output_status = EXIT_OUTPUT};

/* --name and --class take a name as it is (choreo(5) "Rules for every file"),
 * never one made from it. */
static int name_option(const char *option, const char *value, const char **out)
{
	if (!is_name(value))
		return cli_usage_error(&command,
				       "%s '%s' is not a name "
				       "(" NAME_RULE ")",
				       option, value);
	*out = value;
	return 0;
}

static int on_option(void *ctx, int option, const char *value)
{
	import_options *o = ctx;
	switch (option) {
	case 'o':
		if (!*value)
			return cli_usage_error(&command,
					       "empty library folder name for -o");
		o->libdir = value;
		break;
	case OPT_NAME:
		return name_option("--name", value, &o->name);
	case OPT_CLASS:
		return name_option("--class", value, &o->klass);
	case OPT_SCALE:
		if (!cli_number(value, 1 / MAX_MAGNITUDE, MAX_MAGNITUDE, &o->scale))
			return cli_usage_error(
				&command,
				"--scale must be a positive number up "
				"to " LIMIT_TEXT(MAX_MAGNITUDE) ", not '%s'",
				value);
		break;
	case OPT_FPS:
		if (!cli_number(value, 0.001, 10000, &o->fps))
			return cli_usage_error(&command,
					       "--fps must be a number from 0.001 to "
					       "10000, not '%s'",
					       value);
		break;
	case OPT_IN_PLACE:
		o->in_place = true;
		break;
	case OPT_CONTACTS:
		o->contacts = value;
		break;
	case OPT_FORCE:
		o->force = true;
		break;
	case 'v':
		o->verbose = true;
		break;
	}
	return 0;
}

static int parse_options(int argc, char **argv, import_options *o)
{
	int status = cli_parse(&command, argc, argv, on_option, o);
	if (status)
		return status;
	if (o->contacts && !o->in_place)
		return cli_usage_error(&command, "--contacts '%s' needs --in-place",
				       o->contacts);
	if (optind != argc - 1)
		return optind == argc
			       ? cli_usage_error(&command, "no BVH file given")
			       : cli_usage_error(&command,
						 "one BVH file at a time, not '%s'",
						 argv[optind + 1]);
	o->file = argv[optind];
	return 0;
}

/* The file's base name without its extension, made a name. */
static void default_name(const char *file, char out[MAX_NAME_LENGTH + 1])
{
	char stem[4096];
	snprintf(stem, sizeof(stem), "%s", cli_base_name(file));
	char *dot = strrchr(stem, '.');
	if (dot && dot != stem)
		*dot = '\0';
	import_make_name(stem, out);
}

/* The bones the path follows: --contacts, or the default pair. */
static int find_contacts(const import_options *o, const import_plan *p, int out[2])
{
	if (!o->contacts) {
		if (import_default_contacts(p, &out[0], &out[1]))
			return 0;
		cli_error(o->file,
			  "--in-place finds no bone ending in an End Site on each "
			  "side of the ROOT; name two with --contacts");
		return EXIT_INPUT;
	}
	const char *comma = strchr(o->contacts, ',');
	char names[2][128];
	if (!comma || strchr(comma + 1, ',') ||
	    snprintf(names[0], sizeof(names[0]), "%.*s", (int)(comma - o->contacts),
		     o->contacts) >= (int)sizeof(names[0]) ||
	    snprintf(names[1], sizeof(names[1]), "%s", comma + 1) >=
		    (int)sizeof(names[1]))
		return cli_usage_error(&command,
				       "--contacts takes two bone names, A,B, not '%s'",
				       o->contacts);
	for (int i = 0; i < 2; i++) {
		out[i] = import_bone_named(p, names[i]);
		if (out[i] < 0) {
			cli_error("choreo", "--contacts: no bone '%s' in '%s'", names[i],
				  o->file);
			return EXIT_USAGE;
		}
	}
	if (out[0] == out[1])
		return cli_usage_error(&command, "--contacts names '%s' twice", names[0]);
	return 0;
}

/* The frame rate and F (choreo(1) "CHOREO IMPORT"), or an error at the Frame Time. */
static int timing(const import_options *o, const bvh *take, import_settings *s,
		  diag_list *d)
{
	double fps = o->fps;
	if (fps == 0)
		fps = fmin(10000, fmax(1, round(1 / take->frame_time)));
	double f = round((double)(take->frame_count - 1) * fps * take->frame_time);
	if (f + 1 > MAX_FRAMES) {
		diag_pos at = {o->file, take->frame_time_line, take->frame_time_column};
		diag_error(d, at, "the take is more than %d frames long at %g fps",
			   MAX_FRAMES, fps);
		return cli_diagnostics(d);
	}
	s->fps = fps;
	s->entry_frames = f < 1 ? 1 : (long)f;
	return 0;
}

typedef struct {
	const char *folder, *name;
	const textbuf *text;
} planned_file;

/* Removes the folders of `made` (those the import made, deepest last), when
 * empty: a failed import leaves nothing. */
static void remove_made_folders(char (*made)[4200], int count)
{
	while (count > 0)
		rmdir(made[--count]);
}

/* Makes each folder of the files that is not there yet, noting it in made. */
static bool make_folders(const import_options *o, const planned_file *files, size_t n,
			 char (*made)[4200], int *made_count)
{
	const char *folders[5] = {o->libdir};
	for (size_t i = 0; i < n; i++)
		folders[i + 1] = files[i].folder;
	for (size_t i = 0; i <= n; i++) {
		struct stat st;
		if (stat(folders[i], &st) == 0 && S_ISDIR(st.st_mode))
			continue;
		if (!output_make_folder(folders[i])) {
			cli_error("choreo", "cannot write folder '%s': %s", folders[i],
				  strerror(errno));
			return false;
		}
		snprintf(made[(*made_count)++], 4200, "%s", folders[i]);
	}
	return true;
}

/* All four files or none: each written whole under a temporary name, then
 * all renamed into place (output_batch). */
static int write_files(const import_options *o, const planned_file *files, size_t n)
{
	char path[8192];
	for (size_t i = 0; i < n && !o->force; i++) {
		snprintf(path, sizeof(path), "%s/%s", files[i].folder, files[i].name);
		struct stat st;
		if (lstat(path, &st) == 0) {
			cli_error("choreo",
				  "'%s' is there already; --force writes over it", path);
			return EXIT_OUTPUT;
		}
	}
	char made[5][4200];
	int made_count = 0;
	static output_batch batch;
	output_batch_start(&batch);
	bool ok = make_folders(o, files, n, made, &made_count);
	for (size_t i = 0; ok && i < n; i++)
		ok = output_batch_add(&batch, files[i].folder, files[i].name,
				      files[i].text->data, files[i].text->length);
	if (ok)
		ok = output_batch_commit(&batch);
	if (!ok && batch.failed >= 0)
		cli_error("choreo", "cannot write '%s/%s': %s",
			  files[batch.failed].folder, files[batch.failed].name,
			  strerror(errno));
	if (!ok) {
		remove_made_folders(made, made_count);
		return EXIT_OUTPUT;
	}
	for (size_t i = 0; o->verbose && i < n; i++)
		fprintf(stderr, "choreo: wrote %s/%s\n", files[i].folder, files[i].name);
	return 0;
}

static int write_library(const import_options *o, const import_settings *s,
			 const import_texts *t)
{
	char folders[3][4200], names[4][80];
	const char *kinds[] = {"classes", "figures", "actions"};
	for (int i = 0; i < 3; i++)
		if (snprintf(folders[i], sizeof(folders[i]), "%s/%s", o->libdir,
			     kinds[i]) >= (int)sizeof(folders[i]))
			return cli_usage_error(
				&command, "library folder '%s' is too long", o->libdir);
	snprintf(names[0], sizeof(names[0]), "%s.yaml", s->klass);
	for (int i = 1; i < 4; i++)
		snprintf(names[i], sizeof(names[i]), "%s.yaml", s->name);
	planned_file files[] = {
		{folders[0], names[0], &t->klass},
		{folders[1], names[1], &t->figure},
		{folders[2], names[2], &t->action},
		{o->libdir, names[3], &t->choreography},
	};
	return write_files(o, files, sizeof(files) / sizeof(*files));
}

/* What choreo would refuse to load, refused here: a camera or light past
 * 1e9, a file past the 64 MiB choreo reads. */
static int loadable(const import_options *o, const bvh *take, const import_plan *p,
		    const import_texts *t, diag_list *d)
{
	diag_pos root = {o->file, take->nodes[0].line, take->nodes[0].column};
	if (!import_stage_in_range(p)) {
		diag_error(
			d, root,
			"the take spans too far to be framed: its camera "
			"or lights would be past " LIMIT_TEXT(MAX_MAGNITUDE) " in size");
		return cli_diagnostics(d);
	}
	const textbuf *texts[] = {&t->klass, &t->figure, &t->action, &t->choreography};
	const char *kinds[] = {"class", "figure", "action", "choreography"};
	diag_pos frames = {o->file, take->frame_time_line, take->frame_time_column};
	for (int i = 0; i < 4; i++) {
		if (texts[i]->length <= (size_t)MAX_FILE_SIZE)
			continue;
		diag_error(
			d, i == 2 ? frames : root,
			"the take is too long to import: "
			"its %s would be %zu bytes, larger than the %ld MiB choreo reads",
			kinds[i], texts[i]->length, MAX_FILE_MIB);
		return cli_diagnostics(d);
	}
	return 0;
}

static int import_take(const import_options *o, const bvh *take, diag_list *d)
{
	char name[MAX_NAME_LENGTH + 1];
	if (o->name)
		snprintf(name, sizeof(name), "%s", o->name);
	else
		default_name(o->file, name);
	import_taken taken;
	if (!import_taken_read(&taken, o->libdir, name)) {
		import_taken_free(&taken);
		return cli_out_of_memory(&command);
	}
	if (taken.figure_with_bone) {
		int status = cli_usage_error(
			&command,
			"the name '%s' is a bone of the library's figure '%s', "
			"where choreo would put the new figure in its place: "
			"choose another with --name",
			name, taken.figure_with_bone);
		import_taken_free(&taken);
		return status;
	}
	/* its bones clear of the library's figures */
	import_plan *p = import_plan_make_avoiding(o->file, take, o->scale, taken.figures,
						   taken.figure_count, d);
	import_taken_free(&taken);
	if (!p)
		return cli_diagnostics(d);
	import_settings s = {name, o->klass ? o->klass : name, 0, 0, o->in_place, {0, 0}};
	int status = timing(o, take, &s, d);
	if (status == 0 && o->in_place)
		status = find_contacts(o, p, s.contacts);
	import_texts t;
	memset(&t, 0, sizeof(t));
	if (status == 0 && !import_texts_make(p, &s, &t))
		status = cli_out_of_memory(&command);
	if (status == 0)
		status = loadable(o, take, p, &t, d);
	if (status == 0)
		status = write_library(o, &s, &t);
	import_texts_free(&t);
	import_plan_free(p);
	return status;
}

int import_command(int argc, char **argv)
{
	import_options o = {.libdir = ".", .scale = 1};
	int status = parse_options(argc, argv, &o);
	if (status)
		return status == CLI_DONE ? 0 : status;
	diag_list *d = diag_new();
	if (!d)
		return cli_out_of_memory(&command);
	output_catch_signals();
	bvh *take = bvh_read(o.file, o.scale, d);
	status = take ? import_take(&o, take, d) : cli_diagnostics(d);
	bvh_free(take);
	diag_free(d);
	return status;
}
