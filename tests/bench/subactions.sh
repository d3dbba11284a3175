#!/bin/sh
# A choreography whose one action has COUNT SubActions for each of its bones,
# for make bench's seek row in a long action:
#
#   tests/bench/subactions.sh DIR [COUNT]
#
# Writes DIR/subactions.yaml and DIR/library/: a classless figure of two
# bones and the action `long`, COUNT (default 100,000) SubActions a bone of
# one frame each, every one a new target (the first bone two rotation triples
# and a translation, the second a swivel with an ease pair), so the action
# lasts COUNT frames and its script plays it at natural timing.
set -eu
dir=${1:?usage: subactions.sh DIR [COUNT]}
count=${2:-100000}
mkdir -p "$dir/library/figures" "$dir/library/actions"
cat >"$dir/library/figures/seeker.yaml" <<'YAML'
figure: seeker
patriarch:
  name: s_root
  position: [0, 1, 0]
  extent: [0, 0.3, 0]
  children:
    - {name: s_arm, extent: [0, -0.4, 0]}
YAML
awk -v n="$count" 'BEGIN {
	print "action: long"
	print "class: seeker"
	print "bones:"
	split("s_root s_arm", bone, " ")
	for (b = 1; b <= 2; b++) {
		print "  " bone[b] ":"
		for (i = 1; i <= n; i++) {
			a = (i * 37 + b * 11) % 90 - 45
			if (b == 1)
				printf "    - {rotations: [{tilt: %d}, {roll: %d}], translate: [0, %g, 0], frames: 1}\n", a, -a, (i % 10) / 100
			else
				printf "    - {swivel: %d, frames: 1, ease: [0.5, 1]}\n", a
		}
	}
}' >"$dir/library/actions/long.yaml"
cat >"$dir/subactions.yaml" <<'YAML'
choreography: subactions
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: seeker, figure: seeker, scripts: {seeker: [long]}}
YAML
