// choreo 0.1.0
// choreography walk
// frame 95
// time 3.958333
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <2.528772, 1.4, -5.496375> sky <0, 1, 0> right x*image_width/image_height angle 43.607645 look_at <0.778772, 1.05, -0.596375> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <-0.091924, 0, -0.091924, 0, 0.17, 0, 0.091924, 0, -0.091924, 0.979927, 1.06, 0.614541> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.104367, -0.007743, -0.10465, -0.023219, 0.419284, -0.007867, 0.104617, 0.003831, -0.104617, 0.979927, 1.23, 0.614541> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <-0.025148, 0.001443, -0.031073, 0.001551, 0.099931, 0.003386, 0.0311, 0.00037, -0.025153, 0.956708, 1.649284, 0.606674> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <-0.051553, 0.002958, -0.063699, 0.003876, 0.249827, 0.008464, 0.063755, 0.000758, -0.051563, 0.958258, 1.749215, 0.61006> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <-0.007544, 0.000433, -0.009322, 0.00933, 0.000111, -0.007546, -0.000186, -0.011992, -0.000406, 1.033677, 1.876736, 0.592275> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <-0.007544, 0.000433, -0.009322, 0.00933, 0.000111, -0.007546, -0.000186, -0.011992, -0.000406, 0.997213, 1.878828, 0.54722> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <-0.011145, 0.042998, -0.007208, 0.273274, 0.100283, 0.175683, 0.024344, -0.000034, -0.037847, 1.084717, 1.613673, 0.73338> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <-0.030441, 0.013379, -0.013796, 0.108325, 0.278075, 0.030655, 0.014155, -0.001871, -0.033048, 1.357992, 1.713956, 0.909063> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <-0.032226, 0.022326, -0.015067, 0.055729, 0.092995, 0.018605, 0.016514, -0.002183, -0.038556, 1.466317, 1.992031, 0.939718> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.031829, -0.000785, 0.031801, 0.002026, -0.339834, -0.010418, 0.031809, 0.001165, -0.031809, 0.833673, 1.595048, 0.481654> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.025463, -0.000628, 0.02544, 0.038584, -0.29395, -0.045876, 0.025023, 0.007166, -0.024869, 0.835699, 1.255214, 0.471236> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.029707, -0.000733, 0.029681, 0.014148, -0.107782, -0.016821, 0.029194, 0.00836, -0.029014, 0.874284, 0.961264, 0.42536> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0.049497, 0, 0.049497, 0, -0.5, 0, 0.049497, 0, -0.049497, 1.047102, 1.06, 0.681716> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0.03677, 0, 0.03677, 0, -0.475, 0, 0.03677, 0, -0.03677, 1.047102, 0.56, 0.681716> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <-0.060104, 0, -0.060104, 0.14425, 0, -0.14425, 0, -0.085, 0, 1.047102, 0.085, 0.681716> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <-0.003536, 0, -0.003536, -0.024042, -0.085, 0.024042, -0.003283, 0.001857, 0.003283, 1.047102, 0.085, 0.681716> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <-0.003536, 0, -0.003536, 0.103945, -0.085, -0.103945, -0.00177, -0.004328, 0.00177, 1.047102, 0.085, 0.681716> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0.049497, 0, 0.049497, 0, -0.5, 0, 0.049497, 0, -0.049497, 0.912752, 1.06, 0.547365> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0.03677, 0, 0.03677, 0, -0.475, 0, 0.03677, 0, -0.03677, 0.912752, 0.56, 0.547365> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <-0.060104, 0, -0.060104, 0.14425, 0, -0.14425, 0, -0.085, 0, 0.912752, 0.085, 0.547365> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <-0.003536, 0, -0.003536, -0.024042, -0.085, 0.024042, -0.003283, 0.001857, 0.003283, 0.912752, 0.085, 0.547365> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <-0.003536, 0, -0.003536, 0.103945, -0.085, -0.103945, -0.00177, -0.004328, 0.00177, 0.912752, 0.085, 0.547365> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <-0.107246, 0, -0.08999, 0, 0.15, 0, 0.08999, 0, -0.107246, 0.428772, 0.935, -1.382375> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <-0.118576, 0.008112, -0.099494, 0.014365, 0.359507, 0.012192, 0.099632, 0.000046, -0.118737, 0.428772, 1.085, -1.382375> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.037286, -0.001563, -0.025146, -0.002146, 0.079951, -0.001786, 0.025166, -0.000158, -0.037305, 0.443137, 1.444507, -1.370183> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.072133, -0.003431, -0.046701, -0.007171, 0.229815, -0.005808, 0.04675, -0.000366, -0.072182, 0.44099, 1.524458, -1.371969> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.072133, -0.003431, -0.046701, -0.007171, 0.229815, -0.005808, 0.04675, -0.000366, -0.072182, 0.44099, 1.524458, -1.371969> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.053681, -0.002553, -0.034754, 0.04126, -0.068251, -0.058715, -0.022437, -0.046305, 0.038058, 0.432904, 1.609432, -1.365722> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.025163, -0.001197, -0.016291, -0.001091, 0.034972, -0.000884, 0.016308, -0.000128, -0.02518, 0.461487, 1.564256, -1.406552> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.014259, -0.000678, -0.009232, 0.014508, -0.012101, -0.02152, -0.003391, -0.015393, 0.006369, 0.482292, 1.629025, -1.443446> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.01342, -0.000638, -0.008689, 0.008698, -0.000068, -0.013429, 0.000499, -0.015987, 0.000404, 0.502684, 1.653281, -1.419638> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.007549, -0.000359, -0.004887, 0.001631, -0.000013, -0.002518, 0.000281, -0.008993, 0.000227, 0.511382, 1.653213, -1.433068> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.01342, -0.000638, -0.008689, 0.008698, -0.000068, -0.013429, 0.000499, -0.015987, 0.000404, 0.450681, 1.650808, -1.453307> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.007549, -0.000359, -0.004887, 0.001631, -0.000013, -0.002518, 0.000281, -0.008993, 0.000227, 0.459379, 1.65074, -1.466736> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.015517, -0.000738, -0.010046, 0.008421, 0.009174, -0.013681, 0.005528, -0.016048, -0.007359, 0.502684, 1.653281, -1.419638> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.015517, -0.000738, -0.010046, 0.008421, 0.009174, -0.013681, 0.005528, -0.016048, -0.007359, 0.450681, 1.650808, -1.453307> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001645, 0.00627, 0.000482, 0.024075, 0.004388, 0.025102, 0.004429, 0.001509, -0.004512, 0.492382, 1.682541, -1.437182> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.000189, -0.006339, -0.001424, -0.03296, 0.001675, -0.011824, 0.002206, 0.001403, -0.005951, 0.468897, 1.681424, -1.452387> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.018369, 0.00219, -0.011908, 0.004293, 0.049751, 0.002528, 0.011959, -0.000094, -0.018465, 0.503204, 1.617779, -1.320234> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.018178, -0.003929, -0.011753, -0.00738, 0.049196, -0.005029, 0.011959, -0.000094, -0.018465, 0.362292, 1.611077, -1.411464> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.038279, 0.001745, 0.03212, 0.007808, -0.289823, 0.00644, 0.032139, 0.000015, -0.038302, 0.583066, 1.394879, -1.252788> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0.030623, 0.001396, 0.025696, 0.035915, -0.255881, -0.028899, 0.025134, 0.006953, -0.030331, 0.590874, 1.105056, -1.246347> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0.034451, 0.00157, 0.028908, 0.013813, -0.098416, -0.011115, 0.028276, 0.007822, -0.034122, 0.626789, 0.849175, -1.275247> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.009169, -0.047645, -0.012078, -0.123864, 0.08658, -0.247511, 0.04427, -0.002667, -0.023087, 0.300015, 1.414244, -1.490289> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.011757, 0.004814, -0.037929, 0.035323, 0.25668, 0.021628, 0.037845, -0.004175, -0.012261, 0.17615, 1.500824, -1.737799> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.011566, 0.015018, -0.040813, 0.019696, 0.093688, 0.028892, 0.042575, -0.004697, -0.013794, 0.211473, 1.757504, -1.716172> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0.057453, 0, 0.048209, 0, -0.44, 0, 0.048209, 0, -0.057453, 0.493885, 0.935, -1.327738> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0.044431, 0, 0.037282, 0, -0.42, 0, 0.037282, 0, -0.044431, 0.493885, 0.495, -1.327738> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <-0.057453, 0, -0.048209, 0.115702, 0, -0.137888, 0, -0.075, 0, 0.493885, 0.075, -1.327738> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <-0.00383, 0, -0.003214, -0.019284, -0.075, 0.022981, -0.002984, 0.001857, 0.003556, 0.493885, 0.075, -1.327738> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <-0.00383, 0, -0.003214, 0.083562, -0.075, -0.099586, -0.001606, -0.004331, 0.001914, 0.493885, 0.075, -1.327738> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0.057453, 0, 0.048209, 0, -0.44, 0, 0.048209, 0, -0.057453, 0.363658, 0.935, -1.437012> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0.044431, 0, 0.037282, 0, -0.42, 0, 0.037282, 0, -0.044431, 0.363658, 0.495, -1.437012> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <-0.057453, 0, -0.048209, 0.115702, 0, -0.137888, 0, -0.075, 0, 0.363658, 0.075, -1.437012> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <-0.00383, 0, -0.003214, -0.019284, -0.075, 0.022981, -0.002984, 0.001857, 0.003556, 0.363658, 0.075, -1.437012> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <-0.00383, 0, -0.003214, 0.083562, -0.075, -0.099586, -0.001606, -0.004331, 0.001914, 0.363658, 0.075, -1.437012> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <-0.129904, 0, -0.075, 0, 0.13, 0, 0.075, 0, -0.129904, 2.078699, 0.81, -0.165203> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <-0.160215, 0, -0.0925, -0.003441, 0.319926, 0.005959, 0.092479, 0.003978, -0.160178, 2.078699, 0.94, -0.165203> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <-0.042501, -0.000279, -0.034908, 0.000931, 0.059971, -0.001613, 0.034899, -0.001684, -0.042476, 2.075259, 1.259926, -0.159244> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <-0.073411, -0.000482, -0.060296, 0.003647, 0.234887, -0.006317, 0.06028, -0.002909, -0.073368, 2.07619, 1.319897, -0.160857> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <-0.010818, -0.000071, -0.008886, 0.008883, -0.000429, -0.010812, -0.000217, -0.013993, 0.000376, 2.156372, 1.4385, -0.205859> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <-0.010818, -0.000071, -0.008886, 0.008883, -0.000429, -0.010812, -0.000217, -0.013993, 0.000376, 2.103825, 1.438155, -0.249018> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <0.051605, 0.006311, 0.029951, 0.02647, -0.258497, 0.008863, 0.029993, 0.00129, -0.05195, 2.26183, 1.224934, -0.052396> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <0.043004, 0.005259, 0.024959, 0.043025, -0.224338, -0.026859, 0.023731, 0.009691, -0.04293, 2.2883, 0.966437, -0.043533> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <0.043004, 0.005259, 0.024959, 0.016836, -0.087784, -0.01051, 0.023731, 0.009691, -0.04293, 2.331325, 0.742099, -0.070393> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <0.051741, -0.006311, 0.029716, -0.02091, -0.258497, -0.018492, 0.029993, 0.00129, -0.05195, 1.88944, 1.224934, -0.267396> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <0.043118, -0.005259, 0.024763, 0.001748, -0.224338, -0.05069, 0.025313, 0.009691, -0.042016, 1.868529, 0.966437, -0.285888> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <0.043118, -0.005259, 0.024763, 0.000684, -0.087784, -0.019835, 0.025313, 0.009691, -0.042016, 1.870278, 0.742099, -0.336579> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <0.077942, 0, 0.045, 0, -0.385, 0, 0.045, 0, -0.077942, 2.147981, 0.81, -0.125203> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <0.05889, 0, 0.034, 0, -0.36, 0, 0.034, 0, -0.05889, 2.147981, 0.425, -0.125203> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <-0.056292, 0, -0.0325, 0.078, 0, -0.1351, 0, -0.065, 0, 2.147981, 0.065, -0.125203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.013, -0.065, 0.022517, -0.002321, 0.001857, 0.00402, 2.147981, 0.065, -0.125203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.0565, -0.065, -0.097861, -0.001247, -0.004334, 0.002159, 2.147981, 0.065, -0.125203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <0.077942, 0, 0.045, 0, -0.385, 0, 0.045, 0, -0.077942, 2.009417, 0.81, -0.205203> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <0.05889, 0, 0.034, 0, -0.36, 0, 0.034, 0, -0.05889, 2.009417, 0.425, -0.205203> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <-0.056292, 0, -0.0325, 0.078, 0, -0.1351, 0, -0.065, 0, 2.009417, 0.065, -0.205203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.013, -0.065, 0.022517, -0.002321, 0.001857, 0.00402, 2.009417, 0.065, -0.205203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.0565, -0.065, -0.097861, -0.001247, -0.004334, 0.002159, 2.009417, 0.065, -0.205203> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
