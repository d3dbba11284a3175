// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.076158, 14.805859, 0.060194> sky <0, 0, 1> right x*max(5.629451, 3.402742*image_width/image_height) up y*max(3.402742, 5.629451*image_height/image_width) look_at <-0.076158, 1.05769, 0.060194> }
light_source { <-0.076158, 14.805859, 0.060194> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542708, 1.008431, 1.2>, <-0.542708, 1.178431, 1.2>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.2>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542708, 1.178431, 1.2>, <-0.518897, 1.597755, 1.2>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.178431, 1.2>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.518897, 1.597755, 1.2>, <-0.519537, 1.697752, 1.200427>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.518897, 1.597755, 1.2>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.519537, 1.697752, 1.200427>, <-0.521137, 1.947745, 1.201495>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.519537, 1.697752, 1.200427>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.44936, 1.826079, 1.229983>, <-0.437361, 1.826156, 1.229985>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.44936, 1.826079, 1.229983>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.449354, 1.826327, 1.171984>, <-0.437355, 1.826404, 1.171986>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449354, 1.826327, 1.171984>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.509438, 1.552146, 1.377593>, <-0.414607, 1.225973, 1.392375>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.509438, 1.552146, 1.377593>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.414607, 1.225973, 1.392375>, <-0.166374, 1.05764, 1.385735>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.414607, 1.225973, 1.392375>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.166374, 1.05764, 1.385735>, <-0.075355, 0.995917, 1.3833>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.166374, 1.05764, 1.385735>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.533457, 1.55351, 1.022407>, <-0.470371, 1.631629, 0.697572>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.533457, 1.55351, 1.022407>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.470371, 1.631629, 0.697572>, <-0.389172, 1.882839, 0.555093>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.470371, 1.631629, 0.697572>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.389172, 1.882839, 0.555093>, <-0.353895, 1.956574, 0.481481>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.389172, 1.882839, 0.555093>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542708, 1.008431, 1.295>, <-0.561156, 0.508771, 1.295>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.295>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.561156, 0.508771, 1.295>, <-0.875753, 0.152887, 1.295>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.561156, 0.508771, 1.295>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875753, 0.152887, 1.295>, <-0.704386, 0.04221, 1.295>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875753, 0.152887, 1.295>, <-0.950429, 0.09993, 1.295>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875753, 0.152887, 1.295>, <-0.798383, 0.001732, 1.295>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875753, 0.152887, 1.295>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542708, 1.008431, 1.105>, <-0.325457, 0.558095, 1.105>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542708, 1.008431, 1.105>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325457, 0.558095, 1.105>, <-0.254724, 0.088391, 1.105>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325457, 0.558095, 1.105>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254724, 0.088391, 1.105>, <-0.052601, 0.115999, 1.105>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254724, 0.088391, 1.105>, <-0.276908, -0.000428, 1.105>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254724, 0.088391, 1.105>, <-0.097573, 0.024067, 1.105>, 0.025496 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254724, 0.088391, 1.105>, 0.050993 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.724367, 0.9185, -0.8>, <-0.724367, 1.0685, -0.8>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.8>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.724367, 1.0685, -0.8>, <-0.703958, 1.427921, -0.8>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 1.0685, -0.8>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.703958, 1.427921, -0.8>, <-0.704479, 1.507919, -0.80017>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703958, 1.427921, -0.8>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.704479, 1.507919, -0.80017>, <-0.705976, 1.737914, -0.800659>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.704479, 1.507919, -0.80017>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.704479, 1.507919, -0.80017>, <-0.705976, 1.737914, -0.800659>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.704479, 1.507919, -0.80017>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.715008, 1.592854, -0.799669>, <-0.642735, 1.525312, -0.804434>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715008, 1.592854, -0.799669>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.664833, 1.548172, -0.802983>, <-0.665061, 1.583171, -0.803057>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.664833, 1.548172, -0.802983>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.623355, 1.613437, -0.805985>, <-0.597338, 1.601603, -0.807732>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.623355, 1.613437, -0.805985>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.63037, 1.636459, -0.774492>, <-0.614407, 1.636561, -0.775583>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.63037, 1.636459, -0.774492>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.614407, 1.636561, -0.775583>, <-0.611414, 1.63658, -0.775788>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.614407, 1.636561, -0.775583>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.634597, 1.6363, -0.836348>, <-0.618634, 1.636402, -0.837439>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.634597, 1.6363, -0.836348>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.618634, 1.636402, -0.837439>, <-0.615641, 1.636421, -0.837643>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.618634, 1.636402, -0.837439>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.63037, 1.636459, -0.774492>, <-0.614446, 1.645811, -0.775604>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.63037, 1.636459, -0.774492>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.634597, 1.6363, -0.836348>, <-0.618673, 1.645652, -0.83746>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.634597, 1.6363, -0.836348>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.622745, 1.666472, -0.79213>, <-0.628428, 1.669508, -0.75767>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.622745, 1.666472, -0.79213>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.624654, 1.6664, -0.820065>, <-0.634973, 1.669262, -0.853446>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.624654, 1.6664, -0.820065>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.709314, 1.598069, -0.715875>, <-0.709162, 1.647599, -0.709038>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.709314, 1.598069, -0.715875>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.720768, 1.597638, -0.883484>, <-0.721564, 1.647133, -0.890531>, 0.025496 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.720768, 1.597638, -0.883484>, 0.050993 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.712433, 1.388338, -0.615105>, <-0.813686, 1.117424, -0.593808>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.712433, 1.388338, -0.615105>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.813686, 1.117424, -0.593808>, <-0.860798, 0.862626, -0.572401>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.813686, 1.117424, -0.593808>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.860798, 0.862626, -0.572401>, <-0.878917, 0.764626, -0.564168>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.860798, 0.862626, -0.572401>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.700018, 1.387633, -0.984895>, <-0.679981, 1.099313, -1.008772>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.700018, 1.387633, -0.984895>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.679981, 1.099313, -1.008772>, <-0.567592, 0.865383, -1.02444>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.679981, 1.099313, -1.008772>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.567592, 0.865383, -1.02444>, <-0.524365, 0.77541, -1.030466>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.567592, 0.865383, -1.02444>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.724367, 0.9185, -0.715>, <-0.605967, 0.49473, -0.715>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.715>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.605967, 0.49473, -0.715>, <-0.621034, 0.075, -0.715>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.605967, 0.49473, -0.715>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.621034, 0.075, -0.715>, <-0.441034, 0.075, -0.715>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.621034, 0.075, -0.715>, <-0.651034, 0, -0.715>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.621034, 0.075, -0.715>, <-0.491034, 0, -0.715>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621034, 0.075, -0.715>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.724367, 0.9185, -0.885>, <-0.716407, 0.478572, -0.885>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.724367, 0.9185, -0.885>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.716407, 0.478572, -0.885>, <-1.008115, 0.176403, -0.885>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.716407, 0.478572, -0.885>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.008115, 0.176403, -0.885>, <-0.854191, 0.08309, -0.885>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.008115, 0.176403, -0.885>, <-1.072649, 0.12782, -0.885>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.008115, 0.176403, -0.885>, <-0.935828, 0.044875, -0.885>, 0.025496 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.008115, 0.176403, -0.885>, 0.050993 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.258632, 0.7957, 0.141318>, <1.258632, 0.9257, 0.141318>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.258632, 0.7957, 0.141318>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.258632, 0.9257, 0.141318>, <1.274408, 1.24528, 0.14579>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.258632, 0.9257, 0.141318>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.274408, 1.24528, 0.14579>, <1.273842, 1.305277, 0.145756>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.274408, 1.24528, 0.14579>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.273842, 1.305277, 0.145756>, <1.271622, 1.540266, 0.145624>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.273842, 1.305277, 0.145756>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.342311, 1.42696, 0.200767>, <1.355779, 1.427089, 0.204586>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.342311, 1.42696, 0.200767>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.36086, 1.427098, 0.135346>, <1.374328, 1.427228, 0.139165>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.36086, 1.427098, 0.135346>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.221019, 1.209955, 0.354001>, <1.232766, 0.951987, 0.384238>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.221019, 1.209955, 0.354001>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.232766, 0.951987, 0.384238>, <1.324897, 0.745925, 0.428403>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.232766, 0.951987, 0.384238>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.324897, 0.745925, 0.428403>, <1.360948, 0.665293, 0.445685>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.324897, 0.745925, 0.428403>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.324346, 1.210696, -0.063399>, <1.244552, 0.967739, -0.110352>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.324346, 1.210696, -0.063399>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.244552, 0.967739, -0.110352>, <1.211777, 0.742504, -0.143446>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.244552, 0.967739, -0.110352>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.211777, 0.742504, -0.143446>, <1.198952, 0.654369, -0.156396>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.211777, 0.742504, -0.143446>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.236813, 0.7957, 0.218285>, <1.247425, 0.410858, 0.221293>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.236813, 0.7957, 0.218285>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.247425, 0.410858, 0.221293>, <1.151816, 0.064846, 0.194189>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.247425, 0.410858, 0.221293>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.151816, 0.064846, 0.194189>, <1.301902, 0.064846, 0.236737>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.151816, 0.064846, 0.194189>, <1.126802, -0.000154, 0.187098>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.151816, 0.064846, 0.194189>, <1.260532, -0.000154, 0.225009>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.151816, 0.064846, 0.194189>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.280451, 0.7957, 0.064351>, <1.484541, 0.474414, 0.122208>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.280451, 0.7957, 0.064351>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.484541, 0.474414, 0.122208>, <1.343533, 0.145599, 0.082234>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.484541, 0.474414, 0.122208>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.343533, 0.145599, 0.082234>, <1.493373, 0.136689, 0.124712>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.343533, 0.145599, 0.082234>, <1.314987, 0.082191, 0.074141>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.343533, 0.145599, 0.082234>, <1.448499, 0.074251, 0.11199>, 0.025496 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343533, 0.145599, 0.082234>, 0.050993 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
