#include "animation.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/output.h"
#include "../base/textbuf.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif

bool frame_set_make(frame_set *s, const frame_list *asked, long total)
{
	memset(s, 0, sizeof(*s));
	s->total = total;
	s->bits = xcalloc((size_t)total / 8 + 1, 1);
	if (!s->bits)
		return false;
	if (!asked || asked->count == 0) {
		memset(s->bits, 0xff, (size_t)total / 8 + 1);
	} else {
		for (size_t i = 0; i < asked->count; i++) {
			const frame_range *r = &asked->ranges[i];
			/* by count: a step near LONG_MAX must not overflow */
			for (long k = 0, n = frame_range_count(r); k < n; k++) {
				long f = frame_range_at(r, k);
				if (f >= total)
					break;
				s->bits[f / 8] |= (unsigned char)(1u << (f % 8));
			}
		}
	}
	long gap = 0, previous = -1;
	for (long f = 0; f < total; f++) {
		if (!frame_set_has(s, f))
			continue;
		if (previous < 0) {
			s->first = f;
		} else {
			long d = f - previous;
			while (d) { /* gap = gcd(gap, d) */
				long t = gap % d;
				gap = d;
				d = t;
			}
		}
		previous = f;
		s->count++;
	}
	s->last = previous;
	s->step = gap ? gap : 1;
	s->even = s->count > 0 && (s->last - s->first) / s->step + 1 == s->count;
	return true;
}

bool frame_set_has(const frame_set *s, long frame)
{
	return frame >= 0 && frame < s->total && (s->bits[frame / 8] >> (frame % 8) & 1);
}

void frame_set_free(frame_set *s)
{
	free(s->bits);
	s->bits = NULL;
}

void animation_ini_name(char *out, size_t n, const char *base)
{
	snprintf(out, n, "%s.ini", base);
}

void animation_scene_name(char *out, size_t n, const char *base)
{
	snprintf(out, n, "%s.pov", base);
}

/* A small appender that remembers a failure instead of checking each call. */
typedef struct {
	textbuf *b;
	bool ok;
} text;

static void add_bytes(text *t, const char *s, size_t n)
{
	if (!t->ok || !(t->ok = textbuf_reserve(t->b, n)))
		return;
	memcpy(t->b->data + t->b->length, s, n);
	t->b->length += n;
}

static void add(text *t, const char *s)
{
	add_bytes(t, s, strlen(s));
}

static void add_long(text *t, long v)
{
	char s[32];
	snprintf(s, sizeof(s), "%ld", v);
	add(t, s);
}

/* A POV-Ray string's content: quotes and backslashes escaped. */
static void add_escaped(text *t, const char *s)
{
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			add(t, "\\");
		add_bytes(t, s, 1);
	}
}

/* "frames 0 to 95", "frames 0 to 95 by 4", "frame 12", "3 frames from 0 to 37" */
static void add_frames_said(text *t, const frame_set *s)
{
	if (s->count == 1) {
		add(t, "frame ");
		add_long(t, s->first);
	} else if (s->even) {
		add(t, "frames ");
		add_long(t, s->first);
		add(t, " to ");
		add_long(t, s->last);
		if (s->step > 1) {
			add(t, " by ");
			add_long(t, s->step);
		}
	} else {
		add_long(t, s->count);
		add(t, " frames from ");
		add_long(t, s->first);
		add(t, " to ");
		add_long(t, s->last);
	}
}

/* The name POV-Ray gives the PNG of its frame k: the base, then k with as
 * many digits as Final_Frame has. */
static void add_png_name(text *t, const char *base, long k, long final_frame)
{
	char s[64];
	int digits = snprintf(s, sizeof(s), "%ld", final_frame);
	snprintf(s, sizeof(s), "%0*ld", digits, k);
	add(t, base);
	add(t, s);
	add(t, ".png");
}

/* Under motion blur (SPEC 15): what POV-Ray's loop renders, and what not. */
static void add_blur_said(text *t, const model *m, long first)
{
	char name[512];
	int digits = frame_digits(m->frames - 1);
	add(t, "; Motion blur: this renders each frame at its own time, without blur.\n"
	       "; POV-Ray's animation loop cannot average images: the ");
	add_long(t, m->blur_samples);
	add(t, " samples of each\n; frame (");
	sample_file_name(name, sizeof(name), m->basename, first, digits, 0);
	add(t, name);
	add(t, " .. ");
	sample_file_name(name, sizeof(name), m->basename, first, digits, m->blur_samples - 1);
	add(t, name);
	add(t, " for frame ");
	add_long(t, first);
	add(t, ")\n; are averaged by choreo-render into the frame's PNG.\n");
}

bool animation_ini(textbuf *b, const model *m, const frame_set *s)
{
	text t = {b, true};
	b->length = 0;
	const char *base = m->basename;
	long initial = s->even ? s->first : 1;
	long final = s->even ? s->last : s->count;
	add(&t, "; ");
	add(&t, base);
	add(&t, ".ini: POV-Ray's own animation of ");
	add_frames_said(&t, s);
	add(&t, " of the choreography ");
	add(&t, m->name);
	add(&t, ",\n; written by choreo " CHOREO_VERSION " beside the frames.\n; In this folder:\n;   povray ");
	add(&t, base);
	add(&t, ".ini    renders them: ");
	add_png_name(&t, base, initial, final);
	if (s->count > 1) {
		add(&t, " ... ");
		add_png_name(&t, base, final, final);
	}
	add(&t, "\n");
	long half = initial + (s->even ? s->step : 1) * ((s->count - 1) / 2);
	if (s->count > 1) {
		add(&t, ";   povray ");
		add(&t, base);
		add(&t, ".ini +SF");
		add_long(&t, initial);
		add(&t, " +EF");
		add_long(&t, half);
		add(&t, s->even ? "    renders frames " : "    renders POV-Ray's frames ");
		add_long(&t, initial);
		add(&t, " to ");
		add_long(&t, half);
		add(&t, s->even ? " (POV-Ray's frame number is choreo's)\n"
				: "\n; The frames written are not evenly spaced: POV-Ray's frame k is the\n"
				  "; k-th of them, in the order of the list in the master scene.\n");
	}
	if (m->blur_samples)
		add_blur_said(&t, m, s->first);
	add(&t, "Input_File_Name=");
	add(&t, base);
	add(&t, ".pov\nOutput_File_Type=N\nWidth=");
	add_long(&t, m->width);
	add(&t, "\nHeight=");
	add_long(&t, m->height);
	add(&t, "\nAntialias=on\nAntialias_Threshold=0.3\nSampling_Method=2\n"
		"Display=off\nInitial_Frame=");
	add_long(&t, initial);
	add(&t, "\nFinal_Frame=");
	add_long(&t, final);
	add(&t, "\nFrame_Step=");
	add_long(&t, s->even ? s->step : 1);
	add(&t, "\n");
	return t.ok;
}

/* The master scene's body: choreo_frame from POV-Ray's frame_number (itself,
 * or with `indexed` or an uneven set the k-th frame of the set), then the
 * frame file of that number, included. `samples` (a batch under motion blur,
 * indexed): POV-Ray's frame k is sample mod(k - 1, samples) of the
 * (div(k - 1, samples) + 1)-th frame of the set, its file included. */
static void add_master_body(text *t, const model *m, const frame_set *s, bool indexed,
			    int samples)
{
	const char *base = m->basename;
	add(t, "#version 3.7;\n");
	if (samples) {
		add(t, "#declare choreo_sample = mod(frame_number - 1, ");
		add_long(t, samples);
		add(t, ");\n");
	}
	if (s->even && !indexed) {
		add(t, "#declare choreo_frame = frame_number;\n");
	} else {
		add(t, "#declare choreo_frames = array[");
		add_long(t, s->count);
		add(t, "] {");
		long written = 0;
		for (long f = s->first; f <= s->last; f++) {
			if (!frame_set_has(s, f))
				continue;
			add(t, written % 16 ? ", " : written ? ",\n  " : "\n  ");
			add_long(t, f);
			written++;
		}
		add(t, "\n}\n#declare choreo_frame = choreo_frames[");
		if (samples) {
			add(t, "div(frame_number - 1, ");
			add_long(t, samples);
			add(t, ")];\n");
		} else {
			add(t, "frame_number - 1];\n");
		}
	}
	add(t, "#declare choreo_frame_file = concat(\"");
	add_escaped(t, base);
	add(t, "_\", str(choreo_frame, -");
	add_long(t, frame_digits(m->frames - 1));
	add(t, samples ? ", 0), \"_s\", str(choreo_sample, 0, 0), \".pov\");\n"
		       : ", 0), \".pov\");\n");
	add(t, "#if (!file_exists(choreo_frame_file))\n"
		"  #error concat(\"no \", choreo_frame_file, \" in this folder: choreo wrote ");
	add_frames_said(t, s);
	add(t, "\")\n#end\n#include choreo_frame_file\n");
}

bool animation_scene(textbuf *b, const model *m, const frame_set *s)
{
	text t = {b, true};
	b->length = 0;
	const char *base = m->basename;
	add(&t, "// ");
	add(&t, base);
	add(&t, ".pov: the master scene of ");
	add(&t, base);
	add(&t, ".ini (choreo " CHOREO_VERSION ", choreography ");
	add(&t, m->name);
	add(&t, "): POV-Ray's\n// frame_number picks the frame file that choreo wrote, ");
	add_frames_said(&t, s);
	add(&t, ".\n");
	add_master_body(&t, m, s, false, 0);
	return t.ok;
}

void animation_batch_scene_name(char *out, size_t n, const char *base, long first, int digits)
{
	snprintf(out, n, "%s_%0*ld_batch.pov", base, digits, first);
}

bool animation_batch_scene(textbuf *b, const model *m, const frame_set *s)
{
	text t = {b, true};
	b->length = 0;
	char name[512];
	animation_batch_scene_name(name, sizeof(name), m->basename, s->first,
				   frame_digits(m->frames - 1));
	add(&t, "// ");
	add(&t, name);
	add(&t, ": one POV-Ray run over a batch of frames (choreo " CHOREO_VERSION
		", choreography ");
	add(&t, m->name);
	add(&t, "):\n// POV-Ray's frame k, 1 to ");
	int samples = m->blur_samples;
	add_long(&t, s->count * (samples ? samples : 1));
	if (samples) {
		add(&t, ", is sample mod(k - 1, ");
		add_long(&t, samples);
		add(&t, ") of the (div(k - 1, ");
		add_long(&t, samples);
		add(&t, ") + 1)-th of ");
	} else {
		add(&t, ", is the k-th of ");
	}
	add_frames_said(&t, s);
	add(&t, ": povray +I");
	add(&t, name);
	add(&t, " +KFI1 +KFF");
	add_long(&t, s->count * (samples ? samples : 1));
	add(&t, "\n");
	add_master_body(&t, m, s, true, samples);
	return t.ok;
}
