// choreo 0.1.0
// choreography bench
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <0.9, 1.35, 0.3> sky <0, 1, 0> right x*image_width/image_height angle 48.455491 look_at <-1.25, 0.8, 3.4> }
light_source { <3, 7, -2> color rgb <1, 0.95, 0.85> spotlight radius 18 falloff 30 tightness 10 point_at <-1.2, 0.6, 3.6> }
light_source { <-2, 6, -4> color rgb <0.45, 0.5, 0.6> area_light <3, 0, 0>, <0, 0, 3>, 4, 4 adaptive 1 jitter }
// bone bobby/bobby/pelvis
object { Pelvis matrix <-0.14, 0, 0, 0, 0.15, 0, 0, 0, -0.14, -1.2, 0.923, 2.874445> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <-0.154975, -0.000051, -0.002805, 0, 0.359941, -0.006516, 0.002805, -0.002805, -0.154949, -1.2, 1.073, 2.874445> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.045, -0.000015, 0, -0.000026, 0.08, 0, 0, 0, -0.045, -1.2, 1.432941, 2.867929> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.086, -0.000028, 0, -0.000075, 0.23, -0.000001, 0, 0, -0.086, -1.200026, 1.512941, 2.867929> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.086, -0.000028, 0, -0.000075, 0.23, -0.000001, 0, 0, -0.086, -1.200026, 1.512941, 2.867929> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.064, -0.000021, 0, 0.000022, -0.068, -0.072, 0.000015, -0.046529, 0.043944, -1.200054, 1.597941, 2.877929> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.03, -0.00001, 0, -0.000011, 0.035, 0, 0, 0, -0.03, -1.200039, 1.552941, 2.827929> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.017, -0.000006, 0, 0.000004, -0.012, -0.026, 0.000005, -0.015435, 0.007124, -1.200061, 1.617941, 2.785929> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.016, -0.000005, 0, 0, 0, -0.016, 0.000005, -0.016, 0, -1.169068, 1.640951, 2.794928> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.009, -0.000003, 0, 0, 0, -0.003, 0.000003, -0.009, 0, -1.169068, 1.640951, 2.778928> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.016, -0.000005, 0, 0, 0, -0.016, 0.000005, -0.016, 0, -1.231068, 1.640931, 2.794929> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.009, -0.000003, 0, 0, 0, -0.003, 0.000003, -0.009, 0, -1.231068, 1.640931, 2.778929> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.0185, -0.000006, 0, -0.000003, 0.00925, -0.016021, 0.000005, -0.016021, -0.00925, -1.169068, 1.640951, 2.794928> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.0185, -0.000006, 0, -0.000003, 0.00925, -0.016021, 0.000005, -0.016021, -0.00925, -1.231068, 1.640931, 2.794929> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.00087, 0.006304, 0.001325, 0.033999, 0.003011, 0.008, 0.001325, 0.001484, -0.006188, -1.186078, 1.670945, 2.785928> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <-0.000866, -0.006304, -0.001325, -0.034001, 0.002989, 0.008, -0.001326, 0.001483, -0.006188, -1.214078, 1.670936, 2.785928> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.021787, 0.003055, 0, 0.006942, 0.049516, 0, 0, 0, -0.022, -1.116056, 1.602969, 2.877928> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.021785, -0.003069, 0, -0.006975, 0.049511, 0, 0, 0, -0.022, -1.284056, 1.602914, 2.877929> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.049802, 0.004373, 0.000822, 0.024328, -0.285473, 0.044867, 0.001486, -0.007636, -0.049391, -1.01503, 1.393008, 2.872001> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0.039841, 0.003499, 0.000658, 0.022822, -0.258948, -0.004984, 0.000588, 0.000822, -0.039987, -0.990702, 1.107535, 2.916868> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0.044821, 0.003936, 0.00074, 0.008778, -0.099596, -0.001917, 0.000662, 0.000924, -0.044986, -0.96788, 0.848586, 2.911883> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <0.049802, -0.004341, 0.00098, -0.024693, -0.28815, -0.021448, 0.001295, 0.0036, -0.049853, -1.38497, 1.392887, 2.865305> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <0.039841, -0.003473, 0.000784, -0.019926, -0.246641, -0.079821, 0.00181, 0.012171, -0.03806, -1.409663, 1.104737, 2.843857> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <0.044821, -0.003907, 0.000882, -0.007664, -0.094862, -0.0307, 0.002036, 0.013693, -0.042818, -1.429589, 0.858097, 2.764036> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.431306, -0.087036, 0, 0.014836, -0.073518, -1.115, 0.923, 2.874445> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0.058, 0, 0, 0, -0.416694, 0.052592, 0, -0.007263, -0.057543, -1.115, 0.491694, 2.787408> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <-0.075, 0, 0, 0, 0, -0.18, 0, -0.075, 0, -1.115, 0.075, 2.84> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.075, 0.03, 0, 0.001857, 0.004642, -1.115, 0.075, 2.84> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.075, -0.13, 0, -0.004331, 0.002499, -1.115, 0.075, 2.84> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.421695, -0.125592, 0, 0.021408, -0.07188, -1.285, 0.923, 2.874445> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0.058, 0, 0, 0, -0.401338, 0.123804, 0, -0.017097, -0.055423, -1.285, 0.501305, 2.748853> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <-0.075, 0, 0, 0, -0.005599, -0.179913, 0, -0.074964, 0.002333, -1.285, 0.099967, 2.872657> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.074031, 0.032318, 0, 0.002, 0.004582, -1.285, 0.099967, 2.872657> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.079008, -0.127604, 0, -0.004251, 0.002632, -1.285, 0.099967, 2.872657> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -5.318743, 1.007015, 2.75> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.010216, 0.000714, -0.147645, 0.029298, 0.418977, 0, 0.147286, -0.010299, -0.010241, -5.318743, 1.177015, 2.75> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000007, 0.000193, -0.04, 0.000017, 0.099999, 0.000483, 0.04, -0.000007, 0.000007, -5.289446, 1.595992, 2.75> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000014, 0.000396, -0.081999, 0.000042, 0.249997, 0.001207, 0.082, -0.000014, 0.000014, -5.289429, 1.695991, 2.750483> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000002, 0.000058, -0.012, 0.012, -0.000002, 0.000002, -0.000002, -0.012, -0.000058, -5.218412, 1.823838, 2.780112> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000002, 0.000058, -0.012, 0.012, -0.000002, 0.000002, -0.000002, -0.012, -0.000058, -5.218403, 1.824118, 2.722113> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.003318, 0.002915, 0.044783, 0.093891, -0.326466, 0.014292, 0.043123, 0.012227, -0.003991, -5.280298, 1.550243, 2.927573> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <0.002654, 0.002332, 0.035826, 0.255049, -0.15772, -0.00863, 0.018768, 0.030535, -0.003378, -5.186407, 1.223776, 2.941866> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <0.003097, 0.00272, 0.041797, 0.093518, -0.057831, -0.003164, 0.021896, 0.035624, -0.003941, -4.931358, 1.066057, 2.933236> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.00288, -0.003348, 0.044783, -0.190104, -0.281749, -0.00884, 0.037197, -0.024964, -0.004258, -5.304872, 1.551961, 2.572427> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.002304, -0.002678, 0.035826, -0.122129, -0.273725, -0.012611, 0.032801, -0.014488, -0.003192, -5.494975, 1.270212, 2.563587> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.002688, -0.003125, 0.041797, -0.04478, -0.100366, -0.004624, 0.038268, -0.016902, -0.003724, -5.617104, 0.996487, 2.550976> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0, 0, 0.07, 0.015718, -0.499753, 0, 0.069965, 0.0022, 0, -5.318743, 1.007015, 2.845> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0, 0, 0.052, -0.29512, -0.372195, 0, 0.040746, -0.032308, 0, -5.303026, 0.507263, 2.845> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <0, 0, -0.085, 0.187683, -0.079945, 0, -0.03331, -0.078201, 0, -5.598146, 0.135067, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.064591, -0.064877, 0, -0.003543, 0.003528, 0, -5.598146, 0.135067, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.101932, -0.135808, 0, -0.003999, -0.003001, 0, -5.598146, 0.135067, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0, 0, 0.07, 0.234703, -0.441491, 0, 0.061809, 0.032858, 0, -5.318743, 1.007015, 2.655> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0, 0, 0.052, 0.08884, -0.466618, 0, 0.051082, 0.009726, 0, -5.08404, 0.565524, 2.655> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <0, 0, -0.085, 0.1984, 0.047471, 0, 0.01978, -0.082667, 0, -4.9952, 0.098906, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.013287, -0.090578, 0, -0.004947, 0.000726, 0, -4.9952, 0.098906, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.162744, -0.048459, 0, -0.001427, -0.004792, 0, -4.9952, 0.098906, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// prop paper
object { Newspaper matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, -1.72, 0.45, 3.9> texture { pigment { color rgb <0.92, 0.91, 0.86> } finish { diffuse 0.6 specular 0 } } }
