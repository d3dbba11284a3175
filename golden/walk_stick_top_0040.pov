// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.074921, 14.814032, 0.16799> sky <0, 0, 1> right x*max(5.632173, 3.410539*image_width/image_height) up y*max(3.410539, 5.632173*image_height/image_width) look_at <-0.074921, 1.056563, 0.16799> }
light_source { <-0.074921, 14.814032, 0.16799> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542389, 1.008431, 1.2>, <-0.542389, 1.178431, 1.2>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.2>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542389, 1.178431, 1.2>, <-0.513091, 1.597408, 1.2>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.178431, 1.2>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.513091, 1.597408, 1.2>, <-0.513075, 1.697407, 1.200471>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.513091, 1.597408, 1.2>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.513075, 1.697407, 1.200471>, <-0.513036, 1.947404, 1.20165>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.513075, 1.697407, 1.200471>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.44206, 1.825257, 1.230086>, <-0.43006, 1.825255, 1.230088>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.44206, 1.825257, 1.230086>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.44205, 1.825531, 1.172087>, <-0.43005, 1.825529, 1.172089>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.44205, 1.825531, 1.172087>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.504231, 1.551678, 1.377593>, <-0.413677, 1.224292, 1.392375>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.504231, 1.551678, 1.377593>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.413677, 1.224292, 1.392375>, <-0.167668, 1.052724, 1.385735>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.413677, 1.224292, 1.392375>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.167668, 1.052724, 1.385735>, <-0.077465, 0.989816, 1.3833>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.167668, 1.052724, 1.385735>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.52823, 1.553356, 1.022407>, <-0.715455, 1.269706, 1.01297>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.52823, 1.553356, 1.022407>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.715455, 1.269706, 1.01297>, <-0.834781, 0.994767, 0.999927>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715455, 1.269706, 1.01297>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.834781, 0.994767, 0.999927>, <-0.878534, 0.893957, 0.995145>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.834781, 0.994767, 0.999927>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542389, 1.008431, 1.295>, <-0.560837, 0.508771, 1.295>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.295>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.560837, 0.508771, 1.295>, <-0.875434, 0.152887, 1.295>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560837, 0.508771, 1.295>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875434, 0.152887, 1.295>, <-0.704067, 0.04221, 1.295>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875434, 0.152887, 1.295>, <-0.950111, 0.09993, 1.295>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875434, 0.152887, 1.295>, <-0.798065, 0.001732, 1.295>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542389, 1.008431, 1.105>, <-0.325138, 0.558095, 1.105>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.105>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325138, 0.558095, 1.105>, <-0.254405, 0.088391, 1.105>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325138, 0.558095, 1.105>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254405, 0.088391, 1.105>, <-0.052282, 0.115999, 1.105>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254405, 0.088391, 1.105>, <-0.27659, -0.000428, 1.105>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254405, 0.088391, 1.105>, <-0.097255, 0.024067, 1.105>, 0.025515 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.05103 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.723942, 0.9185, -0.8>, <-0.723942, 1.0685, -0.8>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.8>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.723942, 1.0685, -0.8>, <-0.69883, 1.427623, -0.8>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 1.0685, -0.8>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.69883, 1.427623, -0.8>, <-0.698827, 1.507623, -0.800188>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.69883, 1.427623, -0.8>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.698827, 1.507623, -0.800188>, <-0.698818, 1.737622, -0.800727>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698827, 1.507623, -0.800188>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.698827, 1.507623, -0.800188>, <-0.698818, 1.737622, -0.800727>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698827, 1.507623, -0.800188>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.7088, 1.592625, -0.799705>, <-0.63697, 1.52461, -0.804456>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.7088, 1.592625, -0.799705>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.658918, 1.547615, -0.80301>, <-0.658917, 1.582615, -0.803092>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.658918, 1.547615, -0.80301>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.617014, 1.612606, -0.806027>, <-0.591075, 1.600601, -0.807772>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.617014, 1.612606, -0.806027>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.623877, 1.63568, -0.774539>, <-0.607915, 1.635677, -0.77563>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.623877, 1.63568, -0.774539>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.607915, 1.635677, -0.77563>, <-0.604922, 1.635677, -0.775835>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.607915, 1.635677, -0.77563>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.628106, 1.635536, -0.836394>, <-0.612143, 1.635532, -0.837486>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628106, 1.635536, -0.836394>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.612143, 1.635532, -0.837486>, <-0.60915, 1.635532, -0.83769>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.612143, 1.635532, -0.837486>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.623877, 1.63568, -0.774539>, <-0.607893, 1.644927, -0.775653>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.623877, 1.63568, -0.774539>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.628106, 1.635536, -0.836394>, <-0.612122, 1.644782, -0.837509>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628106, 1.635536, -0.836394>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.616057, 1.665639, -0.792183>, <-0.621719, 1.66872, -0.757724>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.616057, 1.665639, -0.792183>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.617966, 1.665573, -0.820118>, <-0.628267, 1.668496, -0.8535>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.617966, 1.665573, -0.820118>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.703071, 1.597821, -0.715912>, <-0.702594, 1.64735, -0.709086>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703071, 1.597821, -0.715912>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.714529, 1.597428, -0.883521>, <-0.715002, 1.646925, -0.890579>, 0.025515 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.714529, 1.597428, -0.883521>, 0.05103 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.707822, 1.388154, -0.615105>, <-0.812613, 1.118589, -0.593808>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.707822, 1.388154, -0.615105>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.812613, 1.118589, -0.593808>, <-0.863056, 0.864429, -0.572401>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.812613, 1.118589, -0.593808>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.863056, 0.864429, -0.572401>, <-0.882457, 0.766675, -0.564168>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.863056, 0.864429, -0.572401>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.695418, 1.387287, -0.984895>, <-0.679156, 1.098729, -1.008772>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.695418, 1.387287, -0.984895>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.679156, 1.098729, -1.008772>, <-0.569839, 0.863348, -1.02444>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.679156, 1.098729, -1.008772>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.569839, 0.863348, -1.02444>, <-0.527794, 0.772817, -1.030466>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.569839, 0.863348, -1.02444>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.723942, 0.9185, -0.715>, <-0.605542, 0.49473, -0.715>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.715>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.605542, 0.49473, -0.715>, <-0.620609, 0.075, -0.715>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.605542, 0.49473, -0.715>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.620609, 0.075, -0.715>, <-0.440609, 0.075, -0.715>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.620609, 0.075, -0.715>, <-0.650609, 0, -0.715>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.620609, 0.075, -0.715>, <-0.490609, 0, -0.715>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.723942, 0.9185, -0.885>, <-0.715982, 0.478572, -0.885>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.885>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.715982, 0.478572, -0.885>, <-1.00769, 0.176403, -0.885>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715982, 0.478572, -0.885>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.00769, 0.176403, -0.885>, <-0.853766, 0.08309, -0.885>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.00769, 0.176403, -0.885>, <-1.072224, 0.12782, -0.885>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.00769, 0.176403, -0.885>, <-0.935403, 0.044875, -0.885>, 0.025515 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.05103 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.261855, 0.7957, 0.122466>, <1.261855, 0.9257, 0.122466>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261855, 0.7957, 0.122466>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.261855, 0.9257, 0.122466>, <1.283331, 1.24492, 0.128554>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261855, 0.9257, 0.122466>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.283331, 1.24492, 0.128554>, <1.283295, 1.30492, 0.12869>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.283331, 1.24492, 0.128554>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.283295, 1.30492, 0.12869>, <1.283153, 1.53992, 0.129223>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.283295, 1.30492, 0.12869>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.352836, 1.425837, 0.184045>, <1.366304, 1.425836, 0.187865>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.352836, 1.425837, 0.184045>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.371387, 1.425996, 0.118625>, <1.384856, 1.425996, 0.122445>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.371387, 1.425996, 0.118625>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.229311, 1.209502, 0.336586>, <1.236451, 0.951215, 0.365517>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.229311, 1.209502, 0.336586>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.236451, 0.951215, 0.365517>, <1.324888, 0.743322, 0.408635>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.236451, 0.951215, 0.365517>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.324888, 0.743322, 0.408635>, <1.359494, 0.661972, 0.425508>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.324888, 0.743322, 0.408635>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.332653, 1.21051, -0.08081>, <1.248539, 0.969256, -0.128988>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.332653, 1.21051, -0.08081>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.248539, 0.969256, -0.128988>, <1.211751, 0.744812, -0.163219>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.248539, 0.969256, -0.128988>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.211751, 0.744812, -0.163219>, <1.197356, 0.656986, -0.176614>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.211751, 0.744812, -0.163219>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.240036, 0.7957, 0.199433>, <1.250648, 0.410858, 0.202441>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.240036, 0.7957, 0.199433>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.250648, 0.410858, 0.202441>, <1.155039, 0.064846, 0.175337>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.250648, 0.410858, 0.202441>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.155039, 0.064846, 0.175337>, <1.305125, 0.064846, 0.217885>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.155039, 0.064846, 0.175337>, <1.130025, -0.000154, 0.168246>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.155039, 0.064846, 0.175337>, <1.263755, -0.000154, 0.206157>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.283674, 0.7957, 0.045499>, <1.487764, 0.474414, 0.103356>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.283674, 0.7957, 0.045499>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.487764, 0.474414, 0.103356>, <1.346756, 0.145599, 0.063382>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.487764, 0.474414, 0.103356>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.346756, 0.145599, 0.063382>, <1.496596, 0.136689, 0.10586>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.346756, 0.145599, 0.063382>, <1.31821, 0.082191, 0.055289>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.346756, 0.145599, 0.063382>, <1.451722, 0.074251, 0.093138>, 0.025515 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.05103 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
