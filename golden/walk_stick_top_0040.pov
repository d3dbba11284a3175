// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.075182, 14.808998, 0.060194> sky <0, 0, 1> right x*max(5.6316, 3.402742*image_width/image_height) up y*max(3.402742, 5.6316*image_height/image_width) look_at <-0.075182, 1.057686, 0.060194> }
light_source { <-0.075182, 14.808998, 0.060194> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542388, 1.008431, 1.2>, <-0.542388, 1.178431, 1.2>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.2>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542388, 1.178431, 1.2>, <-0.518577, 1.597755, 1.2>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.178431, 1.2>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.518577, 1.597755, 1.2>, <-0.519217, 1.697752, 1.200427>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.518577, 1.597755, 1.2>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.519217, 1.697752, 1.200427>, <-0.520817, 1.947745, 1.201495>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.519217, 1.697752, 1.200427>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.449041, 1.826079, 1.229983>, <-0.437041, 1.826156, 1.229985>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449041, 1.826079, 1.229983>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.449035, 1.826327, 1.171984>, <-0.437035, 1.826404, 1.171986>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449035, 1.826327, 1.171984>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.509119, 1.552146, 1.377593>, <-0.414287, 1.225973, 1.392375>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.509119, 1.552146, 1.377593>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.414287, 1.225973, 1.392375>, <-0.166054, 1.05764, 1.385735>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.414287, 1.225973, 1.392375>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.166054, 1.05764, 1.385735>, <-0.075035, 0.995917, 1.3833>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.166054, 1.05764, 1.385735>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.533138, 1.55351, 1.022407>, <-0.470051, 1.631629, 0.697572>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.533138, 1.55351, 1.022407>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.470051, 1.631629, 0.697572>, <-0.388852, 1.882839, 0.555093>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.470051, 1.631629, 0.697572>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.388852, 1.882839, 0.555093>, <-0.353575, 1.956574, 0.481481>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.388852, 1.882839, 0.555093>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542388, 1.008431, 1.295>, <-0.560749, 0.508768, 1.295>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.295>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.560749, 0.508768, 1.295>, <-0.875381, 0.152914, 1.295>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560749, 0.508768, 1.295>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875381, 0.152914, 1.295>, <-0.704053, 0.042177, 1.295>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875381, 0.152914, 1.295>, <-0.950076, 0.099984, 1.295>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875381, 0.152914, 1.295>, <-0.798064, 0.001732, 1.295>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542388, 1.008431, 1.105>, <-0.325137, 0.558095, 1.105>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.105>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325137, 0.558095, 1.105>, <-0.254405, 0.088391, 1.105>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325137, 0.558095, 1.105>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254405, 0.088391, 1.105>, <-0.052281, 0.115999, 1.105>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254405, 0.088391, 1.105>, <-0.276589, -0.000428, 1.105>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254405, 0.088391, 1.105>, <-0.097254, 0.024067, 1.105>, 0.025503 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.051005 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.723333, 0.9185, -0.8>, <-0.723333, 1.0685, -0.8>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.8>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.723333, 1.0685, -0.8>, <-0.702924, 1.427921, -0.8>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 1.0685, -0.8>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.702924, 1.427921, -0.8>, <-0.703445, 1.507919, -0.80017>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.702924, 1.427921, -0.8>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.703445, 1.507919, -0.80017>, <-0.704942, 1.737914, -0.800659>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703445, 1.507919, -0.80017>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.703445, 1.507919, -0.80017>, <-0.704942, 1.737914, -0.800659>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703445, 1.507919, -0.80017>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.713974, 1.592854, -0.799669>, <-0.641701, 1.525312, -0.804434>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.713974, 1.592854, -0.799669>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.663799, 1.548172, -0.802983>, <-0.664027, 1.583171, -0.803057>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.663799, 1.548172, -0.802983>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.622321, 1.613437, -0.805985>, <-0.596304, 1.601603, -0.807732>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.622321, 1.613437, -0.805985>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.629336, 1.636459, -0.774492>, <-0.613373, 1.636561, -0.775583>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629336, 1.636459, -0.774492>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.613373, 1.636561, -0.775583>, <-0.61038, 1.63658, -0.775788>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.613373, 1.636561, -0.775583>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.633563, 1.6363, -0.836348>, <-0.6176, 1.636402, -0.837439>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.633563, 1.6363, -0.836348>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.6176, 1.636402, -0.837439>, <-0.614607, 1.636421, -0.837643>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.6176, 1.636402, -0.837439>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.629336, 1.636459, -0.774492>, <-0.613412, 1.645811, -0.775604>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629336, 1.636459, -0.774492>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.633563, 1.6363, -0.836348>, <-0.617639, 1.645652, -0.83746>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.633563, 1.6363, -0.836348>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.621711, 1.666472, -0.79213>, <-0.627394, 1.669508, -0.75767>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621711, 1.666472, -0.79213>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.62362, 1.6664, -0.820065>, <-0.633939, 1.669262, -0.853446>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62362, 1.6664, -0.820065>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.70828, 1.598069, -0.715875>, <-0.708128, 1.647599, -0.709038>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.70828, 1.598069, -0.715875>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.719734, 1.597638, -0.883484>, <-0.720531, 1.647133, -0.890531>, 0.025503 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.719734, 1.597638, -0.883484>, 0.051005 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.711399, 1.388338, -0.615105>, <-0.812652, 1.117424, -0.593808>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.711399, 1.388338, -0.615105>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.812652, 1.117424, -0.593808>, <-0.859764, 0.862626, -0.572401>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.812652, 1.117424, -0.593808>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.859764, 0.862626, -0.572401>, <-0.877883, 0.764626, -0.564168>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.859764, 0.862626, -0.572401>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.698984, 1.387633, -0.984895>, <-0.678947, 1.099313, -1.008772>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698984, 1.387633, -0.984895>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.678947, 1.099313, -1.008772>, <-0.566558, 0.865383, -1.02444>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.678947, 1.099313, -1.008772>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.566558, 0.865383, -1.02444>, <-0.523331, 0.77541, -1.030466>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.566558, 0.865383, -1.02444>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.723333, 0.9185, -0.715>, <-0.604933, 0.49473, -0.715>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.715>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.604933, 0.49473, -0.715>, <-0.62, 0.075, -0.715>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.604933, 0.49473, -0.715>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.62, 0.075, -0.715>, <-0.44, 0.075, -0.715>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.62, 0.075, -0.715>, <-0.65, 0, -0.715>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.62, 0.075, -0.715>, <-0.49, 0, -0.715>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.723333, 0.9185, -0.885>, <-0.715373, 0.478572, -0.885>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.885>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.715373, 0.478572, -0.885>, <-1.007081, 0.176403, -0.885>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715373, 0.478572, -0.885>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.007081, 0.176403, -0.885>, <-0.853157, 0.08309, -0.885>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.007081, 0.176403, -0.885>, <-1.071616, 0.12782, -0.885>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.007081, 0.176403, -0.885>, <-0.934794, 0.044875, -0.885>, 0.025503 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.051005 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.25984, 0.7957, 0.138502>, <1.25984, 0.9257, 0.138502>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.25984, 0.7957, 0.138502>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.25984, 0.9257, 0.138502>, <1.275616, 1.24528, 0.142974>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.25984, 0.9257, 0.138502>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.275616, 1.24528, 0.142974>, <1.27505, 1.305277, 0.142941>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.275616, 1.24528, 0.142974>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.27505, 1.305277, 0.142941>, <1.27283, 1.540266, 0.142808>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.27505, 1.305277, 0.142941>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.343519, 1.42696, 0.197951>, <1.356987, 1.427089, 0.20177>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.343519, 1.42696, 0.197951>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.362068, 1.427098, 0.13253>, <1.375536, 1.427228, 0.136349>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.362068, 1.427098, 0.13253>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.222227, 1.209955, 0.351185>, <1.233973, 0.951987, 0.381422>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.222227, 1.209955, 0.351185>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.233973, 0.951987, 0.381422>, <1.326104, 0.745925, 0.425587>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.233973, 0.951987, 0.381422>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.326104, 0.745925, 0.425587>, <1.362156, 0.665293, 0.442869>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.326104, 0.745925, 0.425587>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.325554, 1.210696, -0.066215>, <1.24576, 0.967739, -0.113168>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.325554, 1.210696, -0.066215>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.24576, 0.967739, -0.113168>, <1.212985, 0.742504, -0.146262>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.24576, 0.967739, -0.113168>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.212985, 0.742504, -0.146262>, <1.20016, 0.654369, -0.159212>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.212985, 0.742504, -0.146262>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.238021, 0.7957, 0.215469>, <1.24864, 0.410858, 0.218479>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.238021, 0.7957, 0.215469>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.24864, 0.410858, 0.218479>, <1.153025, 0.064848, 0.191374>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.24864, 0.410858, 0.218479>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.153025, 0.064848, 0.191374>, <1.303111, 0.064845, 0.233921>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.153025, 0.064848, 0.191374>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.153025, 0.064848, 0.191374>, <1.12801, -0.000152, 0.184282>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.153025, 0.064848, 0.191374>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.153025, 0.064848, 0.191374>, <1.26174, -0.000154, 0.222193>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.153025, 0.064848, 0.191374>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.281659, 0.7957, 0.061535>, <1.485749, 0.474414, 0.119392>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.281659, 0.7957, 0.061535>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.485749, 0.474414, 0.119392>, <1.34474, 0.145599, 0.079418>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.485749, 0.474414, 0.119392>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.34474, 0.145599, 0.079418>, <1.494581, 0.136689, 0.121896>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.34474, 0.145599, 0.079418>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.34474, 0.145599, 0.079418>, <1.316195, 0.082191, 0.071325>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.34474, 0.145599, 0.079418>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.34474, 0.145599, 0.079418>, <1.449707, 0.074251, 0.109174>, 0.025503 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.34474, 0.145599, 0.079418>, 0.051005 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
