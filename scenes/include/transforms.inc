// transforms.inc for thrifty, written for this project: accepted so that scenes which include it load. thrifty has
// no `transform { }` values yet, so POV-Ray's transformation macros (Shear_Trans, Reorient_Trans, ...) are not
// here; a scene that calls one stops at the call.
#ifndef (Transforms_Inc_Temp)
#declare Transforms_Inc_Temp = version;
#end
