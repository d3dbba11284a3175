// choreo 0.1.0
// choreography walk
// frame 0
// time 0
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <1, 1.4, -5.8> sky <0, 1, 0> right x*image_width/image_height angle 65.470453 look_at <-2, 1.2, 0.1> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -2.35, 1.06, 1.2> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <0, 0, -0.148, -0.010994, 0.419856, 0, 0.147949, 0.003874, 0, -2.35, 1.23, 1.2> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0, 0, -0.04, -0.001309, 0.099991, 0, 0.039997, 0.000524, 0, -2.360994, 1.649856, 1.2> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0, 0, -0.082, -0.003272, 0.249979, 0, 0.081993, 0.001073, 0, -2.362303, 1.749848, 1.2> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0, 0, -0.012, 0.011999, 0.000157, 0, 0.000157, -0.011999, 0, -2.292985, 1.878766, 1.229> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0, 0, -0.012, 0.011999, 0.000157, 0, 0.000157, -0.011999, 0, -2.292985, 1.878766, 1.171> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <-0.000082, 0.003138, 0.04489, 0.008878, -0.339056, 0.023717, 0.044985, 0.001178, 0, -2.359816, 1.604871, 1.378> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <-0.000066, 0.00251, 0.035912, 0.059792, -0.293258, 0.020609, 0.035278, 0.007162, -0.000436, -2.350938, 1.265816, 1.401717> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <-0.000077, 0.002929, 0.041898, 0.021924, -0.107528, 0.007557, 0.041157, 0.008356, -0.000509, -2.291146, 0.972558, 1.422326> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.000082, -0.003138, 0.04489, 0.008878, -0.339056, -0.023717, 0.044985, 0.001178, 0, -2.359816, 1.604871, 1.022> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.000066, -0.00251, 0.035912, 0.059792, -0.293258, -0.020609, 0.035278, 0.007162, 0.000436, -2.350938, 1.265816, 0.998283> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.000077, -0.002929, 0.041898, 0.021924, -0.107528, -0.007557, 0.041157, 0.008356, 0.000509, -2.291146, 0.972558, 0.977674> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0, 0, 0.07, 0, -0.5, 0, 0.07, 0, 0, -2.35, 1.06, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0, 0, 0.052, 0, -0.475, 0, 0.052, 0, 0, -2.35, 0.56, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <0, 0, -0.085, 0.204, 0, 0, 0, -0.085, 0, -2.35, 0.085, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.034, -0.085, 0, -0.004642, 0.001857, 0, -2.35, 0.085, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.147, -0.085, 0, -0.002503, -0.004328, 0, -2.35, 0.085, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0, 0, 0.07, 0.001652, -0.499997, 0, 0.07, 0.000231, 0, -2.35, 1.06, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0, 0, 0.052, -0.001641, -0.474997, 0, 0.052, -0.00018, 0, -2.348348, 0.560003, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <0, 0, -0.085, 0.204, -0.000008, 0, -0.000003, -0.085, 0, -2.349989, 0.085006, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.034003, -0.084999, 0, -0.004642, 0.001857, 0, -2.349989, 0.085006, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.146997, -0.085006, 0, -0.002503, -0.004328, 0, -2.349989, 0.085006, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <0, 0, -0.14, 0, 0.15, 0, 0.14, 0, 0, -2.48, 0.935, -0.8> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0, 0, -0.155, 0, 0.36, 0, 0.155, 0, 0, -2.48, 1.085, -0.8> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <0, 0, -0.045, 0, 0.08, 0, 0.045, 0, 0, -2.48, 1.445, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <0, 0, -0.086, 0, 0.23, 0, 0.086, 0, 0, -2.48, 1.525, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <0, 0, -0.086, 0, 0.23, 0, 0.086, 0, 0, -2.48, 1.525, -0.8> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <0, 0, -0.064, 0.072, -0.068, 0, -0.043944, -0.046529, 0, -2.49, 1.61, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <0, 0, -0.03, 0, 0.035, 0, 0.03, 0, 0, -2.44, 1.565, -0.8> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <0, 0, -0.017, 0.026, -0.012, 0, -0.007124, -0.015435, 0, -2.398, 1.63, -0.8> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <0, 0, -0.016, 0.016, 0, 0, 0, -0.016, 0, -2.407, 1.653, -0.769> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <0, 0, -0.009, 0.003, 0, 0, 0, -0.009, 0, -2.391, 1.653, -0.769> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <0, 0, -0.016, 0.016, 0, 0, 0, -0.016, 0, -2.407, 1.653, -0.831> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <0, 0, -0.009, 0.003, 0, 0, 0, -0.009, 0, -2.391, 1.653, -0.831> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <0, 0, -0.0185, 0.016021, 0.00925, 0, 0.00925, -0.016021, 0, -2.407, 1.653, -0.769> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <0, 0, -0.0185, 0.016021, 0.00925, 0, 0.00925, -0.016021, 0, -2.407, 1.653, -0.831> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001325, 0.006304, -0.000868, -0.008, 0.003, 0.034, 0.006188, 0.001483, 0.001325, -2.398, 1.683, -0.786> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001325, -0.006304, -0.000868, -0.008, 0.003, -0.034, 0.006188, 0.001483, -0.001325, -2.398, 1.683, -0.814> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <0, 0.003062, -0.021786, 0, 0.049513, 0.006959, 0.022, 0, 0, -2.49, 1.615, -0.716> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <0, -0.003062, -0.021786, 0, 0.049513, -0.006959, 0.022, 0, 0, -2.49, 1.615, -0.884> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0, 0.004358, 0.04981, 0, -0.288896, 0.025275, 0.05, 0, 0, -2.48, 1.405, -0.615> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0, 0.003486, 0.039848, 0.045149, -0.255076, 0.022316, 0.039392, 0.006919, -0.000605, -2.48, 1.116104, -0.589725> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0, 0.003922, 0.044829, 0.017365, -0.098106, 0.008583, 0.044316, 0.007784, -0.000681, -2.434851, 0.861028, -0.567409> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <0, -0.004358, 0.04981, 0, -0.288896, -0.025275, 0.05, 0, 0, -2.48, 1.405, -0.985> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <0, -0.003486, 0.039848, 0.045149, -0.255076, -0.022316, 0.039392, 0.006919, 0.000605, -2.48, 1.116104, -1.010275> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <0, -0.003922, 0.044829, 0.017365, -0.098106, -0.008583, 0.044316, 0.007784, 0.000681, -2.434851, 0.861028, -1.032591> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0, 0, 0.075, 0.001454, -0.439998, 0, 0.075, 0.000248, 0, -2.48, 0.935, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0, 0, 0.058, -0.001451, -0.419997, 0, 0.058, -0.0002, 0, -2.478546, 0.495002, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <0, 0, -0.075, 0.18, -0.000007, 0, -0.000003, -0.075, 0, -2.479997, 0.075005, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <0, 0, -0.005, -0.030003, -0.074999, 0, -0.004642, 0.001857, 0, -2.479997, 0.075005, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <0, 0, -0.005, 0.129997, -0.075005, 0, -0.002499, -0.004331, 0, -2.479997, 0.075005, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0, 0, 0.075, 0, -0.44, 0, 0.075, 0, 0, -2.48, 0.935, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0, 0, 0.058, 0, -0.42, 0, 0.058, 0, 0, -2.48, 0.495, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <0, 0, -0.075, 0.18, 0, 0, 0, -0.075, 0, -2.48, 0.075, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <0, 0, -0.005, -0.03, -0.075, 0, -0.004642, 0.001857, 0, -2.48, 0.075, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <0, 0, -0.005, 0.13, -0.075, 0, -0.002499, -0.004331, 0, -2.48, 0.075, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <0, 0, -0.15, 0, 0.13, 0, 0.15, 0, 0, -0.42, 0.81, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <0, 0, -0.185, -0.004189, 0.319973, 0, 0.184984, 0.002422, 0, -0.42, 0.94, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <0, 0, -0.055, -0.000393, 0.059999, 0, 0.054999, 0.00036, 0, -0.424189, 1.259973, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <0, 0, -0.095, -0.001538, 0.234995, 0, 0.094998, 0.000622, 0, -0.424581, 1.319971, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <0, 0, -0.014, 0.014, 0.000092, 0, 0.000092, -0.014, 0, -0.343375, 1.441505, 0.034> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <0, 0, -0.014, 0.014, 0.000092, 0, 0.000092, -0.014, 0, -0.343375, 1.441505, -0.034> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <-0.000082, 0.006271, 0.059671, 0.003385, -0.258554, 0.027177, 0.059995, 0.000785, 0, -0.423731, 1.224976, 0.215> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <-0.000068, 0.005226, 0.049726, 0.042884, -0.224723, 0.023676, 0.049123, 0.009279, -0.000908, -0.420346, 0.966422, 0.242177> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <-0.000068, 0.005226, 0.049726, 0.016781, -0.087935, 0.009265, 0.049123, 0.009279, -0.000908, -0.377462, 0.741699, 0.265854> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <0.000082, -0.006271, 0.059671, 0.003385, -0.258554, -0.027177, 0.059995, 0.000785, 0, -0.423731, 1.224976, -0.215> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <0.000068, -0.005226, 0.049726, 0.042884, -0.224723, -0.023676, 0.049123, 0.009279, 0.000908, -0.420346, 0.966422, -0.242177> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <0.000068, -0.005226, 0.049726, 0.016781, -0.087935, -0.009265, 0.049123, 0.009279, 0.000908, -0.377462, 0.741699, -0.265854> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <0, 0, 0.09, 0.001272, -0.384998, 0, 0.09, 0.000297, 0, -0.42, 0.81, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <0, 0, 0.068, -0.001244, -0.359998, 0, 0.068, -0.000235, 0, -0.418728, 0.425002, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0, 0, -0.065, 0.156, -0.000006, 0, -0.000002, -0.065, 0, -0.419972, 0.065004, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.026002, -0.064999, 0, -0.004642, 0.001857, 0, -0.419972, 0.065004, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.112998, -0.065004, 0, -0.002493, -0.004334, 0, -0.419972, 0.065004, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <0, 0, 0.09, 0, -0.385, 0, 0.09, 0, 0, -0.42, 0.81, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <0, 0, 0.068, 0, -0.36, 0, 0.068, 0, 0, -0.42, 0.425, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0, 0, -0.065, 0.156, 0, 0, 0, -0.065, 0, -0.42, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.026, -0.065, 0, -0.004642, 0.001857, 0, -0.42, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.113, -0.065, 0, -0.002493, -0.004334, 0, -0.42, 0.065, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
