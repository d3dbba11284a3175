#include "info.h"

#include <stdlib.h>
#include <string.h>

#include "../base/numfmt.h"

/* A small appender that remembers a failure instead of checking each call. */
typedef struct {
	textbuf *b;
	bool ok;
} json;

static void add(json *j, const char *s)
{
	size_t n = strlen(s);
	if (!j->ok)
		return;
	if (!textbuf_reserve(j->b, n + NUMFMT_MAX)) {
		j->ok = false;
		return;
	}
	memcpy(j->b->data + j->b->length, s, n);
	j->b->length += n;
}

static void add_string(json *j, const char *s)
{
	add(j, "\"");
	add(j, s);
	add(j, "\"");
}

static void add_number(json *j, double v)
{
	add(j, "");
	if (j->ok)
		j->b->length += numfmt(j->b->data + j->b->length, v);
}

/* An entry's play options (SPEC 8.2), those it gives only. */
static void add_options(json *j, const play_options *o)
{
	if (!o)
		return;
	if (o->mirror)
		add(j, ", \"mirror\": true");
	if (o->phase > 0) {
		add(j, ", \"phase\": ");
		add_number(j, o->phase);
	}
	if (o->reverse)
		add(j, ", \"reverse\": true");
	if (o->blend > 0) {
		add(j, ", \"blend\": ");
		add_number(j, o->blend);
	}
	if (o->clipped) {
		add(j, ", \"clip\": [");
		add_number(j, o->clip_from);
		add(j, ", ");
		add_number(j, o->clip_to);
		add(j, "]");
	}
}

static void add_script(json *j, const script *s)
{
	add(j, "[");
	for (size_t k = 0; k < s->count; k++) {
		add(j, k ? ", {\"action\": " : "{\"action\": ");
		add_string(j, s->actions[k]->name);
		add(j, ", \"frames\": ");
		add_number(j, s->frames[k]);
		add(j, ", \"hold\": ");
		add_number(j, s->span[k] - s->frames[k]);
		add(j, ", \"repeat\": ");
		add_number(j, s->repeat[k]);
		add(j, ", \"start\": ");
		add_number(j, s->start[k]);
		add_options(j, s->options ? &s->options[k] : NULL);
		add(j, "}");
	}
	add(j, "]");
}

/* A character's layers (SPEC 12), when it has any: each one's figure, mode,
 * start and script (its entries' starts counted from the layer's start). */
static void add_layers(json *j, const character *c)
{
	if (!c->layers.count)
		return;
	add(j, ",\n     \"layers\": [");
	for (size_t i = 0; i < c->layers.count; i++) {
		const layer *ly = &c->layers.items[i];
		add(j, i ? ",\n       {\"figure\": " : "\n       {\"figure\": ");
		add_string(j, ly->figure->name);
		add(j, ly->mode == LAYER_ADD ? ", \"mode\": \"add\"" : ", \"mode\": \"replace\"");
		add(j, ", \"start\": ");
		add_number(j, ly->start);
		add(j, ", \"script\": ");
		add_script(j, &ly->script);
		add(j, "}");
	}
	add(j, "]");
}

static void add_character(json *j, const character *c)
{
	add(j, "    {\"name\": ");
	add_string(j, c->name);
	add(j, ", \"bones\": ");
	add_number(j, (double)c->bone_count);
	add(j, ", \"drawn\": ");
	add_number(j, (double)c->drawn_count);
	add(j, ",\n     \"figures\": [");
	for (size_t p = 0; p < c->part_count; p++) {
		const figure *f = c->parts[p].figure;
		add(j, p ? ",\n       {\"figure\": " : "\n       {\"figure\": ");
		add_string(j, f->name);
		add(j, ", \"class\": ");
		add_string(j, f->klass->name);
		add(j, ", \"script\": ");
		add_script(j, &c->parts[p].script);
		add(j, "}");
	}
	add(j, "],\n     \"substitutions\": [");
	for (size_t s = 0; s < c->substitution_count; s++) {
		const substitution *sub = &c->substitutions[s];
		add(j, s ? ", {\"bone\": " : "{\"bone\": ");
		add_string(j, sub->bone);
		add(j, ", \"of\": ");
		add_string(j, sub->parent_figure);
		add(j, ", \"figure\": ");
		add_string(j, sub->figure);
		add(j, "}");
	}
	add(j, "]");
	add_layers(j, c);
	add(j, "}");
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

/* Every action used, once, in order of first use. */
static void add_actions(json *j, const model *m)
{
	const action **seen = NULL;
	size_t count = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		for (size_t p = 0; p < ch->part_count; p++) {
			const script *s = &ch->parts[p].script;
			for (size_t k = 0; k < s->count && j->ok; k++)
				j->ok = note_action(&seen, &count, s->actions[k]);
		}
		for (size_t i = 0; i < ch->layers.count; i++) {
			const script *s = &ch->layers.items[i].script;
			for (size_t k = 0; k < s->count && j->ok; k++)
				j->ok = note_action(&seen, &count, s->actions[k]);
		}
	}
	add(j, "  \"actions\": [");
	for (size_t i = 0; i < count; i++) {
		add(j, i ? ", " : "");
		add_string(j, seen[i]->name);
	}
	add(j, "]\n");
	free(seen);
}

bool info_json(textbuf *b, const model *m)
{
	json j = {b, true};
	b->length = 0;
	add(&j, "{\n  \"choreography\": ");
	add_string(&j, m->name);
	add(&j, ",\n  \"frames\": ");
	add_number(&j, (double)m->frames);
	add(&j, ",\n  \"fps\": ");
	add_number(&j, m->fps);
	add(&j, ",\n  \"image\": {\"width\": ");
	add_number(&j, m->width);
	add(&j, ", \"height\": ");
	add_number(&j, m->height);
	add(&j, "},\n  \"includes\": [");
	for (size_t i = 0; i < m->include_count; i++) {
		add(&j, i ? ", " : "");
		add_string(&j, m->includes[i].name);
	}
	add(&j, "],\n  \"lights\": ");
	add_number(&j, (double)m->light_count);
	add(&j, ",\n  \"characters\": [");
	for (size_t c = 0; c < m->character_count; c++) {
		add(&j, c ? ",\n" : "\n");
		add_character(&j, &m->characters[c]);
	}
	add(&j, "\n  ],\n");
	add_actions(&j, m);
	add(&j, "}\n");
	return j.ok;
}
