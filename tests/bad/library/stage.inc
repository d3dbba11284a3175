// The corpus's stand-in for scenery, for the include cases.
#declare Stage = plane { y, 0 }
