// choreo 0.1.0
// choreography tracking
// frame 10
// time 0.416667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0, 0, 0> }
camera { perspective location <1.5, 1, -3.5> sky <0, 1, 0> right x*image_width/image_height angle 50 look_at <2.123223, 0.873223, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
// bone arm/arm/upper
object { Limb matrix <0, 0, 0.06, -0.353553, -0.353553, 0, 0.042426, -0.042426, 0, 3, 1, 0> texture { pigment { color rgb <0.85, 0.55, 0.35> } finish { diffuse 0.6 specular 0.2 } } }
// bone arm/arm/fore
object { Limb matrix <0, 0, 0.05, -0.4, 0, 0, 0, -0.05, 0, 2.646447, 0.646447, 0> texture { pigment { color rgb <0.9, 0.7, 0.5> } finish { diffuse 0.6 specular 0.2 } } }
