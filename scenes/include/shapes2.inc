// shapes2.inc for thrifty, written for this project: POV-Ray's names for regular solids and a few others, each an
// intersection of planes (thrifty computes it as the polyhedron the planes bound), centred at the origin and about
// 2 units across (this file's own sizes: the dodecahedron's and icosahedron's faces lie 1 unit from the centre,
// the octahedron has its corners at 1 on each axis, the tetrahedron its faces 1 / 3 from the centre).
#ifndef (Shapes2_Inc_Temp)
#declare Shapes2_Inc_Temp = version;
#local Phi = (1 + sqrt(5)) / 2;
#declare Tetrahedron = intersection {
  plane { <1, 1, 1>, 1 / 3 } plane { <-1, -1, 1>, 1 / 3 } plane { <-1, 1, -1>, 1 / 3 } plane { <1, -1, -1>, 1 / 3 }
}
#declare Octahedron = intersection {
  plane { <1, 1, 1>, 1 } plane { <1, 1, -1>, 1 } plane { <1, -1, 1>, 1 } plane { <1, -1, -1>, 1 }
  plane { <-1, 1, 1>, 1 } plane { <-1, 1, -1>, 1 } plane { <-1, -1, 1>, 1 } plane { <-1, -1, -1>, 1 }
  scale 1 / sqrt(3)
}
#declare Dodecahedron = intersection {
  plane { <0, 1, Phi>, 1 } plane { <0, 1, -Phi>, 1 } plane { <0, -1, Phi>, 1 } plane { <0, -1, -Phi>, 1 }
  plane { <1, Phi, 0>, 1 } plane { <1, -Phi, 0>, 1 } plane { <-1, Phi, 0>, 1 } plane { <-1, -Phi, 0>, 1 }
  plane { <Phi, 0, 1>, 1 } plane { <-Phi, 0, 1>, 1 } plane { <Phi, 0, -1>, 1 } plane { <-Phi, 0, -1>, 1 }
}
#declare Icosahedron = intersection {
  #local I = 0;
  #while (I < 8)
    plane { <(mod(I, 2) = 0 ? 1 : -1), (mod(floor(I / 2), 2) = 0 ? 1 : -1), (I < 4 ? 1 : -1)>, 1 }
    #local I = I + 1;
  #end
  #local I = 0;
  #while (I < 4)
    #local A = (mod(I, 2) = 0 ? 1 : -1) / Phi;
    #local B = (I < 2 ? 1 : -1) * Phi;
    plane { <0, A, B>, 1 } plane { <A, B, 0>, 1 } plane { <B, 0, A>, 1 }
    #local I = I + 1;
  #end
}
// A hexagonal prism along y: six faces round the axis, caps at y = -1 and 1.
#declare Hexagon = intersection {
  #local I = 0;
  #while (I < 6)
    plane { x, 1 rotate <0, 60 * I, 0> }
    #local I = I + 1;
  #end
  plane { y, 1 } plane { -y, 1 }
}
// A rhomboid: the slab |y| <= 1, |z| <= 1 between two parallel planes 1 from the origin whose normals lean 30
// degrees from x about z.
#declare Rhomboid = intersection {
  plane { x, 1 rotate <0, 0, -30> } plane { -x, 1 rotate <0, 0, -30> }
  plane { y, 1 } plane { -y, 1 } plane { z, 1 } plane { -z, 1 }
}
// A square pyramid: base 2 x 2 at y = -1, apex at y = 1.
#declare Pyramid = intersection {
  plane { <2, 1, 0>, 1 / sqrt(5) } plane { <-2, 1, 0>, 1 / sqrt(5) }
  plane { <0, 1, 2>, 1 / sqrt(5) } plane { <0, 1, -2>, 1 / sqrt(5) } plane { -y, 1 }
}
// Squares 2 x 2 through the origin, across x, y and z.
#declare Square_X = polygon { <0, -1, -1>, <0, 1, -1>, <0, 1, 1>, <0, -1, 1> }
#declare Square_Y = polygon { <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1> }
#declare Square_Z = polygon { <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
#end
