// cornell.pov's light, in a scene of the project's own: a spotlight facing down from the ceiling, inside a 1 cm
// light-patch box marked no_shadow that encloses it (the box's top lies in the ceiling, the light in the box's
// top). POV-Ray lights the room through the box; thrifty must too (docs/povray.md, "no_shadow").
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.25, -2.9> look_at <0, 1.0, 0> angle 70 }

// The room, seen from inside (inverse turns the box's fronts inwards).
box { <-1.5, 0, -3>, <1.5, 2.5, 1.5> inverse pigment { rgb <0.7, 0.7, 0.7> } finish { diffuse 1 } }
box { <-0.4, 0, -0.2>, <0.1, 0.8, 0.3> pigment { rgb <0.8, 0.4, 0.3> } finish { diffuse 1 } }

light_source {
  <0, 2.5, 0>
  color rgb <1, 1, 1>
  spotlight radius -90 falloff 90 tightness 1 point_at <0, 0, 0>
}

box { <-0.3, 2.49, -0.3>, <0.3, 2.5, 0.3> no_shadow pigment { rgb 1 } finish { diffuse 0.8 } }
