#!/bin/sh
# Writes the BVH cases too big to write by hand (past the limits of choreo(5) "LIMITS":
# joints are bones). Their output is committed; run this again after a change.
cd "$(dirname "$0")" || exit 1

# The awk functions every case is written with: joint(pad, kind, name, offset)
# opens a joint (its name, brace, OFFSET and three rotation channels), chain(n)
# opens a chain of n joints c1..cn from the ROOT down and returns the padding
# inside the last, end_sites(pad) writes two End Sites, motion(channels) one
# frame of that many zeros.
bvh='
function joint(pad, kind, name, offset) {
	print pad kind " " name
	print pad "{"
	print pad "\tOFFSET " offset
	print pad "\tCHANNELS 3 Zrotation Xrotation Yrotation"
}
function chain(n,   i, pad) {
	for (i = 1; i <= n; i++) {
		joint(pad, i == 1 ? "ROOT" : "JOINT", "c" i, "0 1 0")
		pad = pad "\t"
	}
	return pad
}
function end_sites(pad) {
	print pad "End Site"
	print pad "{"
	print pad "\tOFFSET 0 1 0"
	print pad "}"
	print pad "End Site"
	print pad "{"
	print pad "\tOFFSET 1 0 0"
	print pad "}"
}
function motion(channels,   i, row) {
	print "MOTION"
	print "Frames: 1"
	print "Frame Time: 0.04"
	row = "0"
	for (i = 2; i <= channels; i++) row = row " 0"
	print row
}
'

# 257 joints: a ROOT with 256 children, one more than a figure's 256 bones.
awk "$bvh"'BEGIN {
	print "HIERARCHY"
	joint("", "ROOT", "j1", "0 0 0")
	for (i = 2; i <= 257; i++) {
		joint("\t", "JOINT", "j" i, "0 1 0")
		print "\t}"
	}
	print "}"
}' >bvh_too_many_joints.bvh

# A chain of joints 65 deep (the limit is 64).
awk "$bvh"'BEGIN {
	print "HIERARCHY"
	chain(65)
}' >bvh_too_deep.bvh

# 128 joints under the ROOT, each with two End Sites: 129 joints and 128 links
# to their second End Sites, 257 bones.
awk "$bvh"'BEGIN {
	print "HIERARCHY"
	joint("", "ROOT", "r", "0 0 0")
	for (i = 1; i <= 128; i++) {
		joint("\t", "JOINT", "j" i, "0 1 0")
		end_sites("\t\t")
		print "\t}"
	}
	print "}"
	motion(3 * 129)
}' >bvh_too_many_bones.bvh

# A chain of joints 64 deep (the deepest the reader takes) whose last joint has
# two End Sites: the link bone to the second would be 65 deep.
awk "$bvh"'BEGIN {
	print "HIERARCHY"
	pad = chain(64)
	end_sites(pad)
	for (i = 64; i >= 1; i--) {
		pad = substr(pad, 2)
		print pad "}"
	}
	motion(3 * 64)
}' >bvh_link_too_deep.bvh
