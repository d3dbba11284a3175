#!/usr/bin/env bash
# The floors of generator/ (README.md "Layout"), checked on every quoted
# #include of every .c and .h:
#
#   tests/layering.sh
#
# 1. base/ includes only base/;  2. model.h only base/;  3. load/ and eval/
# stand on model.h and base/, neither including the other;  4. emit/, import/,
# diff/, check/ include the floors below, never one another (check/ may
# include load/ and eval/; import/ reads with load/, emit/ writes from eval/);
# 5. a cmd_*.c includes no other command's header;  6. main.c includes the
# cmd_*.h headers only. And no cycle: a module (NAME.c with NAME.h) that
# includes another's header depends on it, and those dependencies, as tsort
# reads them, have no loop.
. "$(dirname "$0")/lib.sh"

# The floors a folder may include besides its own.
allowed() {
	case $1 in
	base) echo "" ;;
	top:model) echo "base" ;;
	load | eval) echo "base top:model" ;;
	emit) echo "base top:model eval" ;;
	import) echo "base top:model load" ;;
	diff) echo "base top:model" ;;
	check) echo "base top:model load eval" ;;
	top:cmd_*) echo "base top:model load eval emit import diff check" ;;
	top:main) echo "top:cmd" ;;
	*) echo "?" ;;
	esac
}

# A file's floor: its folder, or for a file at the top its module's name.
floor_of() {
	local dir=${1%/*} base=${1##*/}
	[ "$dir" = "$1" ] && dir=.
	if [ "$dir" = . ]; then
		base=${base%.[ch]}
		case $base in
		cmd_*) echo "top:cmd_${base#cmd_}" ;;
		*) echo "top:$base" ;;
		esac
	else
		echo "$dir"
	fi
}

cd "$root/generator" || exit 2
make_tmp
edges=$tmp/edges
: >"$edges"
files=0 includes=0
for file in $(find . -name '*.[ch]' | sed 's#^\./##' | sort); do
	files=$((files + 1))
	from=$(floor_of "$file")
	from_module=${file%.[ch]}
	while read -r target; do
		includes=$((includes + 1))
		path=$(realpath -m --relative-to=. "$(dirname "$file")/$target")
		to=$(floor_of "$path")
		to_module=${path%.h}
		[ "$to_module" != "$from_module" ] && echo "$from_module $to_module" >>"$edges"
		[ "$to" = "$from" ] && continue
		ok=0
		for floor in $(allowed "$from"); do
			case $to in
			"$floor" | "$floor"_*) ok=1 ;;
			esac
		done
		[ "$ok" = 1 ] || fail "$file includes $target: $from may not include $to"
	done < <(sed -n 's/^#include "\(.*\)"/\1/p' "$file")
done
[ "$files" -gt 100 ] && [ "$includes" -gt 200 ] ||
	fail "read only $files files and $includes includes: not the tree"
[ "$failed" = 0 ] && pass
if loop=$(tsort "$edges" 2>&1 >/dev/null) && [ -z "$loop" ]; then
	pass
else
	fail "the modules' includes make a cycle: $loop"
fi
summary
