// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.077218, 14.801683, 0.058613> sky <0, 0, 1> right x*max(5.627121, 3.404906*image_width/image_height) up y*max(3.404906, 5.627121*image_height/image_width) look_at <-0.077218, 1.056563, 0.058613> }
light_source { <-0.077218, 14.801683, 0.058613> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542708, 1.008431, 1.2>, <-0.542708, 1.178431, 1.2>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.2>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542708, 1.178431, 1.2>, <-0.51341, 1.597408, 1.2>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.178431, 1.2>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.51341, 1.597408, 1.2>, <-0.513394, 1.697407, 1.200471>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.51341, 1.597408, 1.2>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.513394, 1.697407, 1.200471>, <-0.513354, 1.947404, 1.20165>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.513394, 1.697407, 1.200471>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.442378, 1.825257, 1.230086>, <-0.430378, 1.825255, 1.230088>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.442378, 1.825257, 1.230086>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.442369, 1.825531, 1.172087>, <-0.430369, 1.825529, 1.172089>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.442369, 1.825531, 1.172087>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.50455, 1.551678, 1.377593>, <-0.413995, 1.224292, 1.392375>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.50455, 1.551678, 1.377593>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.413995, 1.224292, 1.392375>, <-0.167987, 1.052724, 1.385735>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.413995, 1.224292, 1.392375>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.167987, 1.052724, 1.385735>, <-0.077784, 0.989816, 1.3833>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.167987, 1.052724, 1.385735>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.528548, 1.553356, 1.022407>, <-0.715774, 1.269706, 1.01297>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.528548, 1.553356, 1.022407>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.715774, 1.269706, 1.01297>, <-0.8351, 0.994767, 0.999927>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715774, 1.269706, 1.01297>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.8351, 0.994767, 0.999927>, <-0.878853, 0.893957, 0.995145>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.8351, 0.994767, 0.999927>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542708, 1.008431, 1.295>, <-0.561156, 0.508771, 1.295>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.295>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.561156, 0.508771, 1.295>, <-0.875753, 0.152887, 1.295>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.561156, 0.508771, 1.295>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875753, 0.152887, 1.295>, <-0.704386, 0.04221, 1.295>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875753, 0.152887, 1.295>, <-0.950429, 0.09993, 1.295>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875753, 0.152887, 1.295>, <-0.798383, 0.001732, 1.295>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542708, 1.008431, 1.105>, <-0.325457, 0.558095, 1.105>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.105>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325457, 0.558095, 1.105>, <-0.254724, 0.088391, 1.105>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325457, 0.558095, 1.105>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254724, 0.088391, 1.105>, <-0.052601, 0.115999, 1.105>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254724, 0.088391, 1.105>, <-0.276908, -0.000428, 1.105>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254724, 0.088391, 1.105>, <-0.097573, 0.024067, 1.105>, 0.02549 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.05098 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.724367, 0.9185, -0.8>, <-0.724367, 1.0685, -0.8>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.8>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.724367, 1.0685, -0.8>, <-0.699255, 1.427623, -0.8>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 1.0685, -0.8>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.699255, 1.427623, -0.8>, <-0.699252, 1.507623, -0.800188>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.699255, 1.427623, -0.8>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.699252, 1.507623, -0.800188>, <-0.699243, 1.737622, -0.800727>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.699252, 1.507623, -0.800188>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.699252, 1.507623, -0.800188>, <-0.699243, 1.737622, -0.800727>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.699252, 1.507623, -0.800188>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.709225, 1.592625, -0.799705>, <-0.637396, 1.52461, -0.804456>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.709225, 1.592625, -0.799705>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.659343, 1.547615, -0.80301>, <-0.659342, 1.582615, -0.803092>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.659343, 1.547615, -0.80301>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.617439, 1.612606, -0.806027>, <-0.5915, 1.600601, -0.807772>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.617439, 1.612606, -0.806027>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.624302, 1.63568, -0.774539>, <-0.60834, 1.635677, -0.77563>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.624302, 1.63568, -0.774539>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.60834, 1.635677, -0.77563>, <-0.605347, 1.635677, -0.775835>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.60834, 1.635677, -0.77563>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.628531, 1.635536, -0.836394>, <-0.612568, 1.635532, -0.837486>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628531, 1.635536, -0.836394>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.612568, 1.635532, -0.837486>, <-0.609575, 1.635532, -0.83769>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.612568, 1.635532, -0.837486>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.624302, 1.63568, -0.774539>, <-0.608318, 1.644927, -0.775653>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.624302, 1.63568, -0.774539>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.628531, 1.635536, -0.836394>, <-0.612547, 1.644782, -0.837509>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628531, 1.635536, -0.836394>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.616482, 1.665639, -0.792183>, <-0.622144, 1.66872, -0.757724>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.616482, 1.665639, -0.792183>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.618391, 1.665573, -0.820118>, <-0.628692, 1.668496, -0.8535>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.618391, 1.665573, -0.820118>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.703496, 1.597821, -0.715912>, <-0.703019, 1.64735, -0.709086>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703496, 1.597821, -0.715912>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.714954, 1.597428, -0.883521>, <-0.715427, 1.646925, -0.890579>, 0.02549 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.714954, 1.597428, -0.883521>, 0.05098 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.708247, 1.388154, -0.615105>, <-0.813038, 1.118589, -0.593808>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.708247, 1.388154, -0.615105>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.813038, 1.118589, -0.593808>, <-0.863481, 0.864429, -0.572401>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.813038, 1.118589, -0.593808>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.863481, 0.864429, -0.572401>, <-0.882882, 0.766675, -0.564168>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.863481, 0.864429, -0.572401>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.695843, 1.387287, -0.984895>, <-0.679581, 1.098729, -1.008772>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.695843, 1.387287, -0.984895>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.679581, 1.098729, -1.008772>, <-0.570264, 0.863348, -1.02444>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.679581, 1.098729, -1.008772>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.570264, 0.863348, -1.02444>, <-0.528219, 0.772817, -1.030466>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.570264, 0.863348, -1.02444>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.724367, 0.9185, -0.715>, <-0.605967, 0.49473, -0.715>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.715>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.605967, 0.49473, -0.715>, <-0.621034, 0.075, -0.715>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.605967, 0.49473, -0.715>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.621034, 0.075, -0.715>, <-0.441034, 0.075, -0.715>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.621034, 0.075, -0.715>, <-0.651034, 0, -0.715>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.621034, 0.075, -0.715>, <-0.491034, 0, -0.715>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.724367, 0.9185, -0.885>, <-0.716407, 0.478572, -0.885>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.885>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.716407, 0.478572, -0.885>, <-1.008115, 0.176403, -0.885>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.716407, 0.478572, -0.885>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.008115, 0.176403, -0.885>, <-0.854191, 0.08309, -0.885>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.008115, 0.176403, -0.885>, <-1.072649, 0.12782, -0.885>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.008115, 0.176403, -0.885>, <-0.935828, 0.044875, -0.885>, 0.02549 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.05098 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.258632, 0.7957, 0.141318>, <1.258632, 0.9257, 0.141318>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.258632, 0.7957, 0.141318>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.258632, 0.9257, 0.141318>, <1.280108, 1.24492, 0.147406>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.258632, 0.9257, 0.141318>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.280108, 1.24492, 0.147406>, <1.280072, 1.30492, 0.147542>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.280108, 1.24492, 0.147406>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.280072, 1.30492, 0.147542>, <1.27993, 1.53992, 0.148075>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.280072, 1.30492, 0.147542>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.349612, 1.425837, 0.202898>, <1.363081, 1.425836, 0.206717>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.349612, 1.425837, 0.202898>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.368164, 1.425996, 0.137477>, <1.381633, 1.425996, 0.141297>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.368164, 1.425996, 0.137477>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.226088, 1.209502, 0.355438>, <1.233228, 0.951215, 0.384369>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.226088, 1.209502, 0.355438>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.233228, 0.951215, 0.384369>, <1.321665, 0.743322, 0.427487>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.233228, 0.951215, 0.384369>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.321665, 0.743322, 0.427487>, <1.356271, 0.661972, 0.44436>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.321665, 0.743322, 0.427487>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.32943, 1.21051, -0.061958>, <1.245316, 0.969256, -0.110136>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.32943, 1.21051, -0.061958>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.245316, 0.969256, -0.110136>, <1.208528, 0.744812, -0.144367>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.245316, 0.969256, -0.110136>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.208528, 0.744812, -0.144367>, <1.194133, 0.656986, -0.157762>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.208528, 0.744812, -0.144367>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.236813, 0.7957, 0.218285>, <1.247425, 0.410858, 0.221293>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.236813, 0.7957, 0.218285>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.247425, 0.410858, 0.221293>, <1.151816, 0.064846, 0.194189>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.247425, 0.410858, 0.221293>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.151816, 0.064846, 0.194189>, <1.301902, 0.064846, 0.236737>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.151816, 0.064846, 0.194189>, <1.126802, -0.000154, 0.187098>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.151816, 0.064846, 0.194189>, <1.260532, -0.000154, 0.225009>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.280451, 0.7957, 0.064351>, <1.484541, 0.474414, 0.122208>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.280451, 0.7957, 0.064351>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.484541, 0.474414, 0.122208>, <1.343533, 0.145599, 0.082234>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.484541, 0.474414, 0.122208>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.343533, 0.145599, 0.082234>, <1.493373, 0.136689, 0.124712>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.343533, 0.145599, 0.082234>, <1.314987, 0.082191, 0.074141>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.343533, 0.145599, 0.082234>, <1.448499, 0.074251, 0.11199>, 0.02549 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.05098 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
