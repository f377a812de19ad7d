// A closed room with one window, lit only by a sun outside: POV-Ray's difference makes the room's shell (a box
// minus a smaller box) and cuts the window through the +x wall, so light reaches the floor through the hole only.
#version 3.7;
camera { location <-2, 1.5, -2> look_at <1.6, 0.1, 0> }
settings { image { width 80 height 60 } }
light_source { <38, 36.5, 0> color rgb 1 }
difference {
  box { <-3, 0, -3>, <3, 3, 3> }
  box { <-2.9, 0.1, -2.9>, <2.9, 2.9, 2.9> }
  box { <2.8, 1, -0.5>, <3.2, 2, 0.5> }
  pigment { rgb 0.8 } finish { diffuse 0.7 }
}
