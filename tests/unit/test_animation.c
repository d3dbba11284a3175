/*
 * animation: the frame set a -f list makes, and NAME.ini and the master scene
 * NAME.pov that let POV-Ray's own animation loop render the frames written.
 * Expected values by hand: 0-95/4 is 24 frames, 0 to 92 by 4, and POV-Ray names
 * its frames with the digits of Final_Frame (92: two); 0,12,37 has gaps 12 and
 * 25 (gcd 1), so it is not even and POV-Ray's frames are 1 to 3.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/emit/animation.h"

static model walk(void)
{
	model m;
	memset(&m, 0, sizeof(m));
	m.name = "walk-and-talk";
	m.basename = "walk";
	m.fps = 24;
	m.frames = 96;
	m.width = 640;
	m.height = 480;
	return m;
}

static frame_set set_of(const char *list, long total)
{
	frame_list l;
	frame_set s;
	assert_null(frame_list_parse(&l, list));
	assert_true(frame_set_make(&s, &l, total));
	return s;
}

/* The text written made a C string: it ends with a newline, which the
 * string's end then stands in for. */
static void end_text(textbuf *b)
{
	assert_true(b->length > 0 && b->data[b->length - 1] == '\n');
	b->data[b->length - 1] = '\0';
}

static void every_frame_by_default(void **state)
{
	(void)state;
	frame_set s;
	assert_true(frame_set_make(&s, NULL, 96));
	assert_int_equal(s.first, 0);
	assert_int_equal(s.last, 95);
	assert_int_equal(s.step, 1);
	assert_int_equal(s.count, 96);
	assert_true(s.even);
	assert_false(frame_set_has(&s, 96));
	assert_false(frame_set_has(&s, -1));
	frame_set_free(&s);
}

static void sets_of_lists(void **state)
{
	(void)state;
	frame_set s = set_of("0-95/4", 96);
	assert_int_equal(s.first, 0);
	assert_int_equal(s.last, 92);
	assert_int_equal(s.step, 4);
	assert_int_equal(s.count, 24);
	assert_true(s.even);
	assert_true(frame_set_has(&s, 8));
	assert_false(frame_set_has(&s, 9));
	frame_set_free(&s);

	s = set_of("0,12,37", 96); /* gaps 12 and 25 */
	assert_int_equal(s.step, 1);
	assert_int_equal(s.count, 3);
	assert_false(s.even);
	frame_set_free(&s);

	s = set_of("20-30,10-25,12", 96); /* overlapping: 10 to 30, each once */
	assert_int_equal(s.first, 10);
	assert_int_equal(s.last, 30);
	assert_int_equal(s.count, 21);
	assert_true(s.even);
	frame_set_free(&s);

	s = set_of("37", 96);
	assert_int_equal(s.first, 37);
	assert_int_equal(s.last, 37);
	assert_int_equal(s.count, 1);
	assert_true(s.even);
	frame_set_free(&s);

	s = set_of("30,6,18", 96); /* a progression given out of order */
	assert_int_equal(s.step, 12);
	assert_true(s.even);
	frame_set_free(&s);
}

static void ini_of_a_stepped_slice(void **state)
{
	(void)state;
	model m = walk();
	frame_set s = set_of("0-95/4", 96);
	textbuf b = {0};
	assert_true(animation_ini(&b, &m, &s));
	const char *want =
		"; walk.ini: POV-Ray's own animation of frames 0 to 92 by 4 of the "
		"choreography walk-and-talk,\n"
		"; written by choreo " CHOREO_VERSION " beside the frames.\n"
		"; In this folder:\n"
		";   povray walk.ini    renders them: walk00.png ... walk92.png\n"
		";   povray walk.ini +SF0 +EF44    renders frames 0 to 44 (POV-Ray's "
		"frame number is choreo's)\n"
		"Input_File_Name=walk.pov\n"
		"Output_File_Type=N\n"
		"Width=640\n"
		"Height=480\n"
		"Antialias=on\n"
		"Antialias_Threshold=0.3\n"
		"Sampling_Method=2\n"
		"Display=off\n"
		"Initial_Frame=0\n"
		"Final_Frame=92\n"
		"Frame_Step=4\n";
	assert_int_equal(b.length, strlen(want));
	assert_memory_equal(b.data, want, b.length);
	textbuf_free(&b);
	frame_set_free(&s);
}

static void scene_of_an_even_set(void **state)
{
	(void)state;
	model m = walk();
	frame_set s = set_of("10-20", 96);
	textbuf b = {0};
	assert_true(animation_scene(&b, &m, &s));
	end_text(&b);
	assert_non_null(strstr(b.data, "\n#declare choreo_frame = frame_number;\n"));
	assert_non_null(
		strstr(b.data, "concat(\"walk_\", str(choreo_frame, -4, 0), \".pov\")"));
	assert_non_null(strstr(b.data, "choreo wrote frames 10 to 20\")"));
	assert_non_null(strstr(b.data, "\n#include choreo_frame_file"));
	textbuf_free(&b);
	frame_set_free(&s);
}

static void uneven_frames_are_numbered_from_1(void **state)
{
	(void)state;
	model m = walk();
	m.frames = 12345; /* frame names of 5 digits */
	frame_set s = set_of("0,12,37", 12345);
	textbuf b = {0};
	assert_true(animation_ini(&b, &m, &s));
	end_text(&b);
	assert_non_null(strstr(b.data, "renders them: walk1.png ... walk3.png\n"));
	assert_non_null(strstr(b.data, "\nInitial_Frame=1\nFinal_Frame=3\nFrame_Step=1"));
	assert_true(animation_scene(&b, &m, &s));
	end_text(&b);
	assert_non_null(strstr(
		b.data, "#declare choreo_frames = array[3] {\n  0, 12, 37\n}\n"
			"#declare choreo_frame = choreo_frames[frame_number - 1];\n"));
	assert_non_null(strstr(b.data, "str(choreo_frame, -5, 0)"));
	assert_non_null(strstr(b.data, "choreo wrote 3 frames from 0 to 37\")"));
	textbuf_free(&b);
	frame_set_free(&s);
}

static void quotes_in_a_base_name_are_escaped(void **state)
{
	(void)state;
	model m = walk();
	m.basename = "a\"b\\c";
	frame_set s = set_of("1", 96);
	textbuf b = {0};
	assert_true(animation_scene(&b, &m, &s));
	end_text(&b);
	assert_non_null(strstr(b.data, "concat(\"a\\\"b\\\\c_\", "));
	textbuf_free(&b);
	frame_set_free(&s);
}

/* A batch of consecutive frames, even as it is, numbers POV-Ray's frames 1
 * to 4 (a run is +KFI1 +KFF4), and its name is after its first frame. */
static void a_batch_is_numbered_from_1(void **state)
{
	(void)state;
	model m = walk();
	frame_set s = set_of("40-43", 96);
	textbuf b = {0};
	char name[64];
	animation_batch_scene_name(name, sizeof(name), m.basename, s.first, 4);
	assert_string_equal(name, "walk_0040_batch.pov");
	assert_true(animation_batch_scene(&b, &m, &s));
	end_text(&b);
	assert_non_null(
		strstr(b.data, "// walk_0040_batch.pov: one POV-Ray run over a batch"));
	assert_non_null(strstr(
		b.data, "povray +Iwalk_0040_batch.pov +KFI1 +KFF4\n#version 3.7;\n"));
	assert_non_null(strstr(
		b.data, "#declare choreo_frames = array[4] {\n  40, 41, 42, 43\n}\n"
			"#declare choreo_frame = choreo_frames[frame_number - 1];\n"));
	assert_null(strstr(b.data, "choreo_frame = frame_number;"));
	assert_non_null(strstr(b.data, "\n#include choreo_frame_file"));
	textbuf_free(&b);
	frame_set_free(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_frame_by_default),
		cmocka_unit_test(sets_of_lists),
		cmocka_unit_test(ini_of_a_stepped_slice),
		cmocka_unit_test(scene_of_an_even_set),
		cmocka_unit_test(uneven_frames_are_numbered_from_1),
		cmocka_unit_test(quotes_in_a_base_name_are_escaped),
		cmocka_unit_test(a_batch_is_numbered_from_1),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
