// POV-Ray's patterned textures and the patterns radial, ripples, waves and crackle as thrifty draws them
// (docs/scene-language.md, "Patterned textures", "Patterns"): a floor of two whole textures in checks, a wall
// blended by a texture_map from a red texture to a checkered one, and four spheres. The radiosity solution uses
// each texture's mean; the final gather and the path tracer show the chosen texture at every shading point.
// thrifty render scenes/povray/textured.pov -o textured.png --set image.width=320 --set image.height=240
#version 3.7;
camera { location <0, 2.2, -5.5> look_at <0, 0.8, 0> angle 55 }
light_source { <2, 6, -4> color rgb 1 }
#default { finish { ambient 0 } }
#declare Tile = texture { pigment { rgb 0.85 } finish { diffuse 0.9 } }
#declare Dark = texture { pigment { rgb <0.15, 0.2, 0.4> } finish { diffuse 0.9 } }
// floor: checker of whole textures
box { <-4, -0.1, -3>, <4, 0, 4> texture { checker texture { Tile } texture { Dark } scale 0.6 } }
// back wall: gradient texture_map between a red texture and a checker-pigment texture
box { <-4, 0, 3>, <4, 4, 3.1>
  texture { gradient x texture_map { [0.2 pigment { rgb <0.7, 0.2, 0.1> } finish { diffuse 0.9 }]
                                     [0.8 pigment { checker rgb 0.9, rgb 0.1 scale 0.25 } finish { diffuse 0.9 }] }
            scale 4 translate -2*x } }
// spheres: radial, ripples, waves, crackle
sphere { <-2.4, 0.6, 0>, 0.6 pigment { radial frequency 6 color_map { [0 rgb <0.9, 0.8, 0.1>] [0.5 rgb <0.9, 0.8, 0.1>] [0.5 rgb <0.1, 0.3, 0.8>] [1 rgb <0.1, 0.3, 0.8>] } } finish { diffuse 0.9 } }
sphere { <-0.8, 0.6, 0>, 0.6 pigment { ripples color_map { [0 rgb 0.1] [1 rgb 0.9] } scale 0.3 } finish { diffuse 0.9 } }
sphere { <0.8, 0.6, 0>, 0.6 pigment { waves color_map { [0 rgb <0.1, 0.4, 0.1>] [1 rgb 0.9] } scale 0.3 } finish { diffuse 0.9 } }
sphere { <2.4, 0.6, 0>, 0.6 pigment { crackle color_map { [0 rgb 0.05] [0.05 rgb 0.05] [0.1 rgb <0.8, 0.6, 0.4>] [1 rgb <0.8, 0.6, 0.4>] } scale 0.3 } finish { diffuse 0.9 } }
