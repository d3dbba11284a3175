#!/bin/sh
# Writes the BVH cases too big to write by hand (past the limits of choreo(5) "LIMITS":
# joints are bones). Their output is committed; run this again after a change.
cd "$(dirname "$0")" || exit 1

# 257 joints: a ROOT with 256 children, one more than a figure's 256 bones.
awk 'BEGIN {
	print "HIERARCHY"
	print "ROOT j1"
	print "{"
	print "\tOFFSET 0 0 0"
	print "\tCHANNELS 3 Zrotation Xrotation Yrotation"
	for (i = 2; i <= 257; i++) {
		print "\tJOINT j" i
		print "\t{"
		print "\t\tOFFSET 0 1 0"
		print "\t\tCHANNELS 3 Zrotation Xrotation Yrotation"
		print "\t}"
	}
	print "}"
}' >bvh_too_many_joints.bvh

# A chain of joints 65 deep (the limit is 64).
awk 'BEGIN {
	print "HIERARCHY"
	pad = ""
	for (i = 1; i <= 65; i++) {
		print pad (i == 1 ? "ROOT" : "JOINT") " c" i
		print pad "{"
		print pad "\tOFFSET 0 1 0"
		print pad "\tCHANNELS 3 Zrotation Xrotation Yrotation"
		pad = pad "\t"
	}
}' >bvh_too_deep.bvh

# 128 joints under the ROOT, each with two End Sites: 129 joints and 128 links
# to their second End Sites, 257 bones.
awk 'BEGIN {
	print "HIERARCHY"
	print "ROOT r"
	print "{"
	print "\tOFFSET 0 0 0"
	print "\tCHANNELS 3 Zrotation Xrotation Yrotation"
	for (i = 1; i <= 128; i++) {
		print "\tJOINT j" i
		print "\t{"
		print "\t\tOFFSET 0 1 0"
		print "\t\tCHANNELS 3 Zrotation Xrotation Yrotation"
		print "\t\tEnd Site"
		print "\t\t{"
		print "\t\t\tOFFSET 0 1 0"
		print "\t\t}"
		print "\t\tEnd Site"
		print "\t\t{"
		print "\t\t\tOFFSET 1 0 0"
		print "\t\t}"
		print "\t}"
	}
	print "}"
	print "MOTION"
	print "Frames: 1"
	print "Frame Time: 0.04"
	row = "0"
	for (i = 1; i < 3 * 129; i++) row = row " 0"
	print row
}' >bvh_too_many_bones.bvh

# A chain of joints 64 deep (the deepest the reader takes) whose last joint has
# two End Sites: the link bone to the second would be 65 deep.
awk 'BEGIN {
	print "HIERARCHY"
	pad = ""
	for (i = 1; i <= 64; i++) {
		print pad (i == 1 ? "ROOT" : "JOINT") " c" i
		print pad "{"
		print pad "\tOFFSET 0 1 0"
		print pad "\tCHANNELS 3 Zrotation Xrotation Yrotation"
		pad = pad "\t"
	}
	print pad "End Site"
	print pad "{"
	print pad "\tOFFSET 0 1 0"
	print pad "}"
	print pad "End Site"
	print pad "{"
	print pad "\tOFFSET 1 0 0"
	print pad "}"
	for (i = 64; i >= 1; i--) {
		pad = substr(pad, 2)
		print pad "}"
	}
	print "MOTION"
	print "Frames: 1"
	print "Frame Time: 0.04"
	row = "0"
	for (i = 2; i <= 192; i++) row = row " 0"
	print row
}' >bvh_link_too_deep.bvh
