// POV-Ray patterns as thrifty draws them (docs/scene-language.md, "Patterns"): a checkered floor, a hexagon wall,
// a brick block and spheres in marble, granite, agate, leopard and onion. The radiosity solution reflects each
// pattern's mean colour; the final gather and the path tracer show the pattern at every shading point.
// thrifty render scenes/povray/patterns.pov -o patterns.png --set image.width=320 --set image.height=240
#version 3.7;
camera { location <0, 2.2, -7> look_at <0, 1, 0> angle 55 }
light_source { <2, 7, -4> color rgb 1 area_light x, z, 2, 2 }
#default { finish { ambient 0 } }
plane { y, 0 pigment { checker rgb 0.85, rgb <0.15, 0.15, 0.3> } finish { diffuse 1 } }
plane { -z, -3 pigment { hexagon rgb <0.8, 0.3, 0.2>, rgb <0.3, 0.7, 0.3>, rgb <0.3, 0.3, 0.8> rotate x * 90 scale 0.4 } }
#declare Stone = color_map { [0 rgb 0.9] [0.5 rgb <0.7, 0.3, 0.2>] [1 rgb 0.1] }
sphere { <-3, 0.7, 0>, 0.7 pigment { marble color_map { Stone } turbulence 0.6 scale 0.5 } }
sphere { <-1.5, 0.7, 0>, 0.7 pigment { granite color_map { Stone } scale 2 } }
sphere { <0, 0.7, 0>, 0.7 pigment { agate color_map { Stone } scale 0.5 } }
sphere { <1.5, 0.7, 0>, 0.7 pigment { leopard color_map { Stone } scale 0.1 } }
sphere { <3, 0.7, 0>, 0.7 pigment { onion color_map { Stone } scale 0.2 } }
box { <-1, 1.5, 1>, <1, 2.5, 2> pigment { brick rgb 0.8, rgb <0.6, 0.2, 0.1> scale 0.08 } rotate y * 20 }
