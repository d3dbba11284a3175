#include "animation.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/output.h"
#include "../base/textbuf.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif

void animation_ini_name(char *out, size_t n, const char *base)
{
	snprintf(out, n, "%s.ini", base);
}

void animation_scene_name(char *out, size_t n, const char *base)
{
	snprintf(out, n, "%s.pov", base);
}

/* A POV-Ray string's content: quotes and backslashes escaped. */
static void add_escaped(textbuf *b, const char *s)
{
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			textbuf_add_char(b, '\\');
		textbuf_add_char(b, *s);
	}
}

/* "frames 0 to 95", "frames 0 to 95 by 4", "frame 12", "3 frames from 0 to 37" */
static void add_frames_said(textbuf *b, const frame_set *s)
{
	if (s->count == 1) {
		textbuf_add_all(b, "frame ", s->first);
	} else if (s->even) {
		textbuf_add_all(b, "frames ", s->first, " to ", s->last);
		if (s->step > 1)
			textbuf_add_all(b, " by ", s->step);
	} else {
		textbuf_add_all(b, s->count, " frames from ", s->first, " to ", s->last);
	}
}

/* The name POV-Ray gives the PNG of its frame k: the base, then k with as
 * many digits as Final_Frame has. */
static void add_png_name(textbuf *b, const char *base, long k, long final_frame)
{
	char s[64];
	int digits = snprintf(s, sizeof(s), "%ld", final_frame);
	snprintf(s, sizeof(s), "%0*ld", digits, k);
	textbuf_add_all(b, base, s, ".png");
}

/* Under motion blur (choreo(1) "MOTION BLUR"): what POV-Ray's loop renders, what not. */
static void add_blur_said(textbuf *b, const model *m, long first)
{
	char from[512], to[512];
	int digits = frame_digits(m->frames - 1);
	sample_file_name(from, sizeof(from), m->basename, first, digits, 0);
	sample_file_name(to, sizeof(to), m->basename, first, digits, m->blur_samples - 1);
	textbuf_add_all(
		b,
		"; Motion blur: this renders each frame at its own time, without blur.\n"
		"; POV-Ray's animation loop cannot average images: the ",
		m->blur_samples, " samples of each\n; frame (", from, " .. ", to,
		" for frame ", first,
		")\n; are averaged by choreo-render into the frame's PNG.\n");
}

bool animation_ini(textbuf *b, const model *m, const frame_set *s)
{
	textbuf_clear(b);
	const char *base = m->basename;
	long initial = s->even ? s->first : 1;
	long final = s->even ? s->last : s->count;
	textbuf_add_all(b, "; ", base, ".ini: POV-Ray's own animation of ");
	add_frames_said(b, s);
	textbuf_add_all(b, " of the choreography ", m->name,
			",\n; written by choreo " CHOREO_VERSION
			" beside the frames.\n; In this folder:\n;   povray ",
			base, ".ini    renders them: ");
	add_png_name(b, base, initial, final);
	if (s->count > 1) {
		textbuf_add(b, " ... ");
		add_png_name(b, base, final, final);
	}
	textbuf_add_char(b, '\n');
	long half = initial + (s->even ? s->step : 1) * ((s->count - 1) / 2);
	if (s->count > 1)
		textbuf_add_all(b, ";   povray ", base, ".ini +SF", initial, " +EF", half,
				s->even ? "    renders frames "
					: "    renders POV-Ray's frames ",
				initial, " to ", half,
				s->even ? " (POV-Ray's frame number is choreo's)\n"
					: "\n; The frames written are not evenly spaced: "
					  "POV-Ray's frame k is the\n"
					  "; k-th of them, in the order of the list in "
					  "the master scene.\n");
	if (m->blur_samples)
		add_blur_said(b, m, s->first);
	textbuf_add_all(b, "Input_File_Name=", base,
			".pov\nOutput_File_Type=N\nWidth=", m->width,
			"\nHeight=", m->height,
			"\nAntialias=on\nAntialias_Threshold=0.3\nSampling_Method=2\n"
			"Display=off\nInitial_Frame=",
			initial, "\nFinal_Frame=", final,
			"\nFrame_Step=", s->even ? s->step : 1, "\n");
	return textbuf_ok(b);
}

/* The list of frames written, for POV-Ray's frame_number to index (under
 * motion blur, a batch's, by div(frame_number - 1, samples)). */
static void add_frame_array(textbuf *b, const frame_set *s, int samples)
{
	textbuf_add_all(b, "#declare choreo_frames = array[", s->count, "] {");
	long written = 0;
	for (long f = s->first; f <= s->last; f++) {
		if (!frame_set_has(s, f))
			continue;
		textbuf_add_all(b, written % 16 ? ", " : written ? ",\n  " : "\n  ", f);
		written++;
	}
	textbuf_add(b, "\n}\n#declare choreo_frame = choreo_frames[");
	if (samples)
		textbuf_add_all(b, "div(frame_number - 1, ", samples, ")];\n");
	else
		textbuf_add(b, "frame_number - 1];\n");
}

/* The master scene's body: choreo_frame from POV-Ray's frame_number (itself,
 * or, `indexed` or the set uneven, the k-th frame of the set), then the frame
 * file of that number, included. `samples` (a batch under motion blur,
 * indexed): POV-Ray's frame k is sample mod(k - 1, samples) of the
 * (div(k - 1, samples) + 1)-th frame of the set, its file included. */
static void add_master_body(textbuf *b, const model *m, const frame_set *s, bool indexed,
			    int samples)
{
	textbuf_add(b, "#version 3.7;\n");
	if (samples)
		textbuf_add_all(b, "#declare choreo_sample = mod(frame_number - 1, ",
				samples, ");\n");
	if (s->even && !indexed)
		textbuf_add(b, "#declare choreo_frame = frame_number;\n");
	else
		add_frame_array(b, s, samples);
	textbuf_add(b, "#declare choreo_frame_file = concat(\"");
	add_escaped(b, m->basename);
	textbuf_add_all(b, "_\", str(choreo_frame, -", frame_digits(m->frames - 1),
			samples ? ", 0), \"_s\", str(choreo_sample, 0, 0), \".pov\");\n"
				: ", 0), \".pov\");\n",
			"#if (!file_exists(choreo_frame_file))\n"
			"  #error concat(\"no \", choreo_frame_file, \" in this folder: "
			"choreo wrote ");
	add_frames_said(b, s);
	textbuf_add(b, "\")\n#end\n#include choreo_frame_file\n");
}

bool animation_scene(textbuf *b, const model *m, const frame_set *s)
{
	textbuf_clear(b);
	const char *base = m->basename;
	textbuf_add_all(
		b, "// ", base, ".pov: the master scene of ", base,
		".ini (choreo " CHOREO_VERSION ", choreography ", m->name,
		"): POV-Ray's\n// frame_number picks the frame file that choreo wrote, ");
	add_frames_said(b, s);
	textbuf_add(b, ".\n");
	add_master_body(b, m, s, false, 0);
	return textbuf_ok(b);
}

void animation_batch_scene_name(char *out, size_t n, const char *base, long first,
				int digits)
{
	snprintf(out, n, "%s_%0*ld_batch.pov", base, digits, first);
}

bool animation_batch_scene(textbuf *b, const model *m, const frame_set *s)
{
	char name[512];
	animation_batch_scene_name(name, sizeof(name), m->basename, s->first,
				   frame_digits(m->frames - 1));
	textbuf_clear(b);
	int samples = m->blur_samples;
	long count = s->count * (samples ? samples : 1);
	textbuf_add_all(b, "// ", name,
			": one POV-Ray run over a batch of frames (choreo " CHOREO_VERSION
			", choreography ",
			m->name, "):\n// POV-Ray's frame k, 1 to ", count);
	if (samples)
		textbuf_add_all(b, ", is sample mod(k - 1, ", samples,
				") of the (div(k - 1, ", samples, ") + 1)-th of ");
	else
		textbuf_add(b, ", is the k-th of ");
	add_frames_said(b, s);
	textbuf_add_all(b, ": povray +I", name, " +KFI1 +KFF", count, "\n");
	add_master_body(b, m, s, true, samples);
	return textbuf_ok(b);
}
