// choreo 0.1.0
// choreography joints
// frame 6
// time 0.25
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.55, 0.7, 0.9> }
camera { perspective location <1.8, 1.5, -2.4> sky <0, 1, 0> right x*image_width/image_height angle 55 look_at <0, 0.75, -0.2> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.45> }
// bone reacher/arm/upper
object { Limb matrix <-0.04, -0.04, 0.02, 0.166667, -0.333333, -0.333333, 0.04, -0.02, 0.04, 0, 1, 0> texture { pigment { color rgb <0.85, 0.55, 0.35> } finish { diffuse 0.6 specular 0.2 } } }
// bone reacher/arm/fore
object { Limb matrix <-0.024686, -0.034072, 0.027013, -0.059623, -0.218305, -0.32983, 0.042838, -0.024382, 0.008394, 0.166667, 0.666667, -0.333333> texture { pigment { color rgb <0.9, 0.7, 0.5> } finish { diffuse 0.6 specular 0.2 } } }
