#!/bin/sh
# make mocap: CMU's take 131_01 (choreos/mocap/131_01.bvh, in CMU units, mixed
# line ends) imported by choreo import at 24 fps with --scale 0.0564444 (metres)
# into out/mocap/library/, every frame of the same take imported at its own
# 120 fps parsed by POV-Ray (tests/import.sh all), then the 24 fps
# choreography (the stage, a camera framing the whole take) rendered through
# tools/choreo-render and assembled into an MP4, a GIF and a contact sheet
# like make demo (tests/demo.sh).
#
#   tests/mocap.sh CHOREO
set -e
choreo=${1:?usage: tests/mocap.sh CHOREO}
here=$(cd "$(dirname "$0")/.." && pwd)
out=out/mocap
"$choreo" import --force -o "$out/library" --name cmu_131_01 --scale 0.0564444 \
	--fps 24 "$here/choreos/mocap/131_01.bvh"
"$here/tests/import.sh" "$choreo" all
"$here/tests/demo.sh" "$choreo" "$out/library/cmu_131_01.yaml" "$out"
