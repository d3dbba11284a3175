/*
 * workers: a run's items (choreo's files to write) shared among processes
 * that make them at once, and put in place one after the other in the
 * order of the items, as one process would.
 *
 * workers_start() forks the other processes; each process, the caller's
 * included, then makes the items whose index modulo the count of workers is
 * its own (workers_mine). A turn goes round a ring of sockets, item after
 * item: workers_turn() waits until the items before this one are settled
 * and says whether the run goes on (a worker that failed earlier stops it,
 * and only the first failure in the order of the items is said: the others
 * are dropped). workers_done() hands the turn on, with this item's outcome.
 * After its last item every worker calls workers_end(): a forked one then
 * returns to exit as the caller's process would (its exit status the
 * status it gives), the caller's waits for the others and gives the run's
 * status: the first failure's, in the order of the items.
 *
 * While the others run, a signal that ends the caller (SIGINT, SIGTERM,
 * SIGHUP) is passed on to them and waited for (output_on_signal), so that
 * when the caller has gone so have their temporary files. On Linux a
 * forked worker whose caller was killed outright (SIGKILL) gets SIGTERM.
 *
 * With one worker nothing is forked and every call is cheap: items in turn.
 */
#ifndef CHOREO_WORKERS_H
#define CHOREO_WORKERS_H

#include <stdbool.h>

enum { WORKERS_MAX = 64 };

/* How many workers a run of `items` items gets by default: the processors
 * this process may run on, at most 8, and one a 16 items at least. */
int workers_default(long items);

/* Forks count - 1 workers (count 1 to WORKERS_MAX) over `items` items. False,
 * with errno, when a fork or a socket failed: nothing was forked then. */
bool workers_start(int count, long items);
/* Whether item `index` is this process's to make. */
bool workers_mine(long index);
/* Waits for the turn of this process's item `index` (every earlier item
 * settled): 0 when the run goes on, else the run's status after an earlier
 * item failed (this item is then to be dropped). */
int workers_turn(long index);
/* Hands the turn on after item `index`: status 0 when it was put in place,
 * else the run's exit status, after this worker said why. */
void workers_done(long index, int status);
/* In a forked worker: returns `status`, its exit status, and the worker
 * then leaves the way the caller's process came (freeing what it holds),
 * doing and saying nothing more (workers_forked). In the caller's process:
 * waits for the others and returns the run's status: `status` when nonzero,
 * else the first failure of the others (a worker ended by a signal is one
 * too: said, status 3). */
int workers_end(int status);
/* Whether this process is a forked worker. */
bool workers_forked(void);

#endif
