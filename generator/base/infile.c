#include "infile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "arena.h"

const char *infile_kind(mode_t mode)
{
	if (S_ISDIR(mode))
		return "a folder";
	if (S_ISFIFO(mode))
		return "a FIFO";
	if (S_ISCHR(mode) || S_ISBLK(mode))
		return "a device";
	if (S_ISSOCK(mode))
		return "a socket";
	return "a regular file";
}

static infile_status failed(const char **why)
{
	*why = strerror(errno);
	return INFILE_ERROR;
}

/* Reads fd to its end, at most max + 1 bytes (one more tells it is too big). */
static infile_status read_all(int fd, size_t hint, size_t max, infile *out,
			      const char **why)
{
	size_t cap = (hint < max ? hint : max) + 2, length = 0;
	char *text = xmalloc(cap);
	if (!text)
		return INFILE_NO_MEMORY;
	for (;;) {
		if (length + 1 == cap) {
			if (length > max)
				break;
			size_t grown = cap * 2 > max + 2 ? max + 2 : cap * 2;
			char *bigger = xrealloc(text, grown);
			if (!bigger) {
				free(text);
				return INFILE_NO_MEMORY;
			}
			text = bigger;
			cap = grown;
		}
		ssize_t n = read(fd, text + length, cap - 1 - length);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			free(text);
			return failed(why);
		}
		if (n == 0)
			break;
		length += (size_t)n;
	}
	if (length > max) {
		free(text);
		return INFILE_TOO_LARGE;
	}
	text[length] = '\0';
	out->text = text;
	out->length = length;
	return INFILE_OK;
}

infile_status infile_read(const char *path, size_t max, infile *out, const char **why)
{
	struct stat st;
	if (stat(path, &st) != 0)
		return failed(why);
	if (!S_ISREG(st.st_mode)) {
		*why = infile_kind(st.st_mode);
		return INFILE_NOT_REGULAR;
	}
	if ((unsigned long long)st.st_size > max)
		return INFILE_TOO_LARGE;
	/* it may have changed since: open without waiting and look again */
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
	if (fd < 0)
		return failed(why);
	infile_status status;
	if (fstat(fd, &st) != 0) {
		status = failed(why);
	} else if (!S_ISREG(st.st_mode)) {
		*why = infile_kind(st.st_mode);
		status = INFILE_NOT_REGULAR;
	} else {
		out->mode = st.st_mode & 07777;
		status = read_all(fd, (size_t)st.st_size, max, out, why);
	}
	int saved = errno;
	close(fd);
	errno = saved;
	return status;
}

char *infile_text(const char *path, size_t max, size_t *length, diag_list *d)
{
	diag_pos whole = {path, 0, 0};
	infile in;
	const char *why;
	switch (infile_read(path, max, &in, &why)) {
	case INFILE_OK:
		*length = in.length;
		return in.text;
	case INFILE_NOT_REGULAR:
		diag_error(d, whole, "cannot read: %s, not a regular file", why);
		return NULL;
	case INFILE_TOO_LARGE:
		diag_error(d, whole, "file is larger than %zu MiB", max >> 20);
		return NULL;
	case INFILE_ERROR:
		diag_error(d, whole, "cannot read: %s", why);
		return NULL;
	case INFILE_NO_MEMORY:
		break;
	}
	diag_out_of_memory(d);
	return NULL;
}
