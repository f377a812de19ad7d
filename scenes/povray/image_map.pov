// image_map as thrifty draws it (docs/scene-language.md, "image_map"): tile.png (thrifty's own 32 x 32 picture:
// four coloured quarters and an arrow pointing up) laid planar and repeated on the floor, once on the back wall
// as a picture, spherical on a ball and cylindrical on a post. The radiosity solution reflects the image's mean
// colour; the final gather and the path tracer show the image at every shading point.
// thrifty render scenes/povray/image_map.pov -o image_map.png --set image.width=320 --set image.height=240
#version 3.7;
global_settings { assumed_gamma 1 radiosity { } }
camera { location <0, 1.6, -4.2> look_at <0, 1.0, 0.5> right x * image_width / image_height angle 62 }
light_source { <0, 3.6, -1.5> color rgb 1.2 area_light x, z, 2, 2 }
#default { finish { ambient 0 diffuse 0.8 } }
plane { y, 0 pigment { image_map { png "tile.png" interpolate 2 } rotate x * 90 scale 0.6 } }
box { <-3, 0, 2>, <3, 4, 2.1> pigment { rgb 0.75 } }
box { <-3.1, 0, -5>, <-3, 4, 2.1> pigment { rgb <0.7, 0.3, 0.25> } }
box { <3, 0, -5>, <3.1, 4, 2.1> pigment { rgb <0.3, 0.45, 0.7> } }
box { <-3, 4, -5>, <3, 4.1, 2.1> pigment { rgb 0.75 } }
// The picture: the image once, 1.6 wide and 1.2 high, its bottom-left corner at (-0.8, 1.2).
box { <-0.8, 1.2, 1.95>, <0.8, 2.4, 2> pigment { image_map { png "tile.png" once } scale <1.6, 1.2, 1> translate <-0.8, 1.2, 0> } }
sphere { 0, 0.6 pigment { image_map { png "tile.png" map_type 1 interpolate 2 } } rotate y * -60 translate <1.5, 0.6, 0.2> }
cylinder { 0, y * 1.4, 0.4 pigment { image_map { png "tile.png" map_type 2 interpolate 2 } scale <1, 1.4, 1> } rotate y * -90 translate <-1.6, 0, 0.4> }
