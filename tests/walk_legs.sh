#!/bin/sh
# tools/walk-legs.py makes a walk for any figure of the biped class: for the
# tall and the short man of the library and for a long-legged bobby (thigh
# 0.55, calf 0.5), it writes walkstart, walk, walkend and sit from the
# figure's own legs; a choreography that plays them (walkstart, two walks,
# walkend, sit) on a path that follows the heels and toes loads (`choreo
# --check`), does not slide (tests/slide.sh: the planted contact, and every
# contact on the floor), goes as far as its legs (a step of 0.62 m scaled by
# them) and sits with its feet on the floor and its hips at the seat's
# height for its size. Its --help answers with the usage, a figure without
# a biped's legs is refused with a message, and the default (bobby) gives
# the library's own legs: the walk's pelvis bob as in
# choreos/library/actions/walk.yaml. Needs PyYAML (python3-yaml).
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/walk_legs.sh CHOREO}
use_choreo
make_tmp
tool="$root/tools/walk-legs.py"

if "$tool" --help | grep -q '^usage: walk-legs.py'; then
	pass
else
	fail "--help prints no usage"
fi

sed -e 's/extent: \[0, -0.44, 0\]/extent: [0, -0.55, 0]/' \
	-e 's/extent: \[0, -0.42, 0\]/extent: [0, -0.5, 0]/' \
	-e 's/^figure: bobby/figure: longlegs/' \
	-e 's/position: \[0, 0.935, 0\]/position: [0, 1.125, 0]/' \
	"$root/choreos/library/figures/bobby.yaml" >"$tmp/longlegs.yaml"
grep -q 'extent: \[0, -0.55, 0\]' "$tmp/longlegs.yaml" || fail "the long-legged figure was not made"

for figure in tall_man short_man longlegs; do
	lib="$tmp/$figure/library"
	mkdir -p "$lib/classes" "$lib/figures" "$lib/actions"
	cp "$root/choreos/library/classes/biped.yaml" "$lib/classes/"
	if [ "$figure" = longlegs ]; then
		cp "$tmp/longlegs.yaml" "$lib/figures/"
	else
		cp "$root/choreos/library/figures/$figure.yaml" "$lib/figures/"
	fi
	ok=1
	for action in walkstart walk walkend sit; do
		if ! "$tool" --figure "$lib/figures/$figure.yaml" --action "$action" \
			>"$lib/actions/$action.yaml" 2>"$tmp/err"; then
			fail "$figure: $action: $(cat "$tmp/err")"
			ok=0
		fi
	done
	[ $ok = 1 ] || continue
	cat >"$tmp/$figure/stroll.yaml" <<-YAML
	choreography: stroll
	library: [library]
	frames: 100
	camera: {location: [2, 1.5, -6], look_at: [2, 0.8, 0]}
	lights: [{location: [-5, 10, -8]}]
	characters:
	  - name: walker
	    figure: $figure
	    path:
	      follow: [l_heel, l_toe, r_heel, r_toe]
	      at: [0, 0, 0]
	      heading: 90
	    scripts:
	      $figure: [walkstart, {action: walk, repeat: 2}, walkend, sit]
	YAML
	if "$choreo" --check "$tmp/$figure/stroll.yaml" 2>"$tmp/err"; then
		pass
	else
		fail "$figure: the walk does not load: $(cat "$tmp/err")"
		continue
	fi
	if "$root/tests/slide.sh" "$choreo" "$tmp/$figure/stroll.yaml" >"$tmp/slide"; then
		pass
	else
		fail "$figure: the walk slides: $(grep FAIL "$tmp/slide" | tr '\n' ' ')"
	fi
	# the walk goes as far as its legs: walkstart and walkend half a step each,
	# two walks of two steps, a step 0.62 m times (thigh + calf) / 0.86
	legs=$(python3 -c 'import sys, yaml
def bones(b):
    yield b
    for c in b.get("children") or []:
        yield from bones(c)
f = yaml.safe_load(open(sys.argv[1]))
print(sum(-b["extent"][1] for b in bones(f["patriarch"]) if b["name"] in ("l_thigh", "l_calf")))' \
		"$lib/figures/$figure.yaml")
	went=$("$choreo" --poses -f 72 "$tmp/$figure/stroll.yaml" | awk '$2 ~ /\/pelvis$/ { print $12 }')
	if awk -v went="$went" -v legs="$legs" 'BEGIN { want = 5 * 0.62 * legs / 0.86; d = went - want
		exit !(d < 1e-3 && d > -1e-3) }'; then
		pass
	else
		fail "$figure: the walk went $went m, not 3.1 m times $legs / 0.86"
	fi
	# seated, the feet are still on the floor, and the hips have come down
	# to 0.525 m at the reference size (the seat's 0.45 and a thigh's radius)
	"$choreo" --poses -f 99 "$tmp/$figure/stroll.yaml" >"$tmp/seated"
	if awk -v legs="$legs" '$2 ~ /_(heel|toe)$/ { y = $7 + $13; if (y > 1e-5 || y < -1e-5) bad = 1; n++ }
		$2 ~ /\/pelvis$/ { hip = $13 }
		END { d = hip - 0.525 * legs / 0.86; exit !(n == 4 && !bad && d < 1e-4 && d > -1e-4) }' "$tmp/seated"; then
		pass
	else
		fail "$figure: seated, a foot is off the floor or the hips are not at the seat:" "$tmp/seated"
	fi
done

# bobby, the default: the library walk's own pelvis bob, entry by entry
"$tool" --action walk | awk '/translate/' >"$tmp/bob.tool"
awk '/^  pelvis:/ { p = 1; next } /^  [a-z_]*:/ { p = 0 } p && /translate/' \
	"$root/choreos/library/actions/walk.yaml" | sed 's/ *#.*//' >"$tmp/bob.library"
if [ -s "$tmp/bob.tool" ] && cmp -s "$tmp/bob.tool" "$tmp/bob.library"; then
	pass
else
	fail "bobby's walk from the tool is not the library's (pelvis)"
fi

# a figure without a biped's legs
cp "$root/choreos/library/figures/arm.yaml" "$tmp/arm.yaml"
if "$tool" --figure "$tmp/arm.yaml" --action walk >/dev/null 2>"$tmp/err"; then
	fail "a figure without legs gave a walk"
elif grep -q "^walk-legs.py: .*no bone plays the role" "$tmp/err"; then
	pass
else
	fail "a figure without legs: $(cat "$tmp/err")"
fi
summary
