// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.138072, 14.35373, 0.124466> sky <0, 0, 1> right x*5.493241 up y*4.11993 look_at <-0.138072, 1.016584, 0.124466> }
light_source { <-0.138072, 14.35373, 0.124466> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.560913, 1.008431, 1.2>, <-0.560913, 1.178431, 1.2>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560913, 1.008431, 1.2>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.560913, 1.178431, 1.2>, <-0.531616, 1.597408, 1.2>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560913, 1.178431, 1.2>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.531616, 1.597408, 1.2>, <-0.5316, 1.697407, 1.199529>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.531616, 1.597408, 1.2>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.5316, 1.697407, 1.199529>, <-0.53156, 1.947404, 1.19835>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.5316, 1.697407, 1.199529>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.460575, 1.825531, 1.227913>, <-0.448575, 1.825529, 1.227911>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.460575, 1.825531, 1.227913>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.460584, 1.825257, 1.169914>, <-0.448584, 1.825255, 1.169912>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.460584, 1.825257, 1.169914>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.546754, 1.553356, 1.377593>, <-0.733979, 1.269706, 1.38703>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.546754, 1.553356, 1.377593>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.733979, 1.269706, 1.38703>, <-0.853305, 0.994767, 1.400073>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.733979, 1.269706, 1.38703>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.853305, 0.994767, 1.400073>, <-0.897058, 0.893957, 1.404855>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.853305, 0.994767, 1.400073>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.522755, 1.551678, 1.022407>, <-0.432201, 1.224292, 1.007625>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.522755, 1.551678, 1.022407>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.432201, 1.224292, 1.007625>, <-0.186193, 1.052724, 1.014265>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.432201, 1.224292, 1.007625>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.186193, 1.052724, 1.014265>, <-0.09599, 0.989816, 1.0167>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.186193, 1.052724, 1.014265>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.560913, 1.008431, 1.295>, <-0.343663, 0.558095, 1.295>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560913, 1.008431, 1.295>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.343663, 0.558095, 1.295>, <-0.27293, 0.088391, 1.295>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.343663, 0.558095, 1.295>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.27293, 0.088391, 1.295>, <-0.070807, 0.115999, 1.295>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.27293, 0.088391, 1.295>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.27293, 0.088391, 1.295>, <-0.295114, -0.000428, 1.295>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.27293, 0.088391, 1.295>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.27293, 0.088391, 1.295>, <-0.115779, 0.024067, 1.295>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.27293, 0.088391, 1.295>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.560913, 1.008431, 1.105>, <-0.581779, 0.508866, 1.105>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560913, 1.008431, 1.105>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.581779, 0.508866, 1.105>, <-0.893965, 0.150865, 1.105>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.581779, 0.508866, 1.105>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.893965, 0.150865, 1.105>, <-0.722599, 0.040188, 1.105>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.893965, 0.150865, 1.105>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.893965, 0.150865, 1.105>, <-0.968642, 0.097909, 1.105>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.893965, 0.150865, 1.105>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.893965, 0.150865, 1.105>, <-0.816596, -0.00029, 1.105>, 0.024674 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.893965, 0.150865, 1.105>, 0.049349 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.723942, 0.9185, -0.8>, <-0.723942, 1.0685, -0.8>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.8>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.723942, 1.0685, -0.8>, <-0.69883, 1.427623, -0.8>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 1.0685, -0.8>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.69883, 1.427623, -0.8>, <-0.698827, 1.507623, -0.800188>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.69883, 1.427623, -0.8>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.698827, 1.507623, -0.800188>, <-0.698818, 1.737622, -0.800727>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698827, 1.507623, -0.800188>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.698827, 1.507623, -0.800188>, <-0.698818, 1.737622, -0.800727>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698827, 1.507623, -0.800188>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.7088, 1.592625, -0.799705>, <-0.63697, 1.52461, -0.804456>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.7088, 1.592625, -0.799705>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.658918, 1.547615, -0.80301>, <-0.658917, 1.582615, -0.803092>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.658918, 1.547615, -0.80301>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.617014, 1.612606, -0.806027>, <-0.591075, 1.600601, -0.807772>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.617014, 1.612606, -0.806027>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.623877, 1.63568, -0.774539>, <-0.607915, 1.635677, -0.77563>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.623877, 1.63568, -0.774539>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.607915, 1.635677, -0.77563>, <-0.604922, 1.635677, -0.775835>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.607915, 1.635677, -0.77563>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.628106, 1.635536, -0.836394>, <-0.612143, 1.635532, -0.837486>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628106, 1.635536, -0.836394>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.612143, 1.635532, -0.837486>, <-0.60915, 1.635532, -0.83769>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.612143, 1.635532, -0.837486>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.623877, 1.63568, -0.774539>, <-0.607893, 1.644927, -0.775653>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.623877, 1.63568, -0.774539>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.628106, 1.635536, -0.836394>, <-0.612122, 1.644782, -0.837509>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.628106, 1.635536, -0.836394>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.616057, 1.665639, -0.792183>, <-0.621719, 1.66872, -0.757724>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.616057, 1.665639, -0.792183>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.617966, 1.665573, -0.820118>, <-0.628267, 1.668496, -0.8535>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.617966, 1.665573, -0.820118>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.703071, 1.597821, -0.715912>, <-0.702594, 1.64735, -0.709086>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703071, 1.597821, -0.715912>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.714529, 1.597428, -0.883521>, <-0.715002, 1.646925, -0.890579>, 0.024674 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.714529, 1.597428, -0.883521>, 0.049349 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.707822, 1.388154, -0.615105>, <-0.812613, 1.118589, -0.593808>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.707822, 1.388154, -0.615105>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.812613, 1.118589, -0.593808>, <-0.863056, 0.864429, -0.572401>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.812613, 1.118589, -0.593808>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.863056, 0.864429, -0.572401>, <-0.882457, 0.766675, -0.564168>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.863056, 0.864429, -0.572401>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.695418, 1.387287, -0.984895>, <-0.679156, 1.098729, -1.008772>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.695418, 1.387287, -0.984895>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.679156, 1.098729, -1.008772>, <-0.569839, 0.863348, -1.02444>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.679156, 1.098729, -1.008772>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.569839, 0.863348, -1.02444>, <-0.527794, 0.772817, -1.030466>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.569839, 0.863348, -1.02444>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.723942, 0.9185, -0.715>, <-0.605542, 0.49473, -0.715>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.715>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.605542, 0.49473, -0.715>, <-0.620609, 0.075, -0.715>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.605542, 0.49473, -0.715>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.620609, 0.075, -0.715>, <-0.440609, 0.075, -0.715>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.620609, 0.075, -0.715>, <-0.650609, 0, -0.715>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.620609, 0.075, -0.715>, <-0.490609, 0, -0.715>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.723942, 0.9185, -0.885>, <-0.718775, 0.47853, -0.885>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.885>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.718775, 0.47853, -0.885>, <-1.00769, 0.173689, -0.885>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.718775, 0.47853, -0.885>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.00769, 0.173689, -0.885>, <-0.853766, 0.080376, -0.885>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.173689, -0.885>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.00769, 0.173689, -0.885>, <-1.072224, 0.125106, -0.885>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.173689, -0.885>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.00769, 0.173689, -0.885>, <-0.935403, 0.042161, -0.885>, 0.024674 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.173689, -0.885>, 0.049349 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.177081, 0.7957, 0.130374>, <1.177081, 0.9257, 0.130374>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.177081, 0.7957, 0.130374>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.177081, 0.9257, 0.130374>, <1.198557, 1.24492, 0.136462>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.177081, 0.9257, 0.130374>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.198557, 1.24492, 0.136462>, <1.198521, 1.30492, 0.136598>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.198557, 1.24492, 0.136462>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.198521, 1.30492, 0.136598>, <1.198379, 1.53992, 0.137131>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.198521, 1.30492, 0.136598>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.268062, 1.425837, 0.191954>, <1.28153, 1.425836, 0.195773>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.268062, 1.425837, 0.191954>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.286613, 1.425996, 0.126533>, <1.300082, 1.425996, 0.130353>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.286613, 1.425996, 0.126533>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.144537, 1.209502, 0.344494>, <1.151677, 0.951215, 0.373425>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.144537, 1.209502, 0.344494>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.151677, 0.951215, 0.373425>, <1.240114, 0.743322, 0.416543>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151677, 0.951215, 0.373425>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.240114, 0.743322, 0.416543>, <1.27472, 0.661972, 0.433416>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.240114, 0.743322, 0.416543>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.247879, 1.21051, -0.072902>, <1.163765, 0.969256, -0.12108>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.247879, 1.21051, -0.072902>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.163765, 0.969256, -0.12108>, <1.126977, 0.744812, -0.155311>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.163765, 0.969256, -0.12108>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.126977, 0.744812, -0.155311>, <1.112582, 0.656986, -0.168706>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.126977, 0.744812, -0.155311>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.155262, 0.7957, 0.207341>, <1.165874, 0.410858, 0.210349>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155262, 0.7957, 0.207341>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.165874, 0.410858, 0.210349>, <1.070265, 0.064846, 0.183245>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.165874, 0.410858, 0.210349>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.070265, 0.064846, 0.183245>, <1.220351, 0.064846, 0.225793>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.070265, 0.064846, 0.183245>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.070265, 0.064846, 0.183245>, <1.045251, -0.000154, 0.176154>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.070265, 0.064846, 0.183245>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.070265, 0.064846, 0.183245>, <1.178981, -0.000154, 0.214065>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.070265, 0.064846, 0.183245>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.1989, 0.7957, 0.053407>, <1.402199, 0.473872, 0.11104>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.1989, 0.7957, 0.053407>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.402199, 0.473872, 0.11104>, <1.261965, 0.1447, 0.071285>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.402199, 0.473872, 0.11104>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.261965, 0.1447, 0.071285>, <1.411806, 0.135789, 0.113763>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261965, 0.1447, 0.071285>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.261965, 0.1447, 0.071285>, <1.23342, 0.081291, 0.063193>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261965, 0.1447, 0.071285>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.261965, 0.1447, 0.071285>, <1.366932, 0.073351, 0.101042>, 0.024674 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261965, 0.1447, 0.071285>, 0.049349 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
