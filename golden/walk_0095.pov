// choreo 0.1.0
// choreography walk
// frame 95
// time 3.958333
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "choreo_stage.inc"
background { color rgb <0.62, 0.75, 0.9> }
camera { perspective location <2.642853, 1.4, -4.906618> sky <0, 1, 0> right x*image_width/image_height angle 43.607645 look_at <0.892853, 1.05, -0.006618> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
object { Pelvis matrix <-0.091924, 0, -0.091924, 0, 0.17, 0, 0.091924, 0, -0.091924, 1.219067, 1.06, 1.148134> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/spine
object { Torso matrix <-0.104508, -0.007746, -0.104508, -0.015543, 0.419424, -0.015543, 0.104652, 0, -0.104652, 1.219067, 1.23, 1.148134> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/neck
object { Limb matrix <-0.025156, 0.001388, -0.031069, 0.002468, 0.099939, 0.002468, 0.031084, -0.000146, -0.025175, 1.203524, 1.649424, 1.132591> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/head
object { Head matrix <-0.051569, 0.002846, -0.063691, 0.006169, 0.249848, 0.006169, 0.063722, -0.000299, -0.051608, 1.205992, 1.749363, 1.135058> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_eye
object { Eye matrix <-0.007547, 0.000416, -0.009321, 0.009325, -0.000044, -0.007552, -0.000296, -0.011993, -0.000296, 1.282562, 1.87602, 1.116057> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_eye
object { Eye matrix <-0.007547, 0.000416, -0.009321, 0.009325, -0.000044, -0.007552, -0.000296, -0.011993, -0.000296, 1.246087, 1.878033, 1.071007> texture { pigment { color rgb <0.1, 0.12, 0.22> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_upperarm
object { Limb matrix <-0.010358, 0.043056, -0.007995, 0.275093, 0.098463, 0.173864, 0.024333, -0.001172, -0.037836, 1.330882, 1.613802, 1.259948> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_forearm
object { Limb matrix <-0.030194, 0.01368, -0.014043, 0.113402, 0.276561, 0.025579, 0.014112, -0.002734, -0.033006, 1.605975, 1.712265, 1.433813> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/l_hand
object { Hand matrix <-0.031815, 0.022633, -0.015478, 0.057425, 0.092285, 0.016909, 0.016464, -0.00319, -0.038506, 1.719376, 1.988826, 1.459391> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_upperarm
object { Limb matrix <0.031815, -0.000785, 0.031815, -0.004196, -0.339948, -0.004196, 0.03182, 0, -0.03182, 1.079497, 1.59517, 1.008563> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_forearm
object { Limb matrix <0.025452, -0.000628, 0.025452, 0.03319, -0.295397, -0.040482, 0.025146, 0.00625, -0.024992, 1.075301, 1.255222, 1.004367> texture { pigment { color rgb <0.2, 0.52, 0.32> } finish { diffuse 0.6 specular 0.15 } } }
// bone tall/tall_man/r_hand
object { Hand matrix <0.029694, -0.000733, 0.029694, 0.01217, -0.108312, -0.014844, 0.029337, 0.007292, -0.029157, 1.108491, 0.959825, 0.963885> texture { pigment { color rgb <0.96, 0.8, 0.68> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_thigh
object { Limb matrix <0.049497, 0, 0.049497, 0, -0.5, 0, 0.049497, 0, -0.049497, 1.286242, 1.06, 1.215309> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_calf
object { Limb matrix <0.03677, 0, 0.03677, 0, -0.475, 0, 0.03677, 0, -0.03677, 1.286242, 0.56, 1.215309> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/l_foot
object { Foot matrix <-0.060104, 0, -0.060104, 0.14425, 0, -0.14425, 0, -0.085, 0, 1.286242, 0.085, 1.215309> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/l_heel
object { Limb matrix <-0.003536, 0, -0.003536, -0.024042, -0.085, 0.024042, -0.003283, 0.001857, 0.003283, 1.286242, 0.085, 1.215309> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/l_toe
object { Limb matrix <-0.003536, 0, -0.003536, 0.103945, -0.085, -0.103945, -0.00177, -0.004328, 0.00177, 1.286242, 0.085, 1.215309> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_thigh
object { Limb matrix <0.049497, 0, 0.049497, 0, -0.5, 0, 0.049497, 0, -0.049497, 1.151892, 1.06, 1.080958> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_calf
object { Limb matrix <0.03677, 0, 0.03677, 0, -0.475, 0, 0.03677, 0, -0.03677, 1.151892, 0.56, 1.080958> texture { pigment { color rgb <0.33, 0.34, 0.38> } finish { diffuse 0.6 specular 0.1 } } }
// bone tall/tall_man/r_foot
object { Foot matrix <-0.060104, 0, -0.060104, 0.14425, 0, -0.14425, 0, -0.085, 0, 1.151892, 0.085, 1.080958> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0.5 } } }
// bone tall/tall_man/r_heel
object { Limb matrix <-0.003536, 0, -0.003536, -0.024042, -0.085, 0.024042, -0.003283, 0.001857, 0.003283, 1.151892, 0.085, 1.080958> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone tall/tall_man/r_toe
object { Limb matrix <-0.003536, 0, -0.003536, 0.103945, -0.085, -0.103945, -0.00177, -0.004328, 0.00177, 1.151892, 0.085, 1.080958> texture { pigment { color rgb <0.1, 0.1, 0.12> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/pelvis
object { Pelvis matrix <-0.107246, 0, -0.08999, 0, 0.15, 0, 0.08999, 0, -0.107246, 0.542853, 0.935, -0.792618> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/spine
object { Torso matrix <-0.118574, 0.008112, -0.099496, 0.014433, 0.359507, 0.012111, 0.099632, 0, -0.118737, 0.542853, 1.085, -0.792618> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/neck
object { Limb matrix <-0.037286, -0.001562, -0.025146, -0.002139, 0.079951, -0.001795, 0.025166, -0.000164, -0.037305, 0.557286, 1.444507, -0.780508> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/skull
object { Skull matrix <-0.072133, -0.00343, -0.046701, -0.007149, 0.229815, -0.005834, 0.046751, -0.000378, -0.072182, 0.555147, 1.524458, -0.782302> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/hair
object { Hair matrix <-0.072133, -0.00343, -0.046701, -0.007149, 0.229815, -0.005834, 0.046751, -0.000378, -0.072182, 0.555147, 1.524458, -0.782302> texture { pigment { color rgb <0.32, 0.19, 0.09> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby_head/jaw
object { Jaw matrix <-0.053681, -0.002552, -0.034754, 0.041254, -0.068262, -0.058706, -0.022442, -0.046298, 0.038063, 0.547068, 1.609433, -0.776065> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/mouth
object { Mouth matrix <-0.025163, -0.001196, -0.016291, -0.001088, 0.034972, -0.000888, 0.016308, -0.000132, -0.02518, 0.575648, 1.56425, -0.81689> texture { pigment { color rgb <0.35, 0.06, 0.08> } finish { diffuse 0.5 specular 0 } } }
// bone bobby/bobby_head/nose
object { Nose matrix <-0.014259, -0.000678, -0.009232, 0.014507, -0.012105, -0.021518, -0.003393, -0.015392, 0.006371, 0.596459, 1.629013, -0.85379> texture { pigment { color rgb <0.92, 0.64, 0.52> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_eye
object { Eye matrix <-0.01342, -0.000638, -0.008689, 0.008698, -0.00007, -0.013429, 0.000497, -0.015987, 0.000406, 0.616853, 1.65327, -0.829986> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/l_pupil
object { Pupil matrix <-0.007549, -0.000359, -0.004887, 0.001631, -0.000013, -0.002518, 0.00028, -0.008993, 0.000228, 0.625551, 1.6532, -0.843415> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/r_eye
object { Eye matrix <-0.01342, -0.000638, -0.008689, 0.008698, -0.00007, -0.013429, 0.000497, -0.015987, 0.000406, 0.56485, 1.650798, -0.863654> texture { pigment { color rgb <0.97, 0.97, 0.95> } finish { diffuse 0.6 specular 0.6 } } }
// bone bobby/bobby_head/r_pupil
object { Pupil matrix <-0.007549, -0.000359, -0.004887, 0.001631, -0.000013, -0.002518, 0.00028, -0.008993, 0.000228, 0.573548, 1.650727, -0.877083> texture { pigment { color rgb <0.1, 0.15, 0.3> } finish { diffuse 0.6 specular 0.8 } } }
// bone bobby/bobby_head/l_lid
object { Lid matrix <-0.015517, -0.000738, -0.010046, 0.008422, 0.009172, -0.013682, 0.005526, -0.016049, -0.007357, 0.616853, 1.65327, -0.829986> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_lid
object { Lid matrix <-0.015517, -0.000738, -0.010046, 0.008422, 0.009172, -0.013682, 0.005526, -0.016049, -0.007357, 0.56485, 1.650798, -0.863654> texture { pigment { color rgb <0.9, 0.68, 0.55> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/l_brow
object { Brow matrix <-0.001644, 0.00627, 0.000481, 0.024076, 0.004389, 0.025102, 0.004429, 0.001508, -0.004512, 0.606554, 1.682528, -0.847532> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/r_brow
object { Brow matrix <0.000188, -0.006339, -0.001424, -0.03296, 0.001677, -0.011825, 0.002206, 0.001402, -0.005951, 0.583069, 1.681412, -0.862737> texture { pigment { color rgb <0.3, 0.18, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby_head/l_ear
object { Ear matrix <-0.018368, 0.002191, -0.011908, 0.004298, 0.049751, 0.002523, 0.011959, -0.000097, -0.018465, 0.617369, 1.617779, -0.730577> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby_head/r_ear
object { Ear matrix <-0.018178, -0.003928, -0.011753, -0.007376, 0.049196, -0.005035, 0.011959, -0.000097, -0.018465, 0.476457, 1.61108, -0.821807> texture { pigment { color rgb <0.9, 0.66, 0.54> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_upperarm
object { Limb matrix <0.038279, 0.001745, 0.03212, 0.007753, -0.289823, 0.006506, 0.032139, 0, -0.038302, 0.697206, 1.394879, -0.6631> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/l_forearm
object { Limb matrix <0.030623, 0.001396, 0.025696, 0.035866, -0.255894, -0.028842, 0.025135, 0.006942, -0.030332, 0.704959, 1.105056, -0.656595> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_hand
object { Hand matrix <0.034451, 0.00157, 0.028908, 0.013795, -0.098421, -0.011093, 0.028277, 0.007809, -0.034124, 0.740825, 0.849162, -0.685437> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_upperarm
object { Limb matrix <-0.009178, -0.047646, -0.012067, -0.123848, 0.086548, -0.24753, 0.04427, -0.00268, -0.023087, 0.414158, 1.414244, -0.900606> texture { pigment { color rgb <0.78, 0.16, 0.12> } finish { diffuse 0.6 specular 0.15 } } }
// bone bobby/bobby/r_forearm
object { Limb matrix <-0.011756, 0.004807, -0.03793, 0.035371, 0.256678, 0.02157, 0.037844, -0.004185, -0.01226, 0.29031, 1.500791, -1.148136> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_hand
object { Hand matrix <-0.011563, 0.015011, -0.040816, 0.019713, 0.09369, 0.028871, 0.042575, -0.004708, -0.013793, 0.325681, 1.757469, -1.126566> texture { pigment { color rgb <0.93, 0.72, 0.58> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_thigh
object { Limb matrix <0.057453, 0, 0.048209, 0, -0.44, 0, 0.048209, 0, -0.057453, 0.607966, 0.935, -0.737981> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_calf
object { Limb matrix <0.044431, 0, 0.037282, 0, -0.42, 0, 0.037282, 0, -0.044431, 0.607966, 0.495, -0.737981> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/l_foot
object { Foot matrix <-0.057453, 0, -0.048209, 0.115702, 0, -0.137888, 0, -0.075, 0, 0.607966, 0.075, -0.737981> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/l_heel
object { Limb matrix <-0.00383, 0, -0.003214, -0.019284, -0.075, 0.022981, -0.002984, 0.001857, 0.003556, 0.607966, 0.075, -0.737981> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/l_toe
object { Limb matrix <-0.00383, 0, -0.003214, 0.083562, -0.075, -0.099586, -0.001606, -0.004331, 0.001914, 0.607966, 0.075, -0.737981> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_thigh
object { Limb matrix <0.057453, 0, 0.048209, 0, -0.44, 0, 0.048209, 0, -0.057453, 0.477739, 0.935, -0.847255> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_calf
object { Limb matrix <0.044431, 0, 0.037282, 0, -0.42, 0, 0.037282, 0, -0.044431, 0.477739, 0.495, -0.847255> texture { pigment { color rgb <0.16, 0.24, 0.5> } finish { diffuse 0.6 specular 0.1 } } }
// bone bobby/bobby/r_foot
object { Foot matrix <-0.057453, 0, -0.048209, 0.115702, 0, -0.137888, 0, -0.075, 0, 0.477739, 0.075, -0.847255> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0.3 } } }
// bone bobby/bobby/r_heel
object { Limb matrix <-0.00383, 0, -0.003214, -0.019284, -0.075, 0.022981, -0.002984, 0.001857, 0.003556, 0.477739, 0.075, -0.847255> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone bobby/bobby/r_toe
object { Limb matrix <-0.00383, 0, -0.003214, 0.083562, -0.075, -0.099586, -0.001606, -0.004331, 0.001914, 0.477739, 0.075, -0.847255> texture { pigment { color rgb <0.25, 0.15, 0.08> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/pelvis
object { Pelvis matrix <-0.129904, 0, -0.075, 0, 0.13, 0, 0.075, 0, -0.129904, 2.079171, 0.81, 0.470708> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <-0.160215, 0, -0.0925, -0.000082, 0.32, 0.000143, 0.0925, 0.000095, -0.160215, 2.079171, 0.94, 0.470708> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <-0.042503, -0.000373, -0.034905, 0.001246, 0.059948, -0.002158, 0.034889, -0.002253, -0.042458, 2.079089, 1.26, 0.47085> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <-0.073414, -0.000645, -0.060291, 0.00488, 0.234797, -0.008452, 0.060262, -0.003892, -0.073337, 2.080335, 1.319948, 0.468692> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <-0.010819, -0.000095, -0.008885, 0.008881, -0.000574, -0.010808, -0.000291, -0.013988, 0.000504, 2.161137, 1.437715, 0.422617> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <-0.010819, -0.000095, -0.008885, 0.008881, -0.000574, -0.010808, -0.000291, -0.013988, 0.000504, 2.108588, 1.437254, 0.379461> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <0.051672, 0.006313, 0.029836, 0.023757, -0.258557, 0.013562, 0.03, 0.000031, -0.051962, 2.265293, 1.225, 0.578335> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <0.04306, 0.005261, 0.024864, 0.040666, -0.225228, -0.022773, 0.023827, 0.00866, -0.043096, 2.28905, 0.966443, 0.591897> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <0.04306, 0.005261, 0.024864, 0.015913, -0.088133, -0.008911, 0.023827, 0.00866, -0.043096, 2.329716, 0.741215, 0.569124> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <0.051675, -0.006313, 0.029831, -0.023624, -0.258557, -0.013793, 0.03, 0.000031, -0.051962, 1.892903, 1.225, 0.363335> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <0.043062, -0.005261, 0.024859, -0.000611, -0.225228, -0.046604, 0.025409, 0.00866, -0.042183, 1.869279, 0.966443, 0.349542> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <0.043062, -0.005261, 0.024859, -0.000239, -0.088133, -0.018236, 0.025409, 0.00866, -0.042183, 1.868668, 0.741215, 0.302938> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <0.077942, 0, 0.045, 0, -0.385, 0, 0.045, 0, -0.077942, 2.148453, 0.81, 0.510708> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <0.05889, 0, 0.034, 0, -0.36, 0, 0.034, 0, -0.05889, 2.148453, 0.425, 0.510708> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <-0.056292, 0, -0.0325, 0.078, 0, -0.1351, 0, -0.065, 0, 2.148453, 0.065, 0.510708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.013, -0.065, 0.022517, -0.002321, 0.001857, 0.00402, 2.148453, 0.065, 0.510708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.0565, -0.065, -0.097861, -0.001247, -0.004334, 0.002159, 2.148453, 0.065, 0.510708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <0.077942, 0, 0.045, 0, -0.385, 0, 0.045, 0, -0.077942, 2.009889, 0.81, 0.430708> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <0.05889, 0, 0.034, 0, -0.36, 0, 0.034, 0, -0.05889, 2.009889, 0.425, 0.430708> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <-0.056292, 0, -0.0325, 0.078, 0, -0.1351, 0, -0.065, 0, 2.009889, 0.065, 0.430708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <-0.00433, 0, -0.0025, -0.013, -0.065, 0.022517, -0.002321, 0.001857, 0.00402, 2.009889, 0.065, 0.430708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <-0.00433, 0, -0.0025, 0.0565, -0.065, -0.097861, -0.001247, -0.004334, 0.002159, 2.009889, 0.065, 0.430708> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
