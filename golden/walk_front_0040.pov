// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.252667, 1.037881, -13.826229> sky <0, 1, 0> right x*5.693893 up y*4.27042 look_at <-0.252667, 1.037881, -0.06896> }
light_source { <-0.252667, 1.037881, -13.826229> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <-0.008284, 0, -0.129736, 0, 0.17, 0, 0.129736, 0, -0.008284, -0.710811, 1.008244, 1.2> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <0.008032, -0.001219, -0.147777, 0.029238, 0.418977, -0.001867, 0.147422, -0.010252, 0.008098, -0.710811, 1.178244, 1.2> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000143, -0.00033, -0.039998, -0.000004, 0.099997, -0.000825, 0.04, 0.000003, 0.000143, -0.681573, 1.597221, 1.198133> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000293, -0.000677, -0.081997, -0.00001, 0.249991, -0.002063, 0.081999, 0.000006, 0.000293, -0.681577, 1.697218, 1.197308> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000043, -0.000099, -0.012, 0.012, 0.000001, 0.000043, 0, -0.012, 0.000099, -0.610686, 1.825458, 1.225505> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000043, -0.000099, -0.012, 0.012, 0.000001, 0.000043, 0, -0.012, 0.000099, -0.610479, 1.824979, 1.167507> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <-0.002218, 0.003501, 0.044809, -0.187046, -0.283632, 0.012904, 0.037513, -0.024567, 0.003776, -0.694366, 1.553797, 1.376065> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <-0.001774, 0.002801, 0.035847, -0.119107, -0.274901, 0.015584, 0.032993, -0.01414, 0.002738, -0.881412, 1.270165, 1.388969> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <-0.00207, 0.003268, 0.041821, -0.043672, -0.100797, 0.005714, 0.038492, -0.016497, 0.003194, -1.000519, 0.995264, 1.404553> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <-0.002655, -0.002762, 0.044837, 0.090396, -0.327428, -0.014815, 0.043299, 0.011805, 0.003291, -0.675045, 1.550865, 1.020602> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <-0.002124, -0.002209, 0.035869, 0.246098, -0.171522, 0.004007, 0.020478, 0.029453, 0.003027, -0.584649, 1.223437, 1.005787> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <-0.002478, -0.002578, 0.041848, 0.090236, -0.062891, 0.001469, 0.023891, 0.034362, 0.003531, -0.338551, 1.051915, 1.009794> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0.00446, 0, 0.069858, 0.160317, -0.473491, -0.010236, 0.066154, 0.02249, -0.004224, -0.704758, 1.008244, 1.294807> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0.003313, 0, 0.051894, 0.152301, -0.449816, -0.009724, 0.049143, 0.016707, -0.003138, -0.544441, 0.534753, 1.284571> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <-0.005416, 0, -0.084827, 0.203033, 0.01502, -0.012963, 0.006245, -0.084769, -0.000399, -0.39214, 0.084937, 1.274847> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0.00446, 0, 0.069858, -0.183328, -0.465031, 0.011705, 0.064972, -0.025718, -0.004148, -0.716864, 1.008244, 1.105193> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0.003313, 0, 0.051894, -0.271142, -0.389625, 0.017312, 0.042567, -0.029743, -0.002718, -0.900193, 0.543214, 1.116898> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <-0.005416, 0, -0.084827, 0.193864, -0.062287, -0.012378, -0.0259, -0.080941, 0.001654, -1.171334, 0.153589, 1.134211> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <-0.004609, 0, -0.139924, 0, 0.15, 0, 0.139924, 0, -0.004609, -0.827667, 0.925667, -0.8> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0.003991, -0.000636, -0.154947, 0.025099, 0.359123, -0.000827, 0.154571, -0.010794, 0.004026, -0.827667, 1.075667, -0.8> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <0.000024, -0.000185, -0.045, -0.000001, 0.079999, -0.000328, 0.045, 0.000001, 0.000024, -0.802568, 1.43479, -0.800827> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.005812, -0.000352, -0.085803, -0.000003, 0.229998, -0.000944, 0.085803, -0.000023, -0.005812, -0.802569, 1.514789, -0.801155> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.005812, -0.000352, -0.085803, -0.000003, 0.229998, -0.000944, 0.085803, -0.000023, -0.005812, -0.802569, 1.514789, -0.801155> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.004325, -0.000262, -0.063853, 0.071836, -0.068018, -0.004587, -0.043843, -0.046517, 0.003161, -0.812548, 1.599791, -0.800828> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.002028, -0.000123, -0.029931, -0.000001, 0.035, -0.000144, 0.029931, -0.000008, -0.002027, -0.762661, 1.554778, -0.804022> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.001149, -0.00007, -0.016961, 0.025941, -0.012007, -0.001708, -0.007107, -0.015433, 0.000545, -0.720758, 1.619767, -0.807128> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.001081, -0.000066, -0.015963, 0.015963, -0.000004, -0.001081, 0, -0.016, 0.000066, -0.727643, 1.642896, -0.775685> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.000608, -0.000037, -0.008979, 0.002993, -0.000001, -0.000203, 0, -0.009, 0.000037, -0.711679, 1.642892, -0.776766> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.001081, -0.000066, -0.015963, 0.015963, -0.000004, -0.001081, 0, -0.016, 0.000066, -0.731833, 1.642642, -0.837543> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.000608, -0.000037, -0.008979, 0.002993, -0.000001, -0.000203, 0, -0.009, 0.000037, -0.71587, 1.642638, -0.838624> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.00125, -0.000076, -0.018458, 0.015985, 0.009246, -0.001121, 0.009229, -0.016024, -0.000559, -0.727643, 1.642896, -0.775685> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.00125, -0.000076, -0.018458, 0.015985, 0.009246, -0.001121, 0.009229, -0.016024, -0.000559, -0.731833, 1.642642, -0.837543> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001381, 0.006301, -0.000802, -0.005684, 0.003141, 0.03445, 0.006264, 0.001487, 0.000898, -0.719813, 1.672824, -0.793377> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001264, -0.006308, -0.00093, -0.01028, 0.002863, -0.033394, 0.006084, 0.001476, -0.001746, -0.721705, 1.672709, -0.821313> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.001472, 0.002973, -0.021748, 0.00047, 0.049541, 0.00674, 0.02195, -0.000006, -0.001487, -0.806871, 1.605135, -0.717041> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.001472, -0.003151, -0.021723, -0.000471, 0.049484, -0.007146, 0.02195, -0.000006, -0.001487, -0.818225, 1.604447, -0.884656> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <-0.000979, 0.004551, 0.049783, -0.104612, -0.26953, 0.022585, 0.046623, -0.017882, 0.002552, -0.81012, 1.395646, -0.615798> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <-0.000783, 0.003641, 0.039826, -0.050266, -0.254123, 0.022245, 0.039238, -0.007633, 0.001469, -0.914732, 1.126116, -0.593213> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <-0.000881, 0.004096, 0.044805, -0.019333, -0.09774, 0.008556, 0.044142, -0.008587, 0.001653, -0.964998, 0.871993, -0.570967> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.001586, -0.004143, 0.049803, 0.016086, -0.288599, -0.023495, 0.049898, 0.002634, 0.001809, -0.800593, 1.394128, -0.985672> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.001269, -0.003314, 0.039842, 0.1092, -0.235406, -0.016104, 0.036279, 0.016655, 0.002541, -0.784507, 1.10553, -1.009167> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.001428, -0.003729, 0.044823, 0.042, -0.090541, -0.006194, 0.040814, 0.018737, 0.002859, -0.675307, 0.870124, -1.025271> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0.002469, 0, 0.074959, 0.056132, -0.436401, -0.001849, 0.074346, 0.009573, -0.002449, -0.824868, 0.925667, -0.715046> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0.00191, 0, 0.057969, 0.05358, -0.416565, -0.001765, 0.057494, 0.007403, -0.001894, -0.768736, 0.489266, -0.716895> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <-0.002469, 0, -0.074959, 0.179902, 0, -0.005926, 0, -0.075, 0, -0.715156, 0.072701, -0.71866> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0.002469, 0, 0.074959, -0.023015, -0.439397, 0.000758, 0.074857, -0.003925, -0.002466, -0.830465, 0.925667, -0.884954> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0.00191, 0, 0.057969, -0.329276, -0.260499, 0.010846, 0.035954, -0.045496, -0.001184, -0.85348, 0.48627, -0.884196> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <-0.002469, 0, -0.074959, 0.169053, -0.061564, -0.005569, -0.025638, -0.070477, 0.000845, -1.182756, 0.225771, -0.873349> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <0.004938, 0, -0.149919, 0, 0.13, 0, 0.149919, 0, 0.004938, 0.952233, 0.801911, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <-0.004764, 0.000759, -0.184937, 0.02231, 0.31922, 0.000735, 0.184488, -0.012883, -0.004805, 0.952233, 0.931911, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <-0.00003, 0.000226, -0.055, -0.000001, 0.059999, 0.000246, 0.055, 0.000001, -0.00003, 0.974543, 1.251132, 0.000735> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <-0.000051, 0.00039, -0.094999, -0.000003, 0.234998, 0.000964, 0.095, 0.000002, -0.000051, 0.974542, 1.311131, 0.000981> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <-0.000008, 0.000057, -0.014, 0.014, 0, -0.000008, 0, -0.014, -0.000057, 1.056559, 1.431992, 0.035433> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <-0.000008, 0.000057, -0.014, 0.014, 0, -0.000008, 0, -0.014, -0.000057, 1.056522, 1.432271, -0.032567> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <0.001974, 0.006012, 0.059665, 0.014568, -0.258331, 0.025547, 0.059873, 0.003149, -0.002298, 0.977639, 1.215335, 0.215581> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <0.001645, 0.00501, 0.049721, 0.096714, -0.207921, 0.01775, 0.045335, 0.020781, -0.003593, 0.992207, 0.957004, 0.241128> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <0.001645, 0.00501, 0.049721, 0.037845, -0.081361, 0.006946, 0.045335, 0.020781, -0.003593, 1.088921, 0.749082, 0.258878> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <0.001099, -0.006501, 0.059637, -0.093872, -0.241215, -0.024565, 0.055942, -0.021428, -0.003367, 0.966567, 1.217099, -0.214272> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <0.000916, -0.005418, 0.049697, -0.044541, -0.224404, -0.023642, 0.049045, -0.00953, -0.001943, 0.872695, 0.975884, -0.238838> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <0.000916, -0.005418, 0.049697, -0.017429, -0.08781, -0.009251, 0.049045, -0.00953, -0.001943, 0.828154, 0.75148, -0.262479> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <-0.002963, 0, 0.089951, -0.049115, -0.381851, -0.001618, 0.089215, -0.011488, 0.002939, 0.9496, 0.801911, 0.079957> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <-0.002239, 0, 0.067963, -0.045926, -0.357055, -0.001513, 0.067407, -0.00868, 0.00222, 0.900484, 0.42006, 0.078339> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0.00214, 0, -0.064965, 0.155915, 0, 0.005136, 0, -0.065, 0, 0.854558, 0.063005, 0.076826> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_thigh
object { Limb matrix <-0.002963, 0, 0.089951, 0.15035, -0.354394, 0.004953, 0.082801, 0.035166, 0.002727, 0.954867, 0.801911, -0.079957> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <-0.002239, 0, 0.067963, 0.006279, -0.359945, 0.000207, 0.067953, 0.001187, 0.002238, 1.105217, 0.447517, -0.075004> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0.00214, 0, -0.064965, 0.155536, 0.010882, 0.005123, 0.004532, -0.064842, 0.000149, 1.111497, 0.087572, -0.074797> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
