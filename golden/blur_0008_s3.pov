// choreo 0.1.0
// choreography blur
// frame 8
// sample 3 of 4, at frame 8.5
// time 1.0625
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "choreo_shapes.inc"
#include "tiny_floor.inc"
background { color rgb <0.6, 0.75, 0.9> }
camera { perspective location <0.3, 1.1, -3.6> sky <0, 1, 0> right x*image_width/image_height angle 45 look_at <0, 0.78, 0> }
light_source { <-4, 8, -6> color rgb <1, 1, 1> }
// bone short/short_man/pelvis
object { Pelvis matrix <0, 0, -0.15, 0, 0.13, 0, 0.15, 0, 0, 0.7, 0.7684, 0> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/spine
object { Torso matrix <0.012874, -0.0009, -0.184549, 0.022322, 0.31922, 0, 0.1841, -0.012874, 0.012905, 0.7, 0.8984, 0> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/neck
object { Limb matrix <-0.000009, -0.000268, -0.054999, 0.00001, 0.059999, -0.000292, 0.055, -0.000009, -0.000009, 0.722322, 1.21762, 0> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/head
object { Head matrix <-0.000016, -0.000462, -0.094999, 0.00004, 0.234997, -0.001144, 0.095, -0.000016, -0.000016, 0.722332, 1.27762, -0.000292> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_eye
object { Eye matrix <-0.000002, -0.000068, -0.014, 0.014, -0.000002, -0.000002, -0.000002, -0.014, 0.000068, 0.804359, 1.39877, 0.033105> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_eye
object { Eye matrix <-0.000002, -0.000068, -0.014, 0.014, -0.000002, -0.000002, -0.000002, -0.014, 0.000068, 0.804347, 1.398439, -0.034894> texture { pigment { color rgb <0.06, 0.05, 0.04> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_upperarm
object { Limb matrix <-0.003715, 0.006547, 0.059526, -0.146626, -0.214227, 0.014411, 0.049409, -0.033364, 0.006753, 0.704919, 1.183752, 0.214476> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_forearm
object { Limb matrix <-0.003096, 0.005456, 0.049605, -0.094848, -0.208838, 0.017049, 0.045445, -0.020227, 0.005061, 0.558293, 0.969525, 0.228887> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_hand
object { Hand matrix <-0.003096, 0.005456, 0.049605, -0.037114, -0.081719, 0.006671, 0.045445, -0.020227, 0.005061, 0.463446, 0.760687, 0.245936> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_upperarm
object { Limb matrix <-0.00459, -0.005966, 0.059526, 0.07332, -0.248702, -0.019273, 0.057382, 0.016446, 0.006073, 0.734842, 1.18166, -0.214476> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_forearm
object { Limb matrix <-0.003825, -0.004972, 0.049605, 0.2014, -0.110989, 0.004405, 0.023842, 0.04351, 0.006199, 0.808162, 0.932958, -0.233749> texture { pigment { color rgb <0.92, 0.56, 0.12> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/r_hand
object { Hand matrix <-0.003825, -0.004972, 0.049605, 0.078809, -0.04343, 0.001724, 0.023842, 0.04351, 0.006199, 1.009562, 0.821968, -0.229344> texture { pigment { color rgb <0.8, 0.58, 0.42> } finish { diffuse 0.6 specular 0.1 } } }
// bone short/short_man/l_thigh
object { Limb matrix <0, 0, 0.09, 0.155485, -0.352207, 0, 0.082334, 0.036347, 0, 0.7, 0.7684, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_calf
object { Limb matrix <0, 0, 0.068, 0.097087, -0.346662, 0, 0.065481, 0.018339, 0, 0.855485, 0.416193, 0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/l_foot
object { Foot matrix <0, 0, -0.065, 0.151366, 0.03774, 0, 0.015725, -0.063069, 0, 0.952572, 0.069532, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/l_heel
object { Limb matrix <0, 0, -0.005, -0.009503, -0.069359, 0, -0.004954, 0.000679, 0, 0.952572, 0.069532, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/l_toe
object { Limb matrix <0, 0, -0.005, 0.125368, -0.035732, 0, -0.001371, -0.004809, 0, 0.952572, 0.069532, 0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_thigh
object { Limb matrix <0, 0, 0.09, 0.007861, -0.38492, 0, 0.089981, 0.001838, 0, 0.7, 0.7684, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_calf
object { Limb matrix <0, 0, 0.068, -0.231983, -0.275289, 0, 0.051999, -0.043819, 0, 0.707861, 0.38348, -0.08> texture { pigment { color rgb <0.42, 0.29, 0.17> } finish { diffuse 0.6 specular 0.05 } } }
// bone short/short_man/r_foot
object { Foot matrix <0, 0, -0.065, 0.13893, -0.070954, 0, -0.029564, -0.057887, 0, 0.475878, 0.108192, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0.5 } } }
// bone short/short_man/r_heel
object { Limb matrix <0, 0, -0.005, -0.052719, -0.046062, 0, -0.00329, 0.003765, 0, 0.475878, 0.108192, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
// bone short/short_man/r_toe
object { Limb matrix <0, 0, -0.005, 0.071071, -0.109284, 0, -0.004192, -0.002726, 0, 0.475878, 0.108192, -0.08> texture { pigment { color rgb <0.08, 0.07, 0.07> } finish { diffuse 0.6 specular 0 } } }
