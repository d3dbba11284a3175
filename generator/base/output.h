/*
 * output: frames and include files into the output folder, never half-written.
 *
 * Every file goes to a fresh temporary name inside the folder and is renamed
 * into place, so a reader (or a killed run) sees the old file or the whole new
 * one. output_catch_signals() makes SIGINT, SIGTERM and SIGHUP remove the
 * temporary file being written and then end the process by that signal.
 * Failures return false with errno set; the caller words the message.
 */
#ifndef CHOREO_OUTPUT_H
#define CHOREO_OUTPUT_H

#include <stdbool.h>
#include <stddef.h>

enum { OUTPUT_PATH_MAX = 4096 };

/* Digits of a frame number: at least 4, as many as the last frame needs. */
int frame_digits(long last_frame);
/* "BASE_0037.pov" into out (size n). */
void frame_file_name(char *out, size_t n, const char *base, long frame, int digits);
/* "BASE_0037_s3.pov": sample 3 of frame 37 under motion blur (choreo(1) "MOTION BLUR"),
 * the sample's number unpadded. */
void sample_file_name(char *out, size_t n, const char *base, long frame, int digits,
		      int sample);

/* Creates the folder and its missing parents. */
bool output_make_folder(const char *folder);
/* Writes folder/name atomically (temp file + rename), mode 0644 less the
 * umask. */
bool output_write(const char *folder, const char *name, const char *data, size_t length);
/* The same with the given permission bits (less the umask). */
bool output_write_as(const char *folder, const char *name, const char *data,
		     size_t length, unsigned mode);

/*
 * output_write in two steps, for a caller that renames a file into place
 * later (choreo's writing processes rename theirs in the order of the
 * frames): output_stage writes the file whole under its temporary name,
 * which the signal handler removes from then on, and output_commit renames
 * it into place or output_discard removes it. One file at a time is staged.
 */
typedef struct {
	char temp[OUTPUT_PATH_MAX], path[OUTPUT_PATH_MAX];
} output_staged;

bool output_stage(output_staged *s, const char *folder, const char *name,
		  const char *data, size_t length);
bool output_commit(output_staged *s);
void output_discard(output_staged *s);

void output_catch_signals(void);
/* A function the signal handler calls, with the signal, after removing its
 * temporary files and before ending the process (choreo's first writing
 * process passes the signal on to the others and waits for them). It must
 * be async-signal-safe. NULL for none. */
void output_on_signal(void (*also)(int sig));

/*
 * A batch: files written all or none (choreo import's four). Each
 * output_batch_add() writes a file whole under a temporary name in its
 * folder; output_batch_commit() then renames every one into place, after
 * checking that no target is a folder. On a failure to write (a full disk, a
 * folder that refuses) and on a signal the temporary files are removed and no
 * file of the batch is in place; `failed` is the index of the file that
 * failed, errno the system's reason. Only a rename that fails after others
 * succeeded (the targets checked, in folders just written to: rare) leaves
 * the files before it in place.
 */
enum { OUTPUT_BATCH_MAX = 4 };
typedef struct {
	int count, failed;
	output_staged file[OUTPUT_BATCH_MAX];
} output_batch;

void output_batch_start(output_batch *b);
bool output_batch_add(output_batch *b, const char *folder, const char *name,
		      const char *data, size_t length);
bool output_batch_commit(output_batch *b);
/* Removes the temporary files of a batch not committed. */
void output_batch_discard(output_batch *b);

#endif
