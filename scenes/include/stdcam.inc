// stdcam.inc for thrifty, written for this project: a camera and lights for small demonstration scenes around the
// origin, with a grey floor. A scene that includes it adds only its objects.
#ifndef (Stdcam_Inc_Temp)
#declare Stdcam_Inc_Temp = version;
camera { location <0, 3, -10> look_at <0, 0, 0> angle 40 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 15, -20> color rgb 0.5 }
plane { y, -1 pigment { rgb 0.6 } }
#end
