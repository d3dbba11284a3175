#!/bin/sh
# Feet that do not slide (choreo(5) "A path"): no ice skating, and flat feet that stay
# flat.
#
#   tests/slide.sh CHOREO [CHOREOGRAPHY...]   (default choreos/walk.yaml choreos/bench.yaml)
#
# From `CHOREO --poses`, per character and frame f: the contacts are the
# bones named *_heel and *_toe (the demo's follow list), a contact's point is
# its bone's end (the matrix's y row plus its translation). Two measures:
#
#   planted  the lowest contact at f (among those within 2e-6 of the lowest,
#            the scene text's rounding, the one that moves least): its world
#            x, z from frame f to f + 1 must not move by more than 2e-6, the
#            rule a path that follows its contacts keeps;
#   floor    every contact on the floor at f and at f + 1 (within 2e-6 of
#            the lowest contact of its character at each frame: the 1e-6 tie
#            of choreo(5) "A path" and the text's rounding): it must not move along
#            the floor by more than 1e-5, so that a foot that turns on its
#            toe lifts its heel and a flat foot turns as a whole or not at all.
#
# The total and the largest step per character are printed for the first,
# the largest step of any contact on the floor (and which) for the second.
# Each measure of each character is a case; the suite fails when --poses
# prints nothing or no character has two contact bones (nothing would be
# checked).
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/slide.sh CHOREO [CHOREOGRAPHY...]}
shift
[ $# -gt 0 ] || set -- "$root/choreos/walk.yaml" "$root/choreos/bench.yaml"
make_tmp
for choreography in "$@"; do
	if ! "$choreo" --poses "$choreography" >"$tmp/poses" 2>"$tmp/err"; then
		fail "choreo --poses $choreography failed:" "$tmp/err"
		continue
	fi
	if [ ! -s "$tmp/poses" ]; then
		fail "choreo --poses $choreography printed nothing"
		continue
	fi
	awk -v limit=2e-6 -v floor_limit=1e-5 -v touch=2e-6 -v file="${choreography##*/}" '
	{
		n = split($2, part, "/"); bone = part[n]
		if (bone !~ /_(heel|toe)$/) next
		f = $1; ch = part[1]
		x[f, ch, bone] = $6 + $12; y[f, ch, bone] = $7 + $13; z[f, ch, bone] = $8 + $14
		if (!((ch, bone) in seen)) { seen[ch, bone] = 1; count[ch]++; name[ch, count[ch]] = bone }
		if (f > last) last = f
	}
	function lowest(f, ch,    i, low) {
		low = 1e30
		for (i = 1; i <= count[ch]; i++) if (y[f, ch, name[ch, i]] < low) low = y[f, ch, name[ch, i]]
		return low
	}
	END {
		for (ch in count) {
			if (count[ch] < 2) { printf "slide: FAIL %s %s: %d contact bones\n", file, ch, count[ch]; continue }
			total = 0; worst = 0; at = 0; skid = 0; skid_at = 0; skid_bone = "-"
			for (f = 0; f < last; f++) {
				low = lowest(f, ch); next_low = lowest(f + 1, ch)
				best = 1e30
				for (i = 1; i <= count[ch]; i++) {
					b = name[ch, i]
					if (y[f, ch, b] > low + touch) continue
					dx = x[f + 1, ch, b] - x[f, ch, b]; dz = z[f + 1, ch, b] - z[f, ch, b]
					d = sqrt(dx * dx + dz * dz); if (d < best) best = d
					if (y[f + 1, ch, b] > next_low + touch) continue
					if (d > skid) { skid = d; skid_at = f; skid_bone = b }
				}
				total += best
				if (best > worst) { worst = best; at = f }
			}
			verdict = worst > limit ? "FAIL" : "ok"
			printf "slide: %s %s %s: planted %.6f m in all, at most %.2g m a frame (frame %d)\n", verdict, file, ch, total, worst, at
			verdict = skid > floor_limit ? "FAIL" : "ok"
			printf "slide: %s %s %s: on the floor at most %.2g m a frame (%s, frame %d)\n", verdict, file, ch, skid, skid_bone, skid_at
		}
	}' "$tmp/poses" >"$tmp/verdicts"
	cat "$tmp/verdicts"
	ok=$(grep -c '^slide: ok ' "$tmp/verdicts")
	bad=$(grep -c '^slide: FAIL ' "$tmp/verdicts")
	passed=$((passed + ok)) failed=$((failed + bad))
	[ $((ok + bad)) -gt 0 ] ||
		fail "no bone of $choreography is named *_heel or *_toe: nothing was checked"
done
summary
