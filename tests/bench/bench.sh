#!/usr/bin/env bash
# The performance benchmark (make bench), as ratios measured side by side in one
# run (absolute times mean little on a noisy machine):
#
#   tests/bench/bench.sh CHOREO_BINARY
#
# Prints a table and writes BENCH.md at the repository root. Every figure is
# the median of BENCH_ROUNDS (default 5, at least 5) rounds; a round runs every
# measurement once, in turn, so the runs of all figures are interleaved, and a
# ratio is formed inside one round from runs made seconds apart. Min and max
# over the rounds are printed beside the median.
#
# Knobs (environment): BENCH_ROUNDS, BENCH_DIR (scratch folder, default
# build/bench; the floor runs there), BENCH_FLOOR_FRAMES (default: as many of
# the 20,000 frames as fit in ~1.2 GB), BENCH_RENDER_SIZES (default
# "320x240 640x480"), BENCH_RENDER_FRAMES (default 40-51 of the demo),
# BENCH_RENDER_LONG (the longer preview at the first size, default 40-87;
# empty for none), BENCH_CALLGRIND (1: also
# count instructions for the scaling figure; default 1 when valgrind exists),
# BENCH_RENDER_CMD (how to call the project's render command, see
# render_project below), BENCH_KEEP=1 (keep the scratch folder),
# BENCH_STRICT=1 (exit 1 when a target is missed), BENCH_SLURM=0 (no Slurm
# row; by default it runs when slurm-wlm and munge are installed, on a
# private one-node cluster, tests/slurm_cluster.sh).
# BENCH_BLUR=0 (leave out row 11, motion blur; tests/bench/blur.sh runs that
# case alone).
set -u
export LC_ALL=C

repo=$(cd "$(dirname "$0")/../.." && pwd)
given=${1:?usage: bench.sh CHOREO_BINARY}
[ -x "$given" ] || { echo "bench: '$given' is not an executable" >&2; exit 2; }
rounds=${BENCH_ROUNDS:-5}
[ "$rounds" -ge 5 ] 2>/dev/null || { echo "bench: BENCH_ROUNDS must be at least 5" >&2; exit 2; }
work=${BENCH_DIR:-$repo/build/bench}
for tool in povray parallel /usr/bin/time cc awk; do
	command -v "$tool" >/dev/null || { echo "bench: needs $tool (make deps)" >&2; exit 2; }
done

rm -rf "$work"
mkdir -p "$work/bin" || exit 3
# A tmpfs for the scaling figure's informative row, when there is one.
shm=""
[ "$(stat -f -c %T /dev/shm 2>/dev/null)" = tmpfs ] && shm=$(mktemp -d /dev/shm/choreo-bench.XXXXXX 2>/dev/null)
slurm_up=0
cleanup() {
	[ "$slurm_up" = 0 ] || slurm_cluster_stop
	[ -n "$shm" ] && rm -rf "$shm"
	[ "${BENCH_KEEP:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT
# Our own copy: a rebuild during the run must not change what is measured.
# choreo-mean (motion blur's mean, row 11) goes beside it, where
# choreo-render looks for it.
choreo=$work/bin/choreo
cp "$given" "$choreo" || exit 3
cp "${given%/*}/choreo-mean" "$work/bin/choreo-mean" || exit 3
export CHOREO_SHAPES=$repo/shapes PATH=$work/bin:$PATH
cc -O2 -std=c11 -o "$work/bin/floor" "$repo/tests/bench/floor.c" || exit 3
nproc=$(nproc)
started=$(date -u '+%Y-%m-%d %H:%M:%S UTC')
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
t_start=${EPOCHREALTIME/./}
say() { printf 'bench: %s\n' "$*" >&2; }
fail() { printf 'bench: error: %s\n' "$*" >&2; exit 3; }

# --- measuring --------------------------------------------------------------

# timeit CMD...: runs CMD (its redirections are the caller's); $us: wall µs.
timeit() {
	local s=${EPOCHREALTIME/./} rc
	"$@"
	rc=$?
	us=$((${EPOCHREALTIME/./} - s))
	return $rc
}
# Samples: one line "KEY VALUE" per round in $work/samples.
add() { echo "$1 $2" >>"$work/samples"; }
min_of() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b + 0 < a + 0) print b; else print a }'; }
div() { awk -v a="$1" -v b="$2" 'BEGIN { if (b + 0 <= 0) print -1; else printf "%.9g\n", a / b }'; }
# stats KEY: "median min max count" of KEY's samples ("- - - 0" without any).
stats() {
	awk -v k="$1" '$1 == k { print $2 }' "$work/samples" 2>/dev/null | sort -g |
		awk '{ v[NR] = $1 } END {
			if (NR == 0) { print "- - - 0"; exit }
			m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
			printf "%.6g %.6g %.6g %d\n", m, v[1], v[NR], NR }'
}
median() { stats "$1" | cut -d' ' -f1; }
fresh() { rm -rf "$@"; sync; }
# phase NAME: the seconds since the last phase go to NAME's total.
phase_at=${EPOCHREALTIME/./}
declare -A phase_s
phase() {
	local t=${EPOCHREALTIME/./}
	phase_s[$1]=$(( ${phase_s[$1]:-0} + t - phase_at ))
	phase_at=$t
} # a fresh folder, earlier writes settled
run_choreo() { "$choreo" -q "$@" || fail "choreo $* failed"; }
# seek_rows KEY YAML FRAME FAR: frame FRAME of YAML vs frame 1, --stdout, one
# process each; three pairs a round, alternating, summed. Samples KEY (the
# ratio), KEY_f1_s and KEY_FAR_s (the seconds of one run of each).
seek_rows() {
	local key=$1 yaml=$2 frame=$3 far=$4 s1=0 s2=0 i
	for i in 1 2 3; do
		timeit run_choreo --stdout -f 1 "$yaml" >"${yaml%/*}/f1.pov"
		s1=$((s1 + us))
		timeit run_choreo --stdout -f "$frame" "$yaml" >"${yaml%/*}/f$frame.pov"
		s2=$((s2 + us))
	done
	add "$key" "$(div "$s2" "$s1")"
	add "${key}_f1_s" "$(div "$s1"e-6 3)"
	add "${key}_${far}_s" "$(div "$s2"e-6 3)"
}

# --- the inputs --------------------------------------------------------------

say "generating synthetic choreographies in $work"
synth() { "$repo/tests/bench/synth.sh" "$work/$1" "$2" "$3" "$4" "$5" "${6:-}" || fail "synth.sh $*"; }
synth floor 20 60 20000 2000   # 20 x 60 bones, 20,000 frames
synth b1k 20 50 2000 200       # 1,000 bones in a frame
synth b10k 200 50 2000 200     # 10,000 bones
synth b100k 2000 50 2000 20    # 100,000 bones
synth long 1 60 1100000 100000 b6,b12 # one character, 100,000 entries, 1,100,000 frames, a followed path
synth mem 2 60 10000 1000      # 10,000 frames of 120 bones (~30 KB a frame)
"$repo/tests/bench/subactions.sh" "$work/subactions" 100000 || fail "subactions.sh" # an action of 100,000 SubActions a bone
"$repo/tests/bench/pins.sh" --gen "$work/pins" || fail "pins.sh --gen" # four pins; a prop attached 10,000 times
"$repo/tests/bench/layers.sh" --gen "$work/layers" >/dev/null || fail "layers.sh --gen" # two layers on every character
floor_yaml=$work/floor/synth.yaml
# Complexity: inputs at 1x and 10x of each kind (tests/bench/complexity.sh).
"$repo/tests/bench/complexity.sh" gen "$work/complexity" || fail "complexity.sh gen"

# Floor: as many frames as fit in ~1.2 GB (and a tenth of the free space);
# the source copy and one written copy exist at a time.
run_choreo --stdout -f 0 "$floor_yaml" >"$work/floor/one.pov"
frame_bytes=$(wc -c <"$work/floor/one.pov")
avail_kb=$(df -Pk "$work" | awk 'NR == 2 { print $4 }')
floor_frames=${BENCH_FLOOR_FRAMES:-$(awk -v b="$frame_bytes" -v a="$avail_kb" 'BEGIN {
	n = 1.2e9 / b; m = a * 1024 * 0.1 / b; if (m < n) n = m; if (n > 20000) n = 20000
	n = int(n / 100) * 100; if (n < 100) n = 100; print n }')}
floor_list=0-$((floor_frames - 1))
say "floor: $floor_frames frames of ~$((frame_bytes / 1024)) KiB, precomputing the source copy"
run_choreo -o "$work/floor/src" -f "$floor_list" "$floor_yaml"
file_bytes() { find "$1" -type f -printf '%s\n' | awk '{ n++; s += $1 } END { printf "%d/%.0f\n", n, s }'; }
floor_files=$(file_bytes "$work/floor/src") # COUNT/BYTES
floor_bytes=${floor_files#*/}

# Parse: the frame POV-Ray parses is the one choreo writes in (a).
parse_frame=1000
parse_m_b1k=1000 parse_m_b10k=100 # frames of the long runs (b): ~245 MB each
povray_parse() { # FILE: POV-Ray's own "Parse Time" in seconds
	povray +W1 +H1 -D -F +I"$1" +L"$repo/shapes" 2>&1 |
		sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' | head -n 1
}

# Scaling: frames of the long runs at each size (~245 MB each).
scale_m_b1k=1000 scale_m_b100k=11

# Render: the demo with a reduced image, the same for every way of rendering.
# Cases SIZE@FRAMES: the first (a preview) runs every way; the others (the
# demo's own size, and a longer preview, where POV-Ray's start-up weighs
# less) the naive loop and the project, for the ratio against the ceiling.
render_frames=${BENCH_RENDER_FRAMES:-40-51}
render_long=${BENCH_RENDER_LONG-40-87}
render_cases=""
for size in ${BENCH_RENDER_SIZES:-320x240 640x480}; do render_cases+="$size@$render_frames "; done
first_case=${render_cases%% *}
[ -z "$render_long" ] || render_cases+="${first_case%@*}@$render_long"
render_use() { # SIZE@FIRST-LAST: the case the render_* functions below render
	render_case=$1 render_size=${1%@*} render_frames=${1#*@}
	render_w=${render_size%x*} render_h=${render_size#*x}
	r_first=${render_frames%-*} r_last=${render_frames#*-}
	r_count=$((r_last - r_first + 1))
	povray_opts="+W$render_w +H$render_h +A0.3 +AM2 -D -V -GA" # as tests/demo.sh
	rdir=$work/render_${render_size}_$render_frames
}
for c in $render_cases; do
	render_use "$c"
	mkdir -p "$rdir/src"
	sed "s/^image: .*/image: {width: $render_w, height: $render_h}/" "$repo/choreos/walk.yaml" >"$rdir/src/walk.yaml"
	ln -s "$repo/choreos/library" "$rdir/src/library"
	grep -q "^image: {width: $render_w, height: $render_h}" "$rdir/src/walk.yaml" || fail "cannot resize the demo"
	run_choreo -o "$rdir/scenes" -f "$render_frames" "$rdir/src/walk.yaml"
	printf '#include concat("walk_", str(frame_number, -4, 0), ".pov")\n' >"$rdir/scenes/master.pov"
done
render_use "$first_case"
# Row 6s: the longer preview through choreo-render --slurm on a private
# one-node cluster of this machine (its default MaxArraySize). On a machine
# loaded by other work the row favours Slurm: slurmstepd starts each task in
# a session of its own, which autogroup scheduling gives a share of the CPUs.
if [ "${BENCH_SLURM:-1}" = 1 ] && [ -n "$render_long" ] && command -v slurmctld >/dev/null; then
	. "$repo/tests/slurm_cluster.sh"
	if slurm_cluster_start "$work/slurm" 1001; then slurm_up=1
	else say "no Slurm row: the cluster did not start: $slurm_cluster_why"; fi
fi
render_frame_list() { seq -f '%04g' "$r_first" "$r_last"; }
# Contiguous slices of the frames for POV-Ray's animation mode: "FIRST LAST".
render_slices() { # COUNT
	awk -v a="$r_first" -v n="$r_count" -v k="$1" 'BEGIN {
		for (i = 0; i < k; i++) { f = a + int(i * n / k); l = a + int((i + 1) * n / k) - 1
			if (l >= f) print f, l } }'
}
png_count() { find "$1" -name '*.png' -size +0 2>/dev/null | wc -l; }
png_size() { # FILE: WIDTHxHEIGHT from the IHDR chunk
	od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8 }'
}
# The project's render command: tools/choreo-render -q --frames SLICE
# CHOREO.yaml (its own default job count), run in a scratch copy of the demo
# folder.
# BENCH_RENDER_CMD replaces the call; it is evaluated in that folder with
# $tool, $frames (FIRST-LAST) and $yaml (walk.yaml) set. Whatever it
# does, it must leave the slice's PNGs somewhere under the folder.
render_tool=$repo/tools/choreo-render
# With OPTIONS (--slurm), the tool with them, whatever BENCH_RENDER_CMD says.
render_project() { # DIR [OPTIONS...]
	local tool=$render_tool frames=$render_frames yaml=walk.yaml dir=$1
	shift
	(cd "$dir" && if [ -n "${BENCH_RENDER_CMD:-}" ] && [ $# = 0 ]; then eval "$BENCH_RENDER_CMD"
		else "$tool" -q "$@" --frames "$frames" "$yaml"; fi) >"$dir.log" 2>&1
}
# render_way KEY: renders the slice one way into a fresh folder, adds "fps".
render_way() {
	local key=$1 out=$rdir/png_$1
	fresh "$out" "$rdir/proj_$1"
	mkdir -p "$out"
	case $key in
	naive)
		timeit /usr/bin/time -f '%U %S' -o "$rdir/naive.cpu" bash -c '
			cd "$1" && for f in $(seq -f "%04g" "$2" "$3"); do
				povray +Iwalk_$f.pov +O"$4/walk_$f.png" $5 >/dev/null 2>&1 || exit 1
			done' naive "$rdir/scenes" "$r_first" "$r_last" "$out" "$povray_opts" ;;
	frames_j1x | frames_j2x)
		local j=$nproc; [ "$key" = frames_j2x ] && j=$((2 * nproc))
		timeit bash -c 'render_frame_list | (cd "$1" && parallel --will-cite -j "$2" --halt now,fail=1 \
			"povray +Iwalk_{}.pov +O$3/walk_{}.png $4 >/dev/null 2>&1")' \
			frames "$rdir/scenes" "$j" "$out" "$povray_opts" ;;
	slices_j1x | slices_j2x)
		local j=$nproc; [ "$key" = slices_j2x ] && j=$((2 * nproc))
		timeit bash -c 'render_slices "$2" | (cd "$1" && parallel --will-cite -j "$2" --colsep " " --halt now,fail=1 \
			"povray +Imaster.pov +O$3/s{1}_.png +KFI{1} +KFF{2} $4 >/dev/null 2>&1")' \
			slices "$rdir/scenes" "$j" "$out" "$povray_opts" ;;
	project)
		out=$rdir/proj_$1
		cp -r "$rdir/src" "$out"
		timeit render_project "$out" ;;
	slurm)
		out=$rdir/proj_$1
		cp -r "$rdir/src" "$out"
		timeit render_project "$out" --slurm ;;
	esac
	local rc=$? n
	n=$(png_count "$out")
	if [ $rc -ne 0 ] || [ "$n" -ne "$r_count" ]; then
		say "render $key: exit $rc, $n of $r_count PNGs (not counted)"
		[ "$key" = project ] && [ -f "$out.log" ] && tail -n 5 "$out.log" >&2
		return 1
	fi
	local first size
	first=$(find "$out" -name '*.png' | head -n 1)
	size=$(png_size "$first")
	[ "$size" = "$render_size" ] || { say "render $key: PNGs are $size, not $render_size (not counted)"; return 1; }
	add "fps_${key}$(case_key)" "$(div "$r_count" "$((us))e-6")"
	rm -rf "$out" "$out.log"
}
# Keys of the first case as they always were; of another, with _WxH, and
# _Nf when it has other frames.
case_key() {
	[ "$render_case" != "$first_case" ] || return 0
	printf '_%s' "$render_size"
	[ "$render_frames" = "${first_case#*@}" ] || printf '_%df' "$r_count"
}
export -f render_frame_list render_slices
export r_first r_last r_count

# --- the rounds -------------------------------------------------------------

: >"$work/samples"
phase setup
render_ways="project frames_j1x frames_j2x slices_j2x"
for round in $(seq 1 "$rounds"); do
	say "round $round of $rounds"

	# 1. floor: choreo writing N frames vs the same bytes by a plain copy;
	# each twice a round, in the order C P R R P C, the faster of its two runs
	# kept. On this ext4 (mounted with discard, in a VM) the first writer after
	# a GB of files was deleted is often slowed, whoever it is; the order gives
	# each writer one run after another's deletion and one after its own or
	# the copy's, and a single stall does not decide the round.
	t_choreo="" t_one="" t_plain="" t_rename="" checked=0
	for way in choreo one plain rename rename plain one choreo; do
		fresh "$work/floor/out"
		case $way in
		choreo)
			timeit run_choreo -o "$work/floor/out" -f "$floor_list" "$floor_yaml"
			t_choreo=$(min_of "$t_choreo" "$us"e-6)
			if [ "$round$checked" = 10 ]; then
				diff -r -q "$work/floor/src" "$work/floor/out" >/dev/null ||
					fail "choreo's output differs between two runs: the floor would copy other bytes"
				checked=1
			fi ;;
		one) # one writing process (-j 1)
			timeit run_choreo -j 1 -o "$work/floor/out" -f "$floor_list" "$floor_yaml"
			t_one=$(min_of "$t_one" "$us"e-6) ;;
		plain)
			t=$("$work/bin/floor" "$work/floor/src" "$work/floor/out") || fail "floor failed"
			[ "$(file_bytes "$work/floor/out")" = "$floor_files" ] || fail "floor wrote other files or bytes"
			t_plain=$(min_of "$t_plain" "$t") ;;
		rename)
			t=$("$work/bin/floor" --rename "$work/floor/src" "$work/floor/out") || fail "floor failed"
			t_rename=$(min_of "$t_rename" "$t") ;;
		esac
	done
	fresh "$work/floor/out"
	add floor_choreo_s "$t_choreo"
	add floor_bytes_per_s "$(div "$floor_bytes" "$t_plain")"
	add floor_plain_s "$t_plain"
	add floor_rename_s "$t_rename"
	add floor "$(div "$t_choreo" "$t_plain")"
	add floor_one_s "$t_one"
	add floor_one "$(div "$t_one" "$t_plain")"
	add floor_vs_rename "$(div "$t_choreo" "$t_rename")"

	phase floor
	# 2. parse: choreo's time for one frame vs POV-Ray's own Parse Time.
	for size in b1k b10k; do
		yaml=$work/$size/synth.yaml
		rm -f "$work/$size/frame.pov"
		timeit run_choreo --stdout -f "$parse_frame" "$yaml" >"$work/$size/frame.pov"
		t_a=$us
		m_var=parse_m_$size m=${!m_var}
		fresh "$work/$size/out"
		# one writing process: a frame's cost, not the throughput of -j
		timeit /usr/bin/time -f '%U %S' -o "$work/$size/cpu" "$choreo" -q -j 1 -o "$work/$size/out" -f "0-$((m - 1))" "$yaml" ||
			fail "choreo failed on $size"
		t_b=$(div "$us" "$m")
		t_c=$(awk -v m="$m" '{ printf "%.9g", $1 / m }' "$work/$size/cpu")
		fresh "$work/$size/out"
		p=$(povray_parse "$work/$size/frame.pov")
		[ -n "$p" ] || fail "no Parse Time from POV-Ray for $size"
		bytes=$(wc -c <"$work/$size/frame.pov")
		add "parse_a_$size" "$(div "$t_a"e-6 "$p")"
		add "parse_b_$size" "$(div "$t_b"e-6 "$p")"
		add "parse_c_$size" "$(div "$t_c" "$p")"
		add "parse_io_$size" "$(div "$(div "$bytes" "$(awk '$1 == "floor_bytes_per_s" { v = $2 } END { print v }' "$work/samples")")" "$p")"
		add "choreo_a_${size}_s" "$t_a"e-6
		add "choreo_b_${size}_s" "$t_b"e-6
		add "choreo_c_${size}_s" "$t_c"
		add "povray_parse_${size}_s" "$p"
	done

	phase parse
	# 3. seek: frame 1,000,000 of the long script vs frame 1.
	seek_rows seek "$work/long/synth.yaml" 1000000 f1m
	# 3'. seek in one action of 100,000 SubActions a bone: its frame 99,999
	# vs frame 1, the same way.
	seek_rows seek_action "$work/subactions/subactions.yaml" 99999 fend

	# 3''' and 10. pins and props: a frame with four pins / without, and seek with
	# them and a prop attached 10,000 times (CPU time: tests/bench/pins.sh).
	read -r r_pins r_seek t_bare t_pinned t_p1 t_p1m <<<"$("$repo/tests/bench/pins.sh" --once "$choreo" "$work/pins")"
	[ -n "$t_p1m" ] || fail "pins.sh --once"
	add pins "$r_pins"
	add pins_bare_s "$t_bare"
	add pins_pinned_s "$t_pinned"
	add seek_props "$r_seek"
	add seek_props_f1_s "$t_p1"
	add seek_props_f1m_s "$t_p1m"
	# 3'' and 9. layers: a frame with two layers on every character vs none
	# (in one process), and seek with layers (tests/bench/layers.sh).
	read -r l_plain l_layered l_f1 l_f1m <<<"$("$repo/tests/bench/layers.sh" --once "$choreo" "$work/layers")"
	add layers_frame "$(div "$l_layered" "$l_plain")"
	add layers_plain_s "$l_plain"
	add layers_layered_s "$l_layered"
	add seek_layers "$(div "$l_f1m" "$l_f1")"
	add seek_layers_f1_s "$l_f1"
	add seek_layers_f1m_s "$l_f1m"

	phase seek
	# 8. import: choreo import of CMU 131_01 against a plain read of its numbers
	read -r t_import t_read <<<"$("$repo/tests/bench/import.sh" --once "$choreo" "$work/import")"
	add import "$(div "$t_import" "$t_read")"
	add import_s "$t_import"
	add import_read_s "$t_read"
	phase import
	# 4. scaling: the cost of a frame inside a run, per drawn bone: (time of
	# M frames - time of 1 frame) / (M - 1) / bones. Again written to a tmpfs
	# (informative): choreo's own cost, without the file system's.
	for where in disk shm; do
		[ $where = shm ] && [ -z "$shm" ] && continue
		for size in b1k b100k; do
			yaml=$work/$size/synth.yaml
			out=$work/$size/out
			[ $where = shm ] && out=$shm/$size
			m_var=scale_m_$size m=${!m_var}
			bones=${size#b}; bones=${bones%k}000
			fresh "$out"
			timeit run_choreo -j 1 -o "$out" -f 0 "$yaml"
			t1=$us
			fresh "$out"
			timeit run_choreo -j 1 -o "$out" -f "0-$((m - 1))" "$yaml"
			tm=$us
			fresh "$out"
			add "bone_${size}_${where}_ns" "$(awk -v a="$tm" -v b="$t1" -v m="$m" -v n="$bones" 'BEGIN { printf "%.6g", (a - b) * 1000 / (m - 1) / n }')"
		done
		key=scaling; [ $where = shm ] && key=scaling_shm
		add $key "$(div "$(awk -v k="bone_b100k_${where}_ns" '$1 == k { v = $2 } END { print v }' "$work/samples")" \
			"$(awk -v k="bone_b1k_${where}_ns" '$1 == k { v = $2 } END { print v }' "$work/samples")")"
	done

	phase scaling
	# 5. memory: peak RSS writing 10,000 frames vs 10 frames.
	for n in 10 10000; do
		fresh "$work/mem/out"
		/usr/bin/time -f '%M' -o "$work/mem/rss_$n" "$choreo" -q -o "$work/mem/out" -f "0-$((n - 1))" "$work/mem/synth.yaml" ||
			fail "choreo failed on the memory choreography"
	done
	fresh "$work/mem/out"
	add rss_10_kb "$(tail -n 1 "$work/mem/rss_10")"
	add rss_10000_kb "$(tail -n 1 "$work/mem/rss_10000")"
	add memory "$(div "$(tail -n 1 "$work/mem/rss_10000")" "$(tail -n 1 "$work/mem/rss_10")")"

	phase memory
	# 7. complexity: --check at 10x the input / at 1x, in CPU time.
	"$repo/tests/bench/complexity.sh" run "$work/complexity" "$choreo" 1 >"$work/complexity.round" ||
		fail "complexity.sh run"
	while read -r kind ratio c1 c10 w1 w10; do
		add "complexity_$kind" "$ratio"
		add "complexity_${kind}_1x_s" "$c1"
		add "complexity_${kind}_10x_s" "$c10"
	done <"$work/complexity.round"

	phase complexity
	# 6. render throughput: frames per second, each way, vs the naive loop,
	# and the project's against the ceiling: all cores busy at the naive
	# loop's CPU per frame, fps x CPU per frame / cores.
	for c in $render_cases; do
		render_use "$c"
		sk=$(case_key)
		render_way naive || continue
		cpu=$(awk '{ print $1 + $2 }' "$rdir/naive.cpu")
		add "naive_cpu_s$sk" "$cpu"
		naive=$(awk -v k="fps_naive$sk" '$1 == k { v = $2 } END { print v }' "$work/samples")
		ways=$render_ways
		[ -z "$sk" ] || ways=project
		[ "$slurm_up" = 0 ] || [ "$render_frames" != "$render_long" ] || ways+=" slurm"
		for way in $ways; do
			render_way "$way" || continue
			last=$(awk -v k="fps_$way$sk" '$1 == k { v = $2 } END { print v }' "$work/samples")
			add "render_$way$sk" "$(div "$last" "$naive")"
			[ "$way" = project ] && add "ceiling_project$sk" \
				"$(awk -v f="$last" -v c="$cpu" -v n="$r_count" -v p="$nproc" 'BEGIN { printf "%.6g", f * c / n / p }')"
			[ "$way" = slurm ] && add "slurm_vs_project$sk" \
				"$(div "$last" "$(awk -v k="fps_project$sk" '$1 == k { v = $2 } END { print v }' "$work/samples")")"
		done
	done
	render_use "$first_case"
	phase render
done

# Instruction counts (user space, deterministic) for the scaling figure: the
# instructions of M frames minus those of 1 frame, per bone.
callgrind_ir() { # YAML FRAMES: instructions of choreo writing FRAMES
	fresh "$work/cg"
	valgrind --tool=callgrind --callgrind-out-file=/dev/null "$choreo" -q -j 1 -o "$work/cg" -f "$2" "$1" 2>&1 |
		sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
}
if [ "${BENCH_CALLGRIND:-1}" = 1 ] && command -v valgrind >/dev/null; then
	say "counting instructions (callgrind)"
	a1=$(callgrind_ir "$work/b1k/synth.yaml" 0) a2=$(callgrind_ir "$work/b1k/synth.yaml" 0-100)
	b1=$(callgrind_ir "$work/b100k/synth.yaml" 0) b2=$(callgrind_ir "$work/b100k/synth.yaml" 0-2)
	fresh "$work/cg"
	ir_b1k=$(awk -v a="$a1" -v b="$a2" 'BEGIN { printf "%.1f", (b - a) / 100 / 1000 }')
	ir_b100k=$(awk -v a="$b1" -v b="$b2" 'BEGIN { printf "%.1f", (b - a) / 2 / 100000 }')
	ir_ratio=$(div "$ir_b100k" "$ir_b1k")
	phase callgrind
else
	ir_b1k=- ir_b100k=- ir_ratio=-
fi

# 11. motion blur: a frame of N samples against a frame, both rendered by
# choreo-render (tests/bench/blur.sh, its own interleaved rounds; runs alone
# too). BENCH_BLUR=0 leaves it out.
blur_samples=4
if [ "${BENCH_BLUR:-1}" != 0 ]; then
	say "motion blur, $rounds rounds"
	"$repo/tests/bench/blur.sh" "$choreo" "$rounds" "$blur_samples" >"$work/blur.out" ||
		fail "tests/bench/blur.sh failed"
	while read -r _ _ ratio plain blurred mean wall wall_plain wall_blurred; do
		add blur "$ratio"; add blur_plain_s "$plain"; add blur_s "$blurred"; add blur_mean_s "$mean"
		add blur_wall "$wall"; add blur_wall_plain_s "$wall_plain"; add blur_wall_s "$wall_blurred"
	done <"$work/blur.out"
	phase blur
fi

# --- the report -------------------------------------------------------------

misses=0 counting=1
verdict() { # VALUE OP TARGET
	awk -v v="$1" -v op="$2" -v t="$3" 'BEGIN {
		if (v == "-") { print "n/a"; exit }
		ok = op == "<=" ? v + 0 <= t + 0 : v + 0 >= t + 0
		print ok ? "met" : "MISSED" }'
}
rows=()
row() { # LABEL KEY OP TARGET DETAIL
	local s v
	read -r med min max n <<<"$(stats "$2")"
	v=$(verdict "$med" "$3" "$4")
	[ "$v" = MISSED ] && [ "$counting" = 1 ] && misses=$((misses + 1))
	[ "$v" = MISSED ] && [ "$counting" = 0 ] && v="not met (informative)"
	[ "$n" = 0 ] && v="not measured"
	rows+=("$(printf '| %s | %s | %s | %s | %s %s | %s | %s |' "$1" "$med" "$min" "$max" "$3" "$4" "$v" "$5")")
}
ms() { awk -v v="$(median "$1")" 'BEGIN { if (v == "-") print "-"; else printf "%.3g ms\n", v * 1000 }'; }
sec() { awk -v v="$(median "$1")" 'BEGIN { if (v == "-") print "-"; else printf "%.3g s\n", v }'; }
fps() { awk -v v="$(median "$1")" 'BEGIN { if (v == "-") print "-"; else printf "%.3g fps\n", v }'; }

row "1 floor (choreo / plain copy)" floor "<=" 2.5 \
	"choreo $(sec floor_choreo_s), copy $(sec floor_plain_s) for $floor_frames frames, $((floor_bytes / 1048576)) MiB"
counting=0
row "1'' floor, one writing process (choreo -j 1 / plain copy)" floor_one "<=" 2.5 \
	"choreo -j 1 $(sec floor_one_s) (row 1: choreo's default, -j the processors; informative)"
row "1' floor (choreo / copy with rename)" floor_vs_rename "<=" 2.5 \
	"copy with temp + rename $(sec floor_rename_s) (choreo renames too; informative)"
counting=1
row "2a parse, 1,000 bones, one process" parse_a_b1k "<=" 0.005 \
	"choreo --stdout -f $parse_frame $(ms choreo_a_b1k_s), POV-Ray Parse Time $(ms povray_parse_b1k_s)"
row "2b parse, 1,000 bones, in a run" parse_b_b1k "<=" 0.005 \
	"choreo $(ms choreo_b_b1k_s) a frame ($parse_m_b1k frames / $parse_m_b1k)"
counting=0
row "2c parse, 1,000 bones, user CPU in a run" parse_c_b1k "<=" 0.005 \
	"choreo $(ms choreo_c_b1k_s) of user CPU a frame (no kernel time: the writing left out; informative)"
counting=1
row "2a parse, 10,000 bones, one process" parse_a_b10k "<=" 0.005 \
	"choreo --stdout -f $parse_frame $(ms choreo_a_b10k_s), POV-Ray Parse Time $(ms povray_parse_b10k_s)"
row "2b parse, 10,000 bones, in a run" parse_b_b10k "<=" 0.005 \
	"choreo $(ms choreo_b_b10k_s) a frame ($parse_m_b10k frames / $parse_m_b10k)"
counting=0
row "2c parse, 10,000 bones, user CPU in a run" parse_c_b10k "<=" 0.005 \
	"choreo $(ms choreo_c_b10k_s) of user CPU a frame (informative)"
row "2io I/O floor alone, 1,000 bones" parse_io_b1k "<=" 0.005 \
	"the plain copy's time for the frame's bytes / Parse Time: the best (b) can be while writing files"
row "2io I/O floor alone, 10,000 bones" parse_io_b10k "<=" 0.005 \
	"the same at 10,000 bones (informative)"
counting=1
row "3 seek (frame 1,000,000 / frame 1)" seek "<=" 1.2 \
	"$(ms seek_f1m_s) / $(ms seek_f1_s), --stdout, one process each"
row "3' seek in an action (frame 99,999 / frame 1)" seek_action "<=" 1.2 \
	"$(ms seek_action_fend_s) / $(ms seek_action_f1_s), one action of 100,000 SubActions a bone"
us() { awk -v v="$(median "$1")" 'BEGIN { if (v == "-") print "-"; else printf "%.3g us\n", v * 1e6 }'; }
row "10 pins (a frame with four pins / without)" pins "<=" 1.2 \
	"$(us pins_pinned_s) / $(us pins_bare_s) of CPU a frame of --poses, one character of 60 bones, 20,000 frames"
row "3''' seek with pins and props (frame 1,000,000 / frame 1)" seek_props "<=" 1.2 \
	"$(ms seek_props_f1m_s) / $(ms seek_props_f1_s) of CPU, --stdout: the long script, four pins, a prop attached 10,000 times"
row "3'' seek with layers (frame 1,000,000 / frame 1)" seek_layers "<=" 1.2 \
	"$(ms seek_layers_f1m_s) / $(ms seek_layers_f1_s), the script of 100,000 entries with two layers, one of 100,000 entries"
row "9 layers, per frame (two on every character / none)" layers_frame "<=" 1.3 \
	"$(ms layers_layered_s) / $(ms layers_plain_s) of CPU a frame (pose and scene text, one process), 20 characters of 50 bones"
row "4 scaling (per bone, 100,000 / 1,000)" scaling "<=" 1.3 \
	"$(median bone_b100k_disk_ns) / $(median bone_b1k_disk_ns) ns a bone; instructions: $ir_b100k / $ir_b1k a bone = $ir_ratio"
if [ -n "$shm" ]; then
	counting=0
	row "4' scaling, written to a tmpfs" scaling_shm "<=" 1.3 \
		"$(median bone_b100k_shm_ns) / $(median bone_b1k_shm_ns) ns a bone: choreo without the file system (informative)"
	counting=1
fi
row "5 memory (RSS 10,000 / 10 frames)" memory "<=" 1.2 \
	"$(median rss_10000_kb) / $(median rss_10_kb) KiB"
for kind in lights characters anchors bones declares; do
	case $kind in
	lights) what="10,000 vs 100,000 named lights" ;;
	characters) what="10,000 vs 100,000 characters" ;;
	anchors) what="10,000 vs 100,000 anchors, their names in one bucket of a 1024-bucket FNV-1a table" ;;
	bones) what="10,000 vs 100,000 distinct bone names, each a would-be substitute" ;;
	declares) what="0.3 vs 3 million #declares in one include, 256 shapes among the last" ;;
	esac
	row "7 complexity, $kind (10x / 1x)" "complexity_$kind" "<=" 12 \
		"--check CPU time $(sec "complexity_${kind}_10x_s") / $(sec "complexity_${kind}_1x_s"): $what"
done
for c in $render_cases; do
	render_use "$c"
	sk=$(case_key) what="6 render at $render_size"
	[ "$render_frames" = "${first_case#*@}" ] || what="$what, $r_count frames"
	row "$what (project / ceiling)" "ceiling_project$sk" ">=" 0.9 \
		"$(fps "fps_project$sk") vs $(fps "fps_naive$sk") for the naive loop, $(sec "naive_cpu_s$sk") of its CPU for $r_count frames on $nproc cores"
done
if [ "$slurm_up" = 1 ]; then
	render_use "${first_case%@*}@$render_long"
	sk=$(case_key)
	row "6s render on Slurm at $render_size, $r_count frames (Slurm / project)" "slurm_vs_project$sk" ">=" 0.8 \
		"$(fps "fps_slurm$sk") vs $(fps "fps_project$sk") here, one node of $nproc CPUs: choreo-render --slurm against its local render"
fi
render_use "$first_case"
counting=0 # the 6' rows show what is reachable; the target is the project's
row "6' render (project / naive loop)" render_project ">=" 3 \
	"$(fps fps_project) vs $(fps fps_naive) (informative: the ceiling differs by size)"
row "6' parallel -j $nproc, one povray a frame" render_frames_j1x ">=" 3 "$(fps fps_frames_j1x)"
row "6' parallel -j $((2 * nproc)), one povray a frame" render_frames_j2x ">=" 3 "$(fps fps_frames_j2x)"
row "6' parallel -j $((2 * nproc)), animation slices" render_slices_j2x ">=" 3 "$(fps fps_slices_j2x) ($((2 * nproc)) slices, +KFI/+KFF)"
counting=1
row "11 motion blur, $blur_samples samples a frame (blurred / plain render, CPU)" blur "<=" "$blur_samples.5" \
	"choreo-render, frames 40-47 at 320x240: $(sec blur_s) of CPU against $(sec blur_plain_s) without blur; wall $(sec blur_wall_s) against $(sec blur_wall_plain_s), a ratio of $(median blur_wall); choreo-mean $(ms blur_mean_s) a frame"
counting=0
row "8 import of 131_01 (choreo import / plain read)" import "<=" 10 \
	"$(ms import_s) / $(ms import_read_s): 995 frames of 31 joints to four YAML files (informative)"
naive_cpu=$(median naive_cpu_s)
naive_wall=$(awk -v f="$(median fps_naive)" -v n="$r_count" 'BEGIN { if (f + 0 <= 0) print 0; else print n / f }')
bound=$(awk -v w="$naive_wall" -v c="$naive_cpu" -v p="$nproc" 'BEGIN { if (c > 0) printf "%.2f", w / (c / p); else printf "-" }')

header='| figure | median | min | max | target | verdict | what was measured (medians) |'
rule='|---|---|---|---|---|---|---|'
table=$(printf '%s\n%s\n' "$header" "$rule"; printf '%s\n' "${rows[@]}")
elapsed=$(((${EPOCHREALTIME/./} - t_start) / 1000000))

printf '\n%s\n\n' "$table"
printf 'render: ceiling on %s cores from the naive loop'"'"'s CPU (%.3g s CPU, %.3g s wall for %d frames): %sx\n' \
	"$nproc" "$naive_cpu" "$naive_wall" "$r_count" "$bound"
phases=$(for k in floor parse seek import scaling memory complexity render callgrind blur; do [ -n "${phase_s[$k]:-}" ] && printf '%s %ss, ' "$k" "$((phase_s[$k] / 1000000))"; done)
printf 'bench: %d rounds in %d s (%s); written to BENCH.md\n' "$rounds" "$elapsed" "${phases%, }"

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
mem=$(awk '/^MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)
fs=$(df -PT "$work" | awk 'NR == 2 { print $2 " (" $1 ", mounted on " $7 ")" }')
rev=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git -C "$repo" status --porcelain -- generator 2>/dev/null | grep -q . && echo ", generator/ with uncommitted changes")
{
	cat <<EOF
# Benchmark

Written by \`tests/bench/bench.sh\` on $started ($elapsed s, $rounds rounds). Every figure is the median
of $rounds interleaved rounds (each round runs every measurement once, in turn; a ratio is formed
inside one round), with the min and max over the rounds.

$table

Render ceiling: the naive loop used $(printf '%.3g' "$naive_cpu") s of CPU for $r_count frames in $(printf '%.3g' "$naive_wall") s of
wall time; with every one of the $nproc cores busy the best possible throughput is ${bound}x the naive loop
at this resolution (CPU per frame grows with the image, the per-invocation idle does not).

## Machine

- \`uname -a\`: $(uname -a)
- cores (nproc): $nproc; CPU: $cpu
- memory: $mem
- output folder: \`$work\` on $fs
- choreo: $("$choreo" --version 2>/dev/null) from commit $rev$dirty, binary \`$given\` (copied before the run)
- $(povray --version 2>&1 | grep -m1 '^POV-Ray'), $(parallel --version 2>/dev/null | head -n 1)

## How each figure was measured

Wall times are taken by bash's \`EPOCHREALTIME\` around each process (microseconds). Every output
folder is deleted and \`sync\` run before each timed run, so that every run writes fresh files and
none pays for another's write-back.

1. **floor**: \`choreo -o DIR -f $floor_list\` (its default job count: a writing process for each
   core) on \`synth.sh 20 60 20000 2000\` (20 characters of 60
   bones, a 20,000-frame choreography, scripts of 2,000 entries; $floor_frames frames written, chosen to
   stay near 1.2 GB) ÷ \`tests/bench/floor\` writing the same files (the output of a run made before
   the rounds, checked byte for byte against round 1's run, read into memory untimed) to a fresh
   folder in the same file system: mkdir, then per file \`open(O_CREAT|O_EXCL)\`, one \`write\`,
   \`close\`, no rename; its own clock around the writing only. Row 1' divides by the same copy
   writing each file to a temporary name and renaming it into place, as choreo does. Each of the
   three runs twice a round, in the order choreo, copy, copy with rename, copy with rename, copy,
   choreo, and the faster of its two runs is kept: here the first writer after a GB of files was
   deleted is often slowed (up to 2x for the copy), whoever it is, and that order gives each one
   run after another writer's deletion and one after its own or a copy's.
   Row 1'' is choreo with one writing process (\`-j 1\`), twice a round beside the others.
2. **parse**: POV-Ray's "Parse Time" from its report of \`povray +W1 +H1 -D -F +IFILE +Lshapes\`
   on frame $parse_frame of \`synth.sh 20 50 2000 200\` (1,000 bones) and of \`synth.sh 200 50 2000 200\`
   (10,000 bones), the file choreo wrote in the same round. choreo's time two ways: (a) one
   process, \`choreo --stdout -f $parse_frame\` to a fresh file, start to exit (loading included); (b)
   inside a run: \`choreo -j 1 -o DIR -f 0-M\` (one writing process: what a frame costs) over M = $parse_m_b1k and $parse_m_b10k frames (about 245 MB each), total ÷ M.
   The target 0.005 is read as (b): the cost of scene text per frame against POV-Ray's cost of
   parsing it; (a) adds loading the YAML and the process start, paid once per farm job, and
   cannot be near 0.005 (a process start alone is about 1 ms). Informative rows: (c) the user CPU
   time of run (b) ÷ M (\`/usr/bin/time %U\`: choreo's own work, the kernel's writing left out), and
   "2io", the plain copy's time for the frame's bytes (at the copy's throughput measured in the
   same round) ÷ Parse Time: the best ratio (b) can reach while frames are written to files.
3. **seek**: \`synth.sh 1 60 1100000 100000 b6,b12\` (one character, a script of 100,000 entries,
   1,100,000 frames, its path following the ends of two chains while its heading turns 90 degrees); \`choreo --stdout -f 1000000\` ÷ \`choreo --stdout -f 1\`, one process each, both
   to a file; three alternating pairs a round, summed.
   Row 3' is the same measure in one long action: \`tests/bench/subactions.sh\` (a figure of two
   bones whose action has 100,000 SubActions a bone, each one frame: two rotation triples and a
   translation, or a swivel with an ease pair), its frame 99,999 ÷ its frame 1.
   Row 3'' is the same as 3 with two layers (\`synth.sh ... b6,b12 2\`): a replace over a chain
   the path does not follow, its weight keyed over all the frames and its script of 100,000
   entries, and an add of sway repeated over all the frames.
9. **layers**: the CPU time of a frame, its pose and its scene text in one process
   (\`tests/bench/layers.c\`, frames 0-199, so that loading does not count), of \`synth.sh 20 50 2000
   200 "" 2\` (20 characters of 50 bones, each with the two layers of 3'') ÷ the same without
   layers, one pass of each a round. \`tests/bench/layers.sh CHOREO\` measures rows 3'' and 9 alone.
11. **motion blur**: \`tools/choreo-render -q -f 40-47\` of the demo at 320x240 with
   \`--motion-blur $blur_samples,0.5\` ÷ without, in fresh folders, the order alternating
   a round: the CPU time of choreo-render and all it runs (POV-Ray at 16 bits, choreo-mean),
   user and system, which other work on the machine leaves alone; the wall times beside it.
   What a blurred frame costs in frames of render time (target: at most N + 0.5).
   \`tests/bench/blur.sh CHOREO\` measures this row alone.
8. **import**: \`choreo import -o DIR --fps 120 choreos/mocap/scaled_131_01.bvh\` (CMU 131_01 in
   metres, 995 frames of 31 joints, into a fresh folder: the class, figure, action and
   choreography written through libyaml's emitter) ÷ a plain read of the same numbers
   (\`tests/bench/bvhread.c\`: the file into memory, every number through strtod), one of each a
   round. \`tests/bench/import.sh CHOREO\` measures this row alone.
4. **scaling**: the cost of one frame inside a run of one writing process (\`-j 1\`), (time of
   \`-f 0-M\` − time of \`-f 0\`) ÷ M,
   per drawn bone, at 100,000 bones (\`synth.sh 2000 50 2000 20\`, M = $((scale_m_b100k - 1))) ÷ at 1,000 bones (M = $((scale_m_b1k - 1))),
   written to files (the same ~245 MB both ways). Wall time, file writing included. Beside it,
   user-space instructions per bone from \`valgrind --tool=callgrind\` (2 frames minus 1 at
   100,000 bones, 101 minus 1 at 1,000), which are exact but do not see the cache or the kernel.
   Row 4' is the same pair of runs written to a tmpfs (\`/dev/shm\`): choreo's own cost per bone,
   without the file system's cost of large files.
5. **memory**: \`/usr/bin/time -f %M\` (peak RSS) of \`choreo -o DIR -f 0-9999\` ÷ \`-f 0-9\` on
   \`synth.sh 2 60 10000 1000\` (120 bones a frame, 10,000 frames).
6. **render**: the demo \`choreos/walk.yaml\` with its image reduced to $render_size, frames
   $render_frames ($r_count frames); the same at each size and frames of the other 6 rows
   (${render_cases% }), naive loop and project only; POV-Ray options \`$povray_opts\` (those of tests/demo.sh); frames per
   second, ÷ the naive loop's in the same round. The naive loop is a shell \`for\` of one
   \`povray +Iwalk_NNNN.pov\` per frame over scenes written before the rounds. The project's render
   command is \`tools/choreo-render -q --frames FRAMES walk.yaml\` (its default job count) in a
   fresh copy of the demo folder (or \`BENCH_RENDER_CMD\`), timed from its start (it runs choreo
   itself) to its exit, counted only when it leaves $r_count PNGs of $render_size. The 6' rows show what is
   reachable with GNU parallel alone: one povray per frame with as many jobs as cores and twice as
   many, and POV-Ray's animation mode over $((2 * nproc)) contiguous slices (\`+KFI/+KFF\`, a master
   scene that includes \`walk_\` + frame_number), $((2 * nproc)) jobs. The ceiling is the naive loop's wall time
   ÷ (its CPU time ÷ cores).
7. **complexity**: \`choreo --check\` at 10 times the input ÷ at 1 time, for each kind of
   \`tests/bench/complexity.sh\`: lights, characters, YAML anchors whose names all fall into one
   bucket of a 1024-bucket FNV-1a table, distinct bone names (characters of 100 substituted
   figures of 99 bones), and 0.3 vs 3 million \`#declare\`s with a 256-bone figure whose shapes are
   among the last declared. Linear is 10. Measured in CPU time (user + system, \`/usr/bin/time\`),
   one run of each a round: the wall time of a process that runs for seconds on a shared
   machine measures the others' load as much as its own work.

The machine is shared: the load average was $load_before before the run and $(cut -d' ' -f1-3 /proc/loadavg) after it
($nproc cores). Other work running at the same time slows both sides of a ratio alike only when it
is steady; that is why each ratio is formed within a round and the median taken.
EOF
} >"$repo/BENCH.md"

if [ "${BENCH_STRICT:-0}" = 1 ] && [ "$misses" -gt 0 ]; then
	exit 1
fi
exit 0
