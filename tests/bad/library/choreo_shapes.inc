// The bad-input corpus's own shapes: found in this library folder before the
// project's shapes folder, so that the corpus does not change with shapes/.
#declare Limb = cylinder { <0, 0, 0>, <0, 1, 0>, 1 }
#declare Ball = sphere { <0, 0.5, 0>, 0.5 }
#declare T_Skin = texture { pigment { color rgb <0.9, 0.7, 0.6> } }
