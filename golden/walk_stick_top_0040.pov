// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.073862, 14.818205, 0.16957> sky <0, 0, 1> right x*max(5.634503, 3.408375*image_width/image_height) up y*max(3.408375, 5.634503*image_height/image_width) look_at <-0.073862, 1.05769, 0.16957> }
light_source { <-0.073862, 14.818205, 0.16957> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542389, 1.008431, 1.2>, <-0.542389, 1.178431, 1.2>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.2>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542389, 1.178431, 1.2>, <-0.518578, 1.597755, 1.2>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.178431, 1.2>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.518578, 1.597755, 1.2>, <-0.519218, 1.697752, 1.200427>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.518578, 1.597755, 1.2>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.519218, 1.697752, 1.200427>, <-0.520818, 1.947745, 1.201495>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.519218, 1.697752, 1.200427>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.449042, 1.826079, 1.229983>, <-0.437042, 1.826156, 1.229985>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449042, 1.826079, 1.229983>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.449036, 1.826327, 1.171984>, <-0.437036, 1.826404, 1.171986>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449036, 1.826327, 1.171984>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.50912, 1.552146, 1.377593>, <-0.414288, 1.225973, 1.392375>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.50912, 1.552146, 1.377593>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.414288, 1.225973, 1.392375>, <-0.166055, 1.05764, 1.385735>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.414288, 1.225973, 1.392375>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.166055, 1.05764, 1.385735>, <-0.075036, 0.995917, 1.3833>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.166055, 1.05764, 1.385735>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.533138, 1.55351, 1.022407>, <-0.470052, 1.631629, 0.697572>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.533138, 1.55351, 1.022407>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.470052, 1.631629, 0.697572>, <-0.388853, 1.882839, 0.555093>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.470052, 1.631629, 0.697572>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.388853, 1.882839, 0.555093>, <-0.353576, 1.956574, 0.481481>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.388853, 1.882839, 0.555093>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542389, 1.008431, 1.295>, <-0.560837, 0.508771, 1.295>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.295>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.560837, 0.508771, 1.295>, <-0.875434, 0.152887, 1.295>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560837, 0.508771, 1.295>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875434, 0.152887, 1.295>, <-0.704067, 0.04221, 1.295>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875434, 0.152887, 1.295>, <-0.950111, 0.09993, 1.295>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875434, 0.152887, 1.295>, <-0.798065, 0.001732, 1.295>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875434, 0.152887, 1.295>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542389, 1.008431, 1.105>, <-0.325138, 0.558095, 1.105>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542389, 1.008431, 1.105>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325138, 0.558095, 1.105>, <-0.254405, 0.088391, 1.105>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325138, 0.558095, 1.105>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254405, 0.088391, 1.105>, <-0.052282, 0.115999, 1.105>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254405, 0.088391, 1.105>, <-0.27659, -0.000428, 1.105>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254405, 0.088391, 1.105>, <-0.097255, 0.024067, 1.105>, 0.025521 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051042 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.723942, 0.9185, -0.8>, <-0.723942, 1.0685, -0.8>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.8>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.723942, 1.0685, -0.8>, <-0.703533, 1.427921, -0.8>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 1.0685, -0.8>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.703533, 1.427921, -0.8>, <-0.704054, 1.507919, -0.80017>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703533, 1.427921, -0.8>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.704054, 1.507919, -0.80017>, <-0.705551, 1.737914, -0.800659>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.704054, 1.507919, -0.80017>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.704054, 1.507919, -0.80017>, <-0.705551, 1.737914, -0.800659>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.704054, 1.507919, -0.80017>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.714583, 1.592854, -0.799669>, <-0.64231, 1.525312, -0.804434>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.714583, 1.592854, -0.799669>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.664408, 1.548172, -0.802983>, <-0.664636, 1.583171, -0.803057>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.664408, 1.548172, -0.802983>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.62293, 1.613437, -0.805985>, <-0.596912, 1.601603, -0.807732>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62293, 1.613437, -0.805985>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.629945, 1.636459, -0.774492>, <-0.613982, 1.636561, -0.775583>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629945, 1.636459, -0.774492>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.613982, 1.636561, -0.775583>, <-0.610989, 1.63658, -0.775788>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.613982, 1.636561, -0.775583>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.634172, 1.6363, -0.836348>, <-0.618209, 1.636402, -0.837439>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.634172, 1.6363, -0.836348>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.618209, 1.636402, -0.837439>, <-0.615216, 1.636421, -0.837643>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.618209, 1.636402, -0.837439>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.629945, 1.636459, -0.774492>, <-0.614021, 1.645811, -0.775604>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629945, 1.636459, -0.774492>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.634172, 1.6363, -0.836348>, <-0.618248, 1.645652, -0.83746>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.634172, 1.6363, -0.836348>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.62232, 1.666472, -0.79213>, <-0.628003, 1.669508, -0.75767>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62232, 1.666472, -0.79213>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.624229, 1.6664, -0.820065>, <-0.634548, 1.669262, -0.853446>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.624229, 1.6664, -0.820065>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.708889, 1.598069, -0.715875>, <-0.708737, 1.647599, -0.709038>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.708889, 1.598069, -0.715875>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.720343, 1.597638, -0.883484>, <-0.721139, 1.647133, -0.890531>, 0.025521 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.720343, 1.597638, -0.883484>, 0.051042 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.712008, 1.388338, -0.615105>, <-0.813261, 1.117424, -0.593808>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.712008, 1.388338, -0.615105>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.813261, 1.117424, -0.593808>, <-0.860372, 0.862626, -0.572401>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.813261, 1.117424, -0.593808>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.860372, 0.862626, -0.572401>, <-0.878492, 0.764626, -0.564168>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.860372, 0.862626, -0.572401>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.699593, 1.387633, -0.984895>, <-0.679555, 1.099313, -1.008772>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.699593, 1.387633, -0.984895>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.679555, 1.099313, -1.008772>, <-0.567167, 0.865383, -1.02444>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.679555, 1.099313, -1.008772>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.567167, 0.865383, -1.02444>, <-0.52394, 0.77541, -1.030466>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.567167, 0.865383, -1.02444>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.723942, 0.9185, -0.715>, <-0.605542, 0.49473, -0.715>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.715>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.605542, 0.49473, -0.715>, <-0.620609, 0.075, -0.715>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.605542, 0.49473, -0.715>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.620609, 0.075, -0.715>, <-0.440609, 0.075, -0.715>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.620609, 0.075, -0.715>, <-0.650609, 0, -0.715>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.620609, 0.075, -0.715>, <-0.490609, 0, -0.715>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.620609, 0.075, -0.715>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.723942, 0.9185, -0.885>, <-0.715982, 0.478572, -0.885>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723942, 0.9185, -0.885>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.715982, 0.478572, -0.885>, <-1.00769, 0.176403, -0.885>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715982, 0.478572, -0.885>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.00769, 0.176403, -0.885>, <-0.853766, 0.08309, -0.885>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.00769, 0.176403, -0.885>, <-1.072224, 0.12782, -0.885>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.00769, 0.176403, -0.885>, <-0.935403, 0.044875, -0.885>, 0.025521 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.00769, 0.176403, -0.885>, 0.051042 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.261855, 0.7957, 0.122466>, <1.261855, 0.9257, 0.122466>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261855, 0.7957, 0.122466>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.261855, 0.9257, 0.122466>, <1.277631, 1.24528, 0.126938>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.261855, 0.9257, 0.122466>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.277631, 1.24528, 0.126938>, <1.277065, 1.305277, 0.126904>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.277631, 1.24528, 0.126938>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.277065, 1.305277, 0.126904>, <1.274845, 1.540266, 0.126772>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.277065, 1.305277, 0.126904>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.345534, 1.42696, 0.181915>, <1.359002, 1.427089, 0.185734>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.345534, 1.42696, 0.181915>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.364083, 1.427098, 0.116494>, <1.377551, 1.427228, 0.120313>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.364083, 1.427098, 0.116494>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.224242, 1.209955, 0.335149>, <1.235989, 0.951987, 0.365386>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.224242, 1.209955, 0.335149>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.235989, 0.951987, 0.365386>, <1.32812, 0.745925, 0.409551>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.235989, 0.951987, 0.365386>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.32812, 0.745925, 0.409551>, <1.364171, 0.665293, 0.426833>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.32812, 0.745925, 0.409551>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.327569, 1.210696, -0.082251>, <1.247775, 0.967739, -0.129204>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.327569, 1.210696, -0.082251>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.247775, 0.967739, -0.129204>, <1.215, 0.742504, -0.162298>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.247775, 0.967739, -0.129204>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.215, 0.742504, -0.162298>, <1.202175, 0.654369, -0.175248>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.215, 0.742504, -0.162298>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.240036, 0.7957, 0.199433>, <1.250648, 0.410858, 0.202441>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.240036, 0.7957, 0.199433>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.250648, 0.410858, 0.202441>, <1.155039, 0.064846, 0.175337>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.250648, 0.410858, 0.202441>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.155039, 0.064846, 0.175337>, <1.305125, 0.064846, 0.217885>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.155039, 0.064846, 0.175337>, <1.130025, -0.000154, 0.168246>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.155039, 0.064846, 0.175337>, <1.263755, -0.000154, 0.206157>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.155039, 0.064846, 0.175337>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.283674, 0.7957, 0.045499>, <1.487764, 0.474414, 0.103356>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.283674, 0.7957, 0.045499>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.487764, 0.474414, 0.103356>, <1.346756, 0.145599, 0.063382>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.487764, 0.474414, 0.103356>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.346756, 0.145599, 0.063382>, <1.496596, 0.136689, 0.10586>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.346756, 0.145599, 0.063382>, <1.31821, 0.082191, 0.055289>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.346756, 0.145599, 0.063382>, <1.451722, 0.074251, 0.093138>, 0.025521 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.346756, 0.145599, 0.063382>, 0.051042 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
