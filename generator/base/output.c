#include "output.h"

#include <assert.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int frame_digits(long last_frame)
{
	int digits = 1;
	for (long n = last_frame; n >= 10; n /= 10)
		digits++;
	return digits < 4 ? 4 : digits;
}

void frame_file_name(char *out, size_t n, const char *base, long frame, int digits)
{
	assert(out && n > 0 && base && frame >= 0);
	assert(digits >= 4 && digits <= 19); /* frame_digits() of a long */
	snprintf(out, n, "%s_%0*ld.pov", base, digits, frame);
}

void sample_file_name(char *out, size_t n, const char *base, long frame, int digits,
		      int sample)
{
	snprintf(out, n, "%s_%0*ld_s%d.pov", base, digits, frame, sample);
}

bool output_make_folder(const char *folder)
{
	char path[OUTPUT_PATH_MAX];
	size_t n = strlen(folder);
	if (n == 0 || n >= sizeof(path)) {
		errno = n == 0 ? ENOENT : ENAMETOOLONG;
		return false;
	}
	memcpy(path, folder, n + 1);
	for (size_t i = 1; i <= n; i++) {
		if (path[i] != '/' && path[i] != '\0')
			continue;
		char kept = path[i];
		path[i] = '\0';
		if (mkdir(path, 0777) != 0 && errno != EEXIST)
			return false;
		path[i] = kept;
	}
	struct stat st;
	if (stat(folder, &st) != 0)
		return false;
	if (!S_ISDIR(st.st_mode)) {
		errno = ENOTDIR;
		return false;
	}
	return true;
}

/*
 * The temporary file being written and the batch being staged, for the
 * signal handler to remove. A single file blocks no signal: `pending` changes
 * only while `have_pending` is 0 (the handler does not read it then), and it
 * is 1 from before the file is created until after it is renamed or removed.
 * A signal in the moments around those calls unlinks a name that does not
 * exist (yet, or any more): harmless. The fences keep the compiler from
 * moving the name's bytes across the flag. A batch is staged and committed
 * with the signals blocked (guard), so that it is all or none.
 */
static char pending[OUTPUT_PATH_MAX];
static volatile sig_atomic_t have_pending;
static output_batch *volatile pending_batch;
static void (*volatile on_signal_also)(int sig);

static void on_signal(int sig)
{
	if (have_pending)
		unlink(pending);
	output_batch *b = pending_batch;
	for (int i = 0; b && i < b->count; i++)
		unlink(b->file[i].temp);
	void (*also)(int) = on_signal_also;
	if (also)
		also(sig);
	signal(sig, SIG_DFL);
	raise(sig);
}

void output_catch_signals(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	int signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
	for (size_t i = 0; i < sizeof(signals) / sizeof(*signals); i++)
		sigaddset(&sa.sa_mask, signals[i]);
	for (size_t i = 0; i < sizeof(signals) / sizeof(*signals); i++) {
		struct sigaction current;
		/* a signal the caller ignores (nohup, a background job) stays so */
		if (sigaction(signals[i], NULL, &current) == 0 &&
		    current.sa_handler == SIG_IGN)
			continue;
		sigaction(signals[i], &sa, NULL);
	}
}

void output_on_signal(void (*also)(int sig))
{
	on_signal_also = also;
}

/* Blocks the handled signals while a batch changes. */
static void guard(bool on, sigset_t *saved)
{
	if (on) {
		sigset_t all;
		sigemptyset(&all);
		sigaddset(&all, SIGINT);
		sigaddset(&all, SIGTERM);
		sigaddset(&all, SIGHUP);
		sigaddset(&all, SIGPIPE);
		sigprocmask(SIG_BLOCK, &all, saved);
	} else {
		sigprocmask(SIG_SETMASK, saved, NULL);
	}
}

/* `path` is the file the handler removes from now on. */
static void pend(const char *path)
{
	size_t n = strlen(path) + 1;
	assert(!have_pending && n <= sizeof(pending));
	memcpy(pending, path, n);
	atomic_signal_fence(memory_order_seq_cst);
	have_pending = 1;
	atomic_signal_fence(memory_order_seq_cst);
}

/* The handler removes no single file from now on. */
static void settle(void)
{
	atomic_signal_fence(memory_order_seq_cst);
	have_pending = 0;
	atomic_signal_fence(memory_order_seq_cst);
}

static int open_temp(const char *folder, char *path, size_t n, unsigned mode)
{
	static unsigned long serial;
	for (int attempt = 0; attempt < 100; attempt++) {
		snprintf(path, n, "%s/.choreo-%ld-%lu.tmp", folder, (long)getpid(),
			 serial++);
		pend(path);
		int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
			      (mode_t)mode);
		if (fd >= 0)
			return fd;
		settle(); /* not ours: never removed */
		if (errno != EEXIST)
			return -1;
	}
	return -1;
}

static bool write_all(int fd, const char *data, size_t length)
{
	while (length > 0) {
		ssize_t n = write(fd, data, length);
		if (n < 0) {
			if (errno == EINTR)
				continue;
			return false;
		}
		data += n;
		length -= (size_t)n;
	}
	return true;
}

/* Renames (or, on failure, removes) the temporary file. */
static bool finish_temp(const char *temp, const char *final_path, bool keep)
{
	bool ok = keep && rename(temp, final_path) == 0;
	int saved_errno = errno;
	if (!ok)
		unlink(temp);
	settle();
	errno = saved_errno;
	return ok;
}

/* Writes data whole into a fresh temporary file of the folder, its name in
 * temp (still in `pending`); false, with errno, and nothing left on failure. */
static bool write_temp(const char *folder, char *temp, size_t n, const char *data,
		       size_t length, unsigned mode)
{
	int fd = open_temp(folder, temp, n, mode);
	if (fd < 0)
		return false;
	bool ok = write_all(fd, data, length);
	int saved_errno = errno;
	if (close(fd) != 0 && ok) {
		ok = false;
		saved_errno = errno;
	}
	if (!ok)
		finish_temp(temp, NULL, false);
	errno = saved_errno;
	return ok;
}

/* Writes the file whole under a temporary name, which stays pending. */
static bool stage_as(output_staged *s, const char *folder, const char *name,
		     const char *data, size_t length, unsigned mode)
{
	if ((size_t)snprintf(s->path, sizeof(s->path), "%s/%s", folder, name) >=
	    sizeof(s->path)) {
		errno = ENAMETOOLONG;
		return false;
	}
	return write_temp(folder, s->temp, sizeof(s->temp), data, length, mode);
}

void output_batch_start(output_batch *b)
{
	b->count = 0;
	b->failed = -1;
}

bool output_batch_add(output_batch *b, const char *folder, const char *name,
		      const char *data, size_t length)
{
	assert(b->count < OUTPUT_BATCH_MAX);
	int i = b->count;
	b->failed = i;
	if (!stage_as(&b->file[i], folder, name, data, length, 0644)) {
		int saved_errno = errno;
		output_batch_discard(b);
		errno = saved_errno;
		return false;
	}
	sigset_t saved;
	guard(true, &saved);
	b->count++;
	pending_batch = b;
	settle();
	guard(false, &saved);
	b->failed = -1;
	return true;
}

bool output_batch_commit(output_batch *b)
{
	for (int i = 0; i < b->count; i++) {
		struct stat st;
		if (lstat(b->file[i].path, &st) == 0 && S_ISDIR(st.st_mode)) {
			output_batch_discard(b);
			b->failed = i;
			errno = EISDIR;
			return false;
		}
	}
	sigset_t saved;
	guard(true, &saved);
	bool ok = true;
	int saved_errno = 0;
	for (int i = 0; i < b->count; i++) {
		if (ok && rename(b->file[i].temp, b->file[i].path) != 0) {
			ok = false;
			saved_errno = errno;
			b->failed = i;
		}
		if (!ok)
			unlink(b->file[i].temp);
	}
	pending_batch = NULL;
	b->count = 0;
	guard(false, &saved);
	errno = saved_errno;
	return ok;
}

void output_batch_discard(output_batch *b)
{
	sigset_t saved;
	guard(true, &saved);
	for (int i = 0; i < b->count; i++)
		unlink(b->file[i].temp);
	b->count = 0;
	pending_batch = NULL;
	guard(false, &saved);
}

bool output_write(const char *folder, const char *name, const char *data, size_t length)
{
	return output_write_as(folder, name, data, length, 0644);
}

bool output_write_as(const char *folder, const char *name, const char *data,
		     size_t length, unsigned mode)
{
	output_staged s;
	return stage_as(&s, folder, name, data, length, mode) && output_commit(&s);
}

bool output_stage(output_staged *s, const char *folder, const char *name,
		  const char *data, size_t length)
{
	return stage_as(s, folder, name, data, length, 0644);
}

bool output_commit(output_staged *s)
{
	return finish_temp(s->temp, s->path, true);
}

void output_discard(output_staged *s)
{
	finish_temp(s->temp, NULL, false);
}
