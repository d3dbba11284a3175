#!/bin/sh
# The planted-contact slide of the demo (SPEC 8.1): no ice skating.
#
#   tests/slide.sh CHOREO [CHOREOGRAPHY]   (default choreos/walk.yaml)
#
# From `CHOREO --poses`, per character and frame f: the contacts are the
# bones named *_heel and *_toe (the demo's follow list), a contact's point is
# its bone's end (the matrix's y row plus its translation), and the planted
# one is the lowest at f (among those within 2e-6 of the lowest, the scene
# text's rounding, the one that moves least). Its world x, z from frame f to
# f + 1 must not move by more than 2e-6, on any frame; the total and the
# largest step per character are printed. A character is a case; the suite
# fails when --poses prints nothing or no character has two contact bones
# (nothing would be checked).
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/slide.sh CHOREO [CHOREOGRAPHY]}
choreography=${2:-choreos/walk.yaml}
make_tmp
if ! "$choreo" --poses "$choreography" >"$tmp/poses" 2>"$tmp/err"; then
	fail "choreo --poses $choreography failed:" "$tmp/err"
	summary
	exit 1
fi
if [ ! -s "$tmp/poses" ]; then
	fail "choreo --poses $choreography printed nothing"
	summary
	exit 1
fi
awk -v limit=2e-6 '
{
	n = split($2, part, "/"); bone = part[n]
	if (bone !~ /_(heel|toe)$/) next
	f = $1; ch = part[1]
	x[f, ch, bone] = $6 + $12; y[f, ch, bone] = $7 + $13; z[f, ch, bone] = $8 + $14
	if (!((ch, bone) in seen)) { seen[ch, bone] = 1; count[ch]++; name[ch, count[ch]] = bone }
	if (f > last) last = f
}
END {
	for (ch in count) {
		if (count[ch] < 2) { printf "slide: FAIL %s: %d contact bones\n", ch, count[ch]; continue }
		total = 0; worst = 0; at = 0
		for (f = 0; f < last; f++) {
			low = 1e30
			for (i = 1; i <= count[ch]; i++) if (y[f, ch, name[ch, i]] < low) low = y[f, ch, name[ch, i]]
			best = 1e30
			for (i = 1; i <= count[ch]; i++) {
				b = name[ch, i]
				if (y[f, ch, b] > low + 2e-6) continue
				dx = x[f + 1, ch, b] - x[f, ch, b]; dz = z[f + 1, ch, b] - z[f, ch, b]
				d = sqrt(dx * dx + dz * dz); if (d < best) best = d
			}
			total += best
			if (best > worst) { worst = best; at = f }
		}
		verdict = worst > limit ? "FAIL" : "ok"
		printf "slide: %s %s: %.6f m in all, at most %.2g m a frame (frame %d)\n", verdict, ch, total, worst, at
	}
}' "$tmp/poses" >"$tmp/verdicts"
cat "$tmp/verdicts"
passed=$(grep -c '^slide: ok ' "$tmp/verdicts")
failed=$(grep -c '^slide: FAIL ' "$tmp/verdicts")
[ $((passed + failed)) -gt 0 ] ||
	fail "no bone of $choreography is named *_heel or *_toe: nothing was checked"
summary
