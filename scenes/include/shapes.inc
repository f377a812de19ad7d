// shapes.inc for thrifty, written for this project: the shape names and macros of POV-Ray's shapes.inc (and the
// older shapes it brings in) that scenes use. The rounded and wire boxes and cylinders are unions of spheres,
// cylinders and boxes; their UseMerge argument is read but a union is always made (for opaque diffuse surfaces it
// looks the same and costs no CSG).
#ifndef (Shapes_Inc_Temp)
#declare Shapes_Inc_Temp = version;
#include "consts.inc"

#declare UnitBox = box { <-1, -1, -1>, <1, 1, 1> }
#declare Cube = box { <-1, -1, -1>, <1, 1, 1> }
#declare Ellipsoid = sphere { <0, 0, 0>, 1 }
#declare Disk_X = cylinder { <-1, 0, 0>, <1, 0, 0>, 1 }
#declare Disk_Y = cylinder { <0, -1, 0>, <0, 1, 0>, 1 }
#declare Disk_Z = cylinder { <0, 0, -1>, <0, 0, 1>, 1 }

// The twelve edges of the box between corners A and B as cylinders of radius R, with a sphere at each corner.
#macro Wire_Box_Union(A, B, R)
  #local L = <min(A.x, B.x), min(A.y, B.y), min(A.z, B.z)>;
  #local H = <max(A.x, B.x), max(A.y, B.y), max(A.z, B.z)>;
  union {
    #local I = 0;
    #while (I < 8)
      #local P = <(mod(I, 2) = 0 ? L.x : H.x), (mod(floor(I / 2), 2) = 0 ? L.y : H.y), (I < 4 ? L.z : H.z)>;
      sphere { P, R }
      #if (P.x = L.x) cylinder { P, <H.x, P.y, P.z>, R } #end
      #if (P.y = L.y) cylinder { P, <P.x, H.y, P.z>, R } #end
      #if (P.z = L.z) cylinder { P, <P.x, P.y, H.z>, R } #end
      #local I = I + 1;
    #end
  }
#end
#macro Wire_Box_Merge(A, B, R) Wire_Box_Union(A, B, R) #end
#macro Wire_Box(A, B, R, UseMerge) Wire_Box_Union(A, B, R) #end

// The box between A and B with its edges rounded to radius R.
#macro Round_Box_Union(A, B, R)
  #local L = <min(A.x, B.x), min(A.y, B.y), min(A.z, B.z)>;
  #local H = <max(A.x, B.x), max(A.y, B.y), max(A.z, B.z)>;
  union {
    box { L + <R, R, 0>, H - <R, R, 0> }
    box { L + <R, 0, R>, H - <R, 0, R> }
    box { L + <0, R, R>, H - <0, R, R> }
    Wire_Box_Union(L + R, H - R, R)
  }
#end
#macro Round_Box_Merge(A, B, R) Round_Box_Union(A, B, R) #end
#macro Round_Box(A, B, R, UseMerge) Round_Box_Union(A, B, R) #end

// The cylinder from A to B of radius R with its rims rounded to radius E: a torus at each end and the cylinders
// between them.
#macro Round_Cylinder_Union(A, B, R, E)
  #local D = vnormalize(B - A);
  #local Tilt = degrees(acos(D.y));
  #local Turn = degrees(atan2(D.x, D.z));
  union {
    cylinder { A + E * D, B - E * D, R }
    cylinder { A, B, R - E }
    torus { R - E, E rotate <Tilt, Turn, 0> translate A + E * D }
    torus { R - E, E rotate <Tilt, Turn, 0> translate B - E * D }
  }
#end
#macro Round_Cylinder_Merge(A, B, R, E) Round_Cylinder_Union(A, B, R, E) #end
#macro Round_Cylinder(A, B, R, E, UseMerge) Round_Cylinder_Union(A, B, R, E) #end
// POV-Ray's quadric shapes. The infinite cylinders are long closed cylinders (2000 units), which serves where a
// scene cuts them with other shapes; the unit sphere and the planes are exact. The cones, paraboloids and
// hyperboloids are quadrics, which thrifty does not build yet: they load as shapes without triangles (one warning).
#declare Sphere = sphere { <0, 0, 0>, 1 }
#declare Cylinder_X = cylinder { <-1000, 0, 0>, <1000, 0, 0>, 1 }
#declare Cylinder_Y = cylinder { <0, -1000, 0>, <0, 1000, 0>, 1 }
#declare Cylinder_Z = cylinder { <0, 0, -1000>, <0, 0, 1000>, 1 }
#declare Plane_X = plane { x, 0 }
#declare Plane_Y = plane { y, 0 }
#declare Plane_Z = plane { z, 0 }
#declare QCone_X = quadric { <-1, 1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare QCone_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare QCone_Z = quadric { <1, 1, -1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare Cone_X = quadric { <-1, 1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare Cone_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare Cone_Z = quadric { <1, 1, -1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare HalfCone_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare Paraboloid_X = quadric { <0, 1, 1>, <0, 0, 0>, <-1, 0, 0>, 0 }
#declare Paraboloid_Y = quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
#declare Paraboloid_Z = quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, -1>, 0 }
#declare Hyperboloid = quadric { <1, 1, -1>, <0, 0, 0>, <0, 0, 0>, -1 }
#declare Hyperboloid_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
#end
