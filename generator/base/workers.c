#define _GNU_SOURCE /* sched_getaffinity */
#include "workers.h"

#include "cli.h"
#include "output.h"

#include <assert.h>
#include <errno.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

/* What goes round the ring after an item: the run's status (0: it goes on)
 * and the item whose failure stopped it. */
typedef struct {
	int status;
	long origin;
} turn;

static int count = 1, self;		/* workers; this process's number */
static long items;			/* of the run */
static int ring_in = -1, ring_out = -1; /* from the worker before, to the next */
static pid_t others[WORKERS_MAX];	/* the caller's: the forked workers */

int workers_default(long item_count)
{
	cpu_set_t set;
	int cpus = sched_getaffinity(0, sizeof(set), &set) == 0 ? CPU_COUNT(&set) : 1;
	long by_items = item_count / 16 > 0 ? item_count / 16 : 1;
	int n = cpus < 8 ? cpus : 8;
	return by_items < n ? (int)by_items : n;
}

/* The caller's signal, passed on to the forked workers and waited for (a
 * stopped one continued, so that it can act on it). */
static void stop_others(int sig)
{
	for (int k = 1; k < count; k++)
		if (others[k] > 0) {
			kill(others[k], sig);
			kill(others[k], SIGCONT);
		}
	for (int k = 1; k < count; k++)
		if (others[k] > 0)
			while (waitpid(others[k], NULL, 0) < 0 && errno == EINTR)
				;
}

/* Sends a turn without SIGPIPE when the next worker is gone. */
static void send_turn(turn t)
{
	while (send(ring_out, &t, sizeof(t), MSG_NOSIGNAL) < 0 && errno == EINTR)
		;
}

/* The ends of the ring this worker keeps: it reads pairs[self][0] and
 * writes pairs[self + 1][1]; every other end is closed. */
static void keep_ends(int pairs[][2])
{
	for (int k = 0; k < count; k++) {
		int reader = k, writer = (k + count - 1) % count;
		if (reader == self)
			ring_in = pairs[k][0];
		else
			close(pairs[k][0]);
		if (writer == self)
			ring_out = pairs[k][1];
		else
			close(pairs[k][1]);
	}
}

/* A forked worker: stopped when the caller dies, its own signals. */
static void become_worker(int k, pid_t caller)
{
	self = k;
	output_on_signal(NULL);
#ifdef __linux__
	prctl(PR_SET_PDEATHSIG, SIGTERM);
#endif
	if (getppid() != caller)
		raise(SIGTERM);
}

/* Ends the forked workers after a failure to start them all. */
static void undo_start(int forked, int pairs[][2])
{
	for (int k = 0; k < count; k++) {
		close(pairs[k][0]);
		close(pairs[k][1]);
	}
	for (int k = 1; k < forked; k++) {
		kill(others[k], SIGKILL);
		waitpid(others[k], NULL, 0);
	}
}

bool workers_start(int n, long item_count)
{
	assert(n >= 1 && n <= WORKERS_MAX && n <= item_count);
	count = n, self = 0, items = item_count;
	if (n == 1)
		return true;
	int pairs[WORKERS_MAX][2];
	for (int k = 0; k < n; k++)
		if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pairs[k]) != 0) {
			int saved = errno;
			count = k;
			undo_start(0, pairs);
			count = 1;
			errno = saved;
			return false;
		}
	pid_t caller = getpid();
	fflush(NULL);
	for (int k = 1; k < n; k++) {
		pid_t pid = fork();
		if (pid == 0) {
			become_worker(k, caller);
			keep_ends(pairs);
			return true;
		}
		if (pid < 0) {
			int saved = errno;
			undo_start(k, pairs);
			count = 1;
			errno = saved;
			return false;
		}
		others[k] = pid;
	}
	keep_ends(pairs);
	output_on_signal(stop_others);
	return true;
}

bool workers_forked(void)
{
	return self != 0;
}

bool workers_mine(long index)
{
	return index % count == self;
}

/* Hands the turn after item `index` on, when there is a next item. */
static void pass(long index, turn t)
{
	long next = index + 1;
	if (next < items && (t.status == 0 || next - t.origin < count))
		send_turn(t);
}

int workers_turn(long index)
{
	assert(workers_mine(index));
	if (count == 1 || index == 0)
		return 0;
	turn t;
	ssize_t got;
	while ((got = recv(ring_in, &t, sizeof(t), MSG_WAITALL)) < 0 && errno == EINTR)
		;
	if (got != (ssize_t)sizeof(t)) /* the worker before is gone: its end said */
		t = (turn){.status = EXIT_OUTPUT, .origin = index - 1};
	if (t.status != 0)
		pass(index, t);
	return t.status;
}

void workers_done(long index, int status)
{
	if (count > 1)
		pass(index, (turn){.status = status, .origin = index});
}

/* The status of forked worker k, once it ended. */
static int ended(int k)
{
	int st;
	while (waitpid(others[k], &st, 0) < 0)
		if (errno != EINTR)
			return EXIT_OUTPUT;
	others[k] = 0;
	if (WIFEXITED(st))
		return WEXITSTATUS(st);
	cli_error("choreo", "a writing process ended by signal %d (%s)", WTERMSIG(st),
		  strsignal(WTERMSIG(st)));
	return EXIT_OUTPUT;
}

int workers_end(int status)
{
	if (count == 1)
		return status;
	close(ring_in);
	close(ring_out);
	if (self != 0)
		return status;
	int first = status;
	for (int k = 1; k < count; k++) {
		int st = ended(k);
		if (first == 0)
			first = st;
	}
	output_on_signal(NULL);
	count = 1;
	return first;
}
