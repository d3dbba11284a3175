# choreo-render-png.sh: whether a file is a whole PNG of a given size, the
# one check that choreo-render (a resume, a frame back from a host), its job
# (each PNG it moves into place) and tests/render.sh make; and whether a
# folder's disk has room to render one. Sourced, not run; choreo-render sends
# it to a render host in front of the job's text.
#
#   png_whole FILE WIDTH HEIGHT
#   png_room FOLDER WIDTH HEIGHT
#
# Status 0 when FILE begins with the PNG signature and an IHDR chunk of
# WIDTH x HEIGHT (its first 24 bytes) and ends with the IEND chunk (its last
# 12). In bash builtins but one `tail`: a resume looks at every frame, and a
# job runs beside POV-Ray on few cores.
#
# Bash holds no NUL in a string, so bytes are compared as their NUL-separated
# pieces, each written LENGTH:TEXT and joined by '/' (the 24 bytes of a
# 320x240 header are 8:\x89PNG\r\n\x1a\n/0:/0:/5:\rIHDR/0:/2:\x01@/0:/0:/0:/1:\xf0):
# two byte strings are equal exactly when their pieces are.

# The pieces of the bytes BYTE... (numbers 0 to 255) into VAR.
png_pieces_of() { # VAR BYTE...
	local -n png_pieces_out=$1
	local LC_ALL=C byte hex char piece="" text=""
	shift
	for byte; do
		if [ "$byte" = 0 ]; then
			text+="${#piece}:$piece/" piece=""
		else
			printf -v hex '%02x' "$byte"
			printf -v char '%b' "\\x$hex"
			piece+=$char
		fi
	done
	png_pieces_out=$text${#piece}:$piece
}

# The pieces of COUNT bytes read from standard input into VAR; status 1 when
# it ends before.
png_pieces_read() { # VAR COUNT
	local -n png_read_out=$1
	local LC_ALL=C left=$2 chunk text=""
	while [ "$left" -gt 0 ]; do
		IFS= read -r -d '' -n "$left" chunk || return 1
		if [ ${#chunk} -lt "$left" ]; then # a NUL ended it
			text+="${#chunk}:$chunk/" left=$((left - ${#chunk} - 1))
			[ "$left" -gt 0 ] || text+=0:
		else
			text+=${#chunk}:$chunk left=0
		fi
	done
	png_read_out=$text
}

declare -gA png_header_pieces=() # by WIDTHxHEIGHT, made once each
png_iend_pieces=""

png_whole() { # FILE WIDTH HEIGHT
	[ -s "$1" ] || return 1
	local LC_ALL=C size=$2x$3 got
	if [ -z "${png_header_pieces[$size]:-}" ]; then
		png_pieces_of "png_header_pieces[$size]" 137 80 78 71 13 10 26 10 0 0 0 13 73 72 68 82 \
			$(($2 >> 24 & 255)) $(($2 >> 16 & 255)) $(($2 >> 8 & 255)) $(($2 & 255)) \
			$(($3 >> 24 & 255)) $(($3 >> 16 & 255)) $(($3 >> 8 & 255)) $(($3 & 255))
		png_pieces_of png_iend_pieces 0 0 0 0 73 69 78 68 174 66 96 130
	fi
	png_pieces_read got 24 <"$1" 2>/dev/null && [ "$got" = "${png_header_pieces[$size]}" ] &&
		png_pieces_read got 12 < <(exec tail -c 12 -- "$1" 2>/dev/null) &&
		[ "$got" = "$png_iend_pieces" ]
}

# Status 1 when the file system of FOLDER has no room to render a frame of
# WIDTH x HEIGHT in it: no free inode, or fewer free bytes than POV-Ray's
# state file (20 bytes a pixel while it renders) and the PNG (at most 8 more:
# 16-bit RGBA) take; for root, who may write into the blocks reserved for it,
# the free blocks, else those free to anyone. Status 0 when there is room, or
# when `stat -f` cannot tell. Asked after a render failed, never per frame:
# a full disk fails every frame after it, the job and choreo-render say so
# and stop.
png_room() { # FOLDER WIDTH HEIGHT
	local avail free block inodes free_inodes
	read -r avail free block inodes free_inodes < <(exec stat -f -c '%a %f %S %c %d' -- "$1" 2>/dev/null) ||
		return 0
	case $avail$free$block$inodes$free_inodes in '' | *[!0-9]*) return 0 ;; esac
	[ "$EUID" != 0 ] || avail=$free
	[ "$inodes" = 0 ] || [ "$free_inodes" != 0 ] || return 1
	[ $((avail * block)) -ge $((28 * $2 * $3)) ]
}
