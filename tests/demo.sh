#!/bin/sh
# The demo vignette (make demo): choreos/walk.yaml written by choreo, every
# frame rendered by POV-Ray through tools/choreo-render (640x480, antialiased,
# all cores, with progress), then an MP4 (H.264, at the choreography's fps), an
# animated GIF and a contact sheet (frame numbers under the tiles) assembled.
# Ends by printing where the files are.
#
#   tests/demo.sh CHOREO [CHOREOGRAPHY.yaml [OUT]]
#
# Another choreography and folder may be given (tests/render.sh runs it on a
# tiny one). A second run renders only what changed: choreo-render resumes.
. "$(dirname "$0")/lib.sh"
set -e
choreo=${1:?usage: demo.sh CHOREO [CHOREOGRAPHY.yaml [OUT]]}
yaml=${2:-choreos/walk.yaml}
here=$(cd "$(dirname "$0")/.." && pwd)
render=$here/tools/choreo-render

for tool in povray parallel ffmpeg ffprobe montage; do
	command -v $tool >/dev/null 2>&1 ||
		{ echo "demo: $tool is missing (make deps installs it)" >&2; exit 3; }
done

# What choreo writes for it (choreo --list): the base name, fps, frame count,
# folder and each frame's file name.
list=$("$choreo" ${3:+-o "$3"} --list "$yaml")
value() { printf '%s\n' "$list" | sed -n "s/^$1 //p"; }
name=$(value name) fps=$(value fps) frames=$(value frames) out=$(value folder)

# Every frame, at the choreography's size, antialiased, four jobs per core.
"$render" --choreo "$choreo" -o "$out" "$yaml"

# The frames of the choreography in order, whatever else is in the folder,
# linked as 000000.png, 000001.png ... for ffmpeg.
seq_dir=$(mktemp -d)
trap 'rm -rf "$seq_dir"' EXIT
printf '%s\n' "$list" | sed -n 's/^frame [0-9]* \(.*\)\.pov$/\1.png/p' | {
	i=0
	while IFS= read -r png; do
		ln -s "$(cd "$out/png" && pwd)/$png" "$seq_dir/$(printf %06d $i).png"
		i=$((i + 1))
	done
}
echo "demo: assembling $frames frames at $fps fps" >&2

# MP4: H.264, yuv420p for every player (even sides), the web-friendly moov first.
ffmpeg -loglevel error -y -framerate "$fps" -i "$seq_dir/%06d.png" -frames:v "$frames" \
	-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -preset medium -crf 18 \
	-pix_fmt yuv420p -movflags +faststart "$out/$name.mp4"

# GIF: at most 320 wide, one palette made for the whole vignette.
ffmpeg -loglevel error -y -framerate "$fps" -i "$seq_dir/%06d.png" -frames:v "$frames" \
	-vf "scale='min(320,iw)':-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a" \
	-loop 0 "$out/$name.gif"

# Contact sheet: about 24 tiles (every Nth frame, the last one too), each
# with its frame number under it.
step=$(( (frames + 23) / 24 ))
[ "$step" -ge 1 ] || step=1
set --
for f in $(seq 0 $((frames - 1))); do
	if [ $((f % step)) -eq 0 ] || [ $f -eq $((frames - 1)) ]; then
		set -- "$@" -label "frame $f" "$seq_dir/$(printf %06d "$f").png"
	fi
done
montage -depth 8 -font DejaVu-Sans -pointsize 13 -fill '#222222' -background '#f4f4f4' \
	-geometry '200x150>+4+4' -tile 6x "$@" "$out/${name}_contact.png"

size() { du -h "$1" | cut -f1; }
echo "demo: done. The vignette $name:"
echo "  frames         $out/png/ ($frames PNGs)"
echo "  video          $out/$name.mp4 ($(size "$out/$name.mp4"), H.264, $fps fps)"
echo "  animated GIF   $out/$name.gif ($(size "$out/$name.gif"))"
echo "  contact sheet  $out/${name}_contact.png ($(size "$out/${name}_contact.png"))"
