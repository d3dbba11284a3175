#!/bin/bash
# Hostile inputs that need files made at test time (choreo(5) "Rules for every file",
# "LIMITS"): input files that are not regular files, include permissions, output names,
# the command line's edges. Each case checks the exit status, the exact message and that
# nothing was written where nothing should be.
#
#   tests/hostile.sh CHOREO
#
#   (a) a FIFO, a device and a folder as the choreography, a figure file or an
#       include file: named as what they are, never opened (no hang)
#   (b) include copies no wider than their source (0600, 0640, 0755, 0444)
#   (c) the default output folder stays inside out/ (base names '.' and '..')
#   (d) a base name whose frame names are too long: refused before any folder
#   (e) --help and --version into a full disk or a closed standard output,
#       also of choreo import (status 3) and choreo diff (its trouble, 2)
#   (f) --stdout without -f on a one-frame choreography
#   (g) one figure substituted for two bones: distinct `// bone` paths
#   (h) C1 control characters in a message
#   (i) -f steps and ranges near LONG_MAX
#   (j) 65,536 bones in a character and 1,000,000 in a frame: at the limits,
#       and one past each
#   (k) a camera that passes through its look_at between keys: refused
#       before anything is written, naming the frame and the key in force,
#       by the run and by --check; the frames before it can be written
#   (l) names that begin with '-' after `--`: a choreography `-dash.yaml`
#       written to `-o -out`, listed, compared by choreo diff, and a BVH
#       file `-take.bvh` imported into `-o -lib`
#
# Messages are compared under LC_ALL=C.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/hostile.sh CHOREO}
use_choreo hostile
export LC_ALL=C
export CHOREO_SHAPES=${CHOREO_SHAPES:-$root/shapes}
make_tmp hostile
if command -v timeout >/dev/null 2>&1; then guard="timeout 10"; else guard=; fi


# expect STATUS MESSAGE ARGS...: runs choreo in $tmp/run and checks the exit
# status and standard error (one exact line; MESSAGE '' for none).
expect() {
	local want=$1 message=$2
	shift 2
	(cd "$tmp/run" && $guard "$choreo" "$@" >"$tmp/out" 2>"$tmp/err")
	local st=$?
	[ "$st" = "$want" ] || bad "exit status $st, expected $want"
	if [ -z "$message" ]; then
		[ -s "$tmp/err" ] && bad "standard error: $(head -n 3 "$tmp/err")"
	elif [ "$(cat "$tmp/err")" != "$message" ]; then
		bad "standard error: $(head -n 3 "$tmp/err")"
		bad "expected:       $message"
	fi
}

# A small library: figure `stub`, figure `body` whose bones `l_arm` and
# `r_arm` are figures of their own, each with a bone `hand`, the figure
# `hand` substituted for both.
run=$tmp/run
mkdir -p "$run/lib/figures"
cat >"$run/lib/figures/stub.yaml" <<'EOF'
figure: stub
patriarch: {name: pole, extent: [0, 1, 0]}
EOF
cat >"$run/lib/figures/body.yaml" <<'EOF'
figure: body
patriarch:
  name: chest
  extent: [0, 0.5, 0]
  children:
    - {name: l_arm, extent: [-0.3, 0, 0]}
    - {name: r_arm, extent: [0.3, 0, 0]}
EOF
# two_bones FIGURE BONE EXTENT CHILD EXTENT: a figure of a bone and its child
two_bones() {
	cat >"$run/lib/figures/$1.yaml" <<EOF
figure: $1
patriarch:
  name: $2
  extent: [$3]
  children:
    - {name: $4, extent: [$5]}
EOF
}
for side in l r; do two_bones "${side}_arm" upper "0, -0.3, 0" hand "0, -0.1, 0"; done
two_bones hand palm "0, -0.05, 0" finger "0, -0.04, 0"
# scene FILE FIGURE [INCLUDES]: a one-frame choreography of FIGURE
scene() {
	cat >"$1" <<EOF
choreography: scene
library: [lib]
frames: 1
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [$3]
characters:
  - {name: who, figure: $2}
EOF
}
scene "$run/good.yaml" stub
if ! (cd "$run" && "$choreo" --check good.yaml); then
	echo "hostile: FAIL the control choreography does not load"
	exit 1
fi

# ------------------------------------------------------------------ (a)
mkfifo "$run/fifo.yaml" "$run/fifo.inc"
mkdir "$run/folder.yaml"
ln -s /dev/zero "$run/zero.yaml"
begin "(a) a FIFO as the choreography"
expect 1 "fifo.yaml: error: cannot read: a FIFO, not a regular file" fifo.yaml
end
begin "(a) a folder as the choreography"
expect 1 "folder.yaml: error: cannot read: a folder, not a regular file" folder.yaml
end
begin "(a) a link to /dev/zero as the choreography"
expect 1 "zero.yaml: error: cannot read: a device, not a regular file" zero.yaml
end
for kind in FIFO folder device; do
	begin "(a) a $kind as a figure file"
	rm -rf "$run/lib/figures/odd.yaml"
	case $kind in
	FIFO) mkfifo "$run/lib/figures/odd.yaml" ;;
	folder) mkdir "$run/lib/figures/odd.yaml" ;;
	device) ln -s /dev/zero "$run/lib/figures/odd.yaml" ;;
	esac
	scene "$run/odd.yaml" odd
	article=a
	[ $kind = folder ] && what="a folder" || what="a $kind"
	expect 1 "lib/figures/odd.yaml: error: cannot read: $what, not a regular file" odd.yaml
	rm -rf "$run/lib/figures/odd.yaml"
	end
done
for kind in dangling loop; do
	begin "(a) a $kind link as a figure file"
	rm -rf "$run/lib/figures/odd.yaml"
	case $kind in
	dangling) ln -s nowhere.yaml "$run/lib/figures/odd.yaml"; why="No such file or directory" ;;
	loop) ln -s odd.yaml "$run/lib/figures/odd.yaml"; why="Too many levels of symbolic links" ;;
	esac
	scene "$run/odd.yaml" odd
	expect 1 "lib/figures/odd.yaml: error: cannot read: $why" odd.yaml
	rm -f "$run/lib/figures/odd.yaml"
	end
done
begin "(a) a FIFO as an include file"
scene "$run/inc.yaml" stub fifo.inc
expect 1 "inc.yaml:5:11: error: cannot read include file 'fifo.inc': './fifo.inc' is a FIFO, not a regular file" inc.yaml
end

# ------------------------------------------------------------------ (b)
begin "(b) include copies no wider than their source"
for mode in 600 640 755 444; do
	echo "#declare Mode_$mode = 1;" >"$run/m$mode.inc"
	chmod $mode "$run/m$mode.inc"
done
scene "$run/modes.yaml" stub "m600.inc, m640.inc, m755.inc, m444.inc"
(umask 022 && expect 0 "" -o out/modes modes.yaml)
for pair in 600:600 640:640 755:644 444:444; do
	got=$(stat -c %a "$run/out/modes/m${pair%:*}.inc" 2>/dev/null)
	[ "$got" = "${pair#*:}" ] || bad "m${pair%:*}.inc copied as ${got:-nothing}, expected ${pair#*:}"
done
got=$(stat -c %a "$run/out/modes/modes_0000.pov" 2>/dev/null)
[ "$got" = 644 ] || bad "a frame is ${got:-missing}, expected 644"
end

# ------------------------------------------------------------------ (c)
for base in .. .; do
	begin "(c) the default output of base name '$base'"
	cp "$run/good.yaml" "$run/$base.yaml"
	rm -rf "$run/out"
	expect 2 "choreo: error: the default output folder 'out/$base' would not be inside 'out/'; choose a folder with -o" "$base.yaml"
	[ -e "$run/out" ] && bad "out/ was made"
	[ -e "$run/${base}_0000.pov" ] && bad "a frame was written beside the choreography"
	expect 0 "" -o "$tmp/dots" "$base.yaml"
	[ -f "$tmp/dots/${base}_0000.pov" ] || bad "-o did not get the frame"
	rm -rf "$tmp/dots"
	end
done

# ------------------------------------------------------------------ (d)
begin "(d) frame names longer than the file system allows"
long=$(printf 'n%.0s' $(seq 1 248))
cp "$run/good.yaml" "$run/$long.yaml"
rm -rf "$run/out"
expect 3 "choreo: error: cannot write frame '${long}_0000.pov' in 'out/$long': File name too long" "$long.yaml"
[ -e "$run/out" ] && bad "out/ was made"
short=${long:0:246} # 246 + _0000.pov is 255
cp "$run/good.yaml" "$run/$short.yaml"
expect 0 "" "$short.yaml"
[ -f "$run/out/$short/${short}_0000.pov" ] || bad "a 255-byte frame name was refused"
end

# ------------------------------------------------------------------ (e)
for option in --help --version; do
	begin "(e) $option into a full disk and a closed standard output"
	if [ -c /dev/full ]; then
		(cd "$run" && "$choreo" $option >/dev/full 2>"$tmp/err")
		st=$?
		[ $st = 3 ] || bad "exit status $st into /dev/full, expected 3"
		[ "$(cat "$tmp/err")" = "choreo: error: cannot write to 'standard output': No space left on device" ] ||
			bad "standard error: $(cat "$tmp/err")"
	fi
	(cd "$run" && "$choreo" $option >&- 2>"$tmp/err")
	st=$?
	[ $st = 3 ] || bad "exit status $st with standard output closed, expected 3"
	(cd "$run" && "$choreo" $option >"$tmp/out" 2>"$tmp/err")
	st=$?
	[ $st = 0 ] && [ -s "$tmp/out" ] && [ ! -s "$tmp/err" ] || bad "$option itself fails ($st)"
	end
done
for sub in "import 3 choreo" "diff 2 choreo diff"; do
	set -- $sub
	word=$1 want=$2
	shift 2
	who="$*"
	begin "(e) choreo $word --help into a full disk and a closed standard output"
	if [ -c /dev/full ]; then
		(cd "$run" && "$choreo" $word --help >/dev/full 2>"$tmp/err")
		st=$?
		[ $st = $want ] || bad "exit status $st into /dev/full, expected $want"
		[ "$(cat "$tmp/err")" = "$who: error: cannot write to 'standard output': No space left on device" ] ||
			bad "standard error: $(cat "$tmp/err")"
	fi
	(cd "$run" && "$choreo" $word --help >&- 2>"$tmp/err")
	st=$?
	[ $st = $want ] || bad "exit status $st with standard output closed, expected $want"
	(cd "$run" && "$choreo" $word --help >"$tmp/out" 2>"$tmp/err")
	st=$?
	[ $st = 0 ] && [ -s "$tmp/out" ] && [ ! -s "$tmp/err" ] || bad "$word --help itself fails ($st)"
	end
done

# ------------------------------------------------------------------ (f)
begin "(f) --stdout without -f on a one-frame choreography"
expect 0 "" --stdout good.yaml
grep -qx '// frame 0' "$tmp/out" || bad "standard output does not hold frame 0"
grep -qx '// bone who/stub/pole' "$tmp/out" || bad "standard output lacks the bone"
(cd "$run" && "$choreo" -o "$tmp/f" good.yaml) && cmp -s "$tmp/out" "$tmp/f/good_0000.pov" ||
	bad "--stdout differs from the frame written to a folder"
end

# ------------------------------------------------------------------ (g)
begin "(g) one figure substituted for two bones"
scene "$run/twice.yaml" body
expect 0 "" --poses twice.yaml
paths=$(cut -d' ' -f2 "$tmp/out")
want="who/body/chest
who/l_arm/upper
who/hand/palm
who/hand/finger
who/r_arm/upper
who/hand#2/palm
who/hand#2/finger"
[ "$paths" = "$want" ] || bad "paths: $(echo $paths)"
[ "$(sort "$tmp/out" | cut -d' ' -f2 | uniq -d)" = "" ] || bad "two bones share a path"
(cd "$run" && "$choreo" --stdout twice.yaml) | grep '^// bone ' | cut -d' ' -f3 >"$tmp/text_paths"
[ "$(cat "$tmp/text_paths")" = "$want" ] || bad "the scene text's paths differ from --poses"
(cd "$run" && "$choreo" -q -o "$tmp/ta" twice.yaml && "$choreo" -q -o "$tmp/tb" twice.yaml &&
	"$choreo" diff "$tmp/ta" "$tmp/tb" >/dev/null) || bad "choreo diff does not read the paths"
end

# ------------------------------------------------------------------ (h)
begin "(h) C1 control characters in a message"
c1=$(printf 'a\302\233''31m/b.yaml') # U+009B, a CSI to some terminals
expect 1 "a?31m/b.yaml: error: cannot read: No such file or directory" "$c1"
end

# ------------------------------------------------------------------ (i)
begin "(i) -f steps and ranges near LONG_MAX"
printf 'choreography: ten\nlibrary: [lib]\nframes: 30\ncamera: {location: [0, 1, -4], look_at: [0, 1, 0]}\ncharacters:\n  - {name: who, figure: stub}\n' >"$run/ten.yaml"
expect 0 "" -o "$tmp/steps" -f 23/9223372036854775807,2-29/9223372036854775806 ten.yaml
[ "$(ls "$tmp/steps" | grep '^ten_' | tr '\n' ' ')" = "ten_0002.pov ten_0023.pov " ] ||
	bad "frames written: $(ls "$tmp/steps" | tr '\n' ' ')"
expect 2 "choreo: error: frame 9223372036854775806 is past the last frame 29 of 'ten.yaml'" -o "$tmp/steps2" -f 0-9223372036854775806/3 ten.yaml
[ -e "$tmp/steps2" ] && bad "a folder was made for a refused list"
end

# ------------------------------------------------------------------ (j)
# A figure of 256 bones, 255 of them substituted by figures of 256 bones:
# 65,536 bones in one character, the limit; one bone more is refused. And
# 1,000,000 drawn bones in a frame (the limit), then one more.
begin "(j) 65,536 bones in a character and 1,000,000 in a frame, at the limit and past it"
awk -v dir="$run/lib/figures" 'BEGIN {
	f = dir "/top.yaml"
	print "figure: top\npatriarch:\n  name: root\n  extent: [0, 0.1, 0]\n  children:" > f
	for (i = 1; i < 256; i++) {
		printf "    - {name: s%d, extent: [0, 0.1, 0]}\n", i > f
		g = dir "/s" i ".yaml"
		printf "figure: s%d\npatriarch:\n  name: s%d_0\n  extent: [0, 0.1, 0]\n  children:\n", i, i > g
		for (j = 1; j < 256; j++) printf "    - {name: s%d_%d, extent: [0, 0.1, 0]}\n", i, j > g
		close(g)
	}
	close(f)
	f = dir "/wide.yaml"
	print "figure: wide\npatriarch:\n  name: w0\n  extent: [0, 0.1, 0]\n  children:" > f
	for (i = 1; i < 256; i++) printf "    - {name: w%d, extent: [0, 0.1, 0]}\n", i > f
	close(f)
	f = dir "/narrow.yaml"
	print "figure: narrow\npatriarch:\n  name: n0\n  extent: [0, 0.1, 0]\n  children:" > f
	for (i = 1; i < 64; i++) printf "    - {name: n%d, extent: [0, 0.1, 0]}\n", i > f
	close(f)
}'
scene "$run/limit.yaml" top
expect 0 "" --check limit.yaml
sed 's/^    - {name: s7_255, extent: \[0, 0.1, 0\]}$/&\n    - {name: tiny, extent: [0, 0.1, 0]}/' \
	"$run/lib/figures/s7.yaml" >"$run/lib/figures/s7.new"
sed -i '/^    - {name: s7_1, /d' "$run/lib/figures/s7.new" # still 256 bones in s7
mv "$run/lib/figures/s7.new" "$run/lib/figures/s7.yaml"
printf 'figure: tiny\npatriarch: {name: tiny_0, extent: [0, 0.1, 0]}\n' >"$run/lib/figures/tiny.yaml"
expect 1 "lib/figures/s255.yaml:260:14: error: more than 65536 bones in a character" --check limit.yaml
# 3,906 characters of 256 drawn bones and one of 64: 1,000,000; then 65
header='choreography: drawn\nlibrary: [lib]\nframes: 1\ncamera: {location: [0, 1, -4], look_at: [0, 1, 0]}\ncharacters:\n'
{ printf "$header"; awk 'BEGIN { for (i = 1; i <= 3906; i++) printf "  - {name: c%d, figure: wide}\n", i }'
	echo "  - {name: last, figure: narrow}"; } >"$run/drawn.yaml"
expect 0 "" --check drawn.yaml
printf '    - {name: n64, extent: [0, 0.1, 0]}\n' >>"$run/lib/figures/narrow.yaml"
expect 1 "drawn.yaml:3912:5: error: character 'last' brings the bones drawn in a frame to 1000001, more than 1000000" --check drawn.yaml
end

# ------------------------------------------------------------------ (k)
begin "(k) a camera that passes through its look_at between two keys"
cat >"$run/through.yaml" <<'EOF'
choreography: through
library: [lib]
frames: 11
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, location: [0, 1, 4]}
characters:
  - {name: who, figure: stub}
EOF
expect 1 "through.yaml:6:7: error: frame 5: the camera cannot aim: its location is its look_at" -o "$tmp/through" through.yaml
[ -e "$tmp/through" ] && bad "the run made its folder: $(ls -A "$tmp/through" | tr '\n' ' ')"
expect 1 "through.yaml:6:7: error: frame 5: the camera cannot aim: its location is its look_at" --check through.yaml
expect 0 "" -o "$tmp/through" -f 0-4 through.yaml
[ "$(ls "$tmp/through" | grep -c '^through_00[0-9][0-9].pov$')" = 5 ] ||
	bad "frames written: $(ls "$tmp/through" | tr '\n' ' ') (expected 0 to 4)"
end

# ------------------------------------------------------------------ (l)
begin "(l) names that begin with '-', after --"
cp "$run/good.yaml" "$run/-dash.yaml"
expect 0 "" -o -out -- -dash.yaml
[ -f "$run/-out/-dash_0000.pov" ] && [ -f "$run/-out/-dash.ini" ] ||
	bad "-out/ holds: $(ls -A -- "$run/-out" 2>&1 | tr '\n' ' ')"
expect 0 "" --list -o -out -- -dash.yaml
grep -qx 'folder -out' "$tmp/out" && grep -qx 'frame 0 -dash_0000.pov' "$tmp/out" ||
	bad "--list: $(tr '\n' ' ' <"$tmp/out")"
expect 0 "" diff -- -out/-dash_0000.pov -out/-dash_0000.pov
expect 0 "" diff -- -out -out
printf 'HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 1 0\n\tCHANNELS 3 Xposition Yposition Zposition\n\tEnd Site\n\t{\n\t\tOFFSET 0 -1 0\n\t}\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0\n' >"$run/-take.bvh"
expect 0 "" import --name take -o -lib -- -take.bvh
expect 0 "" --check -- -lib/take.yaml
expect 2 "choreo: error: unknown option '-d'
try 'choreo --help'" -dash.yaml
end

summary
