/*
 * The floor of the import row of make bench: a plain read of a BVH file's
 * numbers. The whole file into memory, then every word that starts like a
 * number through strtod, summed so that nothing is optimized away. No
 * structure, no checks, no output but the count and the sum.
 *
 *   bvhread FILE.bvh
 */
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
	if (argc != 2)
		return 2;
	FILE *f = fopen(argv[1], "rb");
	if (!f)
		return 1;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *text = malloc((size_t)n + 1);
	if (!text || fread(text, 1, (size_t)n, f) != (size_t)n)
		return 1;
	fclose(f);
	text[n] = '\0';
	double sum = 0;
	long count = 0;
	for (char *s = text; *s;) {
		char c = *s;
		if ((c >= '0' && c <= '9') || c == '-' || c == '.') {
			char *end;
			double v = strtod(s, &end);
			if (end > s) {
				sum += v;
				count++;
				s = end;
				continue;
			}
		}
		s++;
	}
	printf("%ld %.17g\n", count, sum);
	free(text);
	return 0;
}
