// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.077218, 1.056563, -13.686506> sky <0, 1, 0> right x*max(5.627121, 2.424796*image_width/image_height) up y*max(2.424796, 5.627121*image_height/image_width) look_at <-0.077218, 1.056563, 0.058613> }
light_source { <-0.077218, 1.056563, -13.686506> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <0, 0, -0.13, 0, 0.17, 0, 0.13, 0, 0, -0.542708, 1.008431, 1.2> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.009977, 0.000698, -0.147662, 0.029298, 0.418977, 0, 0.147302, -0.0103, -0.010001, -0.542708, 1.178431, 1.2> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <0.000007, 0.000189, -0.04, 0.000016, 0.099999, 0.000471, 0.04, -0.000006, 0.000007, -0.51341, 1.597408, 1.2> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <0.000014, 0.000387, -0.081999, 0.00004, 0.249997, 0.001178, 0.082, -0.000013, 0.000013, -0.513394, 1.697407, 1.200471> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <0.000002, 0.000057, -0.012, 0.012, -0.000002, 0.000002, -0.000002, -0.012, -0.000057, -0.442378, 1.825257, 1.230086> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <0.000002, 0.000057, -0.012, 0.012, -0.000002, 0.000002, -0.000002, -0.012, -0.000057, -0.442369, 1.825531, 1.172087> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <0.003245, 0.00292, 0.044788, 0.090554, -0.327386, 0.014782, 0.043253, 0.011788, -0.003902, -0.50455, 1.551678, 1.377593> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <0.002596, 0.002336, 0.03583, 0.246008, -0.171569, -0.00664, 0.020439, 0.029439, -0.0034, -0.413995, 1.224292, 1.392375> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <0.003029, 0.002725, 0.041802, 0.090203, -0.062908, -0.002435, 0.023846, 0.034346, -0.003967, -0.167987, 1.052724, 1.385735> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.002807, -0.003343, 0.044788, -0.187225, -0.28365, -0.009437, 0.037458, -0.024585, -0.004183, -0.528548, 1.553356, 1.022407> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.002246, -0.002674, 0.03583, -0.119326, -0.274939, -0.013043, 0.032953, -0.014154, -0.003122, -0.715774, 1.269706, 1.01297> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.00262, -0.00312, 0.041802, -0.043753, -0.100811, -0.004782, 0.038446, -0.016513, -0.003642, -0.8351, 0.994767, 0.999927> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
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
object { Torso matrix <0.005196, -0.000363, -0.154912, 0.025112, 0.359123, 0, 0.154535, -0.010806, 0.005209, -0.724367, 1.0685, -0.8> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.000004, -0.000105, -0.045, 0.000003, 0.08, -0.000188, 0.045, -0.000002, -0.000004, -0.699255, 1.427623, -0.8> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.005866, -0.000201, -0.085799, 0.000009, 0.229999, -0.000539, 0.0858, -0.000017, -0.005866, -0.699252, 1.507623, -0.800188> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.005866, -0.000201, -0.085799, 0.000009, 0.229999, -0.000539, 0.0858, -0.000017, -0.005866, -0.699252, 1.507623, -0.800188> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.004365, -0.00015, -0.063851, 0.07183, -0.068014, -0.004751, -0.043843, -0.04652, 0.003106, -0.709225, 1.592625, -0.799705> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.002046, -0.00007, -0.02993, 0.000001, 0.035, -0.000082, 0.02993, -0.000006, -0.002046, -0.659343, 1.547615, -0.80301> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.001159, -0.00004, -0.01696, 0.025939, -0.012005, -0.001745, -0.007108, -0.015434, 0.000522, -0.617439, 1.612606, -0.806027> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.001091, -0.000037, -0.015963, 0.015963, -0.000003, -0.001091, -0.000001, -0.016, 0.000038, -0.624302, 1.63568, -0.774539> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.000614, -0.000021, -0.008979, 0.002993, -0.000001, -0.000205, 0, -0.009, 0.000021, -0.60834, 1.635677, -0.77563> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.001091, -0.000037, -0.015963, 0.015963, -0.000003, -0.001091, -0.000001, -0.016, 0.000038, -0.628531, 1.635536, -0.836394> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.000614, -0.000021, -0.008979, 0.002993, -0.000001, -0.000205, 0, -0.009, 0.000021, -0.612568, 1.635532, -0.837486> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.001262, -0.000043, -0.018457, 0.015985, 0.009247, -0.001114, 0.009228, -0.016023, -0.000593, -0.624302, 1.63568, -0.774539> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.001262, -0.000043, -0.018457, 0.015985, 0.009247, -0.001114, 0.009228, -0.016023, -0.000593, -0.628531, 1.635536, -0.836394> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001381, 0.006302, -0.00079, -0.005662, 0.003081, 0.034459, 0.006264, 0.001485, 0.000897, -0.616482, 1.665639, -0.792183> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.001263, -0.006306, -0.000942, -0.0103, 0.002922, -0.033382, 0.006083, 0.001479, -0.001748, -0.618391, 1.665573, -0.820118> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.001486, 0.003011, -0.021742, 0.000477, 0.04953, 0.006826, 0.021949, -0.000004, -0.001501, -0.703496, 1.597821, -0.715912> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.001486, -0.003113, -0.021728, -0.000473, 0.049497, -0.007059, 0.021949, -0.000004, -0.001501, -0.714954, 1.597428, -0.883521> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <-0.001366, 0.004464, 0.049782, -0.10479, -0.269565, 0.021297, 0.046602, -0.017888, 0.002883, -0.708247, 1.388154, -0.615105> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <-0.001093, 0.003571, 0.039825, -0.050443, -0.25416, 0.021407, 0.039225, -0.007637, 0.001761, -0.813038, 1.118589, -0.593808> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <-0.001229, 0.004018, 0.044803, -0.019401, -0.097754, 0.008233, 0.044128, -0.008591, 0.001981, -0.863481, 0.864429, -0.572401> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.001974, -0.00423, 0.049782, 0.016262, -0.288558, -0.023877, 0.049882, 0.002629, 0.002201, -0.695843, 1.387287, -0.984895> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.001579, -0.003384, 0.039825, 0.109317, -0.235381, -0.015668, 0.036258, 0.016649, 0.002853, -0.679581, 1.098729, -1.008772> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.001776, -0.003807, 0.044803, 0.042045, -0.090531, -0.006026, 0.040791, 0.018731, 0.003209, -0.570264, 0.863348, -1.02444> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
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
object { Torso matrix <0.044461, 0.000434, -0.179577, 0.021476, 0.31922, 0.006088, 0.179148, -0.012898, 0.044324, 1.258632, 0.9257, 0.141318> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <0.015005, 0.000129, -0.052913, -0.000036, 0.06, 0.000136, 0.052914, -0.000002, 0.015005, 1.280108, 1.24492, 0.147406> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <0.025918, 0.000223, -0.091396, -0.000141, 0.234999, 0.000533, 0.091396, -0.000004, 0.025918, 1.280072, 1.30492, 0.147542> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <0.003819, 0.000033, -0.013469, 0.013469, -0.000001, 0.003819, 0.000008, -0.014, -0.000032, 1.349612, 1.425837, 0.202898> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <0.003819, 0.000033, -0.013469, 0.013469, -0.000001, 0.003819, 0.000008, -0.014, -0.000032, 1.368164, 1.425996, 0.137477> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <-0.01392, 0.006117, 0.058042, 0.00714, -0.258287, 0.028931, 0.05834, 0.003143, 0.01366, 1.226088, 1.209502, 0.355438> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <-0.0116, 0.005097, 0.048368, 0.088438, -0.207893, 0.043118, 0.044675, 0.020773, 0.008525, 1.233228, 0.951215, 0.384369> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <-0.0116, 0.005097, 0.048368, 0.034606, -0.08135, 0.016872, 0.044675, 0.020773, 0.008525, 1.321665, 0.743322, 0.427487> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <-0.014762, -0.006396, 0.057803, -0.084115, -0.241254, -0.048178, 0.054821, -0.021436, 0.011628, 1.32943, 1.21051, -0.061958> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <-0.012302, -0.00533, 0.048169, -0.036787, -0.224444, -0.034231, 0.047799, -0.009535, 0.011152, 1.245316, 0.969256, -0.110136> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <-0.012302, -0.00533, 0.048169, -0.014395, -0.087826, -0.013395, 0.047799, -0.009535, 0.011152, 1.208528, 0.744812, -0.144367> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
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
