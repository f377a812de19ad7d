// skies.inc for thrifty, written for this project: POV-Ray's sky names. Cloud patterns are not drawn yet, so each
// sky is the blue-grey its clouds and sky average to; S_Cloud1 to S_Cloud5 are declared as pigments, which
// thrifty's sky_sphere { S_Cloud1 } takes like POV-Ray's declared sky spheres.
#ifndef (Skies_Inc_Temp)
#declare Skies_Inc_Temp = version;
#declare P_Cloud1 = pigment { color rgb <0.65, 0.72, 0.88> }
#declare P_Cloud2 = pigment { color rgb <0.70, 0.75, 0.85> }
#declare P_Cloud3 = pigment { color rgb <0.55, 0.65, 0.85> }
#declare P_Cloud4 = pigment { color rgb <0.60, 0.62, 0.70> }
#declare S_Cloud1 = pigment { P_Cloud1 }
#declare S_Cloud2 = pigment { P_Cloud2 }
#declare S_Cloud3 = pigment { P_Cloud3 }
#declare S_Cloud4 = pigment { P_Cloud4 }
#declare S_Cloud5 = pigment { color rgb <0.50, 0.60, 0.82> }
#end
