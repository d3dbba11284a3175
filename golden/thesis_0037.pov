// choreo 0.1.0
// choreography thesis_table
// frame 37
// time 1.541667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <3.603749, 1.3, -5.2> sky <0, 1, 0> right x*image_width/image_height angle 50 look_at <3.603749, 0.9, 0> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
// bone bobby/bobby/pelvis
object { Pelvis matrix <0, 0, -0.14, 0, 0.15, 0, 0.14, 0, 0, 3.6139, 0.929, 0> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0, 0, -0.155, 0.025112, 0.359123, 0, 0.154622, -0.010812, 0, 3.6139, 1.079, 0> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <0, 0, -0.045, 0, 0.08, 0, 0.045, 0, 0, 3.639012, 1.438123, 0> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <0, 0, -0.086, 0, 0.23, 0, 0.086, 0, 0, 3.639012, 1.518123, 0> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <0, 0, -0.086, 0, 0.23, 0, 0.086, 0, 0, 3.639012, 1.518123, 0> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <0, 0, -0.064, 0.072, -0.068, 0, -0.043944, -0.046529, 0, 3.629012, 1.603123, 0> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <0, 0, -0.03, 0, 0.035, 0, 0.03, 0, 0, 3.679012, 1.558123, 0> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <0, 0, -0.017, 0.026, -0.012, 0, -0.007124, -0.015435, 0, 3.721012, 1.623123, 0> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <0, 0, -0.016, 0.016, 0, 0, 0, -0.016, 0, 3.712012, 1.646123, 0.031> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <0, 0, -0.009, 0.003, 0, 0, 0, -0.009, 0, 3.728012, 1.646123, 0.031> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <0, 0, -0.016, 0.016, 0, 0, 0, -0.016, 0, 3.712012, 1.646123, -0.031> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <0, 0, -0.009, 0.003, 0, 0, 0, -0.009, 0, 3.728012, 1.646123, -0.031> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <0, 0, -0.0185, 0.016021, 0.00925, 0, 0.00925, -0.016021, 0, 3.712012, 1.646123, 0.031> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <0, 0, -0.0185, 0.016021, 0.00925, 0, 0.00925, -0.016021, 0, 3.712012, 1.646123, -0.031> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001325, 0.006304, -0.000868, -0.008, 0.003, 0.034, 0.006188, 0.001483, 0.001325, 3.721012, 1.676123, 0.014> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001325, -0.006304, -0.000868, -0.008, 0.003, -0.034, 0.006188, 0.001483, -0.001325, 3.721012, 1.676123, -0.014> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <0, 0.003062, -0.021786, 0, 0.049513, 0.006959, 0.022, 0, 0, 3.629012, 1.608123, 0.084> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <0, -0.003062, -0.021786, 0, 0.049513, -0.006959, 0.022, 0, 0, 3.629012, 1.608123, -0.084> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.000304, 0.004347, 0.04981, -0.045289, -0.285333, 0.025179, 0.049386, -0.007805, 0.00038, 3.636222, 1.39822, 0.185> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0.000243, 0.003478, 0.039848, 0.004606, -0.258977, 0.022574, 0.039993, 0.000685, -0.000304, 3.590933, 1.112888, 0.210179> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0.000274, 0.003912, 0.044829, 0.001772, -0.099607, 0.008682, 0.044992, 0.00077, -0.000342, 3.595539, 0.85391, 0.232753> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.000304, -0.004347, 0.04981, -0.045289, -0.285333, -0.025179, 0.049386, -0.007805, -0.00038, 3.636222, 1.39822, -0.185> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.000243, -0.003478, 0.039848, 0.004606, -0.258977, -0.022574, 0.039993, 0.000685, 0.000304, 3.590933, 1.112888, -0.210179> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.000274, -0.003912, 0.044829, 0.001772, -0.099607, -0.008682, 0.044992, 0.00077, 0.000342, 3.595539, 0.85391, -0.232753> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0, 0, 0.075, 0.050691, -0.43707, 0, 0.074501, 0.008641, 0, 3.6139, 0.929, 0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0, 0, 0.058, -0.050691, -0.41693, 0, 0.057576, -0.007, 0, 3.664591, 0.49193, 0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <0, 0, -0.075, 0.18, 0, 0, 0, -0.075, 0, 3.6139, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <0, 0, -0.005, -0.03, -0.075, 0, -0.004642, 0.001857, 0, 3.6139, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <0, 0, -0.005, 0.13, -0.075, 0, -0.002499, -0.004331, 0, 3.6139, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0, 0, 0.075, 0.140544, -0.41695, 0, 0.071071, 0.023956, 0, 3.6139, 0.929, -0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0, 0, 0.058, -0.265445, -0.325483, 0, 0.044948, -0.036657, 0, 3.754444, 0.51205, -0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <0, 0, -0.075, 0.170472, -0.057786, 0, -0.024077, -0.07103, 0, 3.488999, 0.186567, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <0, 0, -0.005, -0.05249, -0.061399, 0, -0.003801, 0.003249, 0, 3.488999, 0.186567, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <0, 0, -0.005, 0.099041, -0.112764, 0, -0.003757, -0.0033, 0, 3.488999, 0.186567, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
