// The corpus's stand-in for props, for the include cases.
#declare Crate = box { 0, 1 }
