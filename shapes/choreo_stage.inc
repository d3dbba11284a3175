// choreo_stage.inc: a small open-air set for choreo's demo vignettes.
//
// Units are metres, y up, the floor at y = 0. The set is a paved square:
// a tiled floor (0.75 m tiles), a low brick wall with pillars every 2 m
// along the back (z = 4.5 to 4.8, from x = -30 to 30), street lamps, two
// benches and potted shrubs in front of the wall, and a sky with a soft
// gradient. The actors walk along x in the band -2 < z < 2; a camera at
// z = -4 to -8 looking toward +z sees the wall behind them.
//
// It also declares textures that figures may name with `texture:` (a bone
// takes either `color:` or `texture:`): T_Skin, T_Cloth_Red, T_Cloth_Blue,
// T_Denim, T_Leather, T_Eye_White, T_Iris, T_Hair.
//
// Include it with `include: [choreo_stage.inc]` in a choreography. It uses
// no other include file. choreo(5), THE STAGE, says where each thing stands
// (the benches' seats: y = 0.45, z 3.72 to 4.09, facing -z).

#ifndef(Choreo_Stage_Inc_Temp)
#declare Choreo_Stage_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
  #debug "including choreo_stage.inc\n"
#end

// ---- textures for figures -------------------------------------------------

#declare T_Skin = texture {
  pigment { color rgb <0.93, 0.72, 0.58> }
  finish { diffuse 0.7 specular 0.1 roughness 0.05 }
}
#declare T_Cloth_Red = texture {
  pigment { color rgb <0.75, 0.15, 0.12> }
  normal { bumps 0.08 scale 0.004 }
  finish { diffuse 0.7 }
}
#declare T_Cloth_Blue = texture {
  pigment { color rgb <0.18, 0.3, 0.62> }
  normal { bumps 0.08 scale 0.004 }
  finish { diffuse 0.7 }
}
#declare T_Denim = texture {
  pigment { color rgb <0.16, 0.24, 0.48> }
  normal { wrinkles 0.15 scale 0.01 }
  finish { diffuse 0.7 }
}
#declare T_Leather = texture {
  pigment { color rgb <0.25, 0.14, 0.07> }
  finish { diffuse 0.6 specular 0.4 roughness 0.02 }
}
#declare T_Eye_White = texture {
  pigment { color rgb <0.97, 0.97, 0.95> }
  finish { diffuse 0.7 specular 0.6 roughness 0.005 }
}
#declare T_Iris = texture {
  pigment { color rgb <0.08, 0.12, 0.2> }
  finish { diffuse 0.5 specular 0.8 roughness 0.003 }
}
#declare T_Hair = texture {
  pigment { color rgb <0.2, 0.12, 0.06> }
  finish { diffuse 0.6 specular 0.15 }
}

// ---- textures of the set --------------------------------------------------

#declare T_Stage_Tiles = texture {
  pigment {
    checker color rgb <0.74, 0.66, 0.55>, color rgb <0.58, 0.5, 0.42>
    scale 0.75
  }
  finish { diffuse 0.75 specular 0.05 }
}
// grout lines over the tiles
#declare T_Stage_Grout = texture {
  pigment {
    gradient x
    color_map {
      [0.00 color rgbt <0.35, 0.32, 0.28, 0>]
      [0.02 color rgbt <0.35, 0.32, 0.28, 0>]
      [0.02 color rgbt <1, 1, 1, 1>]
      [0.98 color rgbt <1, 1, 1, 1>]
      [0.98 color rgbt <0.35, 0.32, 0.28, 0>]
    }
    scale 0.75
  }
}
#declare T_Stage_Grout_Z = texture {
  T_Stage_Grout rotate y * 90
}
#declare T_Stage_Brick = texture {
  pigment {
    brick color rgb <0.62, 0.6, 0.56>, color rgb <0.62, 0.3, 0.2>
    brick_size <0.25, 0.0833, 0.125> mortar 0.012
  }
  normal { brick 0.3 brick_size <0.25, 0.0833, 0.125> mortar 0.012 }
  finish { diffuse 0.75 }
}
#declare T_Stage_Stone = texture {
  pigment { color rgb <0.72, 0.7, 0.66> }
  normal { granite 0.15 scale 0.3 }
  finish { diffuse 0.7 }
}
#declare T_Stage_Iron = texture {
  pigment { color rgb <0.12, 0.14, 0.13> }
  finish { diffuse 0.5 specular 0.5 roughness 0.02 metallic }
}
#declare T_Stage_Wood = texture {
  pigment {
    wood color_map { [0 color rgb <0.55, 0.35, 0.18>] [1 color rgb <0.42, 0.25, 0.12>] }
    turbulence 0.1 scale <0.04, 0.04, 1> rotate y * 90
  }
  finish { diffuse 0.7 specular 0.1 }
}
#declare T_Stage_Leaves = texture {
  pigment { color rgb <0.22, 0.45, 0.16> }
  normal { bumps 0.6 scale 0.05 }
  finish { diffuse 0.7 }
}
#declare T_Stage_Pot = texture {
  pigment { color rgb <0.7, 0.38, 0.22> }
  finish { diffuse 0.7 specular 0.1 }
}

// ---- sky ------------------------------------------------------------------

sky_sphere {
  pigment {
    gradient y
    color_map {
      [0.00 color rgb <0.86, 0.88, 0.9>]
      [0.12 color rgb <0.66, 0.78, 0.92>]
      [0.50 color rgb <0.36, 0.54, 0.84>]
      [1.00 color rgb <0.22, 0.38, 0.72>]
    }
  }
}

// ---- floor ----------------------------------------------------------------

plane {
  y, 0
  texture { T_Stage_Tiles }
  texture { T_Stage_Grout }
  texture { T_Stage_Grout_Z }
}

// ---- the back wall --------------------------------------------------------

#declare Stage_Wall = union {
  box { <-30, 0, 4.5>, <30, 1.4, 4.8> texture { T_Stage_Brick } }
  box { <-30, 1.4, 4.45>, <30, 1.48, 4.85> texture { T_Stage_Stone } }
  #local I = -15;
  #while (I <= 15)
    box { <I * 2 - 0.2, 0, 4.4>, <I * 2 + 0.2, 1.6, 4.9> texture { T_Stage_Brick } }
    box { <I * 2 - 0.24, 1.6, 4.36>, <I * 2 + 0.24, 1.68, 4.94> texture { T_Stage_Stone } }
    #local I = I + 1;
  #end
}
object { Stage_Wall }

// ---- street lamps ---------------------------------------------------------

#declare Stage_Lamp = union {
  cylinder { <0, 0, 0>, <0, 0.12, 0>, 0.16 }
  cone { <0, 0.12, 0>, 0.07, <0, 3.0, 0>, 0.04 }
  sphere { <0, 3.0, 0>, 0.06 }
  cylinder { <0, 3.0, 0>, <0, 3.06, 0>, 0.14 }
  cone { <0, 3.06, 0>, 0.14, <0, 3.42, 0>, 0.2 }
  cone { <0, 3.42, 0>, 0.24, <0, 3.56, 0>, 0.02 }
  texture { T_Stage_Iron }
}
#declare Stage_Lamp_Glass = cone {
  <0, 3.08, 0>, 0.13, <0, 3.4, 0>, 0.18
  pigment { color rgbf <1, 0.93, 0.75, 0.3> }
  finish { ambient 0.6 diffuse 0.4 emission 0.4 }
  no_shadow
}
#declare Stage_Lamp_X = array[4] { -11, -4.5, 2.5, 9.5 }
#local I = 0;
#while (I < 4)
  object { Stage_Lamp translate <Stage_Lamp_X[I], 0, 3.8> }
  object { Stage_Lamp_Glass translate <Stage_Lamp_X[I], 0, 3.8> }
  #local I = I + 1;
#end

// ---- a bench --------------------------------------------------------------

#declare Stage_Bench = union {
  #local I = 0;
  #while (I < 3)
    box { <-0.9, 0.42, 0.02 + I * 0.13>, <0.9, 0.45, 0.13 + I * 0.13> texture { T_Stage_Wood } }
    #local I = I + 1;
  #end
  box { <-0.9, 0.55, 0.42>, <0.9, 0.67, 0.45> rotate x * -10 texture { T_Stage_Wood } }
  box { <-0.9, 0.72, 0.45>, <0.9, 0.84, 0.48> rotate x * -10 texture { T_Stage_Wood } }
  #local I = -1;
  #while (I <= 1)
    union {
      box { <-0.03, 0, 0.0>, <0.03, 0.42, 0.06> }
      box { <-0.03, 0, 0.36>, <0.03, 0.9, 0.42> }
      box { <-0.03, 0.36, 0.0>, <0.03, 0.42, 0.42> }
      texture { T_Stage_Iron }
      translate x * I * 0.82
    }
    #local I = I + 2;
  #end
}
object { Stage_Bench translate <-1.2, 0, 3.7> }
object { Stage_Bench translate <6.0, 0, 3.7> }

// ---- trees behind the wall -----------------------------------------------

#declare T_Stage_Bark = texture {
  pigment { color rgb <0.3, 0.22, 0.15> }
  normal { bumps 0.4 scale <0.05, 0.3, 0.05> }
  finish { diffuse 0.7 }
}
#declare T_Stage_Canopy = texture {
  pigment { color rgb <0.2, 0.4, 0.15> }
  normal { bumps 0.8 scale 0.25 }
  finish { diffuse 0.7 }
}
#macro Stage_Tree(X, Z, H)
  union {
    cone { <0, 0, 0>, 0.16, <0, H * 0.6, 0>, 0.09 texture { T_Stage_Bark } }
    blob {
      threshold 0.5
      sphere { <0, H * 0.64, 0>, H * 0.3, 1 }
      sphere { <H * 0.13, H * 0.74, 0.1>, H * 0.25, 1 }
      sphere { <-H * 0.12, H * 0.77, -0.1>, H * 0.23, 1 }
      sphere { <0.05, H * 0.87, 0>, H * 0.21, 1 }
      texture { T_Stage_Canopy }
    }
    translate <X, 0, Z>
  }
#end
object { Stage_Tree(-17, 9.5, 6) }
object { Stage_Tree(-12, 8.5, 5.2) }
object { Stage_Tree(-8.5, 10, 6.5) }
object { Stage_Tree(-5, 8.2, 5) }
object { Stage_Tree(-1.5, 9.2, 6.2) }
object { Stage_Tree(2, 8.4, 5.4) }
object { Stage_Tree(5.5, 9.8, 6.8) }
object { Stage_Tree(9, 8.5, 5) }
object { Stage_Tree(13, 9.4, 6) }
object { Stage_Tree(18, 8.8, 5.5) }

// ---- potted shrubs ---------------------------------------------------------

#declare Stage_Shrub = union {
  cone { <0, 0, 0>, 0.2, <0, 0.45, 0>, 0.28 texture { T_Stage_Pot } }
  torus { 0.28, 0.03 translate y * 0.45 texture { T_Stage_Pot } }
  blob {
    threshold 0.5
    sphere { <0, 0.78, 0>, 0.45, 1 }
    sphere { <0.16, 0.98, 0.05>, 0.36, 1 }
    sphere { <-0.14, 1.0, -0.04>, 0.34, 1 }
    sphere { <0.02, 1.16, 0.0>, 0.3, 1 }
    texture { T_Stage_Leaves }
  }
}
object { Stage_Shrub translate <-13.5, 0, 3.9> }
object { Stage_Shrub scale 1.1 translate <-7.8, 0, 3.9> }
object { Stage_Shrub scale 0.85 translate <-3.0, 0, 4.0> }
object { Stage_Shrub translate <1.0, 0, 4.0> }
object { Stage_Shrub scale 0.9 translate <4.2, 0, 4.0> }
object { Stage_Shrub scale 1.1 translate <8.0, 0, 3.9> }

#version Choreo_Stage_Inc_Temp;
#end
