// choreo 0.1.0
// choreography arm
// frame 5
// sample 0 of 3, at frame 4.75
// time 0.197917
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.55, 0.7, 0.9> }
camera { perspective location <2, 1, -3> sky <0, 1, 0> right x*image_width/image_height angle 50 look_at <2, 0.8, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.45> }
// bone arm/arm/upper
object { Limb matrix <0, 0, 0.06, -0.182235, -0.465607, 0, 0.055873, -0.021868, 0, 2, 1, 0> texture { pigment { color rgb <0.85, 0.55, 0.35> } finish { diffuse 0.6 specular 0.2 } } }
// bone arm/arm/fore
object { Limb matrix <0, 0, 0.05, -0.224795, -0.330858, 0, 0.041357, -0.028099, 0, 1.817765, 0.534393, 0> texture { pigment { color rgb <0.9, 0.7, 0.5> } finish { diffuse 0.6 specular 0.2 } } }
