// choreo 0.1.0
// choreography walk
// frame 40
// time 1.666667
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <-0.108719, 15.178637, -0.298465> sky <0, 0, 1> right x*max(5.557819, 3.911158*image_width/image_height) up y*max(3.911158, 5.557819*image_height/image_width) look_at <-0.108719, 1.057686, -0.298465> }
light_source { <-0.108719, 15.178637, -0.298465> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
light_source { <0, 14, 12> color rgb <0.22, 0.24, 0.28> }
// bone tall/tall_man/pelvis
cylinder { <-0.542388, 1.008431, 1.2>, <-0.542388, 1.178431, 1.2>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.2>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/spine
cylinder { <-0.542388, 1.178431, 1.2>, <-0.518577, 1.597755, 1.2>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.178431, 1.2>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/neck
cylinder { <-0.518577, 1.597755, 1.2>, <-0.519217, 1.697752, 1.200427>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.518577, 1.597755, 1.2>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/head
cylinder { <-0.519217, 1.697752, 1.200427>, <-0.520817, 1.947745, 1.201495>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.519217, 1.697752, 1.200427>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_eye
cylinder { <-0.449041, 1.826079, 1.229983>, <-0.437041, 1.826156, 1.229985>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449041, 1.826079, 1.229983>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_eye
cylinder { <-0.449035, 1.826327, 1.171984>, <-0.437035, 1.826404, 1.171986>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.449035, 1.826327, 1.171984>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_upperarm
cylinder { <-0.509119, 1.552146, 1.377593>, <-0.414287, 1.225973, 1.392375>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.509119, 1.552146, 1.377593>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_forearm
cylinder { <-0.414287, 1.225973, 1.392375>, <-0.166054, 1.05764, 1.385735>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.414287, 1.225973, 1.392375>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_hand
cylinder { <-0.166054, 1.05764, 1.385735>, <-0.075035, 0.995917, 1.3833>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.166054, 1.05764, 1.385735>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_upperarm
cylinder { <-0.533138, 1.55351, 1.022407>, <-0.470051, 1.631629, 0.697572>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.533138, 1.55351, 1.022407>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_forearm
cylinder { <-0.470051, 1.631629, 0.697572>, <-0.388852, 1.882839, 0.555093>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.470051, 1.631629, 0.697572>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_hand
cylinder { <-0.388852, 1.882839, 0.555093>, <-0.353575, 1.956574, 0.481481>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.388852, 1.882839, 0.555093>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_thigh
cylinder { <-0.542388, 1.008431, 1.295>, <-0.560749, 0.508768, 1.295>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.295>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_calf
cylinder { <-0.560749, 0.508768, 1.295>, <-0.875381, 0.152914, 1.295>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.560749, 0.508768, 1.295>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_foot
cylinder { <-0.875381, 0.152914, 1.295>, <-0.704053, 0.042177, 1.295>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_heel
cylinder { <-0.875381, 0.152914, 1.295>, <-0.950076, 0.099984, 1.295>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/l_toe
cylinder { <-0.875381, 0.152914, 1.295>, <-0.798064, 0.001732, 1.295>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.875381, 0.152914, 1.295>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_thigh
cylinder { <-0.542388, 1.008431, 1.105>, <-0.325137, 0.558095, 1.105>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.542388, 1.008431, 1.105>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_calf
cylinder { <-0.325137, 0.558095, 1.105>, <-0.254405, 0.088391, 1.105>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.325137, 0.558095, 1.105>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_foot
cylinder { <-0.254405, 0.088391, 1.105>, <-0.052281, 0.115999, 1.105>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_heel
cylinder { <-0.254405, 0.088391, 1.105>, <-0.276589, -0.000428, 1.105>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone tall/tall_man/r_toe
cylinder { <-0.254405, 0.088391, 1.105>, <-0.097254, 0.024067, 1.105>, 0.026242 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <-0.254405, 0.088391, 1.105>, 0.052484 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/pelvis
cylinder { <-0.723333, 0.9185, -0.8>, <-0.723333, 1.0685, -0.8>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.8>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <-0.723333, 1.0685, -0.8>, <-0.702924, 1.427921, -0.8>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 1.0685, -0.8>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <-0.702924, 1.427921, -0.8>, <-0.703445, 1.507919, -0.80017>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.702924, 1.427921, -0.8>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <-0.703445, 1.507919, -0.80017>, <-0.704942, 1.737914, -0.800659>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703445, 1.507919, -0.80017>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <-0.703445, 1.507919, -0.80017>, <-0.704942, 1.737914, -0.800659>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.703445, 1.507919, -0.80017>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <-0.713974, 1.592854, -0.799669>, <-0.641701, 1.525312, -0.804434>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.713974, 1.592854, -0.799669>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <-0.663799, 1.548172, -0.802983>, <-0.664027, 1.583171, -0.803057>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.663799, 1.548172, -0.802983>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <-0.622321, 1.613437, -0.805985>, <-0.596304, 1.601603, -0.807732>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.622321, 1.613437, -0.805985>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <-0.629336, 1.636459, -0.774492>, <-0.613373, 1.636561, -0.775583>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629336, 1.636459, -0.774492>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <-0.613373, 1.636561, -0.775583>, <-0.61038, 1.63658, -0.775788>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.613373, 1.636561, -0.775583>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <-0.633563, 1.6363, -0.836348>, <-0.6176, 1.636402, -0.837439>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.633563, 1.6363, -0.836348>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <-0.6176, 1.636402, -0.837439>, <-0.614607, 1.636421, -0.837643>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.6176, 1.636402, -0.837439>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <-0.629336, 1.636459, -0.774492>, <-0.613412, 1.645811, -0.775604>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.629336, 1.636459, -0.774492>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <-0.633563, 1.6363, -0.836348>, <-0.617639, 1.645652, -0.83746>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.633563, 1.6363, -0.836348>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <-0.621711, 1.666472, -0.79213>, <-0.627394, 1.669508, -0.75767>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.621711, 1.666472, -0.79213>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <-0.62362, 1.6664, -0.820065>, <-0.633939, 1.669262, -0.853446>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62362, 1.6664, -0.820065>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <-0.70828, 1.598069, -0.715875>, <-0.708128, 1.647599, -0.709038>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.70828, 1.598069, -0.715875>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <-0.719734, 1.597638, -0.883484>, <-0.720531, 1.647133, -0.890531>, 0.026242 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.719734, 1.597638, -0.883484>, 0.052484 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <-0.711399, 1.388338, -0.615105>, <-0.812652, 1.117424, -0.593808>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.711399, 1.388338, -0.615105>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <-0.812652, 1.117424, -0.593808>, <-0.859764, 0.862626, -0.572401>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.812652, 1.117424, -0.593808>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <-0.859764, 0.862626, -0.572401>, <-0.877883, 0.764626, -0.564168>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.859764, 0.862626, -0.572401>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <-0.698984, 1.387633, -0.984895>, <-0.678947, 1.099313, -1.008772>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.698984, 1.387633, -0.984895>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <-0.678947, 1.099313, -1.008772>, <-0.566558, 0.865383, -1.02444>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.678947, 1.099313, -1.008772>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <-0.566558, 0.865383, -1.02444>, <-0.523331, 0.77541, -1.030466>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.566558, 0.865383, -1.02444>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <-0.723333, 0.9185, -0.715>, <-0.604933, 0.49473, -0.715>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.715>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <-0.604933, 0.49473, -0.715>, <-0.62, 0.075, -0.715>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.604933, 0.49473, -0.715>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <-0.62, 0.075, -0.715>, <-0.44, 0.075, -0.715>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <-0.62, 0.075, -0.715>, <-0.65, 0, -0.715>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <-0.62, 0.075, -0.715>, <-0.49, 0, -0.715>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.62, 0.075, -0.715>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <-0.723333, 0.9185, -0.885>, <-0.715373, 0.478572, -0.885>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.723333, 0.9185, -0.885>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <-0.715373, 0.478572, -0.885>, <-1.007081, 0.176403, -0.885>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-0.715373, 0.478572, -0.885>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <-1.007081, 0.176403, -0.885>, <-0.853157, 0.08309, -0.885>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <-1.007081, 0.176403, -0.885>, <-1.071616, 0.12782, -0.885>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <-1.007081, 0.176403, -0.885>, <-0.934794, 0.044875, -0.885>, 0.026242 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <-1.007081, 0.176403, -0.885>, 0.052484 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <1.238535, 0.7957, 0.231995>, <1.238535, 0.9257, 0.231995>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.238535, 0.7957, 0.231995>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <1.238535, 0.9257, 0.231995>, <1.253944, 1.24528, 0.237604>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.238535, 0.9257, 0.231995>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <1.253944, 1.24528, 0.237604>, <1.253382, 1.305277, 0.237529>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.253944, 1.24528, 0.237604>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <1.253382, 1.305277, 0.237529>, <1.251178, 1.540266, 0.237235>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.253382, 1.305277, 0.237529>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <1.317667, 1.42696, 0.297376>, <1.330821, 1.427089, 0.302165>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.317667, 1.42696, 0.297376>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <1.340927, 1.427098, 0.233478>, <1.354082, 1.427228, 0.238267>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.340927, 1.427098, 0.233478>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <1.185547, 1.209955, 0.441378>, <1.195062, 0.951987, 0.47239>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.185547, 1.209955, 0.441378>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <1.195062, 0.951987, 0.47239>, <1.283735, 0.745925, 0.523141>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.195062, 0.951987, 0.47239>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <1.283735, 0.745925, 0.523141>, <1.318434, 0.665293, 0.543001>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.283735, 0.745925, 0.523141>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <1.318971, 1.210696, 0.032602>, <1.242804, 0.967739, -0.020032>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.318971, 1.210696, 0.032602>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <1.242804, 0.967739, -0.020032>, <1.212524, 0.742504, -0.055423>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.242804, 0.967739, -0.020032>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <1.212524, 0.742504, -0.055423>, <1.200675, 0.654369, -0.069272>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.212524, 0.742504, -0.055423>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <1.211174, 0.7957, 0.307171>, <1.221546, 0.410858, 0.310946>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.211174, 0.7957, 0.307171>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <1.221546, 0.410858, 0.310946>, <1.128156, 0.064848, 0.276955>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.221546, 0.410858, 0.310946>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <1.128156, 0.064848, 0.276955>, <1.274748, 0.064845, 0.33031>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.128156, 0.064848, 0.276955>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <1.128156, 0.064848, 0.276955>, <1.103723, -0.000152, 0.268062>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.128156, 0.064848, 0.276955>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <1.128156, 0.064848, 0.276955>, <1.234341, -0.000154, 0.315603>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.128156, 0.064848, 0.276955>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <1.265897, 0.7957, 0.15682>, <1.465236, 0.474414, 0.229373>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.265897, 0.7957, 0.15682>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <1.465236, 0.474414, 0.229373>, <1.32751, 0.145599, 0.179245>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.465236, 0.474414, 0.229373>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <1.32751, 0.145599, 0.179245>, <1.473862, 0.136689, 0.232513>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.32751, 0.145599, 0.179245>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <1.32751, 0.145599, 0.179245>, <1.299629, 0.082191, 0.169097>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.32751, 0.145599, 0.179245>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <1.32751, 0.145599, 0.179245>, <1.430033, 0.074251, 0.21656>, 0.026242 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
sphere { <1.32751, 0.145599, 0.179245>, 0.052484 pigment { color rgb <0.95, 0.65, 0.1> } finish { ambient 1 diffuse 0 } }
