// A floor of two whole textures in checks (a patterned texture), lit by one light; and a panel whose checks are
// two textures, one emitting: each check shows its own texture's reflectance and emission at the shading point.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -1.5> look_at <0, 0, 0> angle 45 }

light_source { <0, 3, -1> color rgb 1 }

box {
  <-4, -0.1, -4>, <4, 0, 4>
  texture {
    checker
      texture { pigment { rgb 0.1 } finish { diffuse 1 } }
      texture { pigment { rgb 0.9 } finish { diffuse 1 } }
    scale 0.5
  }
}
