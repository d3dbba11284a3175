// choreo 0.1.0
// choreography handover
// frame 24
// time 1
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.62, 0.75, 0.9> }
camera { orthographic location <0.104029, 0.468913, -10.297227> sky <0, 1, 0> right x*max(2.742264, 3.231608*image_width/image_height) up y*max(3.231608, 2.742264*image_height/image_width) look_at <0.104029, 0.468913, -0.278704> }
light_source { <0.104029, 0.468913, -10.297227> color rgb <0.6, 0.6, 0.6> }
light_source { <-6, 10, -8> color rgb <1, 0.96, 0.88> }
light_source { <7, 4, -6> color rgb <0.32, 0.36, 0.44> }
// bone bobby/bobby/pelvis
cylinder { <0.35, 0.935, 0>, <0.35, 1.085, 0>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.935, 0>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/spine
cylinder { <0.35, 1.085, 0>, <0.35, 1.445, 0>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 1.085, 0>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/neck
cylinder { <0.35, 1.445, 0>, <0.347196, 1.524951, 0>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 1.445, 0>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/skull
cylinder { <0.347196, 1.524951, 0>, <0.339134, 1.75481, 0>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.347196, 1.524951, 0>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/hair
cylinder { <0.347196, 1.524951, 0>, <0.339134, 1.75481, 0>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.347196, 1.524951, 0>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/jaw
cylinder { <0.354122, 1.610246, 0.001329>, <0.285188, 1.539786, -0.008241>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.354122, 1.610246, 0.001329>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/mouth
cylinder { <0.306173, 1.563537, -0.005317>, <0.304946, 1.598515, -0.005317>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.306173, 1.563537, -0.005317>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/nose
cylinder { <0.262293, 1.627038, -0.0109>, <0.23696, 1.614142, -0.014356>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.262293, 1.627038, -0.0109>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_eye
cylinder { <0.274519, 1.650481, -0.040428>, <0.258671, 1.649925, -0.042555>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.274519, 1.650481, -0.040428>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_pupil
cylinder { <0.258671, 1.649925, -0.042555>, <0.2557, 1.64982, -0.042954>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.258671, 1.649925, -0.042555>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_eye
cylinder { <0.266283, 1.650192, 0.021022>, <0.250435, 1.649636, 0.018895>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.266283, 1.650192, 0.021022>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_pupil
cylinder { <0.250435, 1.649636, 0.018895>, <0.247464, 1.649532, 0.018496>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.250435, 1.649636, 0.018895>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_lid
cylinder { <0.274519, 1.650481, -0.040428>, <0.258326, 1.659168, -0.042558>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.274519, 1.650481, -0.040428>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_lid
cylinder { <0.266283, 1.650192, 0.021022>, <0.25009, 1.658879, 0.018892>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.266283, 1.650192, 0.021022>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_brow
cylinder { <0.262295, 1.68007, -0.024775>, <0.274631, 1.683505, -0.05741>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.262295, 1.68007, -0.024775>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_brow
cylinder { <0.258575, 1.67994, 0.002976>, <0.261878, 1.683057, 0.037738>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.258575, 1.67994, 0.002976>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/l_ear
cylinder { <0.365105, 1.615634, -0.081925>, <0.364294, 1.66515, -0.088822>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.365105, 1.615634, -0.081925>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby_head/r_ear
cylinder { <0.342788, 1.614852, 0.084584>, <0.340128, 1.664302, 0.091481>, 0.018037 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
sphere { <0.342788, 1.614852, 0.084584>, 0.036074 pigment { color rgb <0.15, 0.45, 0.9> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_upperarm
cylinder { <0.35, 1.405, -0.185>, <0.19814, 1.171704, -0.266312>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 1.405, -0.185>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_forearm
cylinder { <0.19814, 1.171704, -0.266312>, <0, 1.05, -0.15>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.19814, 1.171704, -0.266312>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_hand
cylinder { <0, 1.05, -0.15>, <-0.017365, 0.951894, -0.158583>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0, 1.05, -0.15>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_upperarm
cylinder { <0.35, 1.405, 0.185>, <0.35, 1.116104, 0.210275>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 1.405, 0.185>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_forearm
cylinder { <0.35, 1.116104, 0.210275>, <0.304851, 0.861028, 0.232591>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 1.116104, 0.210275>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_hand
cylinder { <0.304851, 0.861028, 0.232591>, <0.287487, 0.762922, 0.241175>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.304851, 0.861028, 0.232591>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_thigh
cylinder { <0.35, 0.935, -0.085>, <0.35, 0.495, -0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.935, -0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_calf
cylinder { <0.35, 0.495, -0.085>, <0.35, 0.075, -0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.495, -0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_foot
cylinder { <0.35, 0.075, -0.085>, <0.17, 0.075, -0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, -0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_heel
cylinder { <0.35, 0.075, -0.085>, <0.38, 0, -0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, -0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/l_toe
cylinder { <0.35, 0.075, -0.085>, <0.22, 0, -0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, -0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_thigh
cylinder { <0.35, 0.935, 0.085>, <0.35, 0.495, 0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.935, 0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_calf
cylinder { <0.35, 0.495, 0.085>, <0.35, 0.075, 0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.495, 0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_foot
cylinder { <0.35, 0.075, 0.085>, <0.17, 0.075, 0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, 0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_heel
cylinder { <0.35, 0.075, 0.085>, <0.38, 0, 0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, 0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone bobby/bobby/r_toe
cylinder { <0.35, 0.075, 0.085>, <0.22, 0, 0.085>, 0.018037 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
sphere { <0.35, 0.075, 0.085>, 0.036074 pigment { color rgb <0.9, 0.2, 0.15> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/pelvis
cylinder { <-0.35, 0.81, 0>, <-0.35, 0.94, 0>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.81, 0>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/spine
cylinder { <-0.35, 0.94, 0>, <-0.35, 1.26, 0>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.94, 0>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/neck
cylinder { <-0.35, 1.26, 0>, <-0.347897, 1.319963, 0>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 1.26, 0>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/head
cylinder { <-0.347897, 1.319963, 0>, <-0.426798, 1.541203, -0.007242>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.347897, 1.319963, 0>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_eye
cylinder { <-0.312577, 1.462149, 0.032508>, <-0.2994, 1.466861, 0.032895>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.312577, 1.462149, 0.032508>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_eye
cylinder { <-0.310103, 1.460807, -0.035434>, <-0.296925, 1.465519, -0.035047>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.310103, 1.460807, -0.035434>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_upperarm
cylinder { <-0.35, 1.225, 0.215>, <-0.35, 0.966424, 0.242177>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 1.225, 0.215>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_forearm
cylinder { <-0.35, 0.966424, 0.242177>, <-0.310061, 0.741159, 0.265854>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.966424, 0.242177>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_hand
cylinder { <-0.310061, 0.741159, 0.265854>, <-0.294433, 0.653012, 0.275118>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.310061, 0.741159, 0.265854>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_upperarm
cylinder { <-0.35, 1.225, -0.215>, <-0.181975, 1.028664, -0.243634>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 1.225, -0.215>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_forearm
cylinder { <-0.181975, 1.028664, -0.243634>, <-0.012365, 0.951894, -0.108583>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.181975, 1.028664, -0.243634>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_hand
cylinder { <-0.012365, 0.951894, -0.108583>, <0.003264, 0.863747, -0.117848>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.012365, 0.951894, -0.108583>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_thigh
cylinder { <-0.35, 0.81, 0.08>, <-0.35, 0.425, 0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.81, 0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_calf
cylinder { <-0.35, 0.425, 0.08>, <-0.35, 0.065, 0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.425, 0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_foot
cylinder { <-0.35, 0.065, 0.08>, <-0.194, 0.065, 0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, 0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_heel
cylinder { <-0.35, 0.065, 0.08>, <-0.376, 0, 0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, 0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/l_toe
cylinder { <-0.35, 0.065, 0.08>, <-0.237, 0, 0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, 0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_thigh
cylinder { <-0.35, 0.81, -0.08>, <-0.35, 0.425, -0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.81, -0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_calf
cylinder { <-0.35, 0.425, -0.08>, <-0.35, 0.065, -0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.425, -0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_foot
cylinder { <-0.35, 0.065, -0.08>, <-0.194, 0.065, -0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, -0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_heel
cylinder { <-0.35, 0.065, -0.08>, <-0.376, 0, -0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, -0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// bone short/short_man/r_toe
cylinder { <-0.35, 0.065, -0.08>, <-0.237, 0, -0.08>, 0.018037 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
sphere { <-0.35, 0.065, -0.08>, 0.036074 pigment { color rgb <0.1, 0.7, 0.25> } finish { ambient 1 diffuse 0 } }
// prop cup
box { <-0.008963, 0.834861, -0.16152>, <0.09926, 0.943083, -0.053297> pigment { color rgb <0.95, 0.95, 0.95> } finish { ambient 1 diffuse 0 } }
// prop ball
box { <0.095889, -0.054111, -0.504111>, <0.204111, 0.054111, -0.395889> pigment { color rgb <0.95, 0.95, 0.95> } finish { ambient 1 diffuse 0 } }
