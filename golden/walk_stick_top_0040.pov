// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.252667, 14.79515, -0.06896> sky <0, 0, 1> right x*5.693893 up y*4.27042 look_at <-0.252667, 1.037881, -0.06896> }
light_source { <-0.252667, 14.79515, -0.06896> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.710811, 1.008244, 1.2>, <-0.710811, 1.178244, 1.2>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.710811, 1.008244, 1.2>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.710811, 1.178244, 1.2>, <-0.681573, 1.597221, 1.198133>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.710811, 1.178244, 1.2>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.681573, 1.597221, 1.198133>, <-0.681577, 1.697218, 1.197308>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.681573, 1.597221, 1.198133>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.681577, 1.697218, 1.197308>, <-0.681587, 1.947209, 1.195245>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.681577, 1.697218, 1.197308>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.610686, 1.825458, 1.225505>, <-0.598686, 1.825459, 1.225548>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.610686, 1.825458, 1.225505>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.610479, 1.824979, 1.167507>, <-0.598479, 1.82498, 1.16755>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.610479, 1.824979, 1.167507>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.694366, 1.553797, 1.376065>, <-0.881412, 1.270165, 1.388969>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.694366, 1.553797, 1.376065>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.881412, 1.270165, 1.388969>, <-1.000519, 0.995264, 1.404553>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.881412, 1.270165, 1.388969>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-1.000519, 0.995264, 1.404553>, <-1.044192, 0.894466, 1.410267>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-1.000519, 0.995264, 1.404553>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.675045, 1.550865, 1.020602>, <-0.584649, 1.223437, 1.005787>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.675045, 1.550865, 1.020602>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.584649, 1.223437, 1.005787>, <-0.338551, 1.051915, 1.009794>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.584649, 1.223437, 1.005787>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.338551, 1.051915, 1.009794>, <-0.248315, 0.989024, 1.011263>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.338551, 1.051915, 1.009794>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.704758, 1.008244, 1.294807>, <-0.544441, 0.534753, 1.284571>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.704758, 1.008244, 1.294807>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.544441, 0.534753, 1.284571>, <-0.39214, 0.084937, 1.274847>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.544441, 0.534753, 1.284571>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.39214, 0.084937, 1.274847>, <-0.189107, 0.099956, 1.261883>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.39214, 0.084937, 1.274847>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.716864, 1.008244, 1.105193>, <-0.900193, 0.543214, 1.116898>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.716864, 1.008244, 1.105193>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.900193, 0.543214, 1.116898>, <-1.171334, 0.153589, 1.134211>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.900193, 0.543214, 1.116898>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-1.171334, 0.153589, 1.134211>, <-0.977471, 0.091302, 1.121833>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-1.171334, 0.153589, 1.134211>, 0.051029 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.827667, 0.925667, -0.8>, <-0.827667, 1.075667, -0.8>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.827667, 0.925667, -0.8>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.827667, 1.075667, -0.8>, <-0.802568, 1.43479, -0.800827>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.827667, 1.075667, -0.8>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.802568, 1.43479, -0.800827>, <-0.802569, 1.514789, -0.801155>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.802568, 1.43479, -0.800827>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.802569, 1.514789, -0.801155>, <-0.802573, 1.744787, -0.802099>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.802569, 1.514789, -0.801155>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.802569, 1.514789, -0.801155>, <-0.802573, 1.744787, -0.802099>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.802569, 1.514789, -0.801155>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.812548, 1.599791, -0.800828>, <-0.740711, 1.531773, -0.805415>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.812548, 1.599791, -0.800828>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.762661, 1.554778, -0.804022>, <-0.762662, 1.589778, -0.804166>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.762661, 1.554778, -0.804022>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.720758, 1.619767, -0.807128>, <-0.694817, 1.60776, -0.808835>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.720758, 1.619767, -0.807128>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.727643, 1.642896, -0.775685>, <-0.711679, 1.642892, -0.776766>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.727643, 1.642896, -0.775685>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.711679, 1.642892, -0.776766>, <-0.708686, 1.642891, -0.776969>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.711679, 1.642892, -0.776766>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.731833, 1.642642, -0.837543>, <-0.71587, 1.642638, -0.838624>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.731833, 1.642642, -0.837543>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.71587, 1.642638, -0.838624>, <-0.712876, 1.642637, -0.838827>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.71587, 1.642638, -0.838624>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.727643, 1.642896, -0.775685>, <-0.711658, 1.652141, -0.776806>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.727643, 1.642896, -0.775685>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.731833, 1.642642, -0.837543>, <-0.715848, 1.651888, -0.838663>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.731833, 1.642642, -0.837543>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.719813, 1.672824, -0.793377>, <-0.725497, 1.675965, -0.758927>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.719813, 1.672824, -0.793377>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.721705, 1.672709, -0.821313>, <-0.731985, 1.675572, -0.854707>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.721705, 1.672709, -0.821313>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.806871, 1.605135, -0.717041>, <-0.806401, 1.654676, -0.710302>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.806871, 1.605135, -0.717041>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.818225, 1.604447, -0.884656>, <-0.818696, 1.653931, -0.891801>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.818225, 1.604447, -0.884656>, 0.051029 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.81012, 1.395646, -0.615798>, <-0.914732, 1.126116, -0.593213>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.81012, 1.395646, -0.615798>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.914732, 1.126116, -0.593213>, <-0.964998, 0.871993, -0.570967>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.914732, 1.126116, -0.593213>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.964998, 0.871993, -0.570967>, <-0.984331, 0.774254, -0.562411>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.964998, 0.871993, -0.570967>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.800593, 1.394128, -0.985672>, <-0.784507, 1.10553, -1.009167>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.800593, 1.394128, -0.985672>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.784507, 1.10553, -1.009167>, <-0.675307, 0.870124, -1.025271>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.784507, 1.10553, -1.009167>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.675307, 0.870124, -1.025271>, <-0.633306, 0.779583, -1.031465>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.675307, 0.870124, -1.025271>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.824868, 0.925667, -0.715046>, <-0.768736, 0.489266, -0.716895>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.824868, 0.925667, -0.715046>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.768736, 0.489266, -0.716895>, <-0.715156, 0.072701, -0.71866>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.768736, 0.489266, -0.716895>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.715156, 0.072701, -0.71866>, <-0.535254, 0.072701, -0.724586>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715156, 0.072701, -0.71866>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.830465, 0.925667, -0.884954>, <-0.85348, 0.48627, -0.884196>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.830465, 0.925667, -0.884954>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.85348, 0.48627, -0.884196>, <-1.182756, 0.225771, -0.873349>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.85348, 0.48627, -0.884196>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.182756, 0.225771, -0.873349>, <-1.013703, 0.164207, -0.878918>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.182756, 0.225771, -0.873349>, 0.051029 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <0.952233, 0.801911, 0>, <0.952233, 0.931911, 0>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.952233, 0.801911, 0>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <0.952233, 0.931911, 0>, <0.974543, 1.251132, 0.000735>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.952233, 0.931911, 0>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <0.974543, 1.251132, 0.000735>, <0.974542, 1.311131, 0.000981>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.974543, 1.251132, 0.000735>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <0.974542, 1.311131, 0.000981>, <0.974539, 1.546129, 0.001945>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.974542, 1.311131, 0.000981>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.056559, 1.431992, 0.035433>, <1.070559, 1.431992, 0.035425>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.056559, 1.431992, 0.035433>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.056522, 1.432271, -0.032567>, <1.070522, 1.432271, -0.032574>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.056522, 1.432271, -0.032567>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <0.977639, 1.215335, 0.215581>, <0.992207, 0.957004, 0.241128>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.977639, 1.215335, 0.215581>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <0.992207, 0.957004, 0.241128>, <1.088921, 0.749082, 0.258878>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.992207, 0.957004, 0.241128>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.088921, 0.749082, 0.258878>, <1.126766, 0.667722, 0.265824>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.088921, 0.749082, 0.258878>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <0.966567, 1.217099, -0.214272>, <0.872695, 0.975884, -0.238838>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.966567, 1.217099, -0.214272>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <0.872695, 0.975884, -0.238838>, <0.828154, 0.75148, -0.262479>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.872695, 0.975884, -0.238838>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <0.828154, 0.75148, -0.262479>, <0.810724, 0.66367, -0.271731>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.828154, 0.75148, -0.262479>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <0.9496, 0.801911, 0.079957>, <0.900484, 0.42006, 0.078339>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.9496, 0.801911, 0.079957>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <0.900484, 0.42006, 0.078339>, <0.854558, 0.063005, 0.076826>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.900484, 0.42006, 0.078339>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <0.854558, 0.063005, 0.076826>, <1.010473, 0.063005, 0.081962>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.854558, 0.063005, 0.076826>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <0.954867, 0.801911, -0.079957>, <1.105217, 0.447517, -0.075004>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <0.954867, 0.801911, -0.079957>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.105217, 0.447517, -0.075004>, <1.111497, 0.087572, -0.074797>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.105217, 0.447517, -0.075004>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.111497, 0.087572, -0.074797>, <1.267032, 0.098454, -0.069674>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.111497, 0.087572, -0.074797>, 0.051029 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
