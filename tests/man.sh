#!/bin/bash
# The manuals: choreo(5) lists exactly the keys choreo accepts, place by
# place; its examples of a figure, an action and a choreography load; its
# sign conventions hold in --poses; groff reads every page in docs/man
# without a warning.
#
#   tests/man.sh CHOREO
#
# The keys come from choreo itself, not from a list kept here. tests/man/ is a
# small choreography and library with a marker comment `#@PLACE` in every kind
# of mapping choreo reads (a bone, a SubAction, a key of the camera ...). For
# each place the marker becomes an unknown key, and choreo's message for it,
# which must point at that very line, lists the keys allowed there: each must
# be documented in the sections of docs/man/choreo.5 that the place maps to
# below. Then, the other way, each key documented in those sections is put at
# the marker of a place that maps to its section: choreo must not call it
# unknown there. A key is documented as the tag of a .TP paragraph written
# `.B KEY:` or `.BR KEY: "..."`, under the nearest .SH or .SS heading.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/man.sh CHOREO}
use_choreo man
manual=$root/docs/man/choreo.5
make_tmp man

# PLACE and the manual's sections that document its keys.
places='class|CLASS FILES
figure|FIGURE FILES
bone|A bone
rotate|rotate
action|ACTION FILES
subaction|A SubAction
rotation|A rotation
choreography|CHOREOGRAPHY FILES
image|image
motion_blur|motion_blur
camera|The camera|Animated values
camera_key|The camera|A key
target|A tracking target
light|A light|Animated values
light_key|A light|A key
character|A character
path|A path|Animated values
path_key|A path|A key
layer_map|A layer
layer_key|A layer|A key
entry|A script entry
pin|A pin|Animated values
pin_key|A pin|A key
prop|A prop|Animated values
prop_key|A prop|A key
attach|An attach entry'

# "SECTION|KEY" for every key the manual documents.
documented=$(awk '
	/^\.S[HS] / { section = substr($0, 5); gsub(/"/, "", section); next }
	/^\.TP/ { tag = 1; next }
	tag && /^\.BR? / {
		key = $2; gsub(/"/, "", key)
		if (key ~ /^[a-z_]+:$/) print section "|" substr(key, 1, length(key) - 1)
	}
	{ tag = 0 }' "$manual")
[ -n "$documented" ] || { echo "man: no keys found in $manual" >&2; exit 2; }
declare -A is_documented
while read -r entry; do is_documented[$entry]=1; done <<<"$documented"

# Where each marker is: "FILE:LINE" by place, FILE relative to tests/man.
rm -rf "$tmp/case" && cp -R "$root/tests/man" "$tmp/case" || exit 2
declare -A marker
while IFS=: read -r file line text; do
	marker[${text##*#@}]=${file#./}:$line
done < <(cd "$tmp/case" && grep -rn '#@[a-z_]*$' .)

# probe PLACE KEY: the fixture with KEY (and a null value) at PLACE's marker,
# in $tmp/case, and $at set to the marker's "FILE:LINE"; then message=$(run)
# and unprobe put the file back. False when tests/man has no such marker.
probe() {
	at=${marker[$1]:-}
	[ -n "$at" ] || return 1
	probed=$tmp/case/${at%:*}
	original=$(<"$probed")
	printf '%s\n' "${original//"#@$1"/"$2: ~"}" >"$probed"
}
unprobe() { printf '%s\n' "$original" >"$probed"; }
run() { (cd "$tmp/case" && "$choreo" --check -L library probe.yaml 2>&1 >/dev/null); }

# The fixture itself is a good choreography.
if ! out=$(run) || [ -n "$out" ]; then
	echo "man: tests/man/probe.yaml does not load: $out" >&2
	exit 1
fi

# The keys allowed at a place, one a line, from choreo's message for an
# unknown key with no close match: "unknown key 'K' in WHAT; the keys here
# are 'a', 'b' and 'c'", the quoted words after WHAT.
allowed_keys() {
	printf '%s\n' "$1" | sed -n "s/.*unknown key 'zz_not_a_key' in [^;:]*[;:]//p" |
		grep -o "'[a-z_]*'" | tr -d "'"
}

while IFS='|' read -r place sections; do
	probe "$place" zz_not_a_key || { fail "no marker #@$place in tests/man"; continue; }
	message=$(run)
	unprobe
	case $message in
	"$at":*"unknown key 'zz_not_a_key'"*) ;;
	"library/$at":*"unknown key 'zz_not_a_key'"*) ;;
	*) fail "#@$place: no unknown-key message at $at: $message"; continue ;;
	esac
	keys=$(allowed_keys "$message")
	case $message in *...) fail "#@$place: choreo cut its list of keys short: $message"; continue ;; esac
	if [ -z "$keys" ]; then
		fail "#@$place: choreo lists no allowed keys: $message"
		continue
	fi
	for key in $keys; do
		found=
		IFS='|' read -ra wanted <<<"$sections"
		for section in "${wanted[@]}"; do
			[ -n "${is_documented[$section|$key]:-}" ] && found=1
		done
		if [ -n "$found" ]; then
			passed=$((passed + 1))
		else
			fail "choreo accepts '$key' at #@$place ($at), but choreo(5) does not document it under ${sections//|/ or }"
		fi
	done
done <<<"$places"

# The other way: every documented key is accepted at some place of its section.
while IFS='|' read -r section key; do
	tried=
	accepted=
	while IFS='|' read -r place sections; do
		case "|$sections|" in *"|$section|"*) ;; *) continue ;; esac
		tried=1
		probe "$place" "$key" || continue
		message=$(run)
		unprobe
		case $message in *"unknown key '$key'"*) ;; *) accepted=1; break ;; esac
	done <<<"$places"
	if [ -z "$tried" ]; then
		fail "choreo(5) section '$section' documents '$key', but no place of tests/man maps to it"
	elif [ -z "$accepted" ]; then
		fail "choreo(5) documents '$key' under '$section', but choreo calls it unknown there"
	else
		passed=$((passed + 1))
	fi
done <<<"$documented"

# The examples: choreo(5)'s figure, action and choreography, one library.
mkdir -p "$tmp/example/library/figures" "$tmp/example/library/actions"
awk -v dir="$tmp/example" '
	/^\.SH / { kind = $2 }
	/^\.EX/ { inside = 1; text = ""; next }
	/^\.EE/ {
		inside = 0
		if (kind == "FIGURE") file = dir "/library/figures/" name ".yaml"
		else if (kind == "ACTION") file = dir "/library/actions/" name ".yaml"
		else if (kind == "CHOREOGRAPHY") file = dir "/example.yaml"
		else next
		printf "%s", text > file
		close(file)
		next
	}
	inside {
		line = $0
		gsub(/\\-/, "-", line)
		if (text == "") { name = line; sub(/^[a-z]*: */, "", name); sub(/ .*/, "", name) }
		text = text line "\n"
	}' "$manual"
if message=$(cd "$tmp/example" && "$choreo" --check example.yaml 2>&1); then
	passed=$((passed + 1))
else
	fail "the examples of choreo(5) do not load: $message"
fi

# The sign conventions of choreo(5), sentence by sentence, on
# tests/man/signs: 30 degrees of each angle on a hanging, an upright and a
# forward bone and on arms held out to each side, and a heading of 30. Each
# check is a bone, a row of its --poses matrix (x, y, z: the images of the
# shape's side, length and front axes), a component of it and its sign.
poses=$(cd "$root/tests/man/signs" && "$choreo" --poses -f 0 -L library signs.yaml) ||
	fail "tests/man/signs does not load"
while read -r bone row axis sign words; do
	value=$(printf '%s\n' "$poses" | awk -v path="$bone" -v row="$row" -v axis="$axis" '
		$2 == path { print $(3 * index("xyz", row) + index("xyz", axis) - 1) }')
	case $sign:$value in
	+:0 | -:-0 | *:) fail "$words: $bone's $row.$axis is '$value'" ;;
	+:[0-9]* | -:-[0-9]*) passed=$((passed + 1)) ;;
	*) fail "$words: $bone's $row.$axis is '$value'" ;;
	esac
done <<'EOF'
tilt/signs/leg y z - positive tilt swings a hanging bone backward
tilt/signs/spine y z + positive tilt leans an upright bone forward
tilt/signs/nose y y - positive tilt tips a forward-pointing bone down
swivel/signs/leg y x + positive swivel swings a hanging bone toward the figure's right
swivel/signs/spine y x - positive swivel leans an upright bone toward the figure's left
swivel/signs/rarm y y + positive swivel raises an arm held out to the right
swivel/signs/larm y y - positive swivel drops an arm held out to the left
swivel/signs/nose x y + positive swivel turns a forward bone about its length, its right side rising
roll/signs/leg z x + positive roll turns a hanging bone's front toward the figure's right
roll/signs/spine z x + positive roll turns an upright bone's front toward the figure's right
roll/signs/nose y x + positive roll swings a forward-pointing bone toward the figure's right
roll/signs/larm y z + positive roll swings an arm held out to the left forward
roll/signs/rarm y z - positive roll swings an arm held out to the right backward
heading/signs/nose y x + a positive heading turns the figure's front toward +x
EOF

# The fuzzer's dictionary knows every documented key, so that make fuzz
# reaches the mappings a new key opens.
dictionary=$root/tests/fuzz/choreo.dict
while read -r entry; do
	key=${entry#*|}
	if grep -qxF "\"$key\"" "$dictionary"; then
		passed=$((passed + 1))
	else
		fail "the key '$key' is not in ${dictionary#"$root"/}"
	fi
done < <(sed 's/^[^|]*|//' <<<"$documented" | sort -u)

# groff's own warnings (-ww), where groff is installed.
if command -v groff >/dev/null 2>&1; then
	for page in "$root"/docs/man/*.[1-9]; do
		warnings=$(groff -man -ww -z "$page" 2>&1)
		if [ -z "$warnings" ]; then
			passed=$((passed + 1))
		else
			fail "groff warns about ${page#"$root"/}: $warnings"
		fi
	done
fi

summary man
