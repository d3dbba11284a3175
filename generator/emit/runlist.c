#include "runlist.h"

#include <stdio.h>
#include <string.h>

#include "../base/numfmt.h"
#include "../base/output.h"
#include "../base/textbuf.h"

/* One line: "WORD VALUE". */
static bool line(textbuf *b, const char *word, const char *value)
{
	size_t w = strlen(word), v = strlen(value);
	if (!textbuf_reserve(b, w + v + 2))
		return false;
	memcpy(b->data + b->length, word, w);
	b->data[b->length + w] = ' ';
	memcpy(b->data + b->length + w + 1, value, v);
	b->data[b->length + w + 1 + v] = '\n';
	b->length += w + v + 2;
	return true;
}

/* The figure of that ordinal that some character draws a bone of, or NULL. */
static const figure *drawn_figure(const model *m, int ordinal)
{
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		for (size_t i = 0; i < ch->bone_count; i++) {
			const figure *f = ch->parts[ch->bones[i].part].figure;
			if (ch->bones[i].drawn && f->ordinal == ordinal)
				return f;
		}
	}
	return NULL;
}

/* "stick R G B FIGURE" for each figure with a drawn bone, by ordinal. */
static bool stick_lines(textbuf *b, const model *m)
{
	int most = -1;
	for (size_t c = 0; c < m->character_count; c++)
		for (size_t p = 0; p < m->characters[c].part_count; p++)
			if (m->characters[c].parts[p].figure->ordinal > most)
				most = m->characters[c].parts[p].figure->ordinal;
	for (int o = 0; o <= most; o++) {
		const figure *f = drawn_figure(m, o);
		if (!f)
			continue;
		vec3 rgb = povtext_stick_color(o);
		char value[3 * NUMFMT_MAX + 600];
		size_t n = numfmt(value, rgb.x);
		value[n++] = ' ';
		n += numfmt(value + n, rgb.y);
		value[n++] = ' ';
		n += numfmt(value + n, rgb.z);
		snprintf(value + n, sizeof(value) - n, " %s", f->name);
		if (!line(b, "stick", value))
			return false;
	}
	return true;
}

bool runlist_text(textbuf *b, const model *m, const frame_set *s,
		  const char *folder, const runlist_check *check)
{
	char number[NUMFMT_MAX + 1], size[64], name[512];
	b->length = 0;
	number[numfmt(number, m->fps)] = '\0';
	snprintf(size, sizeof(size), "%d %d", m->width, m->height);
	bool ok = line(b, "name", m->basename) &&
		  line(b, "fps", number) &&
		  line(b, "image", size);
	snprintf(size, sizeof(size), "%ld", m->frames);
	ok = ok && line(b, "frames", size);
	if (ok && m->blur_samples) {
		number[numfmt(number, m->blur_shutter)] = '\0';
		snprintf(name, sizeof(name), "%d %s", m->blur_samples, number);
		ok = line(b, "motion_blur", name);
	}
	ok = ok && line(b, "folder", folder);
	for (size_t i = 0; ok && i < m->include_count; i++)
		ok = line(b, "include", m->includes[i].name);
	animation_ini_name(name, sizeof(name), m->basename);
	ok = ok && line(b, "animation", name);
	animation_scene_name(name, sizeof(name), m->basename);
	ok = ok && line(b, "animation", name);
	if (ok && check && check->has_view) {
		snprintf(name, sizeof(name), "%s %s", view_side_name(check->view),
			 view_looks_along(check->view));
		ok = line(b, "view", name);
	}
	if (ok && check && check->stick)
		ok = stick_lines(b, m);
	int digits = frame_digits(m->frames - 1);
	for (long f = s->first; ok && s->count && f <= s->last; f++) {
		if (!frame_set_has(s, f))
			continue;
		frame_file_name(name, sizeof(name), m->basename, f, digits);
		snprintf(size, sizeof(size), "frame %ld", f);
		ok = line(b, size, name);
		for (int j = 0; ok && j < m->blur_samples; j++) {
			sample_file_name(name, sizeof(name), m->basename, f, digits, j);
			snprintf(size, sizeof(size), "sample %ld %d", f, j);
			ok = line(b, size, name);
		}
	}
	return ok;
}
