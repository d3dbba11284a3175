/*
 * The I/O floor for the benchmark (tests/bench/bench.sh):
 *
 *   floor [--rename] SRC DST
 *
 * Reads every regular file of SRC (choreo's output of an earlier run: the
 * frames and the include files) into memory, untimed; then, timed, creates
 * the folder DST and writes the very same bytes to fresh files in it, one
 * open/write/close per file, as choreo does. With --rename each file is
 * first written to a temporary name in DST and renamed into place, as choreo
 * does (choreo(1) "DESCRIPTION"); without it the final name is created directly
 * (O_CREAT | O_EXCL: always a fresh file). Prints the seconds the writing
 * took (CLOCK_MONOTONIC) on standard output.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct {
	char *name;
	char *data;
	size_t length;
} file;

static void die(const char *what, const char *where)
{
	fprintf(stderr, "floor: %s '%s': %s\n", what, where, strerror(errno));
	exit(1);
}

static int by_name(const void *a, const void *b)
{
	return strcmp(((const file *)a)->name, ((const file *)b)->name);
}

static void write_all(int fd, const char *data, size_t length, const char *path)
{
	while (length > 0) {
		ssize_t n = write(fd, data, length);
		if (n < 0) {
			if (errno == EINTR)
				continue;
			die("cannot write", path);
		}
		data += n;
		length -= (size_t)n;
	}
}

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec / 1e9;
}

int main(int argc, char **argv)
{
	int rename_mode = argc == 4 && strcmp(argv[1], "--rename") == 0;
	if (argc != 3 + rename_mode) {
		fprintf(stderr, "usage: floor [--rename] SRC DST\n");
		return 2;
	}
	const char *src = argv[1 + rename_mode], *dst = argv[2 + rename_mode];

	DIR *d = opendir(src);
	if (!d)
		die("cannot open", src);
	size_t count = 0, cap = 1024;
	file *files = malloc(cap * sizeof(*files));
	char path[8192];
	struct dirent *e;
	while ((e = readdir(d)) != NULL) {
		if (e->d_name[0] == '.')
			continue;
		snprintf(path, sizeof(path), "%s/%s", src, e->d_name);
		struct stat st;
		if (stat(path, &st) != 0 || !S_ISREG(st.st_mode))
			continue;
		if (count == cap)
			files = realloc(files, (cap *= 2) * sizeof(*files));
		file *f = &files[count++];
		f->name = strdup(e->d_name);
		f->length = (size_t)st.st_size;
		f->data = malloc(f->length + 1);
		int fd = open(path, O_RDONLY);
		if (fd < 0)
			die("cannot open", path);
		size_t got = 0;
		while (got < f->length) {
			ssize_t n = read(fd, f->data + got, f->length - got);
			if (n <= 0)
				die("cannot read", path);
			got += (size_t)n;
		}
		close(fd);
	}
	closedir(d);
	qsort(files, count, sizeof(*files), by_name);

	char temp[8192];
	double start = now();
	if (mkdir(dst, 0777) != 0)
		die("cannot create", dst);
	for (size_t i = 0; i < count; i++) {
		snprintf(path, sizeof(path), "%s/%s", dst, files[i].name);
		const char *target = path;
		if (rename_mode) {
			snprintf(temp, sizeof(temp), "%s/.floor-%ld-%zu.tmp", dst,
				 (long)getpid(), i);
			target = temp;
		}
		int fd = open(target, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
		if (fd < 0)
			die("cannot create", target);
		write_all(fd, files[i].data, files[i].length, target);
		if (close(fd) != 0)
			die("cannot close", target);
		if (rename_mode && rename(temp, path) != 0)
			die("cannot rename", temp);
	}
	double seconds = now() - start;
	printf("%.6f\n", seconds);
	return 0;
}
