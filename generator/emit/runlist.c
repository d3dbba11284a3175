#include "runlist.h"

#include "../base/output.h"
#include "../base/textbuf.h"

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
static void stick_lines(textbuf *b, const model *m)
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
		textbuf_add_all(b, "stick ", rgb.x, " ", rgb.y, " ", rgb.z, " ", f->name,
				"\n");
	}
}

/* "frame F NAME" for each frame written, and under motion blur after each
 * "sample F J NAME" for its samples. */
static void frame_lines(textbuf *b, const model *m, const frame_set *s)
{
	char name[512];
	int digits = frame_digits(m->frames - 1);
	for (long f = s->first; s->count && f <= s->last; f++) {
		if (!frame_set_has(s, f))
			continue;
		frame_file_name(name, sizeof(name), m->basename, f, digits);
		textbuf_add_all(b, "frame ", f, " ", name, "\n");
		for (int j = 0; j < m->blur_samples; j++) {
			sample_file_name(name, sizeof(name), m->basename, f, digits, j);
			textbuf_add_all(b, "sample ", f, " ", j, " ", name, "\n");
		}
	}
}

bool runlist_text(textbuf *b, const model *m, const frame_set *s, const char *folder,
		  const runlist_check *check)
{
	char name[512];
	textbuf_clear(b);
	textbuf_add_all(b, "name ", m->basename, "\nfps ", m->fps, "\nimage ", m->width,
			" ", m->height, "\nframes ", m->frames, "\n");
	if (m->blur_samples)
		textbuf_add_all(b, "motion_blur ", m->blur_samples, " ", m->blur_shutter,
				"\n");
	textbuf_add_all(b, "folder ", folder, "\n");
	for (size_t i = 0; i < m->include_count; i++)
		textbuf_add_all(b, "include ", m->includes[i].name, "\n");
	animation_ini_name(name, sizeof(name), m->basename);
	textbuf_add_all(b, "animation ", name, "\n");
	animation_scene_name(name, sizeof(name), m->basename);
	textbuf_add_all(b, "animation ", name, "\n");
	if (check && check->has_view)
		textbuf_add_all(b, "view ", view_side_name(check->view), " ",
				view_looks_along(check->view), "\n");
	if (check && check->stick)
		stick_lines(b, m);
	frame_lines(b, m, s);
	return textbuf_ok(b);
}
