/*
 * choreo import (choreo(1) "CHOREO IMPORT") against a forward kinematics of its own.
 *
 * The BVH files of tests/unit/fixtures/bvh/ (one per order of the three
 * rotation channels, a joint with three children at different offsets, a
 * joint of six channels below the ROOT, angles that wrap past 180) and CMU's
 * take 131_01 (choreos/mocap/) are imported with the choreo binary beside this
 * test (build/choreo for build/tests/test_bvh), loaded, posed at every frame
 * and written as scene text. Every joint's world position, and every bone's
 * end, is compared with a forward kinematics written here straight from the
 * BVH definitions, with a reader of its own, and nothing of choreo's: right
 * handed, y up, column vectors, a joint's R the product of its rotation
 * channels in listed order, its place its OFFSET or its position channels.
 * Then into POV-Ray's space: z negated, lengths times the scale. Against the
 * pose in memory to 1e-9, against the scene text's matrices to 2e-6 (the text
 * rounds to 1e-6).
 *
 * The reader (load/bvh.h) and the plan (import/plan.h) are tested directly
 * too: line ends, numbers written the odd ways, names made, rotation channels
 * packed into triples, angles unwrapped.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/import/bvh.h"
#include "../../generator/import/plan.h"
#include "../../generator/load/choreo.h"

#include "fixture.h"

#define FIX "tests/unit/fixtures/bvh/"
#define TAKE_131 "choreos/mocap/scaled_131_01.bvh"

static char choreo_binary[4096];
static char work[64];

/* ---- an independent reader and forward kinematics ------------------------ */

enum { MAX_NODES = 512 };

typedef struct {
	char name[128]; /* "" for an End Site */
	int parent;
	double offset[3];
	int channels;
	char axis[6]; /* 'X', 'Y', 'Z' */
	int is_rotation[6];
	int column;
} fk_node;

typedef struct {
	fk_node nodes[MAX_NODES];
	int count;
	int columns;
	long frames;
	double frame_time;
	double *motion;
} fk_take;

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	assert_non_null(f);
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *s = malloc((size_t)n + 1);
	assert_non_null(s);
	assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
	s[n] = '\0';
	fclose(f);
	return s;
}

/* Whitespace-separated words, the braces among them. */
static char *word(char **cursor)
{
	return strtok_r(NULL, " \t\r\n", cursor);
}

static void fk_read(const char *path, fk_take *t)
{
	memset(t, 0, sizeof(*t));
	char *text = slurp(path), *cursor;
	char *w = strtok_r(text, " \t\r\n", &cursor);
	assert_string_equal(w, "HIERARCHY");
	int stack[MAX_NODES], depth = 0, last = -1;
	while ((w = word(&cursor)) && strcmp(w, "MOTION") != 0) {
		if (!strcmp(w, "ROOT") || !strcmp(w, "JOINT") || !strcmp(w, "End")) {
			fk_node *n = &t->nodes[t->count];
			n->parent = depth ? stack[depth - 1] : -1;
			char *name = word(&cursor);
			if (strcmp(w, "End") != 0)
				snprintf(n->name, sizeof(n->name), "%s", name);
			last = t->count++;
		} else if (!strcmp(w, "{")) {
			stack[depth++] = last;
		} else if (!strcmp(w, "}")) {
			depth--;
		} else if (!strcmp(w, "OFFSET")) {
			for (int i = 0; i < 3; i++)
				t->nodes[last].offset[i] = strtod(word(&cursor), NULL);
		} else if (!strcmp(w, "CHANNELS")) {
			fk_node *n = &t->nodes[last];
			n->channels = atoi(word(&cursor));
			n->column = t->columns;
			t->columns += n->channels;
			for (int i = 0; i < n->channels; i++) {
				char *c = word(&cursor);
				n->axis[i] = c[0];
				n->is_rotation[i] = strstr(c, "rotation") != NULL;
			}
		}
	}
	assert_string_equal(word(&cursor), "Frames:");
	t->frames = atol(word(&cursor));
	assert_string_equal(word(&cursor), "Frame");
	assert_string_equal(word(&cursor), "Time:");
	t->frame_time = strtod(word(&cursor), NULL);
	t->motion = malloc(sizeof(double) * (size_t)(t->frames * t->columns));
	for (long i = 0; i < t->frames * t->columns; i++)
		t->motion[i] = strtod(word(&cursor), NULL);
	free(text);
}

typedef struct {
	double r[3][3], t[3];
} rigid; /* p -> r p + t, column vectors */

static rigid rigid_then_parent(rigid parent, rigid local)
{
	rigid out;
	for (int i = 0; i < 3; i++) {
		out.t[i] = parent.t[i];
		for (int j = 0; j < 3; j++) {
			out.r[i][j] = 0;
			for (int k = 0; k < 3; k++)
				out.r[i][j] += parent.r[i][k] * local.r[k][j];
			out.t[i] += parent.r[i][j] * local.t[j];
		}
	}
	return out;
}

/* Right-handed rotation about an axis by degrees, for column vectors. */
static void axis_rotation(char axis, double degrees, double m[3][3])
{
	double a = degrees * 3.14159265358979323846 / 180, c = cos(a), s = sin(a);
	double x[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
	double y[3][3] = {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
	double z[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
	memcpy(m, axis == 'X' ? x : axis == 'Y' ? y : z, sizeof(x));
}

static void mat_mul(double a[3][3], double b[3][3], double out[3][3])
{
	double m[3][3];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] +
				  a[i][2] * b[2][j];
	memcpy(out, m, sizeof(m));
}

/* A joint's local frame from a row: R = product of its rotation channels in
 * listed order; its place the OFFSET, position channels in its stead. */
static rigid fk_local(const fk_node *n, const double *row)
{
	rigid l;
	double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
	memcpy(l.r, id, sizeof(id));
	memcpy(l.t, n->offset, sizeof(l.t));
	for (int i = 0; i < n->channels; i++) {
		double v = row[n->column + i];
		if (n->is_rotation[i]) {
			double m[3][3];
			axis_rotation(n->axis[i], v, m);
			mat_mul(l.r, m, l.r);
		} else {
			l.t[n->axis[i] - 'X'] = v;
		}
	}
	return l;
}

/* ---- quaternions, for the halfway rotation of slerp ----------------------- */

static void to_quaternion(double m[3][3], double q[4])
{
	double trace = m[0][0] + m[1][1] + m[2][2];
	if (trace > 0) {
		double s = sqrt(trace + 1) * 2;
		q[0] = s / 4;
		q[1] = (m[2][1] - m[1][2]) / s;
		q[2] = (m[0][2] - m[2][0]) / s;
		q[3] = (m[1][0] - m[0][1]) / s;
	} else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
		double s = sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
		q[0] = (m[2][1] - m[1][2]) / s;
		q[1] = s / 4;
		q[2] = (m[0][1] + m[1][0]) / s;
		q[3] = (m[0][2] + m[2][0]) / s;
	} else if (m[1][1] > m[2][2]) {
		double s = sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
		q[0] = (m[0][2] - m[2][0]) / s;
		q[1] = (m[0][1] + m[1][0]) / s;
		q[2] = s / 4;
		q[3] = (m[1][2] + m[2][1]) / s;
	} else {
		double s = sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
		q[0] = (m[1][0] - m[0][1]) / s;
		q[1] = (m[0][2] + m[2][0]) / s;
		q[2] = (m[1][2] + m[2][1]) / s;
		q[3] = s / 4;
	}
}

static void from_quaternion(const double q[4], double m[3][3])
{
	double w = q[0], x = q[1], y = q[2], z = q[3];
	double r[3][3] = {
		{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
		{2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
		{2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)},
	};
	memcpy(m, r, sizeof(r));
}

/* Halfway along the shorter arc from a to b; the place halfway too. */
static rigid halfway(rigid a, rigid b)
{
	double qa[4], qb[4], q[4];
	to_quaternion(a.r, qa);
	to_quaternion(b.r, qb);
	double dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
	double n = 0;
	for (int i = 0; i < 4; i++) {
		q[i] = qa[i] + (dot < 0 ? -qb[i] : qb[i]);
		n += q[i] * q[i];
	}
	for (int i = 0; i < 4; i++)
		q[i] /= sqrt(n);
	rigid h;
	from_quaternion(q, h.r);
	for (int i = 0; i < 3; i++)
		h.t[i] = (a.t[i] + b.t[i]) / 2;
	return h;
}

/*
 * Every node's world position (End Sites too) at captured frame f, or halfway
 * between f and f + 1, in POV-Ray's space with lengths times scale; and where
 * its OFFSET puts it in its parent (the end of the parent's bone, choreo(1)
 * "CHOREO IMPORT"), which differs from its position only when it has position channels.
 */
static void fk_positions(const fk_take *t, long f, bool half, double scale, vec3 *out,
			 vec3 *at_offset)
{
	rigid world[MAX_NODES];
	for (int i = 0; i < t->count; i++) {
		const fk_node *n = &t->nodes[i];
		rigid local;
		if (!n->name[0]) {
			double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
			memcpy(local.r, id, sizeof(id));
			memcpy(local.t, n->offset, sizeof(local.t));
		} else {
			local = fk_local(n, t->motion + f * t->columns);
			if (half)
				local = halfway(
					local,
					fk_local(n, t->motion + (f + 1) * t->columns));
		}
		world[i] = n->parent < 0 ? local
					 : rigid_then_parent(world[n->parent], local);
		out[i] = vec3_make(world[i].t[0] * scale, world[i].t[1] * scale,
				   -world[i].t[2] * scale);
		if (n->parent < 0) {
			at_offset[i] = vec3_make(n->offset[0] * scale,
						 n->offset[1] * scale,
						 -n->offset[2] * scale);
			continue;
		}
		local.t[0] = n->offset[0], local.t[1] = n->offset[1],
		local.t[2] = n->offset[2];
		rigid rest = rigid_then_parent(world[n->parent], local);
		at_offset[i] = vec3_make(rest.t[0] * scale, rest.t[1] * scale,
					 -rest.t[2] * scale);
	}
}

/* ---- choreo's side: import, load, pose ---------------------------------------- */

static void import(const char *file, const char *options)
{
	char command[8192];
	snprintf(command, sizeof(command), "'%s' import --force -o '%s' %s '%s'",
		 choreo_binary, work, options, file);
	assert_int_equal(system(command), 0);
}

static model *load_import(const char *name)
{
	char path[256];
	snprintf(path, sizeof(path), "%s/%s.yaml", work, name);
	return fixture_model(path, NULL);
}

/* The take's node named `name` (a joint), or -1. */
static int fk_joint(const fk_take *t, const char *name)
{
	for (int i = 0; i < t->count; i++)
		if (strcmp(t->nodes[i].name, name) == 0)
			return i;
	return -1;
}

/* The node a bone of the import ends at: a joint's first child, or the child
 * named after "_to_" in a link bone's name. */
static int fk_bone_end(const fk_take *t, const char *bone_name)
{
	int j = fk_joint(t, bone_name);
	if (j >= 0) {
		for (int i = j + 1; i < t->count; i++)
			if (t->nodes[i].parent == j)
				return i;
		return -1;
	}
	const char *to = strstr(bone_name, "_to_");
	assert_non_null(to);
	char parent[128];
	snprintf(parent, sizeof(parent), "%.*s", (int)(to - bone_name), bone_name);
	int p = fk_joint(t, parent);
	assert_true(p >= 0);
	for (int i = p + 1; i < t->count; i++)
		if (t->nodes[i].parent == p &&
		    strcmp(t->nodes[i].name[0] ? t->nodes[i].name : "End_Site", to + 4) ==
			    0)
			return i;
	fail_msg("no child '%s' of '%s'", to + 4, parent);
	return -1;
}

static int fk_bone_pivot(const fk_take *t, const char *bone_name)
{
	int j = fk_joint(t, bone_name);
	if (j >= 0)
		return j;
	return t->nodes[fk_bone_end(t, bone_name)].parent;
}

static void check_near(vec3 got, vec3 want, double tol, long frame, const char *bone_name,
		       const char *what)
{
	double d = vec3_length(vec3_sub(got, want));
	if (!(d <= tol))
		fail_msg("frame %ld, %s %s: <%.12g, %.12g, %.12g>, expected <%.12g, "
			 "%.12g, "
			 "%.12g> (%.3g away)",
			 frame, bone_name, what, got.x, got.y, got.z, want.x, want.y,
			 want.z, d);
}

/* Every bone's pivot and end in memory, frame by frame. */
static void check_pose(const model *m, pose *p, long frame, const vec3 *fk,
		       const vec3 *fk_end, const fk_take *t)
{
	const character *ch = &m->characters[0];
	for (size_t i = 0; i < ch->bone_count; i++) {
		const bone *b = ch->bones[i].bone;
		vec3 pivot = affine_apply(p->world[i], vec3_make(0, 0, 0));
		vec3 end = affine_apply(p->world[i], b->extent);
		check_near(pivot, fk[fk_bone_pivot(t, b->name)], 1e-9, frame, b->name,
			   "pivot");
		int e = fk_bone_end(t, b->name);
		if (e >= 0)
			check_near(end, fk_end[e], 1e-9, frame, b->name, "end");
	}
}

/* Every drawn bone's pivot and end from the scene text's matrices. */
static size_t check_text(const char *text, long frame, const vec3 *fk, const vec3 *fk_end,
			 const fk_take *t)
{
	size_t bones = 0;
	for (const char *s = strstr(text, "// bone "); s; s = strstr(s + 1, "// bone ")) {
		const char *eol = strchr(s, '\n');
		const char *slash = s;
		for (const char *c = s; c < eol; c++)
			if (*c == '/')
				slash = c;
		char name[128];
		snprintf(name, sizeof(name), "%.*s", (int)(eol - slash - 1), slash + 1);
		const char *mx = strstr(eol, "matrix <");
		assert_non_null(mx);
		double v[12];
		assert_int_equal(sscanf(mx,
					"matrix <%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,"
					"%lf,%lf,%lf>",
					&v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
					&v[7], &v[8], &v[9], &v[10], &v[11]),
				 12);
		vec3 pivot = vec3_make(v[9], v[10], v[11]);
		vec3 end = vec3_make(v[3] + v[9], v[4] + v[10], v[5] + v[11]);
		check_near(pivot, fk[fk_bone_pivot(t, name)], 2e-6, frame, name, "pivot");
		check_near(end, fk_end[fk_bone_end(t, name)], 2e-6, frame, name, "end");
		bones++;
	}
	return bones;
}

/*
 * Imports `file` (with `options`), then at every frame of the choreography
 * compares the pose and the scene text with the forward kinematics. With
 * `halves`, the choreography has two frames per captured one and the odd
 * frames are checked against the halfway rotations.
 */
static void check_import(const char *file, const char *name, const char *options,
			 double scale, bool halves)
{
	fk_take *t = malloc(sizeof(*t));
	assert_non_null(t);
	fk_read(file, t);
	import(file, options);
	model *m = load_import(name);
	long step = halves ? 2 : 1;
	assert_int_equal(m->frames, (t->frames - 1) * step + 1);
	pose *p = pose_new(m);
	povtext *w = povtext_new(m, NULL);
	textbuf text = {0};
	vec3 *fk = malloc(sizeof(vec3) * MAX_NODES);
	vec3 *fk_end = malloc(sizeof(vec3) * MAX_NODES);
	size_t drawn = 0;
	for (long frame = 0; frame < m->frames; frame++) {
		fk_positions(t, frame / step, frame % step != 0, scale, fk, fk_end);
		pose_frame(p, (double)frame);
		check_pose(m, p, frame, fk, fk_end, t);
		assert_true(povtext_frame(w, &text, p, frame));
		textbuf_add_char(&text, '\0'); /* check_text reads a string */
		assert_true(textbuf_ok(&text));
		drawn += check_text(text.data, frame, fk, fk_end, t);
	}
	assert_true(drawn >= (size_t)m->frames);
	free(fk);
	free(fk_end);
	textbuf_free(&text);
	povtext_free(w);
	pose_free(p);
	model_free(m);
	free(t->motion);
	free(t);
}

static void each_channel_order(void **state)
{
	(void)state;
	const char *orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
	for (int i = 0; i < 6; i++) {
		char file[128], name[32];
		snprintf(file, sizeof(file), FIX "order_%s.bvh", orders[i]);
		snprintf(name, sizeof(name), "order_%s", orders[i]);
		check_import(file, name, "", 1, false);
		check_import(file, name, "--scale 2.5", 2.5, false);
	}
}

static void three_children(void **state)
{
	(void)state;
	check_import(FIX "three_children.bvh", "three_children", "", 1, false);
}

static void six_channels_below_the_root(void **state)
{
	(void)state;
	check_import(FIX "six_channel_joint.bvh", "six_channel_joint", "", 1, false);
}

/* 178 to -178 about y is 4 degrees through 180, not 356 through 0: halfway
 * frames of slerp agree with the shorter arc. */
static void angles_that_wrap(void **state)
{
	(void)state;
	check_import(FIX "wrap.bvh", "wrap", "", 1, false);
	check_import(FIX "wrap.bvh", "wrap", "--fps 50", 1, true);
	for (int i = 0; i < 6; i++) {
		const char *orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
		char file[128], name[32];
		snprintf(file, sizeof(file), FIX "order_%s.bvh", orders[i]);
		snprintf(name, sizeof(name), "order_%s", orders[i]);
		check_import(file, name, "--fps 50", 1, true);
	}
}

/* CMU 131_01 in metres, every joint of its 995 frames at 120 fps. */
static void take_131_01(void **state)
{
	(void)state;
	check_import(TAKE_131, "scaled_131_01", "--fps 120", 1, false);
}

/*
 * --in-place: the ROOT's x and z travel is left to a path that follows the
 * default contacts (the lowest End Site on each side of the ROOT: the toes).
 * At frame 0 the two imports agree; at every frame the root's height and
 * every joint relative to the root agree, and the followed root is the
 * captured one less the slide of the planted toe (the lower one, choreo(5) "A path")
 * summed over the frames before: the capture's own foot slip, printed here.
 */
static void in_place_follows_the_feet(void **state)
{
	(void)state;
	import(TAKE_131, "--fps 120");
	model *captured = load_import("scaled_131_01");
	import(TAKE_131, "--fps 120 --in-place");
	model *followed = load_import("scaled_131_01");
	assert_int_equal(captured->frames, followed->frames);
	pose *a = pose_new(captured), *b = pose_new(followed);
	const character *ch = &captured->characters[0];
	size_t bones = ch->bone_count, toe[2] = {0, 0};
	for (size_t i = 0; i < bones; i++) {
		if (strcmp(ch->bones[i].bone->name, "RightToe") == 0)
			toe[0] = i;
		if (strcmp(ch->bones[i].bone->name, "LeftToe") == 0)
			toe[1] = i;
	}
	assert_true(toe[0] && toe[1]);
	double largest = 0, at_end = 0;
	long largest_frame = 0;
	vec3 slip = vec3_make(0, 0, 0), planted_end = vec3_make(0, 0, 0);
	int planted = 0;
	for (long f = 0; f < captured->frames; f++) {
		pose_frame(a, (double)f);
		pose_frame(b, (double)f);
		vec3 ends[2];
		for (int k = 0; k < 2; k++)
			ends[k] = affine_apply(a->world[toe[k]],
					       ch->bones[toe[k]].bone->extent);
		if (f > 0)
			slip = vec3_add(slip, vec3_sub(ends[planted], planted_end));
		planted = ends[1].y < ends[0].y ? 1 : 0;
		planted_end = ends[planted];
		vec3 ra = affine_apply(a->world[0], vec3_make(0, 0, 0));
		vec3 rb = affine_apply(b->world[0], vec3_make(0, 0, 0));
		assert_near(rb.y, ra.y, 1e-9);
		for (size_t i = 1; i < bones; i++) {
			vec3 pa = vec3_sub(affine_apply(a->world[i], vec3_make(0, 0, 0)),
					   ra);
			vec3 pb = vec3_sub(affine_apply(b->world[i], vec3_make(0, 0, 0)),
					   rb);
			check_near(pb, pa, 1e-9, f, ch->bones[i].bone->name,
				   "pivot from the root");
		}
		assert_near(rb.x, ra.x - slip.x, 1e-9);
		assert_near(rb.z, ra.z - slip.z, 1e-9);
		double d = hypot(rb.x - ra.x, rb.z - ra.z);
		if (f == 0)
			assert_near(d, 0, 1e-9);
		if (d > largest)
			largest = d, largest_frame = f;
		at_end = d;
	}
	print_message("131_01 --in-place: the followed root ends %.3f m from the "
		      "captured root (at most %.3f m, at frame %ld of %ld)\n",
		      at_end, largest, largest_frame, captured->frames - 1);
	assert_true(largest > 0.01 && largest < 1);
	pose_free(a);
	pose_free(b);
	model_free(captured);
	model_free(followed);
}

/* ---- the reader and the plan ------------------------------------------------------ */

static const char small[] =
	"HIERARCHY\n"
	"ROOT a\n"
	"{\n"
	"\tOFFSET -0.00000 .5 1e-1\n"
	"\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
	"\tJOINT b\n"
	"\t{\n"
	"\t\tOFFSET 0 1 0\n"
	"\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
	"\t\tEnd Site\n"
	"\t\t{\n"
	"\t\t\tOFFSET 0 1 0\n"
	"\t\t}\n"
	"\t}\n"
	"}\n"
	"MOTION\n"
	"Frames: 2\n"
	"Frame Time: .0083333\n"
	"0 1 2 3 4 5 6 7 8\n"
	"9 10 11 12 13 14 15 16 17\n";

static bvh *parse(const char *text, diag_list *d)
{
	return bvh_parse("t.bvh", text, strlen(text), 1, d);
}

static char *replace_all(const char *text, const char *from, const char *to)
{
	size_t n = strlen(text), lf = strlen(from), lt = strlen(to);
	char *out = malloc(n * (lt + 1) + 1), *o = out;
	for (const char *s = text; *s;) {
		if (strncmp(s, from, lf) == 0) {
			memcpy(o, to, lt);
			o += lt;
			s += lf;
		} else {
			*o++ = *s++;
		}
	}
	*o = '\0';
	return out;
}

static void same_take(const bvh *a, const bvh *b)
{
	assert_int_equal(a->node_count, b->node_count);
	assert_int_equal(a->column_count, b->column_count);
	assert_int_equal(a->frame_count, b->frame_count);
	assert_true(a->frame_time == b->frame_time);
	for (size_t i = 0; i < a->node_count; i++) {
		assert_int_equal(a->nodes[i].parent, b->nodes[i].parent);
		assert_int_equal(a->nodes[i].line, b->nodes[i].line);
		assert_memory_equal(a->nodes[i].offset, b->nodes[i].offset,
				    sizeof(a->nodes[i].offset));
	}
	assert_memory_equal(a->motion, b->motion,
			    sizeof(double) * a->column_count * (size_t)a->frame_count);
}

static void line_ends_and_numbers(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	bvh *lf = parse(small, d);
	assert_non_null(lf);
	assert_true(lf->frame_time == 0.0083333);
	assert_true(lf->nodes[0].offset[0] == 0 && !signbit(lf->nodes[0].offset[0]));
	assert_true(lf->nodes[0].offset[1] == 0.5 && lf->nodes[0].offset[2] == 0.1);
	assert_int_equal(lf->node_count, 3);
	assert_null(lf->nodes[2].name);
	assert_int_equal(lf->nodes[1].first_column, 6);
	assert_int_equal(lf->nodes[1].channels[1].axis, 0);
	assert_true(bvh_value(lf, 1, 8) == 17);
	char *crlf = replace_all(small, "\n", "\r\n");
	char *cr = replace_all(small, "\n", "\r");
	char *mixed = replace_all(small, "}\n", "}\r\n");
	const char *variants[] = {crlf, cr, mixed};
	for (int i = 0; i < 3; i++) {
		bvh *other = parse(variants[i], d);
		assert_non_null(other);
		same_take(lf, other);
		bvh_free(other);
	}
	assert_int_equal(diag_count(d), 0);
	/* a message on a CRLF file counts lines as an LF one does */
	char *broken = replace_all(crlf, "Zrotation Xrotation", "Zrotation Xrot");
	assert_null(parse(broken, d));
	FILE *f = tmpfile();
	diag_print(d, f);
	rewind(f);
	char line[256];
	assert_non_null(fgets(line, sizeof(line), f));
	assert_string_equal(line, "t.bvh:9:24: error: unknown channel 'Xrot'\n");
	fclose(f);
	free(broken);
	free(crlf);
	free(cr);
	free(mixed);
	bvh_free(lf);
	diag_free(d);
}

static void names_made(void **state)
{
	(void)state;
	char out[MAX_NAME_LENGTH + 1];
	import_make_name("Left Arm", out);
	assert_string_equal(out, "Left_Arm");
	import_make_name("131_01", out);
	assert_string_equal(out, "_131_01");
	import_make_name("-x", out);
	assert_string_equal(out, "_-x");
	import_make_name("caf\xc3\xa9:1", out);
	assert_string_equal(out, "caf__1");
	import_make_name("", out);
	assert_string_equal(out, "_");
	char longer[100];
	memset(longer, 'a', 99);
	longer[99] = '\0';
	import_make_name(longer, out);
	assert_int_equal(strlen(out), 63);
	longer[0] = '7';
	import_make_name(longer, out);
	assert_int_equal(strlen(out), 63);
	assert_int_equal(out[0], '_');
	assert_int_equal(out[1], '7');
}

/* Two joints whose names are made alike, and a link bone whose name a joint
 * has taken: the smallest free suffixes, joints named before links. */
static void names_taken(void **state)
{
	(void)state;
	const char text[] = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation "
			    "Yrotation Zrotation\n"
			    "JOINT x y\n"; /* a name is one word: this is a mistake */
	diag_list *d = diag_new();
	assert_null(parse(text, d));
	diag_free(d);
	const char good[] =
		"HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation "
		"Zrotation\n"
		"JOINT a.b\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n"
		"End Site\n{\nOFFSET 0 1 0\n}\n}\n"
		"JOINT a:b\n{\nOFFSET 1 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n"
		"End Site\n{\nOFFSET 0 1 0\n}\n}\n"
		"JOINT r_to_a_b_2\n{\nOFFSET 0 0 1\nCHANNELS 3 Xrotation Yrotation "
		"Zrotation\n"
		"End Site\n{\nOFFSET 0 1 0\n}\n}\n"
		"}\nMOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0 0 0 0 0 0 0 0 0 0\n";
	d = diag_new();
	bvh *b = parse(good, d);
	assert_non_null(b);
	import_plan *p = import_plan_make("t.bvh", b, 1, d);
	assert_non_null(p);
	const char *want[] = {"r",   "r_to_a_b_2_2", "r_to_r_to_a_b_2",
			      "a_b", "a_b_2",	     "r_to_a_b_2"};
	/* bones: r, its two links (to a:b and r_to_a_b_2), then the joints */
	assert_int_equal(p->bone_count, 6);
	for (int i = 0; i < 6; i++)
		assert_string_equal(p->bones[i].name, want[i]);
	assert_int_equal(import_bone_named(p, "a_b"), 3);
	import_plan_free(p);
	bvh_free(b);
	diag_free(d);
}

/* choreo(1) "CHOREO IMPORT": c1 c2 c3 apply c3 first; a new triple whenever the next axis
 * cannot follow inside the current one (roll y, tilt x, swivel z). */
static void rotations_packed(void **state)
{
	(void)state;
	struct {
		const char *order;
		int triples;
		const char *slots; /* per triple, the axes in roll, tilt, swivel order */
	} cases[] = {
		{"XYZ", 2, "Z|YX"}, {"XZY", 2, "YZ|X"}, {"YXZ", 3, "Z|X|Y"},
		{"YZX", 2, "XZ|Y"}, {"ZXY", 1, "YXZ"},	{"ZYX", 2, "X|YZ"},
	};
	for (int i = 0; i < 6; i++) {
		char file[128];
		snprintf(file, sizeof(file), FIX "order_%s.bvh", cases[i].order);
		diag_list *d = diag_new();
		bvh *b = bvh_read(file, 1, d);
		assert_non_null(b);
		import_plan *p = import_plan_make(file, b, 1, d);
		assert_non_null(p);
		const import_bone *thigh = &p->bones[1];
		assert_int_equal(thigh->triple_count, cases[i].triples);
		char slots[16] = "";
		for (int t = 0; t < thigh->triple_count; t++) {
			if (t)
				strcat(slots, "|");
			for (int s = 0; s < 3; s++) {
				int c = thigh->triples[t].column[s];
				if (c >= 0) {
					int axis = b->nodes[1].channels[c - 6].axis;
					strncat(slots, &"XYZ"[axis], 1);
				}
			}
		}
		assert_string_equal(slots, cases[i].slots);
		import_plan_free(p);
		bvh_free(b);
		diag_free(d);
	}
}

/* The base's Y angle 170, 178, -178, -170, 175 becomes roll -170, -178,
 * -182, -190, -175: neighbours at most 180 apart. */
static void angles_unwrapped(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	bvh *b = bvh_read(FIX "wrap.bvh", 1, d);
	import_plan *p = import_plan_make("wrap.bvh", b, 1, d);
	assert_non_null(p);
	int roll = p->bones[0].triples[1].column[0];
	double want[] = {-170, -178, -182, -190, -175};
	for (long f = 0; f < 5; f++)
		assert_near(import_value(p, f, roll), want[f], 0);
	int x = p->bones[1].triples[0].column[1];
	double want_x[] = {0, 20, -20, -185, -170}; /* -(0, -20, 20, -175, 170) */
	for (long f = 0; f < 5; f++)
		assert_near(import_value(p, f, x), want_x[f], 0);
	import_plan_free(p);
	bvh_free(b);
	diag_free(d);
}

static int make_work(void **state)
{
	(void)state;
	snprintf(work, sizeof(work), "/tmp/choreo-test-bvh.XXXXXX");
	return mkdtemp(work) ? 0 : -1;
}

static int remove_work(void **state)
{
	(void)state;
	char command[128];
	snprintf(command, sizeof(command), "rm -rf '%s'", work);
	return system(command) == 0 ? 0 : -1;
}

int main(int argc, char **argv)
{
	(void)argc;
	const char *slash = strrchr(argv[0], '/');
	snprintf(choreo_binary, sizeof(choreo_binary), "%.*s/../choreo",
		 slash ? (int)(slash - argv[0]) : 1, slash ? argv[0] : ".");
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(line_ends_and_numbers),
		cmocka_unit_test(names_made),
		cmocka_unit_test(names_taken),
		cmocka_unit_test(rotations_packed),
		cmocka_unit_test(angles_unwrapped),
		cmocka_unit_test(each_channel_order),
		cmocka_unit_test(three_children),
		cmocka_unit_test(six_channels_below_the_root),
		cmocka_unit_test(angles_that_wrap),
		cmocka_unit_test(take_131_01),
		cmocka_unit_test(in_place_follows_the_feet),
	};
	return cmocka_run_group_tests_name("bvh", tests, make_work, remove_work);
}
