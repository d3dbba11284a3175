#!/bin/bash
# Output faults: a full disk, an unwritable folder, hostile paths in
# the output folder. Each must end in exit status 3 with the system's message,
# leave no temporary file (.choreo-*.tmp), damage no frame that was there
# before, never leave a truncated frame, and never write outside the output
# folder.
#
#   tests/faults.sh CHOREO
#
#   (a) --stdout, --poses and --info into /dev/full (and a closed stdout)
#   (b) a 256 KiB tmpfs filled so that the run fails at every point of the
#       output in turn (the include file, rewritten frames, new frames)
#   (c) an unwritable output folder: chmod 555 run as nobody, chattr +i,
#       a read-only bind mount; each where it works, skipped where not
#   (d) planted symlinks, a hard link, a FIFO, a folder and dangling
#       temporary-name symlinks in the output folder
#   (e) -o naming a regular file, or nothing (-o '')
#   (f) choreo import: its four files all or none, on a full disk (a fresh
#       library, and --force over an earlier take) and into a blocked folder
#   (g) choreo --batches: the master scenes all or none, on a full disk
#
# Needs root for (b), (c) as root and the mounts; skips those cases, saying
# why, otherwise. Messages are compared under LC_ALL=C.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/faults.sh CHOREO}
use_choreo faults
export LC_ALL=C
shapes=${CHOREO_SHAPES:-$root/shapes}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-faults.XXXXXX") || exit 2
chmod 755 "$tmp" # (c) runs choreo as nobody, who must reach the kit
mounts=() immutable=()
cleanup() {
	for f in "${immutable[@]}"; do chattr -i "$f" 2>/dev/null; done
	for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount "${mounts[i]}" 2>/dev/null; done
	chmod -R u+rwx "$tmp" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
if command -v timeout >/dev/null 2>&1; then guard="timeout 20"; else guard=; fi

show() { sed 's/^/    | /' "$1" | head -n 8; }
# reached_a_fit WHAT: a case of its own unless the sweep of WHAT, over disks
# ever less full, came to one where the run fits ($fits = 1).
reached_a_fit() {
	[ $fits = 1 ] || {
		begin "$1 sweep reaches a disk that fits"
		bad "it never fit: the sweep is too short"
		end
	}
}

# The kit: a copy of the binary beside its shapes, and the library, all
# readable by anyone (so that nobody can run it too).
kit=$tmp/kit
mkdir -p "$kit/bin" "$kit/src/a" "$kit/src/b"
cp "$choreo" "$kit/bin/choreo"
cp -r "$shapes" "$kit/shapes"
cp -r "$root/choreos" "$kit/choreos"
export CHOREO_SHAPES=$kit/shapes # wherever the binary under test lives
chmod -R a+rX "$kit"
# Two choreographies of one name (run): a is what was on disk before, b what
# the run writes. One biped; b has another camera and eight lights more, so that
# its frames take three pages of 4 KiB where a's take two: rewriting a frame
# of a then needs room, and a full disk fails on frames that were there.
walking_bobby "$kit/choreos/library" 16 2 >"$kit/src/a/run.yaml"
sed -e 's/location: \[0, 1.4, -6\]/location: [0.5, 1.5, -7]/' \
	-e 's/^lights: \[\(.*\)\]$/lights: [\1'"$(printf ', {location: [%d, 5, -3]}' 1 2 3 4 5 6 7 8)"']/' \
	"$kit/src/a/run.yaml" >"$kit/src/b/run.yaml"
a=$kit/src/a/run.yaml b=$kit/src/b/run.yaml
chmod -R a+rX "$kit"

# References, written elsewhere: every frame of a and of b.
if ! "$choreo" -q -o "$tmp/ref_a" "$a" || ! "$choreo" -q -o "$tmp/ref_b" "$b"; then
	echo "faults: FAIL reference runs: choreo could not write the test choreographies"
	echo "faults: 0 passed, 1 failed"
	exit 1
fi
ref=$tmp/ref_b
last_bone=$(grep '^// bone ' "$ref/run_0000.pov" | tail -n 1)
if cmp -s "$tmp/ref_a/run_0000.pov" "$ref/run_0000.pov"; then
	echo "faults: FAIL the two test choreographies write the same frame" && exit 1
fi

# no_temp DIR: no temporary file left (regular files only: (d) plants
# symlinks of that name on purpose).
no_temp() {
	local left
	left=$(find "$1" -name '.choreo-*' ! -type l 2>/dev/null | head -n 5)
	[ -z "$left" ] || bad "temporary files left: $(echo $left)"
}

# complete FILE: a whole frame, ending with the last bone's object line.
complete() {
	local n
	n=$(tail -c 1 "$1" | od -An -c | tr -d ' ')
	[ "$n" = '\n' ] || return 1
	[ "$(tail -n 2 "$1" | head -n 1)" = "$last_bone" ] || return 1
	tail -n 1 "$1" | grep -q '^object { .* }$'
}

# ------------------------------------------------------------------ (a)
if [ -c /dev/full ]; then
	for args in "--stdout -f 5" "--poses" "--info"; do
		begin "(a) $args into /dev/full"
		# shellcheck disable=SC2086
		$guard "$choreo" $args "$b" >/dev/full 2>"$tmp/err"
		st=$?
		[ $st = 3 ] || bad "exit status $st, expected 3"
		grep -qx "choreo: error: cannot write to 'standard output': No space left on device" "$tmp/err" ||
			{ bad "standard error lacks the system's message (No space left on device):"; show "$tmp/err"; }
		[ "$(wc -l <"$tmp/err")" = 1 ] || { bad "expected one line on standard error:"; show "$tmp/err"; }
		end
	done
else
	skip "(a) /dev/full" "/dev/full is not a character device here"
fi
begin "(a) --stdout into a closed standard output"
$guard "$choreo" --stdout -f 5 "$b" >&- 2>"$tmp/err"
st=$?
[ $st = 3 ] || bad "exit status $st, expected 3"
grep -q "standard output.*Bad file descriptor" "$tmp/err" ||
	{ bad "standard error lacks the system's message (Bad file descriptor):"; show "$tmp/err"; }
end

# ------------------------------------------------------------------ (b)
# The folder holds frames 0-9 of a (and the include file); the disk is then
# filled but for K pages, and b is written over it, all 24 frames. For every
# K, from the include file failing up to everything fitting: status 3 (or 0
# when it all fit), one message naming the file with the system's message,
# no temporary file, frames before the named one complete new ones (the
# reference's bytes), the named one and those after it as they were (a's
# bytes) or absent.
mnt=$tmp/full
mkdir -p "$mnt"
if mount -t tmpfs -o size=256k,mode=755 tmpfs "$mnt" 2>"$tmp/mount.err"; then
	mounts+=("$mnt")
	fits=0
	for k in $(seq 0 32); do
		begin "(b) full disk, $k pages free, -j $((k % 2 ? 3 : 1))"
		rm -rf "$mnt/out" "$mnt/fill" "$tmp/before"
		if ! "$choreo" -q -f 0-9 -o "$mnt/out" "$a" 2>"$tmp/err"; then
			bad "could not write the frames that exist before the run:"
			show "$tmp/err"
			end
			continue
		fi
		cp -a "$mnt/out" "$tmp/before"
		dd if=/dev/zero of="$mnt/fill" bs=4096 2>/dev/null
		truncate -s "-$((k * 4096))" "$mnt/fill"
		# one writing process, then three (-j 3: they rename in the frames' order)
		jobs=$((k % 2 ? 3 : 1))
		$guard "$choreo" -q -j $jobs -o "$mnt/out" "$b" >"$tmp/out" 2>"$tmp/err"
		st=$?
		failed_at=
		if [ $st = 0 ]; then
			fits=1
			[ -s "$tmp/err" ] && { bad "status 0 but a message:"; show "$tmp/err"; }
		elif [ $st = 3 ]; then
			failed_at=$(sed -n "s/^choreo: error: cannot write \(frame\|include file\|file\) '\([^'/]*\)': No space left on device$/\2/p" "$tmp/err")
			if [ -z "$failed_at" ] || [ "$(wc -l <"$tmp/err")" != 1 ]; then
				bad "expected one line 'choreo: error: cannot write frame|include file|file 'NAME': No space left on device', got:"
				show "$tmp/err"
			elif [ ! -e "$ref/$failed_at" ]; then
				bad "the message names '$failed_at', not a file of the run"
			fi
		else
			bad "exit status $st, expected 3 (or 0 when everything fits)"
			show "$tmp/err"
		fi
		[ -s "$tmp/out" ] && bad "wrote to standard output"
		no_temp "$mnt/out"
		# In the order choreo writes: the include file, frames 0..23, then
		# POV-Ray's animation files run.ini and run.pov.
		state=new
		[ "$failed_at" = choreo_shapes.inc ] && state=old
		for f in choreo_shapes.inc $(cd "$ref" && ls run_*.pov) run.ini run.pov; do
			[ -n "$failed_at" ] && [ "$f" = "$failed_at" ] && state=old
			file=$mnt/out/$f
			if [ $state = new ]; then
				if [ ! -f "$file" ]; then
					bad "$f is missing, though written before the failure"
				elif ! cmp -s "$file" "$ref/$f"; then
					bad "$f differs from the reference run's"
				fi
			elif [ -e "$tmp/before/$f" ]; then
				cmp -s "$file" "$tmp/before/$f" ||
					bad "$f, there before the run, was changed though the run failed before it"
			elif [ -e "$file" ]; then
				bad "$f was written after the failure"
			fi
			case $f in run_*.pov) [ ! -e "$file" ] || complete "$file" ||
				bad "$f is not a whole frame (its last lines are not '$last_bone' and its object)" ;; esac
		done
		extra=$(cd "$mnt/out" && ls -A | grep -v '^run_[0-9]*\.pov$' | grep -vx -e choreo_shapes.inc -e run.ini -e run.pov)
		[ -z "$extra" ] || bad "unexpected files in the folder: $(echo $extra)"
		end
		[ $fits = 1 ] && break
	done
	[ $fits = 1 ] || { begin "(b) the sweep reaches a disk that fits the run"; bad "it never fit: the sweep is too short"; end; }

	# A fresh folder on a disk with no room at all.
	begin "(b) full disk, fresh folder"
	rm -rf "$mnt/out" "$mnt/fill"
	dd if=/dev/zero of="$mnt/fill" bs=4096 2>/dev/null
	$guard "$choreo" -q -o "$mnt/out" "$b" 2>"$tmp/err"
	st=$?
	[ $st = 3 ] || bad "exit status $st, expected 3"
	grep -q "cannot write include file 'choreo_shapes.inc': No space left on device" "$tmp/err" ||
		{ bad "expected the include file and 'No space left on device' named:"; show "$tmp/err"; }
	no_temp "$mnt/out"
	[ -z "$(ls -A "$mnt/out" 2>/dev/null)" ] || bad "files left in the folder: $(ls -A "$mnt/out")"
	end
	umount "$mnt" && mounts=("${mounts[@]:0:${#mounts[@]}-1}")
else
	skip "(b) full disk" "cannot mount a tmpfs ($(head -n 1 "$tmp/mount.err")); run as root"
fi

# ------------------------------------------------------------------ (c)
# unwritable METHOD EXPECTED_MESSAGE RUNNER...: the folder has frame 0 of a;
# made unwritable (by the caller), b's run must end in status 3 with
# EXPECTED_MESSAGE, and leave the folder as it was.
unwritable() {
	local method=$1 want=$2 dir=$3
	shift 3
	begin "(c) unwritable folder: $method"
	(cd "$dir" && find . -printf '%p %y %s %m %T@\n' | sort && md5sum ./*) >"$tmp/c.before" 2>/dev/null
	(cd "$kit" && $guard "$@" -q -o "$dir" "$b") >"$tmp/out" 2>"$tmp/err"
	st=$?
	[ $st = 3 ] || bad "exit status $st, expected 3"
	grep -qx "choreo: error: cannot write include file 'choreo_shapes.inc': $want" "$tmp/err" ||
		{ bad "expected the system's message ($want):"; show "$tmp/err"; }
	(cd "$dir" && find . -printf '%p %y %s %m %T@\n' | sort && md5sum ./*) >"$tmp/c.after" 2>/dev/null
	cmp -s "$tmp/c.before" "$tmp/c.after" ||
		{ bad "the folder changed:"; diff "$tmp/c.before" "$tmp/c.after" | sed 's/^/    /'; }
	no_temp "$dir"
	end
}
fresh() { # DIR: a folder holding frame 0 of a
	rm -rf "$1"
	"$choreo" -q -f 0 -o "$1" "$a" && chmod -R a+rX "$1"
}

# As an unprivileged user, chmod 555 is enough. As root, run as nobody.
as_user='' who=''
if [ "$(id -u)" != 0 ]; then
	as_user=" " who="as $(id -un)"
else
	for runner in "runuser -u nobody --" "setpriv --reuid=nobody --regid=nogroup --clear-groups" \
		"setpriv --reuid=65534 --regid=65534 --clear-groups" "su nobody -s /bin/sh -c"; do
		if [ "${runner#su }" != "$runner" ]; then
			$runner "$kit/bin/choreo --version" >/dev/null 2>&1 || continue
		else
			$runner "$kit/bin/choreo" --version >/dev/null 2>&1 || continue
		fi
		as_user=$runner who="as nobody, through ${runner%% *}"
		break
	done
fi
if [ -n "$as_user" ]; then
	dir=$tmp/c555/out
	mkdir -p "$tmp/c555" && fresh "$dir" && chmod 555 "$dir" "$tmp/c555"
	if [ "${as_user#su }" != "$as_user" ]; then
		# su takes one command string
		sucmd() { $as_user "$(printf '%q ' "$kit/bin/choreo" "$@")"; }
		run_as=(sucmd)
	else
		# shellcheck disable=SC2206
		run_as=($as_user "$kit/bin/choreo")
	fi
	unwritable "chmod 555, $who" "Permission denied" "$dir" "${run_as[@]}"
	begin "(c) a new folder in an unwritable one: chmod 555"
	(cd "$kit" && $guard "${run_as[@]}" -q -o "$tmp/c555/new" "$b") >"$tmp/out" 2>"$tmp/err"
	st=$?
	[ $st = 3 ] || bad "exit status $st, expected 3"
	grep -qx "choreo: error: cannot write folder '$tmp/c555/new': Permission denied" "$tmp/err" ||
		{ bad "expected the system's message (Permission denied):"; show "$tmp/err"; }
	[ -e "$tmp/c555/new" ] && bad "the folder was made"
	end
	chmod 755 "$dir" "$tmp/c555"
else
	skip "(c) chmod 555" "no way to run as nobody (runuser, setpriv, su all failed)"
fi

if [ "$(id -u)" = 0 ]; then
	dir=$tmp/cimm/out
	mkdir -p "$tmp/cimm" && fresh "$dir"
	if chattr +i "$dir" 2>"$tmp/chattr.err"; then
		immutable+=("$dir")
		if touch "$dir/probe" 2>/dev/null; then
			rm -f "$dir/probe"
			skip "(c) chattr +i" "an immutable folder is still writable here"
		else
			unwritable "chattr +i, as root" "Operation not permitted" "$dir" "$choreo"
		fi
		chattr -i "$dir"
	else
		skip "(c) chattr +i" "chattr +i does not work on $tmp ($(head -n 1 "$tmp/chattr.err"))"
	fi

	dir=$tmp/cro/out
	mkdir -p "$tmp/cro" && fresh "$dir"
	if mount --bind "$dir" "$dir" 2>"$tmp/mount.err"; then
		mounts+=("$dir")
		if mount -o remount,bind,ro "$dir" 2>"$tmp/mount.err" && ! touch "$dir/probe" 2>/dev/null; then
			unwritable "read-only bind mount, as root" "Read-only file system" "$dir" "$choreo"
		else
			skip "(c) read-only bind mount" "cannot remount read-only ($(head -n 1 "$tmp/mount.err"))"
		fi
		umount "$dir" && mounts=("${mounts[@]:0:${#mounts[@]}-1}")
	else
		skip "(c) read-only bind mount" "cannot bind-mount ($(head -n 1 "$tmp/mount.err"))"
	fi
fi

# ------------------------------------------------------------------ (d)
# A sandbox: the choreography, files outside the output folder, and the
# output folder with traps planted in it. After the run, everything outside
# the output folder is as it was (names, types, sizes, modes, times,
# contents) and the traps are replaced by regular files, whole frames.
sandbox=$tmp/sandbox
out=$sandbox/out
mkdir -p "$out" "$sandbox/ghosts"
cp "$b" "$sandbox/run.yaml"
for n in 1 2 3 4; do echo "outside file $n, not choreo's" >"$sandbox/outside$n.txt"; done
ln -s ../outside1.txt "$out/run_0000.pov"             # relative symlink out
ln -s "$sandbox/outside2.txt" "$out/run_0001.pov"     # absolute symlink out
ln -s "$sandbox/outside3.txt" "$out/choreo_shapes.inc" # the include file too
ln "$sandbox/outside4.txt" "$out/run_0002.pov"        # a hard link
ln -s "$sandbox/ghosts/created" "$out/run_0003.pov"   # dangling: must not be created
mkfifo "$out/run_0004.pov"                            # must not block
# Temporary names, .choreo-PID-N.tmp, for the PIDs that come next: dangling
# symlinks into ghosts/, which must stay empty (O_EXCL, no following).
: &
base=$!
wait
names=()
for ((p = base + 2; p < base + 200; p++)); do
	for s in 0 1 2 3; do names+=("$sandbox/ghosts/.choreo-$p-$s.tmp"); done
done
ln -s "${names[@]}" "$out/"
snapshot() {
	(cd "$sandbox" && find . -path ./out -prune -o -printf '%p %y %s %m %T@ %l\n' | sort &&
		find . -path ./out -prune -o -type f -exec md5sum {} + | sort -k 2)
}
snapshot >"$tmp/d.before"
begin "(d) planted symlinks, hard link, FIFO and temporary names in the output folder"
(cd "$sandbox" && exec $guard "$choreo" -q -o out run.yaml) >"$tmp/out" 2>"$tmp/err" &
cpid=$!
wait $cpid
st=$?
[ $st = 0 ] || { bad "exit status $st, expected 0:"; show "$tmp/err"; }
snapshot >"$tmp/d.after"
cmp -s "$tmp/d.before" "$tmp/d.after" ||
	{ bad "something outside the output folder changed:"; diff "$tmp/d.before" "$tmp/d.after" | sed 's/^/    /'; }
for f in run_0000.pov run_0001.pov run_0002.pov run_0003.pov run_0004.pov choreo_shapes.inc; do
	if [ -L "$out/$f" ] || [ ! -f "$out/$f" ]; then
		bad "$f is not a regular file after the run"
	elif ! cmp -s "$out/$f" "$ref/$f"; then
		bad "$f differs from the reference run's"
	fi
done
[ "$(stat -c %h "$out/run_0002.pov")" = 1 ] || bad "run_0002.pov is still hard-linked to the outside file"
diff -rq "$ref" "$out" 2>&1 | grep -v "^Only in $out: \.choreo-" | grep -q . &&
	{ bad "the folder differs from the reference run's:"; diff -rq "$ref" "$out" 2>&1 | grep -v "\.choreo-" | head -n 5 | sed 's/^/    /'; }
no_temp "$out"
end
if [ "$cpid" -lt $((base + 2)) ] || [ "$cpid" -ge $((base + 200)) ]; then
	echo "faults: note: choreo ran as PID $cpid, outside the planted temporary names ($((base + 2))-$((base + 199)))"
fi

begin "(d) a folder planted where a frame goes"
rm -rf "$out" && mkdir -p "$out/run_0000.pov" && echo keep >"$out/run_0000.pov/inside"
snapshot >"$tmp/d.before"
(cd "$sandbox" && exec $guard "$choreo" -q -o out run.yaml) >"$tmp/out" 2>"$tmp/err"
st=$?
[ $st = 3 ] || bad "exit status $st, expected 3"
grep -qx "choreo: error: cannot write frame 'run_0000.pov': Is a directory" "$tmp/err" ||
	{ bad "expected the system's message (Is a directory):"; show "$tmp/err"; }
[ "$(cat "$out/run_0000.pov/inside" 2>/dev/null)" = keep ] || bad "the planted folder was changed"
snapshot >"$tmp/d.after"
cmp -s "$tmp/d.before" "$tmp/d.after" || bad "something outside the output folder changed"
no_temp "$out"
end

# ------------------------------------------------------------------ (e)
echo "a regular file, not a folder" >"$tmp/plain"
for o in plain plain/sub; do
	begin "(e) -o naming a regular file: $o"
	(cd "$tmp" && exec $guard "$choreo" -q -o "$o" "$b") >"$tmp/out" 2>"$tmp/err"
	st=$?
	[ $st = 3 ] || bad "exit status $st, expected 3"
	grep -qx "choreo: error: cannot write folder '$o': Not a directory" "$tmp/err" ||
		{ bad "expected the folder named and the system's message (Not a directory):"; show "$tmp/err"; }
	[ "$(cat "$tmp/plain")" = "a regular file, not a folder" ] || bad "the file was changed"
	left=$(cd "$tmp" && ls -A | grep '^\.choreo-')
	[ -z "$left" ] || bad "temporary files left beside it: $left"
	end
done

# An empty -o names no folder: a mistake of the command line (choreo(1):
# status 2), refused before anything is written, the same for choreo import.
for command in write import; do # choreo, choreo import
	begin "(e) choreo $command -o ''"
	mkdir "$tmp/e_empty"
	if [ $command = write ]; then
		args=(-o '' "$b")
	else
		args=(import -o '' "$root/tests/unit/fixtures/bvh/three_children.bvh")
	fi
	(cd "$tmp/e_empty" && exec $guard "$choreo" "${args[@]}") >"$tmp/out" 2>"$tmp/err"
	st=$?
	[ $st = 2 ] || bad "exit status $st, expected 2"
	grep -qx "choreo: error: empty \(library \)\?folder name for -o" "$tmp/err" ||
		{ bad "expected the empty name refused:"; show "$tmp/err"; }
	[ -z "$(ls -A "$tmp/e_empty")" ] || bad "wrote files: $(ls -A "$tmp/e_empty")"
	rm -rf "$tmp/e_empty"
	end
done

# ------------------------------------------------------------------ (f)
# import_state LIB: the files under LIB, with their bytes.
import_state() {
	(cd "$1" 2>/dev/null && find . -print | LC_ALL=C sort && find . -type f -exec md5sum {} + | LC_ALL=C sort -k 2)
}
bvh=$root/tests/unit/fixtures/bvh/three_children.bvh
# The reference: what an import writes, at the first scale and the second.
"$choreo" import -o "$tmp/f_ref1" --name t "$bvh" && "$choreo" import -o "$tmp/f_ref2" --name t --scale 2 "$bvh" ||
	{ fail "(f) reference imports failed"; summary; exit 1; }
import_state "$tmp/f_ref2" >"$tmp/f_ref2.state"
import_state "$tmp/f_ref1" >"$tmp/f_ref1.state"
if mount -t tmpfs -o size=256k,mode=755 tmpfs "$mnt" 2>"$tmp/mount.err"; then
	mounts+=("$mnt")
	for force in "" --force; do
		fits=0
		for k in $(seq 0 12); do
			begin "(f) choreo import ${force:+--force over an earlier take }onto a full disk, $k pages free"
			rm -rf "$mnt/lib" "$mnt/fill"
			[ -n "$force" ] && cp -r "$tmp/f_ref1" "$mnt/lib"
			import_state "$mnt/lib" >"$tmp/f_before"
			dd if=/dev/zero of="$mnt/fill" bs=4096 2>/dev/null
			truncate -s "-$((k * 4096))" "$mnt/fill"
			$guard "$choreo" import $force -o "$mnt/lib" --name t --scale 2 "$bvh" >"$tmp/out" 2>"$tmp/err"
			st=$?
			import_state "$mnt/lib" >"$tmp/f_after"
			if [ $st = 0 ]; then
				fits=1
				cmp -s "$tmp/f_after" "$tmp/f_ref2.state" || bad "status 0, but the library is not the new take's four files"
			elif [ $st = 3 ]; then
				grep -qx "choreo: error: cannot write .*: No space left on device" "$tmp/err" ||
					{ bad "expected the file and 'No space left on device' named:"; show "$tmp/err"; }
				cmp -s "$tmp/f_before" "$tmp/f_after" ||
					{ bad "the failed import changed the library:"; diff "$tmp/f_before" "$tmp/f_after" | head -n 8 | sed 's/^/    /'; }
			else
				bad "exit status $st, expected 3 (or 0 when it fits)"
				show "$tmp/err"
			fi
			no_temp "$mnt"
			end
			[ $fits = 1 ] && break
		done
		reached_a_fit "(f) the import"
	done
	umount "$mnt" && mounts=("${mounts[@]:0:${#mounts[@]}-1}")
else
	skip "(f) import onto a full disk" "cannot mount a tmpfs ($(head -n 1 "$tmp/mount.err")); run as root"
fi

# A blocked folder: actions/ is a file, so the third file cannot be written.
begin "(f) choreo import into a library whose actions/ is a file"
mkdir -p "$tmp/f_blocked" && echo "not a folder" >"$tmp/f_blocked/actions"
import_state "$tmp/f_blocked" >"$tmp/f_before"
$guard "$choreo" import -o "$tmp/f_blocked" --name t "$bvh" >"$tmp/out" 2>"$tmp/err"
st=$?
[ $st = 3 ] || bad "exit status $st, expected 3"
grep -qx "choreo: error: cannot write folder '$tmp/f_blocked/actions': Not a directory" "$tmp/err" ||
	{ bad "expected the folder and 'Not a directory' named:"; show "$tmp/err"; }
import_state "$tmp/f_blocked" >"$tmp/f_after"
cmp -s "$tmp/f_before" "$tmp/f_after" ||
	{ bad "the failed import changed the library:"; diff "$tmp/f_before" "$tmp/f_after" | sed 's/^/    /'; }
end

# ------------------------------------------------------------------ (g)
# Three batches' master scenes (a page each) onto a disk with K pages free:
# all three, or status 3 naming the scene and none of them left.
if mount -t tmpfs -o size=256k,mode=755 tmpfs "$mnt" 2>"$tmp/mount.err"; then
	mounts+=("$mnt")
	fits=0
	for k in $(seq 0 4); do
		begin "(g) choreo --batches onto a full disk, $k pages free"
		rm -rf "$mnt/out" "$mnt/fill" && mkdir "$mnt/out"
		dd if=/dev/zero of="$mnt/fill" bs=4096 2>/dev/null
		truncate -s "-$((k * 4096))" "$mnt/fill"
		printf '0-3\n4-7\n8-11\n' | $guard "$choreo" --batches - -o "$mnt/out" "$a" >"$tmp/out" 2>"$tmp/err"
		st=$?
		scenes=$(cd "$mnt/out" && ls -A | tr '\n' ' ')
		if [ $st = 0 ]; then
			fits=1
			[ "$scenes" = "run_0000_batch.pov run_0004_batch.pov run_0008_batch.pov " ] ||
				bad "status 0, but the folder holds '$scenes'"
		elif [ $st = 3 ]; then
			grep -qx "choreo: error: cannot write batch scene 'run_000[048]_batch.pov': No space left on device" "$tmp/err" ||
				{ bad "expected the scene and 'No space left on device' named:"; show "$tmp/err"; }
			[ -z "$scenes" ] || bad "the failed run left '$scenes'"
			[ ! -s "$tmp/out" ] || bad "the failed run said what it wrote: $(head -n 1 "$tmp/out")"
		else
			bad "exit status $st, expected 3 (or 0 when it fits)"
			show "$tmp/err"
		fi
		end
		[ $fits = 1 ] && break
	done
	reached_a_fit "(g) the --batches"
	umount "$mnt" && mounts=("${mounts[@]:0:${#mounts[@]}-1}")
else
	skip "(g) --batches onto a full disk" "cannot mount a tmpfs ($(head -n 1 "$tmp/mount.err")); run as root"
fi

summary
