// A panel in checks of two whole textures, one emitting and one black: the camera sees each check's own emission.
#version 3.7;

camera { location <0, 0, -2> look_at <0, 0, 0> angle 40 }

box {
  <-3, -3, 0>, <3, 3, 0.1>
  texture {
    checker
      texture { pigment { rgb 1 } finish { diffuse 0 emission 1 } }
      texture { pigment { rgb 0 } finish { diffuse 0 } }
    scale 0.25
  }
}
