#include "info.h"

#include <stdlib.h>

/* A name in quotes. */
static void add_string(textbuf *b, const char *s)
{
	textbuf_add_all(b, "\"", s, "\"");
}

/* An entry's play options (choreo(5) "A script entry"), those it gives only. */
static void add_options(textbuf *b, const play_options *o)
{
	if (!o)
		return;
	if (o->mirror)
		textbuf_add(b, ", \"mirror\": true");
	if (o->phase > 0)
		textbuf_add_all(b, ", \"phase\": ", o->phase);
	if (o->reverse)
		textbuf_add(b, ", \"reverse\": true");
	if (o->blend > 0)
		textbuf_add_all(b, ", \"blend\": ", o->blend);
	if (o->clipped)
		textbuf_add_all(b, ", \"clip\": [", o->clip_from, ", ", o->clip_to, "]");
}

static void add_script(textbuf *b, const script *s)
{
	textbuf_add_char(b, '[');
	for (size_t k = 0; k < s->count; k++) {
		textbuf_add(b, k ? ", {\"action\": " : "{\"action\": ");
		add_string(b, s->actions[k]->name);
		textbuf_add_all(b, ", \"frames\": ", s->frames[k],
				", \"hold\": ", s->span[k] - s->frames[k],
				", \"repeat\": ", s->repeat[k],
				", \"start\": ", s->start[k]);
		add_options(b, s->options ? &s->options[k] : NULL);
		textbuf_add_char(b, '}');
	}
	textbuf_add_char(b, ']');
}

/* A character's layers (choreo(5) "A layer"), when it has any: each one's figure, mode,
 * start and script (its entries' starts counted from the layer's start). */
static void add_layers(textbuf *b, const character *c)
{
	if (!c->layers.count)
		return;
	textbuf_add(b, ",\n     \"layers\": [");
	for (size_t i = 0; i < c->layers.count; i++) {
		const layer *ly = &c->layers.items[i];
		textbuf_add(b, i ? ",\n       {\"figure\": " : "\n       {\"figure\": ");
		add_string(b, ly->figure->name);
		textbuf_add_all(b,
				ly->mode == LAYER_ADD ? ", \"mode\": \"add\""
						      : ", \"mode\": \"replace\"",
				", \"start\": ", ly->start, ", \"script\": ");
		add_script(b, &ly->script);
		textbuf_add_char(b, '}');
	}
	textbuf_add_char(b, ']');
}

static void add_character(textbuf *b, const character *c)
{
	textbuf_add(b, "    {\"name\": ");
	add_string(b, c->name);
	textbuf_add_all(b, ", \"bones\": ", (long)c->bone_count,
			", \"drawn\": ", (long)c->drawn_count, ",\n     \"figures\": [");
	for (size_t p = 0; p < c->part_count; p++) {
		const figure *f = c->parts[p].figure;
		textbuf_add(b, p ? ",\n       {\"figure\": " : "\n       {\"figure\": ");
		add_string(b, f->name);
		textbuf_add(b, ", \"class\": ");
		add_string(b, f->klass->name);
		textbuf_add(b, ", \"script\": ");
		add_script(b, &c->parts[p].script);
		textbuf_add_char(b, '}');
	}
	textbuf_add(b, "],\n     \"substitutions\": [");
	for (size_t s = 0; s < c->substitution_count; s++) {
		const substitution *sub = &c->substitutions[s];
		textbuf_add(b, s ? ", {\"bone\": " : "{\"bone\": ");
		add_string(b, sub->bone);
		textbuf_add(b, ", \"of\": ");
		add_string(b, sub->parent_figure);
		textbuf_add(b, ", \"figure\": ");
		add_string(b, sub->figure);
		textbuf_add_char(b, '}');
	}
	textbuf_add_char(b, ']');
	add_layers(b, c);
	textbuf_add_char(b, '}');
}

/* Appends a to the distinct actions seen so far, unless it is there. */
static bool note_action(const action ***seen, size_t *count, const action *a)
{
	for (size_t i = 0; i < *count; i++)
		if ((*seen)[i] == a)
			return true;
	const action **grown = xrealloc(*seen, (*count + 1) * sizeof(*grown));
	if (!grown)
		return false;
	grown[(*count)++] = a;
	*seen = grown;
	return true;
}

/* Every action used, once, in order of first use; false when memory runs
 * out for the list. */
static bool add_actions(textbuf *b, const model *m)
{
	const action **seen = NULL;
	size_t count = 0;
	bool ok = true;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		for (size_t p = 0; p < ch->part_count; p++) {
			const script *s = &ch->parts[p].script;
			for (size_t k = 0; k < s->count && ok; k++)
				ok = note_action(&seen, &count, s->actions[k]);
		}
		for (size_t i = 0; i < ch->layers.count; i++) {
			const script *s = &ch->layers.items[i].script;
			for (size_t k = 0; k < s->count && ok; k++)
				ok = note_action(&seen, &count, s->actions[k]);
		}
	}
	textbuf_add(b, "  \"actions\": [");
	for (size_t i = 0; i < count; i++) {
		textbuf_add(b, i ? ", " : "");
		add_string(b, seen[i]->name);
	}
	textbuf_add(b, "]\n");
	free(seen);
	return ok;
}

bool info_json(textbuf *b, const model *m)
{
	textbuf_clear(b);
	textbuf_add(b, "{\n  \"choreography\": ");
	add_string(b, m->name);
	textbuf_add_all(b, ",\n  \"frames\": ", m->frames, ",\n  \"fps\": ", m->fps,
			",\n  \"image\": {\"width\": ", m->width,
			", \"height\": ", m->height, "},\n");
	if (m->blur_samples)
		textbuf_add_all(b, "  \"motion_blur\": {\"samples\": ", m->blur_samples,
				", \"shutter\": ", m->blur_shutter, "},\n");
	textbuf_add(b, "  \"includes\": [");
	for (size_t i = 0; i < m->include_count; i++) {
		textbuf_add(b, i ? ", " : "");
		add_string(b, m->includes[i].name);
	}
	textbuf_add_all(b, "],\n  \"lights\": ", (long)m->light_count,
			",\n  \"characters\": [");
	for (size_t c = 0; c < m->character_count; c++) {
		textbuf_add(b, c ? ",\n" : "\n");
		add_character(b, &m->characters[c]);
	}
	textbuf_add(b, "\n  ],\n");
	bool listed = add_actions(b, m);
	textbuf_add(b, "}\n");
	return listed && textbuf_ok(b);
}
