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
set -e
choreo=${1:?usage: demo.sh CHOREO [CHOREOGRAPHY.yaml [OUT]]}
yaml=${2:-choreos/walk.yaml}
name=$(basename "$yaml")
name=${name%.yaml} name=${name%.yml}
out=${3:-out/$name}
here=$(cd "$(dirname "$0")/.." && pwd)
render=$here/tools/choreo-render

for tool in povray parallel ffmpeg ffprobe montage; do
	command -v $tool >/dev/null 2>&1 ||
		{ echo "demo: $tool is missing (make deps installs it)" >&2; exit 3; }
done

# Every frame, at the choreography's size, antialiased, four jobs per core.
"$render" --choreo "$choreo" -o "$out" "$yaml"

# The frames of the choreography, whatever else is in the folder.
info=$("$choreo" --info "$yaml" | tr ',{}' '\n\n\n')
field() { printf '%s\n' "$info" | sed -n "s/^[[:space:]]*\"$1\":[[:space:]]*\([0-9.]*\)[[:space:]]*$/\1/p" | head -n 1; }
fps=$(field fps) frames=$(field frames)
[ -n "$fps" ] && [ -n "$frames" ] || { echo "demo: no fps or frames in choreo --info" >&2; exit 3; }
last=$((frames - 1))
digits=${#last}
[ "$digits" -ge 4 ] || digits=4 # as choreo names its frames: the last one's digits, at least 4
pattern="$out/png/${name}_%0${digits}d.png"
echo "demo: assembling $frames frames at $fps fps" >&2

# MP4: H.264, yuv420p for every player (even sides), the web-friendly moov first.
ffmpeg -loglevel error -y -framerate "$fps" -i "$pattern" -frames:v "$frames" \
	-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -preset medium -crf 18 \
	-pix_fmt yuv420p -movflags +faststart "$out/$name.mp4"

# GIF: at most 320 wide, one palette made for the whole vignette.
ffmpeg -loglevel error -y -framerate "$fps" -i "$pattern" -frames:v "$frames" \
	-vf "scale='min(320,iw)':-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a" \
	-loop 0 "$out/$name.gif"

# Contact sheet: about 24 tiles (every Nth frame, the last one too), each
# with its frame number under it.
step=$(( (frames + 23) / 24 ))
[ "$step" -ge 1 ] || step=1
set --
for f in $(seq 0 $((frames - 1))); do
	if [ $((f % step)) -eq 0 ] || [ $f -eq $((frames - 1)) ]; then
		set -- "$@" -label "frame $f" "$out/png/$(printf "%s_%0${digits}d.png" "$name" "$f")"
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
