#!/bin/sh
# choreo diff end to end (choreo(1) "CHOREO DIFF"): two runs of the demo, the second with
# one library action changed in a temporary copy of the library, and diff must
# report exactly the bones of the roles that the change moves, in exactly the
# frames where the action plays, and nothing else.
#
#   tests/diff.sh CHOREO
#
# The change: the action `wave` gets a first entry `{roll: 7}` for its role
# r_forearm, a jump at action time 0 that no later entry undoes (none gives
# roll), so the forearm is rolled 7 degrees about its own long axis for the
# whole action and nowhere else. A roll alone leaves the forearm's pivot and
# end in place: only its side axes tell. Moved: the bone playing r_forearm
# and the one playing its child r_hand (biped.yaml; l_forearm and l_hand for
# a mirrored wave), in every figure that plays wave, at every frame of each
# wave entry (but the first of a blended one); when wave is a script's last
# entry, also after it, where the figure keeps its last pose (choreo(5) "A script"). The
# frames come from `choreo --info`, not from this script. This runs on the
# demo without its wave layer (below), whose wave the info does not list.
#
# Then the layer itself (choreo(5) "A layer"): the demo against the demo without the
# tall man's wave layer (the lines between its `wave layer: begins` and
# `ends` comments left out) moves exactly the bones of the arm chain the
# layer's roles name (r_upperarm and below: r_upperarm, r_forearm, r_hand),
# in exactly the frames where the layer's weight is above 0: strictly
# between its first and its last key, both of weight 0 (read from the demo).
#
# Then pins and props: a pin's target moved 1 cm in choreos/handover.yaml
# moves exactly the pinned arms and the cup they hand over.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/diff.sh CHOREO}
make_tmp diff

mkdir -p "$tmp/plain" || exit 2
awk '/# wave layer: begins/, /# wave layer: ends/ { next } { print }' \
	"$root/choreos/walk.yaml" >"$tmp/plain/walk.yaml"
cmp -s "$root/choreos/walk.yaml" "$tmp/plain/walk.yaml" &&
	{ echo "diff: the demo has no wave layer to leave out" >&2; exit 2; }
cp -R "$root/choreos/library" "$tmp/plain/library" || exit 2
demo=$tmp/plain/walk.yaml
cp -R "$root/choreos/library" "$tmp/library" || exit 2
awk '{ print } /^  r_forearm:/ { print "    - {roll: 7}" }' \
	"$root/choreos/library/actions/wave.yaml" >"$tmp/library/actions/wave.yaml"
grep -q '^    - {roll: 7}$' "$tmp/library/actions/wave.yaml" ||
	{ echo "diff: the change did not apply to wave.yaml" >&2; exit 2; }

"$choreo" -q -o "$tmp/a" "$demo" || exit 2
"$choreo" -q -L "$tmp/library" -o "$tmp/b" "$demo" || exit 2
"$choreo" --info "$demo" >"$tmp/info" || exit 2

# CHARACTER FIGURE FIRST END SIDE for each entry of wave, from the JSON
# summary (one figure a line); END is the choreography's last frame + 1 for a
# last entry. A mirrored wave moves the left forearm and hand (SIDE l); a
# blended one shows nothing at its first frame, where the blend's weight is 0.
awk '
/"frames": [0-9]+,$/ && !total { total = $2 + 0 }
/"name": "/ { split($0, q, "\""); name = q[4] }
/"figure": "/ {
	split($0, q, "\""); figure = q[4]
	n = split($0, entries, "\\{\"action\": \"")
	for (i = 2; i <= n; i++) {
		split(entries[i], w, "\"")
		line = entries[i]
		mirror = index(line, "\"mirror\": true") > 0
		blend = match(line, /"blend": [0-9.]+/) > 0
		sub(/, "(phase|blend)".*/, "", line)
		gsub(/[^0-9]+/, " ", line)
		split(line, v, " ")
		frames = v[1]; hold = v[2]; repeat = v[3]; start = v[4]
		end = start + repeat * (frames + hold)
		if (i == n) end = total
		if (w[1] == "wave") print name, figure, start + blend, end, mirror ? "l" : "r"
	}
}' "$tmp/info" >"$tmp/plays"
[ -s "$tmp/plays" ] || fail "no figure of the demo plays wave"

"$choreo" --poses -f 0 "$demo" >"$tmp/poses" || exit 2
while read -r character figure first end side; do
	for role in "${side}_forearm" "${side}_hand"; do
		grep -q " $character/$figure/$role " "$tmp/poses" ||
			fail "the demo's $character/$figure has no bone $role"
		f=$first
		while [ "$f" -lt "$end" ]; do
			printf 'walk_%04d.pov %s/%s/%s\n' "$f" "$character" "$figure" "$role"
			f=$((f + 1))
		done
	done
done <"$tmp/plays" | sort >"$tmp/expected"

"$choreo" diff "$tmp/a" "$tmp/b" >"$tmp/out" 2>"$tmp/err"
status=$?
[ $status -eq 1 ] || fail "diff of the changed runs: status $status, not 1"
[ -s "$tmp/err" ] && fail "diff wrote to standard error: $(cat "$tmp/err")"
tail -n 1 "$tmp/out" | grep -q '^summary: 96 frames compared, ' ||
	fail "the last line is not the summary: $(tail -n 1 "$tmp/out")"
sed '$d' "$tmp/out" >"$tmp/lines"
grep -v ' moved [0-9.e+-]*$' "$tmp/lines" >"$tmp/other" &&
	fail "lines other than moves: $(head -3 "$tmp/other")"
awk '{ print $1, $2 }' "$tmp/lines" | sort >"$tmp/reported"
if ! cmp -s "$tmp/expected" "$tmp/reported"; then
	fail "reported moves differ from the expected (< expected, > reported):"
	diff "$tmp/expected" "$tmp/reported" | head -20 >&2
fi
moves=$(wc -l <"$tmp/expected")
grep -q "^summary: 96 frames compared, [0-9]* differ, $moves moved past 1e-06," "$tmp/out" ||
	fail "the summary does not count $moves moves: $(tail -n 1 "$tmp/out")"

# A tolerance above the largest move: nothing, status 0.
"$choreo" diff --tolerance 1 "$tmp/a" "$tmp/b" >"$tmp/out" ||
	fail "diff --tolerance 1: status $?, not 0"
[ "$(wc -l <"$tmp/out")" -eq 1 ] || fail "diff --tolerance 1 printed more than the summary"

# The same run twice: nothing moved, status 0.
"$choreo" -q -o "$tmp/a2" "$demo" || exit 2
"$choreo" diff "$tmp/a" "$tmp/a2" >"$tmp/out" || fail "diff of the same run: status $?, not 0"
[ "$(cat "$tmp/out")" = "summary: 96 frames compared, 0 differ, 0 moved past 1e-06, largest 0, 0 only in one, 0 frames only in one" ] ||
	fail "diff of the same run: $(cat "$tmp/out")"

# Frames in one folder only; two single files.
rm "$tmp/a2/walk_0005.pov"
"$choreo" diff "$tmp/a2" "$tmp/a" >"$tmp/out"
[ $? -eq 1 ] && grep -qx 'walk_0005.pov only in B' "$tmp/out" ||
	fail "a frame only in B: $(head -3 "$tmp/out")"
read -r character figure first end side <"$tmp/plays"
frame=$(printf 'walk_%04d.pov' "$first")
"$choreo" diff "$tmp/a/$frame" "$tmp/b/$frame" >"$tmp/out"
[ $? -eq 1 ] && grep -q "^$frame $character/$figure/${side}_forearm moved " "$tmp/out" ||
	fail "two files: $(head -3 "$tmp/out")"

# Usage errors and unreadable input: status 2, and where.
expect_2() {
	"$choreo" diff "$@" >/dev/null 2>"$tmp/err"
	[ $? -eq 2 ] || fail "choreo diff $*: status not 2"
}
expect_2 "$tmp/a"
expect_2 --tolerance -1 "$tmp/a" "$tmp/b"
expect_2 "$tmp/a" "$tmp/b/walk_0001.pov"
expect_2 "$tmp/a/walk_0001.pov" "$tmp/nothing.pov"
grep -q "cannot read '$tmp/nothing.pov'" "$tmp/err" || fail "unreadable: $(cat "$tmp/err")"
sed '0,/ matrix </s// matrix <x /' "$tmp/a/walk_0001.pov" >"$tmp/bad.pov"
line=$(grep -n ' matrix <x' "$tmp/bad.pov" | cut -d: -f1)
column=$(($(sed -n "${line}p" "$tmp/bad.pov" | sed 's/ matrix <x.*//' | wc -c) + 9))
expect_2 "$tmp/a/walk_0001.pov" "$tmp/bad.pov"
grep -qx "$tmp/bad.pov:$line:$column: error: expected a number, found 'x'" "$tmp/err" ||
	fail "malformed: $(cat "$tmp/err")"

# Pins and props (choreo(5) "A pin", "A prop"): in choreos/handover.yaml, Bobby's pinned
# hand reaches 1 cm higher from frame 16. What moves is his left arm (upper arm,
# forearm, hand), the short man's right arm (pinned to Bobby's hand) and the
# cup (riding one hand, then the other), nothing else, and nothing at frame 0
# (the pin's weight is 0 there).
sed 's/target: \[0, 1.05, -0.15\], weight: 1/target: [0, 1.06, -0.15], weight: 1/' \
	"$root/choreos/handover.yaml" >"$tmp/handover.yaml"
grep -q 'target: \[0, 1.06, -0.15\]' "$tmp/handover.yaml" ||
	{ echo "diff: the change did not apply to handover.yaml" >&2; exit 2; }
cp -R "$root/choreos/library" "$tmp/library_h" && sed -i 's/^library: \[library\]/library: [library_h]/' "$tmp/handover.yaml"
"$choreo" -q -o "$tmp/ha" "$root/choreos/handover.yaml" || exit 2
"$choreo" -q -o "$tmp/hb" "$tmp/handover.yaml" || exit 2
"$choreo" diff "$tmp/ha" "$tmp/hb" >"$tmp/hout"
[ $? -eq 1 ] || fail "handover: diff status not 1"
moved=$(awk '$3 == "moved" { print $2 }' "$tmp/hout" | sort -u | tr '\n' ' ')
[ "$moved" = "bobby/bobby/l_forearm bobby/bobby/l_hand bobby/bobby/l_upperarm prop/cup short/short_man/r_forearm short/short_man/r_hand short/short_man/r_upperarm " ] ||
	fail "handover: moved $moved"
grep -q '^handover_0000.pov ' "$tmp/hout" && fail "handover: frame 0 moved"
grep -q '^handover_0016.pov bobby/bobby/l_forearm moved 0.01$' "$tmp/hout" ||
	fail "handover: the forearm's end did not move 1 cm at frame 16: $(grep 0016 "$tmp/hout" | head -3)"
# choreo's own --inline frames read as the frames they are.
"$choreo" -q --inline -f 0-9 -o "$tmp/inline" "$demo" || exit 2
"$choreo" diff "$tmp/a/walk_0003.pov" "$tmp/inline/walk_0003.pov" >"$tmp/out" ||
	fail "an --inline frame against its plain one: status $?, not 0: $(head -3 "$tmp/out")"
# A check rendering's stick frame is named as one.
"$choreo" --stdout --stick -f 3 "$demo" >"$tmp/stick.pov" || exit 2
expect_2 "$tmp/a/walk_0003.pov" "$tmp/stick.pov"
grep -q "^$tmp/stick.pov:[0-9]*:1: error: a check rendering's stick figure (--stick): " "$tmp/err" ||
	fail "a stick frame: $(cat "$tmp/err")"
# An empty .pov is no frame.
: >"$tmp/empty.pov"
expect_2 "$tmp/empty.pov" "$tmp/empty.pov"
grep -qx "$tmp/empty.pov:1:1: error: no camera line: not a frame choreo wrote (the file is empty)" "$tmp/err" ||
	fail "an empty frame: $(cat "$tmp/err")"
# Tolerances: decimal only; one that underflows a double is 0.
expect_2 --tolerance 0x10 "$tmp/a/walk_0001.pov" "$tmp/a/walk_0001.pov"
expect_2 --tolerance inf "$tmp/a/walk_0001.pov" "$tmp/a/walk_0001.pov"
"$choreo" diff --tolerance 1e-400 "$tmp/a/walk_0001.pov" "$tmp/a/walk_0001.pov" >"$tmp/out" ||
	fail "--tolerance 1e-400: status $?, not 0"
grep -q " moved past 0, " "$tmp/out" || fail "--tolerance 1e-400 is not 0: $(cat "$tmp/out")"

# The wave layer: the demo with it against the demo without it.
"$choreo" -q -o "$tmp/layered" "$root/choreos/walk.yaml" || exit 2
key_frames=$(awk '/# wave layer: begins/, /# wave layer: ends/' "$root/choreos/walk.yaml" |
	sed -n 's/.*{frame: \([0-9]*\), weight: \([0-9.]*\).*/\1 \2/p')
first=$(echo "$key_frames" | head -n 1) last=$(echo "$key_frames" | tail -n 1)
[ "${first#* }" = 0 ] && [ "${last#* }" = 0 ] ||
	fail "the wave layer's first and last keys are not of weight 0: $key_frames"
for role in r_upperarm r_forearm r_hand; do
	grep -q " tall/tall_man/$role " "$tmp/poses" || fail "the demo has no tall/tall_man/$role"
	f=$((${first% *} + 1))
	while [ "$f" -lt "${last% *}" ]; do
		printf 'walk_%04d.pov tall/tall_man/%s\n' "$f" "$role"
		f=$((f + 1))
	done
done | sort >"$tmp/expected_layer"
"$choreo" diff "$tmp/a" "$tmp/layered" >"$tmp/out" 2>"$tmp/err"
status=$?
[ $status -eq 1 ] || fail "diff with and without the wave layer: status $status, not 1"
sed '$d' "$tmp/out" | awk '{ print $1, $2 }' | sort >"$tmp/reported_layer"
if ! cmp -s "$tmp/expected_layer" "$tmp/reported_layer"; then
	fail "the wave layer's moves differ from the expected (< expected, > reported):"
	diff "$tmp/expected_layer" "$tmp/reported_layer" | head -20 >&2
fi
layer_moves=$(wc -l <"$tmp/expected_layer")

if [ $failed -eq 0 ]; then
	pass
	echo "diff: $moves moves of the forearm and hand found where wave plays, $layer_moves of the arm where the wave layer weighs"
fi
summary
