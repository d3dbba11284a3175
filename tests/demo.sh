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
name=$(basename "$yaml" .yaml)
out=${3:-out/$name}
here=$(cd "$(dirname "$0")/.." && pwd)
render=$here/tools/choreo-render

for tool in povray parallel ffmpeg ffprobe montage; do
	command -v $tool >/dev/null 2>&1 ||
		{ echo "demo: $tool is missing (make deps installs it)" >&2; exit 3; }
done

# Every frame, at the choreography's size, antialiased, four jobs per core.
"$render" --choreo "$choreo" -o "$out" "$yaml"

info=$("$choreo" --info "$yaml")
fps=$(printf '%s\n' "$info" | tr ',{}' '\n\n\n' | sed -n 's/^[[:space:]]*"fps":[[:space:]]*\([0-9.]*\)[[:space:]]*$/\1/p' | head -n 1)
[ -n "$fps" ] || { echo "demo: no fps in choreo --info" >&2; exit 3; }
first=$(ls "$out/png" | grep "^${name}_[0-9]*\.png$" | head -n 1)
digits=$(printf '%s' "$first" | sed "s/^${name}_\([0-9]*\)\.png$/\1/" | tr -d '\n' | wc -c)
frames=$(ls "$out/png" | grep -c "^${name}_[0-9]*\.png$")
pattern="$out/png/${name}_%0${digits}d.png"
echo "demo: assembling $frames frames at $fps fps" >&2

# MP4: H.264, yuv420p for every player (even sides), the web-friendly moov first.
ffmpeg -loglevel error -y -framerate "$fps" -i "$pattern" \
	-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -preset medium -crf 18 \
	-pix_fmt yuv420p -movflags +faststart "$out/$name.mp4"

# GIF: at most 320 wide, one palette made for the whole vignette.
ffmpeg -loglevel error -y -framerate "$fps" -i "$pattern" \
	-vf "scale='min(320,iw)':-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a" \
	-loop 0 "$out/$name.gif"

# Contact sheet: about 24 tiles (every Nth frame, the last one too), each
# with its frame number under it.
step=$(( (frames + 23) / 24 ))
[ "$step" -ge 1 ] || step=1
set --
n=0
for png in $(ls "$out/png" | grep "^${name}_[0-9]*\.png$"); do
	number=$(printf '%s' "$png" | sed "s/^${name}_0*\([0-9]\)/\1/; s/\.png$//")
	if [ $((n % step)) -eq 0 ] || [ $n -eq $((frames - 1)) ]; then
		set -- "$@" -label "frame $number" "$out/png/$png"
	fi
	n=$((n + 1))
done
montage -depth 8 -font DejaVu-Sans -pointsize 13 -fill '#222222' -background '#f4f4f4' \
	-geometry '200x150>+4+4' -tile 6x "$@" "$out/${name}_contact.png" 2>/dev/null ||
	montage -depth 8 -pointsize 13 -background '#f4f4f4' -geometry '200x150>+4+4' -tile 6x \
		"$@" "$out/${name}_contact.png"

size() { du -h "$1" | cut -f1; }
echo "demo: done. The vignette $name:"
echo "  frames         $out/png/ ($frames PNGs)"
echo "  video          $out/$name.mp4 ($(size "$out/$name.mp4"), H.264, $fps fps)"
echo "  animated GIF   $out/$name.gif ($(size "$out/$name.gif"))"
echo "  contact sheet  $out/${name}_contact.png ($(size "$out/${name}_contact.png"))"
