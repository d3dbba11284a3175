// choreo_shapes.inc: the unit shapes that choreo places on bones.
//
// Shape space (choreo(5) "A bone", shape): a bone is the unit segment from <0,0,0> (its
// pivot) to <0,1,0> (its end) with radius 1. choreo places a shape with one
// matrix: scale <radius, |extent|, radius>, then the smallest rotation that
// carries +y onto the bone's extent, then the bone's world frame. The shapes
// are therefore stretched non-uniformly; each is built to look right when its
// length is a few times its radius (a limb) or about its radius (an eye).
//
// Facing: a bone along +y (spine, neck, head) or -y (arms, legs) keeps shape
// +z facing the front of the figure (+z). A bone along +z (a foot, a jaw, an
// eye) has shape +z pointing DOWN, because the rotation that carries +y onto
// +z carries +z onto -y: so Foot's sole and Jaw's chin are on the shape's +z
// side, and Lid covers the shape's -z half (the top of an eye).
//
// The shapes carry no texture: choreo adds one after the matrix. Each is one
// object (a primitive, a union, an intersection, a difference or a blob),
// declared as `#declare Name = ...` at the start of a line so that choreo
// finds it. Units: shape space is relative; a figure's radii and extents are
// in metres.
//
// Shapes: Limb (default: a capsule tapering from 1 at the pivot to 0.8 at the
// end), Capsule (the same, not tapered), Box, Ball, Cone, Disc, Head, Skull,
// Hair, Jaw, Eye, Pupil, Lid, Brow, Nose, Ear, Mouth, Torso, Pelvis, Hand,
// Foot.
//
// Props (choreo(5) "A prop": things characters hold, placed by their own matrix, not on
// a bone): Newspaper, Cup, Play_Ball, in metres at their natural size, each
// resting on the plane y = 0 with its origin at the middle of its underside,
// so that a prop `at` a point of a seat or the floor lies on it.

#ifndef(Choreo_Shapes_Inc_Temp)
#declare Choreo_Shapes_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
  #debug "including choreo_shapes.inc\n"
#end

// A tapered capsule: a cone from radius 1 at the pivot to 0.8 at the end,
// closed by flattened spherical caps (about a seventh of the length deep)
// that reach past both ends, so that joints look closed when a limb bends.
#declare Limb = union {
  cone { <0, 0, 0>, 1, <0, 1, 0>, 0.8 }
  sphere { <0, 0, 0>, 1 scale <1, 0.14, 1> }
  sphere { <0, 0, 0>, 1 scale <0.8, 0.12, 0.8> translate <0, 1, 0> }
}

// The same capsule without the taper.
#declare Capsule = union {
  cylinder { <0, 0, 0>, <0, 1, 0>, 1 }
  sphere { <0, 0, 0>, 1 scale <1, 0.14, 1> }
  sphere { <0, 0, 0>, 1 scale <1, 0.14, 1> translate <0, 1, 0> }
}

// The box that fills the segment's bounds.
#declare Box = box { <-1, 0, -1>, <1, 1, 1> }

// An ellipsoid filling the segment: a sphere of the bone's radius when the
// bone is two radii long.
#declare Ball = sphere { <0, 0, 0>, 1 scale <1, 0.5, 1> translate <0, 0.5, 0> }

// A cone from the pivot (radius 1) to a rounded tip at the end.
#declare Cone = union {
  cone { <0, 0, 0>, 1, <0, 0.9, 0>, 0.18 }
  sphere { <0, 0.9, 0>, 0.18 scale <1, 0.55, 1> translate <0, 0.405, 0> }
}

// A flat round disc across the bone at its pivot (a pupil, a button).
#declare Disc = cylinder { <0, 0, 0>, <0, 1, 0>, 1 }

// A whole head on a neck, the bone pointing up from the neck's top: cranium,
// face and chin toward +z, a nose, ears. Best at a length of 2.6 to 3 radii.
#declare Head = union {
  sphere { <0, 0, 0>, 1 scale <1, 0.42, 1.12> translate <0, 0.6, -0.06> }      // cranium
  sphere { <0, 0, 0>, 1 scale <0.8, 0.36, 0.86> translate <0, 0.38, 0.16> }    // face, jaw
  sphere { <0, 0, 0>, 1 scale <0.42, 0.12, 0.42> translate <0, 0.13, 0.45> }   // chin
  sphere { <0, 0, 0>, 1 scale <0.16, 0.11, 0.26> translate <0, 0.46, 0.95> }   // nose
  sphere { <0, 0, 0>, 1 scale <0.14, 0.12, 0.22> translate <-0.96, 0.5, -0.05> } // ear
  sphere { <0, 0, 0>, 1 scale <0.14, 0.12, 0.22> translate <0.96, 0.5, -0.05> }  // ear
}

// The cranium and upper face of an articulated head (its jaw, eyes, lids and
// nose are bones of their own): the bone points up from the neck's top.
#declare Skull = union {
  sphere { <0, 0, 0>, 1 scale <1, 0.43, 1.1> translate <0, 0.6, -0.06> }      // cranium
  sphere { <0, 0, 0>, 1 scale <0.82, 0.26, 0.86> translate <0, 0.4, 0.12> }   // cheeks
  sphere { <0, 0, 0>, 1 scale <0.5, 0.12, 0.5> translate <0, 0.3, 0.4> }      // upper lip
  sphere { <0, 0, 0>, 1 scale <0.72, 0.3, 0.75> translate <0, 0.36, -0.2> }   // back of the head
}

// Hair for a bone that lies on a Skull bone (same pivot, extent and
// radius): a bowl cut over the top and back of the cranium, clear of the
// forehead and face.
#declare Hair = difference {
  sphere { <0, 0, 0>, 1 scale <1.08, 0.47, 1.17> translate <0, 0.61, -0.07> }
  plane { y, 0.4 }
  box { <-2, -1, 0.25>, <2, 0.76, 2> rotate x * -12 }
}

// A lower jaw for a bone that runs from its hinge below the ears forward
// and down to the chin: a flattened ellipsoid, thin across the shape's z
// (which faces down and back for such a bone).
#declare Jaw = sphere { <0, 0, 0>, 1 scale <0.8, 0.56, 0.42> translate <0, 0.5, 0.04> }

// An eyeball centred on the pivot: round when the bone is one radius long.
#declare Eye = sphere { <0, 0, 0>, 1 }

// A pupil: centred on the pivot like an eye; with a bone much shorter than
// its radius it is a flat lens (put its pivot on the eye's surface).
#declare Pupil = sphere { <0, 0, 0>, 1 }

// An eyelid: the upper half of a ball centred on the pivot, for a bone that
// points forward like its eye (shape -z is up there). Make it a little bigger
// than the eye; a tilt of +90 from level covers the front: the eye closes.
#declare Lid = intersection {
  sphere { <0, 0, 0>, 1 }
  plane { z, 0.02 }
}

// An eyebrow: a thin bent capsule.
#declare Brow = union {
  cylinder { <0, 0, 0>, <0, 1, 0>, 1 }
  sphere { <0, 0, 0>, 1 scale <1, 0.3, 1> }
  sphere { <0, 0, 0>, 1 scale <1, 0.3, 1> translate <0, 1, 0> }
}

// A nose for a bone pointing forward from the face.
#declare Nose = union {
  sphere { <0, 0, 0>, 1 scale <0.5, 0.6, 0.55> translate <0, 0.45, -0.1> }
  sphere { <0, 0, 0>, 1 scale <0.75, 0.32, 0.62> translate <0, 0.72, 0.15> }
}

// An ear, flat, for a bone pointing up from its root at the side of the head.
#declare Ear = sphere { <0, 0, 0>, 1 scale <0.35, 0.5, 1> translate <0, 0.5, 0> }

// The inside of a mouth: a ball to hide behind the lips.
#declare Mouth = sphere { <0, 0, 0>, 1 scale <1, 0.5, 1> translate <0, 0.5, 0> }

// A chest for a spine bone pointing up from the waist: wider than deep,
// broad shoulders near the end (at about 0.9 of the length, 1.2 radii out).
#declare Torso = blob {
  threshold 0.5
  sphere { <0, 0, 0>, 1.85, 1 scale <0.74, 0.4, 0.55> translate <0, 0.36, 0> }      // belly
  sphere { <0, 0, 0>, 1.85, 1 scale <0.94, 0.36, 0.62> translate <0, 0.64, 0.02> }  // chest
  sphere { <0, 0, 0>, 1.85, 1 scale <1.18, 0.17, 0.5> translate <0, 0.87, -0.02> }  // shoulders
  sphere { <0, 0, 0>, 1.85, 0.6 scale <0.5, 0.2, 0.4> translate <0, 0.97, 0> }      // collar
}

// Hips for a pelvis bone pointing up from the hip joints (which sit at
// about 0.6 radii either side): reaching down past the joints.
#declare Pelvis = blob {
  threshold 0.5
  sphere { <0, 0, 0>, 1.85, 1 scale <0.92, 0.6, 0.62> translate <0, 0.24, 0> }
  sphere { <0, 0, 0>, 1.85, 1 scale <0.8, 0.45, 0.56> translate <0, 0.78, 0> }
}

// A mitten for a bone hanging from the wrist (-y): flat across x (the palm
// faces the thigh), thumb toward +z.
#declare Hand = union {
  sphere { <0, 0, 0>, 1 scale <0.48, 0.45, 0.9> translate <0, 0.4, 0> }      // palm
  sphere { <0, 0, 0>, 1 scale <0.42, 0.4, 0.8> translate <0, 0.72, -0.05> }  // fingers
  sphere { <0, 0, 0>, 1 scale <0.3, 0.3, 0.3> translate <0, 0.35, 0.85> }    // thumb
}

// A foot for a bone pointing forward from the ankle (+z): the sole is flat
// at shape z = +1, which is one radius below the ankle, so a foot of radius
// equal to the ankle's height stands on the floor. Heel behind the pivot.
#declare Foot = intersection {
  union {
    sphere { <0, 0, 0>, 1 scale <0.55, 0.38, 0.72> translate <0, -0.05, 0.35> }  // heel, ankle
    sphere { <0, 0, 0>, 1 scale <0.62, 0.62, 0.42> translate <0, 0.5, 0.62> }    // arch
    sphere { <0, 0, 0>, 1 scale <0.64, 0.3, 0.32> translate <0, 0.86, 0.7> }     // toes
  }
  plane { z, 1 }
}

// ---- props ------------------------------------------------------------------

// A folded newspaper lying flat: 0.3 m across x, 0.4 m along z, a few sheets
// thick, the fold along its -x edge rounded, a darker band of headline
// across its top page near +z.
#declare Newspaper = union {
  box { <-0.15, 0, -0.2>, <0.15, 0.008, 0.2> }
  cylinder { <-0.15, 0.004, -0.2>, <-0.15, 0.004, 0.2>, 0.004 }
  box { <-0.13, 0.0081, 0.12>, <0.13, 0.0085, 0.17> pigment { color rgb 0.15 } }
}

// A cup: 0.09 m tall, 0.08 m across, hollow with a bottom, a handle toward +x.
#declare Cup = union {
  difference {
    cylinder { <0, 0, 0>, <0, 0.09, 0>, 0.04 }
    cylinder { <0, 0.006, 0>, <0, 0.1, 0>, 0.035 }
  }
  torus { 0.022, 0.005 rotate x * 90 translate <0.045, 0.05, 0> }
}

// A ball 0.22 m across (a football), resting on its underside.
#declare Play_Ball = sphere { <0, 0.11, 0>, 0.11 }

#version Choreo_Shapes_Inc_Temp;
#end
