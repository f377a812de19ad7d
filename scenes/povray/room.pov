// A POV-Ray scene written in POV-Ray's own syntax, as thrifty reads it: a room with a window-less box, a ball and a
// lamp, lit by a point light_source (a small emitting sphere) and an emitting ceiling panel (finish emission).
// It shows the header, colors.inc, textures with #declare and #default, plane, light_source and POV-Ray's camera.
#version 3.7;
global_settings { ambient_light 1 }
#include "colors.inc"

#default { finish { ambient 0 diffuse 0.7 } }
#declare Wall = texture { pigment { color rgb <0.85, 0.82, 0.75> } }
#declare Lamp = texture { pigment { White } finish { emission 3 diffuse 0 } }

camera {
  perspective
  location <0, 1.6, -4.5>
  direction z
  right x * image_width / image_height
  sky y
  look_at <0, 1, 0>
  angle 60
}

light_source { <1.5, 2.6, -1> color rgb <1, 0.95, 0.85> fade_distance 2 fade_power 2 }

plane { y, 0 pigment { color rgb <0.55, 0.5, 0.45> } }
box { <-3, 0, 2> <3 3 2.1> texture { Wall } }                     // the back wall
box { <-3.1, 0, -5> <-3, 3, 2.1> texture { Wall } }               // the left wall
box { <-1, 2.98, -0.5> <1, 3, 0.5> texture { Lamp } }            // a ceiling panel shining down
box { <-0.4, 0, 0> <0.4, 0.8, 0.8> rotate y * 20 pigment { Firebrick } }
sphere { <0.9, 0.4, -0.6> 0.4 pigment { color red 0.2 green 0.35 blue 0.65 } finish { diffuse 0.8 } }
