// choreo 0.1.0
// choreography arm
// frame 5
// time 0.208333
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.55, 0.7, 0.9> }
camera { perspective location <2, 1, -3> sky <0, 1, 0> right x*image_width/image_height angle 50 look_at <2, 0.8, 0> }
light_source { <-4, 6, -5> color rgb <1, 1, 1> }
light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.45> }
// bone arm/arm/upper
cylinder { <2, 1, 0>, <1.808658, 0.53806, 0>, 0.006641 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <2, 1, 0>, 0.013283 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone arm/arm/fore
cylinder { <1.808658, 0.53806, 0>, <1.570379, 0.216777, 0>, 0.006641 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <1.808658, 0.53806, 0>, 0.013283 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
