#!/bin/sh
# The demo vignette: choreos/walk.yaml written, every frame rendered by POV-Ray
# (640x480, antialiased, all cores, GNU parallel), then an MP4, a GIF and a
# contact sheet assembled. Prints where the files are.
set -e
choreo=${1:?usage: demo.sh CHOREO}
out=out/walk
rm -rf "$out"
"$choreo" -o "$out" choreos/walk.yaml
fps=$("$choreo" --info choreos/walk.yaml | sed -n 's/^  "fps": \([0-9.]*\),$/\1/p')
frames=$(ls "$out" | grep -c '^walk_[0-9]*\.pov$')
echo "demo: rendering $frames frames at 640x480 on $(nproc) cores"
mkdir -p "$out/png"
ls "$out" | grep '^walk_[0-9]*\.pov$' | sed 's/\.pov$//' |
	(cd "$out" && parallel --bar -j "$(nproc)" --halt now,fail=1 \
		'povray +I{}.pov +Opng/{}.png +W640 +H480 +A0.3 +AM2 -D -V -GA >/dev/null 2>&1 || { echo "POV-Ray failed on {}.pov" >&2; exit 1; }')
ffmpeg -loglevel error -y -framerate "$fps" -i "$out/png/walk_%04d.png" \
	-c:v libx264 -pix_fmt yuv420p "$out/walk.mp4"
ffmpeg -loglevel error -y -framerate "$fps" -i "$out/png/walk_%04d.png" \
	-vf "scale=320:-1:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse" "$out/walk.gif"
montage -label '%t' -pointsize 14 -geometry 160x120+2+2 -tile 8x \
	$(ls "$out"/png/walk_*.png | awk 'NR % 4 == 1') "$out/walk_contact.png"
echo "demo: frames in $out/png/, video $out/walk.mp4, GIF $out/walk.gif, contact sheet $out/walk_contact.png"
