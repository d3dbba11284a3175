#!/bin/sh
# Writes a synthetic choreography for benchmarks into DIR:
#   synth.sh DIR CHARACTERS BONES FRAMES ENTRIES [FOLLOW] [LAYERS]
# CHARACTERS characters of one figure of BONES bones (a tree of chains of 6),
# each with a script of ENTRIES entries that spans FRAMES frames. With FOLLOW
# (roles, comma-separated: say b6,b12, the ends of the first two chains) each
# path follows those contacts from its start instead of keying `at` at the
# end; the heading is keyed at both ends either way. With LAYERS = 2 (BONES
# at least 25) each character also plays two layers (choreo(5) "A layer") over chains
# the path does not follow: a replace over b13's chain with a script of
# ENTRIES entries like its own and a weight keyed from 0 to 1 over the
# frames, and an add over b19's chain at weight 0.5, sway repeated in 24
# frames a play over all the frames.
set -e
dir=$1 characters=$2 bones=$3 frames=$4 entries=$5 follow=${6:-} layers=${7:-0}
mkdir -p "$dir/library/classes" "$dir/library/figures" "$dir/library/actions"
awk -v dir="$dir" -v chars="$characters" -v bones="$bones" -v frames="$frames" \
    -v entries="$entries" -v follow="$follow" -v layers="$layers" '
function parent(i) { return i % 6 == 1 || i == 1 ? 0 : i - 1 }
function indent(n,  s) { s = ""; while (n-- > 0) s = s "  "; return s }
BEGIN {
	# class: b0 is the root; chains of 6 bones hang from it
	cls = dir "/library/classes/synth.yaml"
	print "class: synth\nbones:\n  b0:" > cls
	for (i = 1; i < bones; i++) {
		depth = (i - 1) % 6 + 2
		printf "%sb%d:\n", indent(depth), i > cls
	}
	fig = dir "/library/figures/synth.yaml"
	print "figure: synth\nclass: synth\npatriarch:\n  name: b0\n  position: [0, 1, 0]\n  extent: [0, 0.3, 0]\n  children:" > fig
	for (i = 1; i < bones; i++) {
		depth = (i - 1) % 6
		pad = indent(2 * depth + 2)
		printf "%s- name: b%d\n%s  extent: [0.05, -0.12, 0.01]\n%s  radius: 0.03\n%s  color: [0.7, 0.4, 0.3]\n", pad, i, pad, pad, pad > fig
		if (depth < 5 && i + 1 < bones) printf "%s  children:\n", pad > fig
	}
	act = dir "/library/actions/sway.yaml"
	print "action: sway\nclass: synth\nreference: 0.3\nbones:" > act
	for (i = 0; i < bones; i++) {
		printf "  b%d:\n    - {tilt: %d, frames: 6, ease: 0.5}\n    - {tilt: %d, swivel: 10, frames: 6}\n    - {hold: 3}\n    - {tilt: 0, swivel: 0, translate: [0, 0.01, 0], frames: 9, ease: 1}\n", i, (i % 7) * 5 - 15, 15 - (i % 5) * 6 > act
	}
	ch = dir "/synth.yaml"
	printf "choreography: synth\nlibrary: [library]\nframes: %d\ncamera:\n  keys:\n    - {frame: 0, location: [0, 2, -12], look_at: [0, 1, 0], focal_length: 35}\n    - {frame: %d, location: [4, 2, -12], focal_length: 50, ease: 1}\nlights:\n  - {name: key, location: [-5, 8, -5]}\ncharacters:\n", frames, frames - 1 > ch
	per = int(frames / entries); if (per < 1) per = 1
	for (c = 0; c < chars; c++) {
		printf "  - name: c%d\n    figure: synth\n    path:\n", c > ch
		if (follow != "") {
			gsub(/,/, ", ", follow)
			printf "      follow: [%s]\n      keys:\n        - {frame: 0, at: [%d, 0, 0], heading: 0}\n        - {frame: %d, heading: 90}\n", follow, c - chars / 2, frames - 1 > ch
		} else
			printf "      keys:\n        - {frame: 0, at: [%d, 0, 0], heading: 0}\n        - {frame: %d, at: [%d, 0, 5], heading: 90}\n", c - chars / 2, frames - 1, c - chars / 2 > ch
		printf "    scripts:\n      synth: [" > ch
		for (e = 0; e < entries; e++) printf "%s[sway, %d, %d]", e ? ", " : "", per - (e % 3 == 0 && per > 1), (e % 3 == 0 && per > 1) > ch
		print "]" > ch
		if (layers == 2) {
			printf "    layers:\n      - roles: [b13]\n        keys: [{frame: 0, weight: 0}, {frame: %d, weight: 1}]\n        script: [", frames - 1 > ch
			for (e = 0; e < entries; e++) printf "%s[sway, %d]", e ? ", " : "", per > ch
			printf "]\n      - {roles: [b19], mode: add, weight: 0.5, script: [{action: sway, frames: 24, repeat: %d}]}\n", int(frames / 24) + 1 > ch
		}
	}
}'
