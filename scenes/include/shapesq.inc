// shapesq.inc for thrifty, written for this project: the names of POV-Ray's quartic and cubic shapes
// (Bicorn, Helix, Piriform, Steiner_Surface, ...). thrifty does not build quartics yet: each name is a quartic
// read past, so a scene that uses one loads, and the object is not drawn (one warning where it is placed).
#ifndef (Shapesq_Inc_Temp)
#declare Shapesq_Inc_Temp = version;
#declare Bicorn = quartic { }
#declare Crossed_Trough = quartic { }
#declare Cubic_Cylinder = quartic { }
#declare Cubic_Saddle_1 = quartic { }
#declare Devils_Curve = quartic { }
#declare Folium = quartic { }
#declare Glob_5 = quartic { }
#declare Twin_Glob = quartic { }
#declare Heart = quartic { }
#declare Helix = quartic { }
#declare Helix_1 = quartic { }
#declare Hyperbolic_Torus_40_12 = quartic { }
#declare Lemniscate = quartic { }
#declare Quartic_Loop_1 = quartic { }
#declare Monkey_Saddle = quartic { }
#declare Parabolic_Torus_40_12 = quartic { }
#declare Piriform = quartic { }
#declare Quartic_Paraboloid = quartic { }
#declare Quartic_Cylinder = quartic { }
#declare Steiner_Surface = quartic { }
#declare Torus_40_12 = quartic { }
#declare Witch_Hat = quartic { }
#declare Sinsurf = quartic { }
#end
