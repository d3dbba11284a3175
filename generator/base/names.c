#include "names.h"

#include <stddef.h>

static bool name_char(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	       (c >= '0' && c <= '9') || c == '_';
}

bool is_name(const char *s)
{
	if (!((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') ||
	      s[0] == '_'))
		return false;
	size_t i = 1;
	for (; s[i]; i++)
		if (i >= MAX_NAME_LENGTH || !(name_char(s[i]) || s[i] == '-'))
			return false;
	return true;
}

bool is_ident(const char *s)
{
	if (!(s[0] >= 'A' && s[0] <= 'Z'))
		return false;
	for (size_t i = 1; s[i]; i++)
		if (i > 39 || !name_char(s[i]))
			return false;
	return true;
}

bool is_file_name(const char *s)
{
	if (!*s)
		return false;
	for (; *s; s++)
		if (!name_char(*s) && *s != '-' && *s != '.')
			return false;
	return true;
}
