// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.076158, 1.05769, -13.687975> sky <0, 1, 0> right x*max(5.629451, 2.427274*image_width/image_height) up y*max(2.427274, 5.629451*image_height/image_width) look_at <-0.076158, 1.05769, 0.060194> }
light_source { <-0.076158, 1.05769, -13.687975> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -0.542708, 1.008431, 1.2> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.009985, 0.000567, -0.147662, 0.023811, 0.419325, 0, 0.147424, -0.008371, -0.010001, -0.542708, 1.178431, 1.2> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000004, 0.000171, -0.04, -0.00064, 0.099997, 0.000427, 0.039999, 0.000256, 0.000005, -0.518897, 1.597755, 1.2> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000009, 0.00035, -0.081999, -0.0016, 0.249993, 0.001068, 0.081998, 0.000525, 0.000011, -0.519537, 1.697752, 1.200427> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000001, 0.000051, -0.012, 0.012, 0.000077, 0.000002, 0.000077, -0.012, -0.000051, -0.44936, 1.826079, 1.229983> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000001, 0.000051, -0.012, 0.012, 0.000077, 0.000002, 0.000077, -0.012, -0.000051, -0.449354, 1.826327, 1.171984> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.003207, 0.002962, 0.044788, 0.094832, -0.326172, 0.014782, 0.043095, 0.012353, -0.003902, -0.509438, 1.552146, 1.377593> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <0.002565, 0.00237, 0.03583, 0.248233, -0.168334, -0.00664, 0.020052, 0.029704, -0.0034, -0.414607, 1.225973, 1.392375> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <0.002993, 0.002765, 0.041802, 0.091019, -0.061722, -0.002435, 0.023394, 0.034655, -0.003967, -0.166374, 1.05764, 1.385735> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <-0.001327, -0.043674, -0.010761, 0.063087, 0.07812, -0.324834, 0.044199, -0.003264, 0.007799, -0.533457, 1.55351, 1.022407> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.008243, -0.019267, -0.029272, 0.081199, 0.25121, -0.142479, 0.033662, -0.004008, 0.012117, -0.470371, 1.631629, 0.697572> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.006346, -0.030814, -0.027825, 0.035277, 0.073735, -0.073612, 0.039272, -0.004676, 0.014136, -0.389172, 1.882839, 0.555093> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0, 0, 0.07, -0.018448, -0.49966, 0, 0.069952, -0.002583, 0, -0.542708, 1.008431, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0, 0, 0.052, -0.314597, -0.355884, 0, 0.03896, -0.03444, 0, -0.561156, 0.508771, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <0, 0, -0.085, 0.171367, -0.110677, 0, -0.046116, -0.071403, 0, -0.875753, 0.152887, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.074677, -0.052957, 0, -0.002892, 0.004079, 0, -0.875753, 0.152887, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.077369, -0.151156, 0, -0.004451, -0.002278, 0, -0.875753, 0.152887, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0, 0, 0.07, 0.217251, -0.450336, 0, 0.063047, 0.030415, 0, -0.542708, 1.008431, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0, 0, 0.052, 0.070733, -0.469704, 0, 0.05142, 0.007743, 0, -0.325457, 0.558095, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <0, 0, -0.085, 0.202123, 0.027608, 0, 0.011503, -0.084218, 0, -0.254724, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.022184, -0.088819, 0, -0.004851, 0.001212, 0, -0.254724, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.157151, -0.064324, 0, -0.001894, -0.004627, 0, -0.254724, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <0, 0, -0.14, 0, 0.15, 0, 0.14, 0, 0, -0.724367, 0.9185, -0.8> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0.005201, -0.000295, -0.154912, 0.020409, 0.359421, 0, 0.154663, -0.008782, 0.005209, -0.724367, 1.0685, -0.8> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.000002, -0.000096, -0.045, -0.000521, 0.079998, -0.00017, 0.044999, 0.000293, -0.000003, -0.703958, 1.427921, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.005863, -0.00022, -0.0858, -0.001497, 0.229995, -0.000489, 0.085798, 0.000546, -0.005864, -0.704479, 1.507919, -0.80017> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.005863, -0.00022, -0.0858, -0.001497, 0.229995, -0.000489, 0.085798, 0.000546, -0.005864, -0.704479, 1.507919, -0.80017> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.004363, -0.000164, -0.063851, 0.072274, -0.067541, -0.004765, -0.043538, -0.046807, 0.003095, -0.715008, 1.592854, -0.799669> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.002045, -0.000077, -0.02993, -0.000228, 0.034999, -0.000074, 0.02993, 0.00019, -0.002046, -0.664833, 1.548172, -0.802983> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.001159, -0.000044, -0.01696, 0.026017, -0.011835, -0.001747, -0.007007, -0.01548, 0.000519, -0.623355, 1.613437, -0.805985> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.001091, -0.000041, -0.015963, 0.015962, 0.000102, -0.001091, 0.000104, -0.016, 0.000034, -0.63037, 1.636459, -0.774492> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.000614, -0.000023, -0.008979, 0.002993, 0.000019, -0.000205, 0.000059, -0.009, 0.000019, -0.614407, 1.636561, -0.775583> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.001091, -0.000041, -0.015963, 0.015962, 0.000102, -0.001091, 0.000104, -0.016, 0.000034, -0.634597, 1.6363, -0.836348> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.000614, -0.000023, -0.008979, 0.002993, 0.000019, -0.000205, 0.000059, -0.009, 0.000019, -0.618634, 1.636402, -0.837439> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.001261, -0.000047, -0.018457, 0.015924, 0.009352, -0.001112, 0.009333, -0.015962, -0.000597, -0.63037, 1.636459, -0.774492> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.001261, -0.000047, -0.018457, 0.015924, 0.009352, -0.001112, 0.009333, -0.015962, -0.000597, -0.634597, 1.6363, -0.836348> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001422, 0.006293, -0.000789, -0.005683, 0.003036, 0.03446, 0.006254, 0.001526, 0.000897, -0.622745, 1.666472, -0.79213> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001304, -0.006298, -0.000943, -0.010319, 0.002862, -0.033382, 0.006074, 0.001519, -0.001747, -0.624654, 1.6664, -0.820065> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.001505, 0.003006, -0.021742, 0.000152, 0.04953, 0.006837, 0.021948, 0.00014, -0.0015, -0.709314, 1.598069, -0.715875> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.001465, -0.003118, -0.021729, -0.000797, 0.049494, -0.007048, 0.021948, 0.00014, -0.0015, -0.720768, 1.597638, -0.883484> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <-0.001424, 0.004446, 0.049782, -0.101253, -0.270914, 0.021297, 0.046832, -0.017277, 0.002883, -0.712433, 1.388338, -0.615105> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <-0.001139, 0.003557, 0.039825, -0.047112, -0.254798, 0.021407, 0.039321, -0.007122, 0.001761, -0.813686, 1.117424, -0.593808> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <-0.001282, 0.004001, 0.044803, -0.01812, -0.097999, 0.008233, 0.044237, -0.008013, 0.001981, -0.860798, 0.862626, -0.572401> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.001918, -0.004256, 0.049782, 0.020038, -0.28832, -0.023877, 0.049844, 0.003282, 0.002201, -0.700018, 1.387633, -0.984895> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.001535, -0.003405, 0.039825, 0.112389, -0.23393, -0.015668, 0.036037, 0.017123, 0.002853, -0.679981, 1.099313, -1.008772> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.001727, -0.00383, 0.044803, 0.043227, -0.089973, -0.006026, 0.040542, 0.019263, 0.003209, -0.567592, 0.865383, -1.02444> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0, 0, 0.075, 0.118401, -0.42377, 0, 0.072234, 0.020182, 0, -0.724367, 0.9185, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0, 0, 0.058, -0.015067, -0.41973, 0, 0.057963, -0.002081, 0, -0.605967, 0.49473, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <0, 0, -0.075, 0.18, 0, 0, 0, -0.075, 0, -0.621034, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <0, 0, -0.005, -0.03, -0.075, 0, -0.004642, 0.001857, 0, -0.621034, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <0, 0, -0.005, 0.13, -0.075, 0, -0.002499, -0.004331, 0, -0.621034, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0, 0, 0.075, 0.007961, -0.439928, 0, 0.074988, 0.001357, 0, -0.724367, 0.9185, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0, 0, 0.058, -0.291708, -0.302169, 0, 0.041728, -0.040284, 0, -0.716407, 0.478572, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <0, 0, -0.075, 0.153924, -0.093313, 0, -0.03888, -0.064135, 0, -1.008115, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <0, 0, -0.005, -0.064535, -0.048583, 0, -0.003007, 0.003995, 0, -1.008115, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <0, 0, -0.005, 0.072287, -0.131528, 0, -0.004382, -0.002408, 0, -1.008115, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <0.040911, 0, -0.144313, 0, 0.13, 0, 0.144313, 0, 0.040911, 1.258632, 0.7957, 0.141318> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <0.044455, 0.000319, -0.179579, 0.015776, 0.31958, 0.004472, 0.179348, -0.009475, 0.044381, 1.258632, 0.9257, 0.141318> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <0.015003, 0.000112, -0.052914, -0.000567, 0.059997, -0.000034, 0.052912, 0.000508, 0.015003, 1.274408, 1.24528, 0.14579> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <0.025914, 0.000193, -0.091397, -0.002219, 0.234989, -0.000132, 0.091393, 0.000878, 0.025915, 1.273842, 1.305277, 0.145756> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <0.003819, 0.000028, -0.013469, 0.013468, 0.000129, 0.003819, 0.000132, -0.013999, 0.000008, 1.342311, 1.42696, 0.200767> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <0.003819, 0.000028, -0.013469, 0.013468, 0.000129, 0.003819, 0.000132, -0.013999, 0.000008, 1.36086, 1.427098, 0.135346> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <-0.01403, 0.006161, 0.05801, 0.011746, -0.257969, 0.030237, 0.058274, 0.004252, 0.013642, 1.221019, 1.209955, 0.354001> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <-0.011691, 0.005134, 0.048342, 0.092131, -0.206061, 0.044165, 0.044296, 0.021609, 0.008418, 1.232766, 0.951987, 0.384238> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <-0.011691, 0.005134, 0.048342, 0.036051, -0.080633, 0.017282, 0.044296, 0.021609, 0.008418, 1.324897, 0.745925, 0.428403> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <-0.014648, -0.006366, 0.057835, -0.079794, -0.242957, -0.046953, 0.055194, -0.020395, 0.011734, 1.324346, 1.210696, -0.063399> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <-0.012207, -0.005305, 0.048196, -0.032775, -0.225235, -0.033094, 0.047961, -0.008624, 0.011198, 1.244552, 0.967739, -0.110352> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <-0.012207, -0.005305, 0.048196, -0.012825, -0.088135, -0.01295, 0.047961, -0.008624, 0.011198, 1.211777, 0.742504, -0.143446> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <-0.024547, 0, 0.086588, 0.010612, -0.384842, 0.003008, 0.086552, 0.002579, 0.024537, 1.236813, 0.7957, 0.218285> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <-0.018546, 0, 0.065422, -0.095609, -0.346012, -0.027104, 0.06288, -0.018771, 0.017826, 1.247425, 0.410858, 0.221293> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0.017728, 0, -0.062536, 0.150086, 0, 0.042547, 0, -0.065, 0, 1.151816, 0.064846, 0.194189> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <0.001364, 0, -0.00481, -0.025014, -0.065, -0.007091, -0.004466, 0.001857, -0.001266, 1.151816, 0.064846, 0.194189> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <0.001364, 0, -0.00481, 0.108716, -0.065, 0.03082, -0.002399, -0.004334, -0.00068, 1.151816, 0.064846, 0.194189> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <-0.024547, 0, 0.086588, 0.20409, -0.321286, 0.057857, 0.072258, 0.049589, 0.020484, 1.280451, 0.7957, 0.064351> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <-0.018546, 0, 0.065422, -0.141008, -0.328814, -0.039974, 0.059755, -0.027684, 0.01694, 1.484541, 0.474414, 0.122208> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0.017728, 0, -0.062536, 0.149841, -0.008911, 0.042478, -0.003572, -0.064894, -0.001013, 1.343533, 0.145599, 0.082234> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <0.001364, 0, -0.00481, -0.028546, -0.063409, -0.008092, -0.004357, 0.002119, -0.001235, 1.343533, 0.145599, 0.082234> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <0.001364, 0, -0.00481, 0.104966, -0.071349, 0.029757, -0.002633, -0.004185, -0.000746, 1.343533, 0.145599, 0.082234> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
