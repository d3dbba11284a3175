// choreo 0.1.0
// choreography handover
// frame 24
// time 1
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <0.3, 1.35, -2.6> sky <0, 1, 0> right x*image_width/image_height angle 45 look_at <0, 0.95, 0.1> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
// bone bobby/bobby/pelvis
object { Pelvis matrix <0, 0, 0.14, 0, 0.15, 0, -0.14, 0, 0, 0.35, 0.935, 0> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0, 0, 0.155, 0, 0.36, 0, -0.155, 0, 0, 0.35, 1.085, 0> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.005978, -0.00021, 0.044601, -0.002804, 0.079951, 0, -0.044573, -0.001563, -0.005981, 0.35, 1.445, 0> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.011424, -0.000401, 0.085237, -0.008062, 0.229859, 0, -0.085184, -0.002988, -0.011431, 0.347196, 1.524951, 0> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.011424, -0.000401, 0.085237, -0.008062, 0.229859, 0, -0.085184, -0.002988, -0.011431, 0.347196, 1.524951, 0> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.008502, -0.000298, 0.063432, -0.068934, -0.07046, -0.00957, 0.045158, -0.044974, 0.005841, 0.354122, 1.610246, 0.001329> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.003985, -0.00014, 0.029734, -0.001227, 0.034978, 0, -0.029716, -0.001042, -0.003988, 0.306173, 1.563537, -0.005317> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.002258, -0.000079, 0.016849, -0.025333, -0.012896, -0.003456, 0.007597, -0.015178, 0.000947, 0.262293, 1.627038, -0.0109> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.002125, -0.000075, 0.015858, -0.015848, -0.000556, -0.002127, 0.000561, -0.01599, 0, 0.274519, 1.650481, -0.040428> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.001196, -0.000042, 0.00892, -0.002972, -0.000104, -0.000399, 0.000315, -0.008994, 0, 0.258671, 1.649925, -0.042555> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.002125, -0.000075, 0.015858, -0.015848, -0.000556, -0.002127, 0.000561, -0.01599, 0, 0.266283, 1.650192, 0.021022> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.001196, -0.000042, 0.00892, -0.002972, -0.000104, -0.000399, 0.000315, -0.008994, 0, 0.250435, 1.649636, 0.018895> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.002458, -0.000086, 0.018336, -0.016194, 0.008688, -0.00213, -0.008601, -0.016333, -0.00123, 0.274519, 1.650481, -0.040428> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.002458, -0.000086, 0.018336, -0.016194, 0.008688, -0.00213, -0.008601, -0.016333, -0.00123, 0.266283, 1.650192, 0.021022> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <0.000976, 0.006342, 0.001036, 0.012336, 0.003434, -0.032635, -0.006005, 0.001274, -0.002136, 0.262295, 1.68007, -0.024775> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <-0.001207, -0.00635, 0.000684, 0.003302, 0.003118, 0.034762, -0.006358, 0.001261, 0.000491, 0.258575, 1.67994, 0.002976> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.003001, 0.002958, 0.021593, -0.000811, 0.049515, -0.006897, -0.021791, -0.000764, -0.002924, 0.365105, 1.615634, -0.081925> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.002787, -0.003161, 0.021593, -0.00266, 0.049451, 0.006897, -0.021791, -0.000764, -0.002924, 0.342788, 1.614852, 0.084584> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.003, 0.014674, -0.047704, -0.15186, -0.233296, -0.081312, -0.042491, 0.025822, 0.005271, 0.35, 1.405, -0.185> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <-0.017829, -0.004875, -0.035473, -0.19814, -0.121704, 0.116312, -0.018786, 0.035009, 0.00463, 0.19814, 1.171704, -0.266312> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0, 0.003922, -0.044829, -0.017365, -0.098106, -0.008583, -0.044316, 0.007784, 0.000681, 0, 1.05, -0.15> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <0, -0.004358, -0.04981, 0, -0.288896, 0.025275, -0.05, 0, 0, 0.35, 1.405, 0.185> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <0, -0.003486, -0.039848, -0.045149, -0.255076, 0.022316, -0.039392, 0.006919, -0.000605, 0.35, 1.116104, 0.210275> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <0, -0.003922, -0.044829, -0.017365, -0.098106, 0.008583, -0.044316, 0.007784, -0.000681, 0.304851, 0.861028, 0.232591> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0, 0, -0.075, 0, -0.44, 0, -0.075, 0, 0, 0.35, 0.935, -0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0, 0, -0.058, 0, -0.42, 0, -0.058, 0, 0, 0.35, 0.495, -0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <0, 0, 0.075, -0.18, 0, 0, 0, -0.075, 0, 0.35, 0.075, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <0, 0, 0.005, 0.03, -0.075, 0, 0.004642, 0.001857, 0, 0.35, 0.075, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <0, 0, 0.005, -0.13, -0.075, 0, 0.002499, -0.004331, 0, 0.35, 0.075, -0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0, 0, -0.075, 0, -0.44, 0, -0.075, 0, 0, 0.35, 0.935, 0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0, 0, -0.058, 0, -0.42, 0, -0.058, 0, 0, 0.35, 0.495, 0.085> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <0, 0, 0.075, -0.18, 0, 0, 0, -0.075, 0, 0.35, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <0, 0, 0.005, 0.03, -0.075, 0, 0.004642, 0.001857, 0, 0.35, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <0, 0, 0.005, -0.13, -0.075, 0, 0.002499, -0.004331, 0, 0.35, 0.075, 0.085> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <0, 0, -0.15, 0, 0.13, 0, 0.15, 0, 0, -0.35, 0.81, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <0, 0, -0.185, 0, 0.32, 0, 0.185, 0, 0, -0.35, 0.94, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <0.007306, -0.000256, -0.054512, 0.002103, 0.059963, 0, 0.054478, -0.001911, 0.007311, -0.35, 1.26, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <0.003457, -0.001874, -0.094919, -0.078901, 0.22124, -0.007242, 0.089419, 0.031975, 0.002625, -0.347897, 1.319963, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <0.000509, -0.000276, -0.013988, 0.013177, 0.004712, 0.000387, 0.0047, -0.01318, 0.000431, -0.312577, 1.462149, 0.032508> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <0.000509, -0.000276, -0.013988, 0.013177, 0.004712, 0.000387, 0.0047, -0.01318, 0.000431, -0.310103, 1.460807, -0.035434> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <0, 0.006272, 0.059671, 0, -0.258576, 0.027177, 0.06, 0, 0, -0.35, 1.225, 0.215> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <0, 0.005226, 0.049726, 0.039939, -0.225265, 0.023676, 0.04924, 0.008635, -0.000908, -0.35, 0.966424, 0.242177> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <0, 0.005226, 0.049726, 0.015628, -0.088147, 0.009265, 0.04924, 0.008635, -0.000908, -0.310061, 0.741159, 0.265854> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <0.000673, -0.008094, 0.059448, 0.168025, -0.196336, -0.028634, 0.045783, 0.038492, 0.004722, -0.35, 1.225, -0.215> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <-0.02721, 0.011065, 0.040462, 0.169611, -0.07677, 0.135051, 0.020003, 0.045815, 0.000923, -0.181975, 1.028664, -0.243634> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <0, -0.005226, 0.049726, 0.015628, -0.088147, -0.009265, 0.04924, 0.008635, 0.000908, -0.012365, 0.951894, -0.108583> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <0, 0, 0.09, 0, -0.385, 0, 0.09, 0, 0, -0.35, 0.81, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <0, 0, 0.068, 0, -0.36, 0, 0.068, 0, 0, -0.35, 0.425, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0, 0, -0.065, 0.156, 0, 0, 0, -0.065, 0, -0.35, 0.065, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.026, -0.065, 0, -0.004642, 0.001857, 0, -0.35, 0.065, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.113, -0.065, 0, -0.002493, -0.004334, 0, -0.35, 0.065, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <0, 0, 0.09, 0, -0.385, 0, 0.09, 0, 0, -0.35, 0.81, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <0, 0, 0.068, 0, -0.36, 0, 0.068, 0, 0, -0.35, 0.425, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0, 0, -0.065, 0.156, 0, 0, 0, -0.065, 0, -0.35, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.026, -0.065, 0, -0.004642, 0.001857, 0, -0.35, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.113, -0.065, 0, -0.002493, -0.004334, 0, -0.35, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// prop cup
object { Cup matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0.045149, 0.888972, -0.107409> texture { pigment { color rgb <0.95, 0.95, 0.9> } finish { diffuse 0.6 specular 0.3 } } }
// prop ball
object { Play_Ball matrix <0.984808, 0.173648, 0, -0.163176, 0.925417, 0.34202, 0.059391, -0.336824, 0.939693, 0.15, 0, -0.45> texture { pigment { color rgb <0.85, 0.25, 0.2> } finish { diffuse 0.6 specular 0 } } }
