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

/* Digits of a frame number: at least 4, as many as the last frame needs. */
int frame_digits(long last_frame);
/* "BASE_0037.pov" into out (size n). */
void frame_file_name(char *out, size_t n, const char *base, long frame,
		     int digits);
/* "BASE_0037_s3.pov": sample 3 of frame 37 under motion blur (SPEC 15), the
 * sample's number unpadded. */
void sample_file_name(char *out, size_t n, const char *base, long frame,
		      int digits, int sample);

/* Creates the folder and its missing parents. */
bool output_make_folder(const char *folder);
/* Writes folder/name atomically (temp file + rename), mode 0644 less the
 * umask. */
bool output_write(const char *folder, const char *name, const char *data,
		  size_t length);
/* The same with the given permission bits (less the umask). */
bool output_write_as(const char *folder, const char *name, const char *data,
		     size_t length, unsigned mode);
void output_catch_signals(void);

#endif
