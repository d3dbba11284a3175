#!/bin/bash
# The bash completion of tools/completion/choreo: sourced, then asked what it
# offers on a few command lines (COMP_WORDS and COMP_CWORD, as bash sets them)
# in a folder with one file of each kind; and the options it offers after '-'
# are exactly those that `choreo --help`, `choreo import --help`, `choreo diff
# --help` and `choreo-render --help` list; and tools/walk-legs.py --help is a
# short usage.
#
#   tests/completion.sh CHOREO
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/completion.sh CHOREO}
use_choreo completion
make_tmp completion
# shellcheck source=../tools/completion/choreo
. "$root/tools/completion/choreo" || exit 2
cd "$tmp" || exit 2
mkdir lib 'my shots'
touch walk.yaml run.yml jump.bvh walk_0001.pov walk_0002.pov notes.txt

# expect FUNCTION "EXPECTED WORDS" WORD... : the line is the words, the cursor
# at the end of the last one; COMPREPLY, sorted, must be EXPECTED.
expect()
{
	local fn=$1 want=$2
	shift 2
	COMP_WORDS=("$@")
	COMP_CWORD=$(($# - 1))
	COMP_LINE="$*"
	COMP_POINT=${#COMP_LINE}
	COMPREPLY=()
	"$fn" 2>/dev/null
	local got
	got=$(printf '%s\n' "${COMPREPLY[@]}" | sort -u | tr '\n' ' ')
	got=${got% }
	if [ "$got" = "$want" ]; then
		pass
	else
		fail "'$*' offers '$got', expected '$want'"
	fi
}

expect _choreo "--view" choreo --vi
expect _choreo "--stdout --stick" choreo --st
expect _choreo "back bottom" choreo --view b
expect _choreo "back bottom front left right top" choreo -f 3 --view ''
expect _choreo "top" choreo --view = t
expect _choreo "import" choreo im
expect _choreo "diff import lib my shots run.yml walk.yaml" choreo ''
expect _choreo "lib my shots run.yml walk.yaml" choreo -q ''
expect _choreo "walk.yaml" choreo -q w
expect _choreo "lib my shots" choreo -o ''
expect _choreo "lib" choreo -L l
expect _choreo "" choreo -f ''
expect _choreo "jump.bvh lib my shots" choreo import ''
expect _choreo "--class --contacts" choreo import --c
expect _choreo "lib" choreo import -o l
expect _choreo "lib my shots walk_0001.pov walk_0002.pov" choreo diff ''
expect _choreo "--tolerance" choreo diff --t
expect _choreo_render "--quality --quiet" choreo-render --qu
expect _choreo_render "draft final" choreo-render -Q ''
expect _choreo_render "lib my shots run.yml walk.yaml" choreo-render -s 320x240 ''
expect _choreo_render "notes.txt" choreo-render --hosts n
expect _choreo_render "lib my shots" choreo-render -o ''

# The options of a usage text: the first column of its lines that start with
# an option, each word there that starts with '-'.
help_options()
{
	"$@" --help | sed -n 's/^ \{1,\}\(-[^ ].*\)$/\1/p' | sed 's/  .*//' |
		tr ' ,' '\n\n' | grep -- '^-' | sort -u | tr '\n' ' ' | sed 's/ $//'
}
expect _choreo "$(help_options "$choreo")" choreo -
expect _choreo "$(help_options "$choreo" import)" choreo import -
expect _choreo "$(help_options "$choreo" diff)" choreo diff -
expect _choreo_render "$(help_options "$root/tools/choreo-render")" choreo-render -

# The tools' --help is a short usage, not their output.
if command -v python3 >/dev/null 2>&1; then
	python3 "$root/tools/walk-legs.py" --help >"$tmp/help" 2>&1
	if [ $? = 0 ] && head -n 1 "$tmp/help" | grep -q '^usage: ' && [ "$(wc -l <"$tmp/help")" -lt 20 ]; then
		pass
	else
		fail "tools/walk-legs.py --help is not a short usage:" "$tmp/help" 5
	fi
else
	skip "tools/walk-legs.py --help" "python3 is not installed"
fi

# Both commands are registered.
for command in choreo choreo-render; do
	if complete -p "$command" >/dev/null 2>&1; then
		pass
	else
		fail "no completion registered for $command"
	fi
done
summary completion
