#!/bin/sh
# Writes the bad-input cases that are too big to write by hand. Their output is
# committed; run this from anywhere to write them again after a change here.
cd "$(dirname "$0")" || exit 1

# 257 bones in one figure: the patriarch and 256 children (the limit is 256).
{
	echo '# Broken on purpose: 257 bones, one more than a figure may have.'
	echo 'figure: many_bones'
	echo 'patriarch:'
	echo '  name: b1'
	echo '  children:'
	i=2
	while [ $i -le 257 ]; do echo "    - {name: b$i}"; i=$((i + 1)); done
} >library/figures/many_bones.yaml

# A chain of bones 65 deep (the limit is 64).
awk 'BEGIN {
	print "# Broken on purpose: a chain of bones 65 deep, one more than the limit."
	print "figure: deep_chain"
	print "patriarch:"
	print "  name: c1"
	print "  extent: [0, 0.01, 0]"
	pad = "  "
	for (i = 2; i <= 65; i++) {
		print pad "children:"
		print pad "  - name: c" i
		print pad "    extent: [0, 0.01, 0]"
		pad = pad "    "
	}
}' >library/figures/deep_chain.yaml

# 100,001 entries in one list (the limit is 100,000): 100 a line, the last
# one alone on its line.
awk 'BEGIN {
	print "# the mistake: a list of 100,001 entries, one more than the limit"
	print "choreography: list_too_long"
	print "library: [library]"
	print "camera: {location: [0, 1, -4], look_at: [0, 1, 0]}"
	print "background: ["
	line = "  0"
	for (i = 1; i < 100; i++) line = line ", 0"
	for (i = 0; i < 1000; i++) print line ","
	print "  0]"
}' >list_too_long.yaml

# 100,000 nested flow lists (the limit is 512 levels).
awk 'BEGIN {
	print "# the mistake: 100,000 nested lists, far past the limit of 512 levels"
	s = "["
	for (i = 0; i < 17; i++) s = s s
	printf "choreography: %s\n", substr(s, 1, 100000)
}' >deep_nesting.yaml

# A character name of 10,000 letters (a name has at most 63).
awk 'BEGIN {
	print "# the mistake: a character name of 10,000 letters (a name has at most 63)"
	print "choreography: name_10000_chars"
	print "library: [library]"
	print "camera: {location: [0, 1, -4], look_at: [0, 1, 0]}"
	print "characters:"
	s = "a"
	for (i = 0; i < 14; i++) s = s s
	print "  - name: " substr(s, 1, 10000)
	print "    figure: sticky"
}' >name_10000_chars.yaml

# Amplification through substitution: figure amp0 has two bones whose
# figures (amp0_l, amp0_r) each hang amp1 in their place, and so on down to
# amp14: every level doubles the bones, 98,299 in all, past the 65,536 a
# character may have once substituted. A few small files.
awk 'BEGIN {
	top = 14
	for (k = 0; k <= top; k++) {
		f = "library/figures/amp" k ".yaml"
		printf "# Broken on purpose (with amp0 .. amp%d): a level of a tree that doubles\n", top > f
		printf "# its bones at every level through substitution.\nfigure: amp%d\n", k > f
		printf "patriarch:\n  name: p\n  extent: [0, 0.1, 0]\n" > f
		if (k < top) {
			printf "  children:\n    - {name: amp%d_l, extent: [-0.1, 0, 0]}\n", k > f
			printf "    - {name: amp%d_r, extent: [0.1, 0, 0]}\n", k > f
			for (s = 0; s < 2; s++) {
				side = s ? "r" : "l"
				g = "library/figures/amp" k "_" side ".yaml"
				printf "# Broken on purpose: one half of amp%d, where amp%d hangs.\n", k, k + 1 > g
				printf "figure: amp%d_%s\npatriarch: {name: amp%d, extent: [0, 0.1, 0]}\n", k, side, k + 1 > g
				close(g)
			}
		}
		close(f)
	}
}'

