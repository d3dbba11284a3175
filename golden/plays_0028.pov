// choreo 0.1.0
// choreography plays
// frame 28
// time 1.166667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <0, 1.3, -5.2> sky <0, 1, 0> right x*image_width/image_height angle 61.927513 look_at <0, 1, 0> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
// bone lefty/short_man/pelvis
object { Pelvis matrix <-0.15, 0, 0, 0, 0.13, 0, 0, 0, -0.15, 1.4, 0.81, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone lefty/short_man/spine
object { Torso matrix <-0.184746, -0.009682, 0, -0.016748, 0.319561, 0, 0, 0, -0.185, 1.4, 0.94, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/neck
object { Limb matrix <-0.054665, 0.001909, -0.005749, 0.002094, 0.059963, 0, 0.005746, -0.000201, -0.054699, 1.383252, 1.259561, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/head
object { Head matrix <-0.094422, 0.003297, -0.00993, 0.008201, 0.234857, 0, 0.009924, -0.000347, -0.09448, 1.385346, 1.319525, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/l_eye
object { Eye matrix <-0.013915, 0.000486, -0.001463, 0.001463, -0.000051, -0.013923, -0.000489, -0.013991, 0, 1.431929, 1.438972, -0.077997> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone lefty/short_man/r_eye
object { Eye matrix <-0.013915, 0.000486, -0.001463, 0.001463, -0.000051, -0.013923, -0.000489, -0.013991, 0, 1.364342, 1.441332, -0.085105> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone lefty/short_man/l_upperarm
object { Limb matrix <-0.019233, 0.056779, 0.002501, 0.238441, 0.083477, -0.061462, -0.014225, -0.002253, -0.058246, 1.59979, 1.235862, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/l_forearm
object { Limb matrix <-0.041809, 0.022509, 0.015664, 0.088054, 0.204266, -0.058498, -0.019637, -0.004637, -0.045748, 1.83823, 1.319338, -0.061462> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/l_hand
object { Hand matrix <-0.03543, 0.033235, 0.011839, 0.05276, 0.06672, -0.029408, -0.019637, -0.004637, -0.045748, 1.926285, 1.523604, -0.11996> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/r_upperarm
object { Limb matrix <0.059918, -0.00314, 0, -0.013607, -0.259644, 0, 0, 0, -0.06, 1.170379, 1.213357, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/r_forearm
object { Limb matrix <0.049931, -0.002617, 0, -0.011854, -0.226195, -0.039939, 0.000454, 0.008671, -0.04924, 1.156772, 0.953714, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/r_hand
object { Hand matrix <0.049931, -0.002617, 0, -0.004639, -0.088511, -0.015628, 0.000454, 0.008671, -0.04924, 1.144917, 0.727518, -0.039939> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone lefty/short_man/l_thigh
object { Limb matrix <0.09, 0, 0, 0, -0.385, 0, 0, 0, -0.09, 1.48, 0.81, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone lefty/short_man/l_calf
object { Limb matrix <0.068, 0, 0, 0, -0.36, 0, 0, 0, -0.068, 1.48, 0.425, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone lefty/short_man/l_foot
object { Foot matrix <-0.065, 0, 0, 0, 0, -0.156, 0, -0.065, 0, 1.48, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone lefty/short_man/l_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.065, 0.026, 0, 0.001857, 0.004642, 1.48, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone lefty/short_man/l_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.065, -0.113, 0, -0.004334, 0.002493, 1.48, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone lefty/short_man/r_thigh
object { Limb matrix <0.09, 0, 0, 0, -0.385, 0, 0, 0, -0.09, 1.32, 0.81, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone lefty/short_man/r_calf
object { Limb matrix <0.068, 0, 0, 0, -0.36, 0, 0, 0, -0.068, 1.32, 0.425, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone lefty/short_man/r_foot
object { Foot matrix <-0.065, 0, 0, 0, 0, -0.156, 0, -0.065, 0, 1.32, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone lefty/short_man/r_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.065, 0.026, 0, 0.001857, 0.004642, 1.32, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone lefty/short_man/r_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.065, -0.113, 0, -0.004334, 0.002493, 1.32, 0.065, 0> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby/pelvis
object { Pelvis matrix <-0.14, 0, 0, 0, 0.15, 0, 0, 0, -0.14, 0, 0.903896, 0> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/spine
object { Torso matrix <-0.15484, 0.000688, -0.007002, 0.002333, 0.359624, -0.01628, 0.006964, -0.007048, -0.154683, 0, 1.053896, 0> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone righty/bobby/neck
object { Limb matrix <-0.044995, -0.000285, 0.000608, -0.000508, 0.079998, -0.000043, -0.000608, -0.000028, -0.044996, 0.002333, 1.41352, -0.01628> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/skull
object { Skull matrix <-0.08599, -0.000545, 0.001162, -0.00146, 0.229995, -0.000122, -0.001162, -0.000053, -0.085992, 0.001825, 1.493518, -0.016323> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/hair
object { Hair matrix <-0.08599, -0.000545, 0.001162, -0.00146, 0.229995, -0.000122, -0.001162, -0.000053, -0.085992, 0.001825, 1.493518, -0.016323> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone righty/bobby_head/jaw
object { Jaw matrix <-0.063993, -0.000406, 0.000865, -0.000541, -0.068043, -0.071957, 0.000889, -0.046501, 0.043965, 0.001421, 1.578523, -0.006369> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/mouth
object { Mouth matrix <-0.029997, -0.00019, 0.000405, -0.000222, 0.034999, -0.000019, -0.000405, -0.000019, -0.029997, 0.001031, 1.533493, -0.056341> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone righty/bobby_head/nose
object { Nose matrix <-0.016998, -0.000108, 0.00023, -0.000275, -0.012016, -0.025991, 0.000194, -0.015431, 0.007132, 0.000051, 1.598466, -0.098371> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/l_eye
object { Eye matrix <-0.015998, -0.000101, 0.000216, -0.000216, -0.00001, -0.015999, 0.000102, -0.016, 0.000009, 0.031023, 1.621667, -0.089803> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone righty/bobby_head/l_pupil
object { Pupil matrix <-0.008999, -0.000057, 0.000122, -0.000041, -0.000002, -0.003, 0.000057, -0.009, 0.000005, 0.030807, 1.621658, -0.105802> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone righty/bobby_head/r_eye
object { Eye matrix <-0.015998, -0.000101, 0.000216, -0.000216, -0.00001, -0.015999, 0.000102, -0.016, 0.000009, -0.03097, 1.621274, -0.088965> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone righty/bobby_head/r_pupil
object { Pupil matrix <-0.008999, -0.000057, 0.000122, -0.000041, -0.000002, -0.003, 0.000057, -0.009, 0.000005, -0.031186, 1.621264, -0.104964> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone righty/bobby_head/l_lid
object { Lid matrix <-0.018498, -0.000117, 0.00025, -0.000275, 0.00924, -0.016025, -0.000023, -0.016027, -0.009241, 0.031023, 1.621667, -0.089803> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/r_lid
object { Lid matrix <-0.018498, -0.000117, 0.00025, -0.000275, 0.00924, -0.016025, -0.000023, -0.016027, -0.009241, -0.03097, 1.621274, -0.088965> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/l_brow
object { Brow matrix <-0.00089, 0.006299, 0.001333, 0.034085, 0.00322, 0.007538, 0.001232, 0.001488, -0.006206, 0.013713, 1.651553, -0.098589> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby_head/r_brow
object { Brow matrix <-0.000846, -0.00631, -0.00131, -0.033907, 0.002789, 0.008457, -0.001418, 0.001471, -0.006171, -0.014284, 1.651376, -0.09821> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby_head/l_ear
object { Ear matrix <-0.021803, 0.002924, 0.000293, 0.006644, 0.049557, -0.00012, -0.000297, -0.000014, -0.021998, 0.08538, 1.584055, -0.007507> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby_head/r_ear
object { Ear matrix <-0.021764, -0.0032, 0.000296, -0.007272, 0.049468, 0.000068, -0.000297, -0.000014, -0.021998, -0.082602, 1.58299, -0.005237> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/l_upperarm
object { Limb matrix <0.049787, 0.004132, 0.002053, 0.017708, -0.267859, 0.109717, 0.00346, -0.018711, -0.046238, 0.186883, 1.372741, -0.006114> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone righty/bobby/l_forearm
object { Limb matrix <0.039829, 0.003306, 0.001643, 0.018759, -0.253396, 0.055121, 0.002302, -0.008325, -0.039056, 0.204591, 1.104882, 0.103603> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/l_hand
object { Hand matrix <0.044808, 0.003719, 0.001848, 0.007215, -0.09746, 0.0212, 0.002589, -0.009366, -0.043938, 0.22335, 0.851486, 0.158725> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/r_upperarm
object { Limb matrix <0.045684, -0.01922, 0.006596, -0.101764, -0.263883, -0.064107, 0.010251, 0.007784, -0.048315, -0.182735, 1.374383, -0.022829> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone righty/bobby/r_forearm
object { Limb matrix <0.033942, -0.021003, 0.002609, -0.083809, -0.158803, -0.188037, 0.016783, 0.023707, -0.027501, -0.2845, 1.110499, -0.086937> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/r_hand
object { Hand matrix <0.038185, -0.023628, 0.002935, -0.032234, -0.061078, -0.072322, 0.018881, 0.02667, -0.030939, -0.368308, 0.951697, -0.274973> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/l_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.424142, -0.117062, 0, 0.019954, -0.072297, 0.085, 0.903896, 0> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/l_calf
object { Limb matrix <0.058, 0, 0, 0, -0.413435, -0.073971, 0, 0.010215, -0.057093, 0.085, 0.479754, -0.117062> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/l_foot
object { Foot matrix <-0.075, 0, 0, 0, 0.028382, -0.177748, 0, -0.074062, -0.011826, 0.085, 0.066319, -0.191033> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone righty/bobby/l_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.078792, 0.017799, 0, 0.001102, 0.004877, 0.085, 0.066319, -0.191033> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby/l_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.053564, -0.140199, 0, -0.004671, 0.001784, 0.085, 0.066319, -0.191033> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby/r_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.439961, -0.005822, 0, 0.000992, -0.074993, -0.085, 0.903896, 0> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/r_calf
object { Limb matrix <0.058, 0, 0, 0, -0.3775, 0.184103, 0, -0.025424, -0.052131, -0.085, 0.463935, -0.005822> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone righty/bobby/r_foot
object { Foot matrix <-0.075, 0, 0, 0, -0.05422, -0.17164, 0, -0.071517, 0.022592, -0.085, 0.086435, 0.178281> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone righty/bobby/r_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.06248, 0.051198, 0, 0.003169, 0.003867, -0.085, 0.086435, 0.178281> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone righty/bobby/r_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.110676, -0.10137, 0, -0.003377, 0.003687, -0.085, 0.086435, 0.178281> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/pelvis
object { Pelvis matrix <-0.112583, 0, -0.065, 0, 0.17, 0, 0.065, 0, -0.112583, -1.5, 1.0413, 0.6> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.13058, 0.000347, -0.069661, 0.014649, 0.418977, -0.025373, 0.069471, -0.010318, -0.130274, -1.5, 1.2113, 0.6> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <-0.034639, 0.000094, -0.020003, 0.000205, 0.1, 0.000114, 0.020003, -0.000002, -0.034639, -1.485351, 1.630277, 0.574627> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <-0.071011, 0.000192, -0.041006, 0.000512, 0.249999, 0.000285, 0.041006, -0.000003, -0.071011, -1.485146, 1.730277, 0.574741> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <-0.010392, 0.000028, -0.006001, 0.006001, 0, -0.010392, -0.000025, -0.012, -0.000014, -1.424265, 1.858205, 0.527904> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <-0.010392, 0.000028, -0.006001, 0.006001, 0, -0.010392, -0.000025, -0.012, -0.000014, -1.474492, 1.858341, 0.4989> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.039716, 0.003026, 0.02094, 0.028579, -0.338756, -0.00525, 0.020816, 0.002373, -0.039825, -1.329871, 1.584969, 0.661128> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <0.031773, 0.002421, 0.016752, 0.074672, -0.271942, -0.10233, 0.014359, 0.015007, -0.029404, -1.301292, 1.246213, 0.655877> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <0.037068, 0.002824, 0.019544, 0.02738, -0.099712, -0.037521, 0.016752, 0.017509, -0.034305, -1.22662, 0.974271, 0.553547> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.039497, -0.003237, 0.021319, -0.078077, -0.316499, 0.096603, 0.018926, -0.016118, -0.03751, -1.64397, 1.585804, 0.493564> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.031598, -0.002589, 0.017055, -0.045936, -0.29368, 0.040519, 0.016346, -0.006879, -0.031329, -1.722047, 1.269304, 0.590167> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.036864, -0.003021, 0.019898, -0.016843, -0.107683, 0.014857, 0.01907, -0.008026, -0.03655, -1.767983, 0.975624, 0.630685> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0.060622, 0, 0.035, 0.004523, -0.499918, -0.007834, 0.034994, 0.001266, -0.060612, -1.417728, 1.0413, 0.6475> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0.045033, 0, 0.026, -0.164954, -0.341739, 0.285709, 0.018706, -0.036116, -0.032399, -1.413204, 0.541382, 0.639666> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <-0.073612, 0, -0.0425, 0.087224, -0.105755, -0.151076, -0.022032, -0.072686, 0.038161, -1.578159, 0.199643, 0.925375> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.03657, -0.055061, 0.06334, -0.001504, 0.003995, 0.002604, -1.578159, 0.199643, 0.925375> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.04082, -0.148892, -0.070702, -0.002192, -0.002404, 0.003797, -1.578159, 0.199643, 0.925375> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0.060622, 0, 0.035, 0.067273, -0.481557, -0.11652, 0.033709, 0.018836, -0.058386, -1.582272, 1.0413, 0.5525> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0.045033, 0, 0.026, -0.00852, -0.474694, 0.014757, 0.025983, -0.001865, -0.045004, -1.514999, 0.559743, 0.43598> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <-0.073612, 0, -0.0425, 0.102, 0, -0.176669, 0, -0.085, 0, -1.52352, 0.085049, 0.450737> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.017, -0.085, 0.029445, -0.002321, 0.001857, 0.00402, -1.52352, 0.085049, 0.450737> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.0735, -0.085, -0.127306, -0.001251, -0.004328, 0.002168, -1.52352, 0.085049, 0.450737> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
