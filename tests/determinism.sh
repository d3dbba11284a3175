#!/bin/bash
# The same bytes everywhere (choreo(1) "DESCRIPTION"): every frame and include
# file of every example (choreos/*.yaml), and the --poses, --no-substitute
# --poses and --info outputs, under LC_ALL=C, de_DE.UTF-8 and tr_TR.UTF-8,
# from choreo built with gcc and with clang at -O0 and -O2, all the same as
# the default build's under LC_ALL=C. And the build refuses -ffast-math.
#
#   tests/determinism.sh CHOREO      (CHOREO: the default build, build/choreo)
#
# Builds into build/det-{gcc,clang}-{O0,O2}/ with the Makefile. Generates
# the two locales with localedef (from Debian's `locales`, which tests/deps.sh
# installs) and skips a locale, saying why, only when it cannot be made. Run from anywhere; works in the repository root.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/determinism.sh CHOREO}
use_choreo determinism
cd "$root" || exit 2
# Builds outside build/ find their shapes here, as `make asan` does.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-determinism.XXXXXX") || exit 2
trap 'rm -rf "$tmp" "$root/build/det-fast" "$root/build/det-ofast"' EXIT
trap 'exit 130' INT TERM

# ---------------------------------------------------------------- locales
# norm NAME: how locale -a spells it (de_DE.UTF-8 -> de_de.utf8).
norm() { echo "$1" | tr 'A-Z' 'a-z' | sed 's/utf-8/utf8/'; }
have_locale() { locale -a 2>/dev/null | tr 'A-Z' 'a-z' | grep -qx "$(norm "$1")"; }
locales=(C)
for loc in de_DE.UTF-8 tr_TR.UTF-8; do
	if ! have_locale "$loc"; then
		# localedef is in libc-bin; the locale sources it reads are in the
		# package locales, which tests/deps.sh installs.
		if command -v localedef >/dev/null 2>&1; then
			localedef -i "${loc%%.*}" -f UTF-8 "$loc" >"$tmp/localedef.log" 2>&1
		fi
	fi
	if ! have_locale "$loc"; then
		why="localedef is missing; tests/deps.sh installs it"
		command -v localedef >/dev/null 2>&1 && why="localedef failed: $(tail -n 1 "$tmp/localedef.log" 2>/dev/null)"
		skip "locale $loc: not in 'locale -a' and cannot be made ($why)"
		continue
	fi
	# The locale is real: its decimal point is a comma.
	point=$(LC_ALL=$loc locale decimal_point 2>/dev/null)
	if [ "$point" != "," ]; then
		skip "locale $loc: listed, but its decimal point is '$point', not ','"
		continue
	fi
	locales+=("$loc")
done

# ----------------------------------------------------------------- builds
builds=()
for cc in gcc clang; do
	for opt in -O0 -O2; do
		b=build/det-$cc$opt
		if ! command -v $cc >/dev/null 2>&1; then
			fail "$cc is not installed: cannot build $b"
			continue
		fi
		if make -s -j2 BUILD="$b" CC=$cc OPT="$opt" "$b/choreo" >"$tmp/build.log" 2>&1; then
			pass
			builds+=("$root/$b/choreo")
		else
			fail "make BUILD=$b CC=$cc OPT=$opt failed:" "$tmp/build.log" 30
		fi
	done
done

# ---------------------------------------------------------------- outputs
# outputs BINARY LOCALE DIR: everything compared, for every example.
outputs() {
	local bin=$1 loc=$2 dir=$3 c name status=0
	mkdir -p "$dir"
	for c in choreos/*.yaml; do
		name=$(basename "$c" .yaml)
		LC_ALL=$loc "$bin" -q -o "$dir/$name" "$c" 2>>"$dir.err" || status=1
		LC_ALL=$loc "$bin" --poses "$c" >"$dir/$name.poses" 2>>"$dir.err" || status=1
		LC_ALL=$loc "$bin" --no-substitute --poses "$c" >"$dir/$name.nosub.poses" 2>>"$dir.err" || status=1
		LC_ALL=$loc "$bin" --info "$c" >"$dir/$name.info" 2>>"$dir.err" || status=1
	done
	[ -s "$dir.err" ] && status=1
	return $status
}

if ! outputs "$choreo" C "$tmp/base"; then
	fail "the default build ($choreo) failed under LC_ALL=C:" "$tmp/base.err"
	summary
	exit 1
fi
files=$(find "$tmp/base" -type f | wc -l)
i=0
for bin in "$choreo" "${builds[@]}"; do
	label=${bin#"$root"/}
	for loc in "${locales[@]}"; do
		[ "$bin" = "$choreo" ] && [ "$loc" = C ] && continue
		i=$((i + 1))
		dir=$tmp/run$i
		if ! outputs "$bin" "$loc" "$dir"; then
			fail "$label under LC_ALL=$loc: a run failed:" "$dir.err"
		elif ! diff -r "$tmp/base" "$dir" >"$dir.diff" 2>&1; then
			sed -i "s#$tmp/base#DEFAULT#g; s#$dir#THIS#g" "$dir.diff"
			fail "$label under LC_ALL=$loc differs from the default build under LC_ALL=C:" "$dir.diff"
		else
			pass
		fi
		rm -rf "$dir"
	done
done
echo "determinism: compared $files files for each of $i builds and locales"

# ---------------------------------------------------------------- jobs
# Written by 1 to 4 processes at once (-j), every example's folder is the
# default run's; and so under motion blur over a frame list out of order
# (the files of one process, -j 1, the reference).
jobs_outputs() { # JOBS DIR
	local c name status=0
	mkdir -p "$2"
	for c in choreos/*.yaml; do
		name=$(basename "$c" .yaml)
		"$choreo" -q -j "$1" -o "$2/$name" "$c" 2>>"$2.err" || status=1
		"$choreo" -q -j "$1" --motion-blur 3 -f 20,3-9,0,23 -o "$2/$name.blur" "$c" \
			2>>"$2.err" || status=1
	done
	[ -s "$2.err" ] && status=1
	return $status
}
for j in 1 2 3 4; do
	dir=$tmp/jobs$j
	if ! jobs_outputs $j "$dir"; then
		fail "-j $j: a run failed:" "$dir.err"
		continue
	fi
	for c in choreos/*.yaml; do
		name=$(basename "$c" .yaml)
		against=$tmp/jobs1/$name.blur
		[ $j = 1 ] && against=""
		if ! diff -r "$tmp/base/$name" "$dir/$name" >"$dir.diff" 2>&1 ||
			{ [ -n "$against" ] && ! diff -r "$against" "$dir/$name.blur" >"$dir.diff" 2>&1; }; then
			fail "-j $j: $name's frames differ from one process's:" "$dir.diff"
		else
			pass
		fi
	done
done
rm -rf "$tmp"/jobs[2-4]

# --------------------------------------------------------------- fast-math
# The Makefile refuses it, before building anything.
want="choreo refuses -ffast-math and its parts: its output must be the same bytes everywhere"
refuses() { # LABEL MAKE-ARGS...
	local label=$1
	shift
	rm -rf build/det-fast
	if make "$@" >"$tmp/fast.log" 2>&1; then
		fail "$label: the build did not refuse fast math"
	elif ! grep -qF "$want" "$tmp/fast.log"; then
		fail "$label: the build failed without the Makefile's message ('$want'):" "$tmp/fast.log"
	elif [ -e build/det-fast/choreo ]; then
		fail "$label: refused, but built build/det-fast/choreo"
	else
		pass
	fi
}
refuses "make OPT='-O2 -ffast-math'" BUILD=build/det-fast OPT='-O2 -ffast-math'
refuses "make CFLAGS=-ffast-math" BUILD=build/det-fast CFLAGS=-ffast-math build/det-fast/choreo
# -Ofast is -O3 -ffast-math (gcc and clang): refused the same way.
refuses "make OPT=-Ofast" BUILD=build/det-fast OPT=-Ofast build/det-fast/choreo

summary
