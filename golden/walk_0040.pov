// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <2.15275, 1.649422, -5.384709> sky <0, 1, 0> right x*image_width/image_height angle 55.249436 look_at <-1.172077, 1.097184, 0.197682> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -0.542388, 1.008431, 1.2> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.009985, 0.000567, -0.147662, 0.023811, 0.419325, 0, 0.147424, -0.008371, -0.010001, -0.542388, 1.178431, 1.2> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000004, 0.000171, -0.04, -0.00064, 0.099997, 0.000427, 0.039999, 0.000256, 0.000005, -0.518577, 1.597755, 1.2> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000009, 0.00035, -0.081999, -0.0016, 0.249993, 0.001068, 0.081998, 0.000525, 0.000011, -0.519217, 1.697752, 1.200427> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000001, 0.000051, -0.012, 0.012, 0.000077, 0.000002, 0.000077, -0.012, -0.000051, -0.449041, 1.826079, 1.229983> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000001, 0.000051, -0.012, 0.012, 0.000077, 0.000002, 0.000077, -0.012, -0.000051, -0.449035, 1.826327, 1.171984> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.003207, 0.002962, 0.044788, 0.094832, -0.326172, 0.014782, 0.043095, 0.012353, -0.003902, -0.509119, 1.552146, 1.377593> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <0.002565, 0.00237, 0.03583, 0.248233, -0.168334, -0.00664, 0.020052, 0.029704, -0.0034, -0.414287, 1.225973, 1.392375> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <0.002993, 0.002765, 0.041802, 0.091019, -0.061722, -0.002435, 0.023394, 0.034655, -0.003967, -0.166054, 1.05764, 1.385735> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <-0.001327, -0.043674, -0.010761, 0.063087, 0.07812, -0.324834, 0.044199, -0.003264, 0.007799, -0.533138, 1.55351, 1.022407> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.008243, -0.019267, -0.029272, 0.081199, 0.25121, -0.142479, 0.033662, -0.004008, 0.012117, -0.470051, 1.631629, 0.697572> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.006346, -0.030814, -0.027825, 0.035277, 0.073735, -0.073612, 0.039272, -0.004676, 0.014136, -0.388852, 1.882839, 0.555093> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0, 0, 0.07, -0.018361, -0.499663, 0, 0.069953, -0.002571, 0, -0.542388, 1.008431, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0, 0, 0.052, -0.314632, -0.355854, 0, 0.038957, -0.034444, 0, -0.560749, 0.508768, 1.295> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <0, 0, -0.085, 0.171328, -0.110737, 0, -0.04614, -0.071387, 0, -0.875381, 0.152914, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.074695, -0.052931, 0, -0.002891, 0.00408, 0, -0.875381, 0.152914, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.077317, -0.151182, 0, -0.004452, -0.002277, 0, -0.875381, 0.152914, 1.295> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0, 0, 0.07, 0.217251, -0.450336, 0, 0.063047, 0.030415, 0, -0.542388, 1.008431, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0, 0, 0.052, 0.070733, -0.469704, 0, 0.05142, 0.007743, 0, -0.325137, 0.558095, 1.105> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <0, 0, -0.085, 0.202123, 0.027608, 0, 0.011503, -0.084218, 0, -0.254405, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.022184, -0.088819, 0, -0.004851, 0.001212, 0, -0.254405, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.157151, -0.064324, 0, -0.001894, -0.004627, 0, -0.254405, 0.088391, 1.105> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <0, 0, -0.14, 0, 0.15, 0, 0.14, 0, 0, -0.723333, 0.9185, -0.8> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <0.005201, -0.000295, -0.154912, 0.020409, 0.359421, 0, 0.154663, -0.008782, 0.005209, -0.723333, 1.0685, -0.8> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.000002, -0.000096, -0.045, -0.000521, 0.079998, -0.00017, 0.044999, 0.000293, -0.000003, -0.702924, 1.427921, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.005863, -0.00022, -0.0858, -0.001497, 0.229995, -0.000489, 0.085798, 0.000546, -0.005864, -0.703445, 1.507919, -0.80017> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.005863, -0.00022, -0.0858, -0.001497, 0.229995, -0.000489, 0.085798, 0.000546, -0.005864, -0.703445, 1.507919, -0.80017> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.004363, -0.000164, -0.063851, 0.072274, -0.067541, -0.004765, -0.043538, -0.046807, 0.003095, -0.713974, 1.592854, -0.799669> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.002045, -0.000077, -0.02993, -0.000228, 0.034999, -0.000074, 0.02993, 0.00019, -0.002046, -0.663799, 1.548172, -0.802983> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.001159, -0.000044, -0.01696, 0.026017, -0.011835, -0.001747, -0.007007, -0.01548, 0.000519, -0.622321, 1.613437, -0.805985> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.001091, -0.000041, -0.015963, 0.015962, 0.000102, -0.001091, 0.000104, -0.016, 0.000034, -0.629336, 1.636459, -0.774492> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.000614, -0.000023, -0.008979, 0.002993, 0.000019, -0.000205, 0.000059, -0.009, 0.000019, -0.613373, 1.636561, -0.775583> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.001091, -0.000041, -0.015963, 0.015962, 0.000102, -0.001091, 0.000104, -0.016, 0.000034, -0.633563, 1.6363, -0.836348> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.000614, -0.000023, -0.008979, 0.002993, 0.000019, -0.000205, 0.000059, -0.009, 0.000019, -0.6176, 1.636402, -0.837439> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.001261, -0.000047, -0.018457, 0.015924, 0.009352, -0.001112, 0.009333, -0.015962, -0.000597, -0.629336, 1.636459, -0.774492> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.001261, -0.000047, -0.018457, 0.015924, 0.009352, -0.001112, 0.009333, -0.015962, -0.000597, -0.633563, 1.6363, -0.836348> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001422, 0.006293, -0.000789, -0.005683, 0.003036, 0.03446, 0.006254, 0.001526, 0.000897, -0.621711, 1.666472, -0.79213> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001304, -0.006298, -0.000943, -0.010319, 0.002862, -0.033382, 0.006074, 0.001519, -0.001747, -0.62362, 1.6664, -0.820065> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.001505, 0.003006, -0.021742, 0.000152, 0.04953, 0.006837, 0.021948, 0.00014, -0.0015, -0.70828, 1.598069, -0.715875> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.001465, -0.003118, -0.021729, -0.000797, 0.049494, -0.007048, 0.021948, 0.00014, -0.0015, -0.719734, 1.597638, -0.883484> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <-0.001424, 0.004446, 0.049782, -0.101253, -0.270914, 0.021297, 0.046832, -0.017277, 0.002883, -0.711399, 1.388338, -0.615105> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <-0.001139, 0.003557, 0.039825, -0.047112, -0.254798, 0.021407, 0.039321, -0.007122, 0.001761, -0.812652, 1.117424, -0.593808> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <-0.001282, 0.004001, 0.044803, -0.01812, -0.097999, 0.008233, 0.044237, -0.008013, 0.001981, -0.859764, 0.862626, -0.572401> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.001918, -0.004256, 0.049782, 0.020038, -0.28832, -0.023877, 0.049844, 0.003282, 0.002201, -0.698984, 1.387633, -0.984895> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.001535, -0.003405, 0.039825, 0.112389, -0.23393, -0.015668, 0.036037, 0.017123, 0.002853, -0.678947, 1.099313, -1.008772> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.001727, -0.00383, 0.044803, 0.043227, -0.089973, -0.006026, 0.040542, 0.019263, 0.003209, -0.566558, 0.865383, -1.02444> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0, 0, 0.075, 0.118401, -0.42377, 0, 0.072234, 0.020182, 0, -0.723333, 0.9185, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0, 0, 0.058, -0.015067, -0.41973, 0, 0.057963, -0.002081, 0, -0.604933, 0.49473, -0.715> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <0, 0, -0.075, 0.18, 0, 0, 0, -0.075, 0, -0.62, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <0, 0, -0.005, -0.03, -0.075, 0, -0.004642, 0.001857, 0, -0.62, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <0, 0, -0.005, 0.13, -0.075, 0, -0.002499, -0.004331, 0, -0.62, 0.075, -0.715> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0, 0, 0.075, 0.007961, -0.439928, 0, 0.074988, 0.001357, 0, -0.723333, 0.9185, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0, 0, 0.058, -0.291708, -0.302169, 0, 0.041728, -0.040284, 0, -0.715373, 0.478572, -0.885> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <0, 0, -0.075, 0.153924, -0.093313, 0, -0.03888, -0.064135, 0, -1.007081, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <0, 0, -0.005, -0.064535, -0.048583, 0, -0.003007, 0.003995, 0, -1.007081, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <0, 0, -0.005, 0.072287, -0.131528, 0, -0.004382, -0.002408, 0, -1.007081, 0.176403, -0.885> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <0.051303, 0, -0.140954, 0, 0.13, 0, 0.140954, 0, 0.051303, 1.238535, 0.7957, 0.231995> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <0.057403, 0.000319, -0.175869, 0.015409, 0.31958, 0.005608, 0.175643, -0.009475, 0.057312, 1.238535, 0.9257, 0.231995> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <0.018813, 0.000112, -0.051682, -0.000563, 0.059997, -0.000075, 0.05168, 0.000508, 0.018813, 1.253944, 1.24528, 0.237604> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <0.032496, 0.000193, -0.089269, -0.002204, 0.234989, -0.000294, 0.089265, 0.000878, 0.032496, 1.253382, 1.305277, 0.237529> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <0.004789, 0.000028, -0.013155, 0.013155, 0.000129, 0.004789, 0.000131, -0.013999, 0.000017, 1.317667, 1.42696, 0.297376> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <0.004789, 0.000028, -0.013155, 0.013155, 0.000129, 0.004789, 0.000131, -0.013999, 0.000017, 1.340927, 1.427098, 0.233478> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <-0.018213, 0.006161, 0.056836, 0.009515, -0.257969, 0.031012, 0.057127, 0.004252, 0.017846, 1.185547, 1.209955, 0.441378> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <-0.015178, 0.005134, 0.047363, 0.088673, -0.206061, 0.050752, 0.043567, 0.021609, 0.011619, 1.195062, 0.951987, 0.47239> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <-0.015178, 0.005134, 0.047363, 0.034698, -0.080633, 0.019859, 0.043567, 0.021609, 0.011619, 1.283735, 0.745925, 0.523141> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <-0.018817, -0.006366, 0.056616, -0.076167, -0.242957, -0.052635, 0.054194, -0.020395, 0.015719, 1.318971, 1.210696, 0.032602> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <-0.015681, -0.005305, 0.04718, -0.03028, -0.225235, -0.035391, 0.047019, -0.008624, 0.014658, 1.242804, 0.967739, -0.020032> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <-0.015681, -0.005305, 0.04718, -0.011849, -0.088135, -0.013849, 0.047019, -0.008624, 0.014658, 1.212524, 0.742504, -0.055423> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <-0.030782, 0, 0.084572, 0.010372, -0.384842, 0.003775, 0.084538, 0.00258, 0.030769, 1.211174, 0.7957, 0.307171> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <-0.023257, 0, 0.063899, -0.093389, -0.34601, -0.033991, 0.061416, -0.018772, 0.022354, 1.221546, 0.410858, 0.310946> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0.022231, 0, -0.06108, 0.146592, -0.000003, 0.053355, -0.000001, -0.065, 0, 1.128156, 0.064848, 0.276955> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <0.00171, 0, -0.004698, -0.024433, -0.065, -0.008893, -0.004362, 0.001857, -0.001588, 1.128156, 0.064848, 0.276955> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <0.00171, 0, -0.004698, 0.106184, -0.065002, 0.038648, -0.002343, -0.004334, -0.000853, 1.128156, 0.064848, 0.276955> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <-0.030782, 0, 0.084572, 0.199339, -0.321286, 0.072553, 0.070576, 0.049589, 0.025688, 1.265897, 0.7957, 0.15682> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <-0.023257, 0, 0.063899, -0.137726, -0.328814, -0.050128, 0.058364, -0.027684, 0.021243, 1.465236, 0.474414, 0.229373> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0.022231, 0, -0.06108, 0.146353, -0.008911, 0.053268, -0.003489, -0.064894, -0.00127, 1.32751, 0.145599, 0.179245> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <0.00171, 0, -0.004698, -0.027881, -0.063409, -0.010148, -0.004256, 0.002119, -0.001549, 1.32751, 0.145599, 0.179245> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <0.00171, 0, -0.004698, 0.102523, -0.071349, 0.037315, -0.002572, -0.004185, -0.000936, 1.32751, 0.145599, 0.179245> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
