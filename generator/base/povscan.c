#include "povscan.h"

#include <assert.h>
#include <string.h>

/* Where the tokenizer resumes after what starts at p ('"' or '/'): past a
 * comment or string, or past a plain slash. */
static const char *skip_comment_or_string(const char *p, const char *end)
{
	assert(p < end && (*p == '"' || *p == '/'));
	if (*p == '"') {
		for (p++; p < end; p++) {
			if (*p == '\\' && p + 1 < end)
				p++;
			else if (*p == '"')
				return p + 1;
		}
		return end;
	}
	if (p + 1 < end && p[1] == '/') {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		return nl ? nl + 1 : end;
	}
	if (p + 1 < end && p[1] == '*') {
		size_t depth = 1;
		for (p += 2; p < end && depth > 0; p++) {
			if (*p == '*' && p + 1 < end && p[1] == '/') {
				depth--;
				p++;
			} else if (*p == '/' && p + 1 < end && p[1] == '*') {
				depth++;
				p++;
			}
		}
		return p;
	}
	return p + 1; /* a plain slash */
}

const char *povscan_directive(const char *p, const char *end)
{
	assert(p <= end);
	while (p < end && *p != '#') {
		if (*p == '"' || *p == '/')
			p = skip_comment_or_string(p, end);
		else
			p++;
	}
	return p;
}
