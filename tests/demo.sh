#!/bin/sh
# The demo vignette (make demo): choreos/walk.yaml written by choreo, every
# frame rendered by POV-Ray through tools/choreo-render (640x480, antialiased,
# all cores, with progress), which then assembles an MP4 (H.264, at the
# choreography's fps), an animated GIF and a contact sheet (frame numbers under
# the tiles). Ends by printing where the files are.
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

for tool in povray ffmpeg montage; do
	command -v $tool >/dev/null 2>&1 ||
		{ echo "demo: $tool is missing (make deps installs it)" >&2; exit 3; }
done

# What choreo writes for it (choreo --list): the base name, fps, frame count
# and folder.
list=$("$choreo" ${3:+-o "$3"} --list -- "$yaml")
value() { printf '%s\n' "$list" | sed -n "s/^$1 //p"; }
name=$(value name) fps=$(value fps) frames=$(value frames) out=$(value folder)

# Every frame, at the choreography's size, antialiased, four jobs per core,
# then the MP4, the GIF and the contact sheet (choreo-render --video, --sheet).
"$render" --choreo "$choreo" -o "$out" --video mp4,gif --sheet -- "$yaml"

size() { du -h "$1" | cut -f1; }
echo "demo: done. The vignette $name:"
echo "  frames         $out/png/ ($frames PNGs)"
echo "  video          $out/$name.mp4 ($(size "$out/$name.mp4"), H.264, $fps fps)"
echo "  animated GIF   $out/$name.gif ($(size "$out/$name.gif"))"
echo "  contact sheet  $out/${name}_contact.png ($(size "$out/${name}_contact.png"))"
