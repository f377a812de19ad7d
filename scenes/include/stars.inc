// stars.inc for thrifty, written for this project: POV-Ray's star field textures Starfield1 to Starfield6. thrifty
// shows a pattern as its mean colour, so each is the near-black of a night sky with a trace of starlight.
#ifndef (Stars_Inc_Temp)
#declare Stars_Inc_Temp = version;
#declare Starfield1 = texture { pigment { color rgb <0.02, 0.02, 0.025> } finish { diffuse 0.7 } }
#declare Starfield2 = texture { pigment { color rgb <0.025, 0.025, 0.03> } finish { diffuse 0.7 } }
#declare Starfield3 = texture { pigment { color rgb <0.03, 0.03, 0.035> } finish { diffuse 0.7 } }
#declare Starfield4 = texture { pigment { color rgb <0.015, 0.015, 0.02> } finish { diffuse 0.7 } }
#declare Starfield5 = texture { pigment { color rgb <0.02, 0.02, 0.03> } finish { diffuse 0.7 } }
#declare Starfield6 = texture { pigment { color rgb <0.03, 0.03, 0.04> } finish { diffuse 0.7 } }
#end
