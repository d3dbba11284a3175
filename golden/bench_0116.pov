// choreo 0.1.0
// choreography bench
// frame 116
// time 4.833333
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <0.9, 1.35, 0.3> sky <0, 1, 0> right x*image_width/image_height angle 48.455491 look_at <-1.25, 0.8, 3.4> }
light_source { <3, 7, -2> color rgb <1, 0.95, 0.85> spotlight radius 18 falloff 30 tightness 10 point_at <-1.2, 0.6, 3.6> }
light_source { <-2, 6, -4> color rgb <0.45, 0.5, 0.6> area_light <3, 0, 0>, <0, 0, 3>, 4, 4 adaptive 1 jitter }
// bone bobby/bobby/pelvis
object { Pelvis matrix <-0.14, 0, 0, 0, 0.15, 0, 0, 0, -0.14, -1.2, 0.525, 3.898976> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <-0.15441, 0, 0.013509, -0.00328, 0.358028, -0.037487, -0.013435, -0.016202, -0.153564, -1.2, 0.675, 3.898976> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.040785, -0.000537, 0.019008, 0.002601, 0.079573, 0.007829, -0.01896, 0.004609, -0.04055, -1.20328, 1.033028, 3.861489> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.084155, 0.007608, 0.016002, 0.042212, 0.180484, 0.136175, -0.008053, 0.052762, -0.067434, -1.200679, 1.112601, 3.869318> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.084155, 0.007608, 0.016002, 0.042212, 0.180484, 0.136175, -0.008053, 0.052762, -0.067434, -1.200679, 1.112601, 3.869318> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.062627, 0.005662, 0.011909, -0.019222, -0.009188, -0.096717, -0.004425, -0.063472, 0.006909, -1.184142, 1.173167, 3.927485> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.029356, 0.002654, 0.005582, 0.006423, 0.027465, 0.020722, -0.002809, 0.018405, -0.023523, -1.197083, 1.16853, 3.861636> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.016635, 0.001504, 0.003163, -0.004637, 0.006535, -0.027492, -0.002166, -0.016483, -0.003553, -1.189086, 1.245304, 3.867188> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.015657, 0.001415, 0.002977, -0.001498, 0.009816, -0.012546, -0.002936, -0.012555, -0.009473, -1.153688, 1.255089, 3.882094> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.008807, 0.000796, 0.001675, -0.000281, 0.001841, -0.002352, -0.001652, -0.007062, -0.005329, -1.155186, 1.264905, 3.869548> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.015657, 0.001415, 0.002977, -0.001498, 0.009816, -0.012546, -0.002936, -0.012555, -0.009473, -1.214357, 1.260574, 3.893631> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.008807, 0.000796, 0.001675, -0.000281, 0.001841, -0.002352, -0.001652, -0.007062, -0.005329, -1.215856, 1.27039, 3.881085> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.018103, 0.001637, 0.003442, 0.000197, 0.017088, -0.007086, -0.003807, -0.006897, -0.016739, -1.153688, 1.255089, 3.882094> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.018103, 0.001637, 0.003442, 0.000197, 0.017088, -0.007086, -0.003807, -0.006897, -0.016739, -1.214357, 1.260574, 3.893631> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <0.000432, 0.004211, 0.004933, 0.03457, -0.005562, 0.001723, 0.00099, 0.004843, -0.004221, -1.16566, 1.285656, 3.895962> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <-0.00213, -0.004057, -0.00461, -0.031971, 0.000454, 0.014376, -0.001604, 0.005078, -0.003727, -1.193059, 1.288133, 3.901173> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.020757, 0.00433, 0.005867, 0.015896, 0.038238, 0.02802, -0.00206, 0.013497, -0.01725, -1.101027, 1.169659, 3.914815> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.02188, -0.000475, 0.002241, 0.002278, 0.039469, 0.03061, -0.00206, 0.013497, -0.01725, -1.265422, 1.184522, 3.946076> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.049369, 0.007285, -0.003107, 0.024365, -0.236157, -0.166542, -0.006714, 0.028091, -0.040815, -1.018619, 0.993247, 3.849531> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0.032762, -0.00273, -0.022787, -0.120746, -0.17209, -0.152988, -0.013476, 0.02986, -0.022952, -0.994254, 0.75709, 3.682988> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0.036857, -0.003071, -0.025635, -0.046441, -0.066189, -0.058842, -0.01516, 0.033592, -0.025821, -1.115, 0.585, 3.53> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <0.041716, -0.019573, -0.019409, -0.147854, -0.081211, -0.23589, 0.010486, 0.043828, -0.021661, -1.387211, 0.993247, 3.881778> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <0.015, -0.030949, 0.020424, 0.215065, 0.007964, -0.145889, 0.01674, 0.025311, 0.02606, -1.535065, 0.912036, 3.645889> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <0.044694, -0.003901, -0.003499, -0.009312, -0.019048, -0.097726, 0.003145, 0.044004, -0.008876, -1.32, 0.92, 3.5> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.03, -0.438976, 0, 0.074825, -0.005114, -1.115, 0.525, 3.898976> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0.058, 0, 0, 0, -0.42, 0, 0, 0, -0.058, -1.115, 0.495, 3.46> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <-0.075, 0, 0, 0, 0, -0.18, 0, -0.075, 0, -1.115, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.075, 0.03, 0, 0.001857, 0.004642, -1.115, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.075, -0.13, 0, -0.004331, 0.002499, -1.115, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0.075, 0, 0, 0, -0.03, -0.438976, 0, 0.074825, -0.005114, -1.285, 0.525, 3.898976> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0.058, 0, 0, 0, -0.42, 0, 0, 0, -0.058, -1.285, 0.495, 3.46> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <-0.075, 0, 0, 0, 0, -0.18, 0, -0.075, 0, -1.285, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <-0.005, 0, 0, 0, -0.075, 0.03, 0, 0.001857, 0.004642, -1.285, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <-0.005, 0, 0, 0, -0.075, -0.13, 0, -0.004331, 0.002499, -1.285, 0.075, 3.46> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -1.363592, 1.049047, 2.75> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.00283, 0.000198, -0.147973, 0.029298, 0.418977, 0, 0.147612, -0.010322, -0.002837, -1.363592, 1.219047, 2.75> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000002, 0.000053, -0.04, 0.000001, 0.1, 0.000134, 0.04, -0.000001, 0.000002, -1.334294, 1.638024, 2.75> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000004, 0.00011, -0.082, 0.000003, 0.25, 0.000334, 0.082, -0.000001, 0.000004, -1.334293, 1.738024, 2.750134> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000001, 0.000016, -0.012, 0.012, 0, 0.000001, 0, -0.012, -0.000016, -1.263292, 1.865984, 2.779308> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000001, 0.000016, -0.012, 0.012, 0, 0.000001, 0, -0.012, -0.000016, -1.26329, 1.866062, 2.721308> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.000972, 0.043718, -0.010621, 0.091975, 0.075338, 0.318535, 0.043311, -0.003784, -0.011611, -1.334029, 1.592895, 2.927967> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <-0.010486, 0.019547, -0.028354, 0.096551, 0.249281, 0.13615, 0.032432, -0.004366, -0.015004, -1.242054, 1.668234, 3.246503> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <-0.008318, 0.031061, -0.027019, 0.042488, 0.07283, 0.070644, 0.037837, -0.005094, -0.017505, -1.145504, 1.917515, 3.382652> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.000639, -0.003191, 0.044882, -0.093321, -0.32621, -0.021866, 0.043267, -0.012278, -0.001489, -1.340837, 1.593372, 2.572033> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.000512, -0.002553, 0.035906, -0.031003, -0.297673, -0.020725, 0.035804, -0.003675, -0.000771, -1.434158, 1.267161, 2.550167> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.000597, -0.002979, 0.04189, -0.011368, -0.109147, -0.007599, 0.041771, -0.004288, -0.0009, -1.465161, 0.969488, 2.529442> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0, 0, 0.07, 0.031032, -0.499036, 0, 0.069865, 0.004344, 0, -1.363592, 1.049047, 2.845> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0, 0, 0.052, -0.095846, -0.46523, 0, 0.05093, -0.010493, 0, -1.33256, 0.550011, 2.845> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <0, 0, -0.085, 0.204, 0, 0, 0, -0.085, 0, -1.428406, 0.084781, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.034, -0.085, 0, -0.004642, 0.001857, 0, -1.428406, 0.084781, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.147, -0.085, 0, -0.002503, -0.004328, 0, -1.428406, 0.084781, 2.845> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0, 0, 0.07, 0.232639, -0.442582, 0, 0.061962, 0.032569, 0, -1.363592, 1.049047, 2.655> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0, 0, 0.052, -0.249533, -0.404176, 0, 0.044247, -0.027317, 0, -1.130953, 0.606465, 2.655> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <0, 0, -0.085, 0.200813, -0.035921, 0, -0.014967, -0.083672, 0, -1.380486, 0.202289, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.048436, -0.077685, 0, -0.004243, 0.002645, 0, -1.380486, 0.202289, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.129736, -0.109556, 0, -0.003226, -0.00382, 0, -1.380486, 0.202289, 2.655> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// prop paper
object { Newspaper matrix <0.99673, 0.004957, -0.080652, 0.002097, 0.996194, 0.087144, 0.080777, -0.087028, 0.992926, -1.413316, 0.862732, 3.583142> texture { pigment { color rgb <0.92, 0.91, 0.86> } finish { diffuse 0.6 specular 0 } } }
