#include "staging.h"

#include "../base/output.h"

bool stage_includes(const char *folder, const model *m, const char **failed_name)
{
	for (size_t i = 0; i < m->include_count; i++) {
		const include_file *f = &m->includes[i];
		/* never more readable than the source: choreo(5) "CHOREOGRAPHY FILES" */
		if (!output_write_as(folder, f->name, f->text, f->length,
				     f->mode & 0644)) {
			*failed_name = f->name;
			return false;
		}
	}
	return true;
}
