#!/bin/sh
# make mocap: CMU's take 131_01 (choreos/mocap/131_01.bvh, in CMU units, mixed
# line ends) imported by choreo import at 24 fps with --scale 0.0564444 (metres)
# into out/mocap/library/, every frame of the same take imported at its own
# 120 fps parsed by POV-Ray (tests/import.sh all), then the 24 fps
# choreography (the stage, a camera framing the whole take) rendered through
# tools/choreo-render and assembled into an MP4, a GIF and a contact sheet
# like make demo (tests/demo.sh). Each of the three is a case.
#
#   tests/mocap.sh CHOREO
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/mocap.sh CHOREO}
use_choreo
out=out/mocap
if "$choreo" import --force -o "$out/library" --name cmu_131_01 --scale 0.0564444 \
	--fps 24 "$root/choreos/mocap/131_01.bvh"; then
	pass
	if "$root/tests/demo.sh" "$choreo" "$out/library/cmu_131_01.yaml" "$out"; then pass; else
		fail "the 24 fps take was not rendered (tests/demo.sh)"; fi
else
	fail "choreo import of 131_01 at 24 fps failed"
fi
if "$root/tests/import.sh" "$choreo" all; then pass; else fail "tests/import.sh all failed"; fi
summary
