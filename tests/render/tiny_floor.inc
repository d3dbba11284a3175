// tiny_floor.inc: a checkered floor for the render tests' choreography.
#declare Tiny_Floor = plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.55 scale 0.5 } }
object { Tiny_Floor }
