// woodmaps.inc for thrifty, written for this project: POV-Ray's wood colour map names M_Wood1A to M_Wood19B.
// thrifty shows a map as the mean of its colours, so each name is declared as a pigment of one wood tone (the same
// eight tones as woods.inc), which color_map { M_Wood1A } and pigment { M_Wood1A } both take.
#ifndef (Woodmaps_Inc_Temp)
#declare Woodmaps_Inc_Temp = version;
#declare M_Wood1A = pigment { color rgb <0.72, 0.52, 0.32> }
#declare M_Wood1B = pigment { color rgb <0.45, 0.26, 0.13> }
#declare M_Wood2A = pigment { color rgb <0.85, 0.7, 0.48> }
#declare M_Wood2B = pigment { color rgb <0.6, 0.38, 0.22> }
#declare M_Wood3A = pigment { color rgb <0.38, 0.22, 0.12> }
#declare M_Wood3B = pigment { color rgb <0.8, 0.62, 0.4> }
#declare M_Wood4A = pigment { color rgb <0.66, 0.45, 0.25> }
#declare M_Wood4B = pigment { color rgb <0.55, 0.33, 0.17> }
#declare M_Wood5A = pigment { color rgb <0.72, 0.52, 0.32> }
#declare M_Wood5B = pigment { color rgb <0.45, 0.26, 0.13> }
#declare M_Wood6A = pigment { color rgb <0.85, 0.7, 0.48> }
#declare M_Wood6B = pigment { color rgb <0.6, 0.38, 0.22> }
#declare M_Wood7A = pigment { color rgb <0.38, 0.22, 0.12> }
#declare M_Wood7B = pigment { color rgb <0.8, 0.62, 0.4> }
#declare M_Wood8A = pigment { color rgb <0.66, 0.45, 0.25> }
#declare M_Wood8B = pigment { color rgb <0.55, 0.33, 0.17> }
#declare M_Wood9A = pigment { color rgb <0.72, 0.52, 0.32> }
#declare M_Wood9B = pigment { color rgb <0.45, 0.26, 0.13> }
#declare M_Wood10A = pigment { color rgb <0.85, 0.7, 0.48> }
#declare M_Wood10B = pigment { color rgb <0.6, 0.38, 0.22> }
#declare M_Wood11A = pigment { color rgb <0.38, 0.22, 0.12> }
#declare M_Wood11B = pigment { color rgb <0.8, 0.62, 0.4> }
#declare M_Wood12A = pigment { color rgb <0.66, 0.45, 0.25> }
#declare M_Wood12B = pigment { color rgb <0.55, 0.33, 0.17> }
#declare M_Wood13A = pigment { color rgb <0.72, 0.52, 0.32> }
#declare M_Wood13B = pigment { color rgb <0.45, 0.26, 0.13> }
#declare M_Wood14A = pigment { color rgb <0.85, 0.7, 0.48> }
#declare M_Wood14B = pigment { color rgb <0.6, 0.38, 0.22> }
#declare M_Wood15A = pigment { color rgb <0.38, 0.22, 0.12> }
#declare M_Wood15B = pigment { color rgb <0.8, 0.62, 0.4> }
#declare M_Wood16A = pigment { color rgb <0.66, 0.45, 0.25> }
#declare M_Wood16B = pigment { color rgb <0.55, 0.33, 0.17> }
#declare M_Wood17A = pigment { color rgb <0.72, 0.52, 0.32> }
#declare M_Wood17B = pigment { color rgb <0.45, 0.26, 0.13> }
#declare M_Wood18A = pigment { color rgb <0.85, 0.7, 0.48> }
#declare M_Wood18B = pigment { color rgb <0.6, 0.38, 0.22> }
#declare M_Wood19A = pigment { color rgb <0.38, 0.22, 0.12> }
#declare M_Wood19B = pigment { color rgb <0.8, 0.62, 0.4> }
#end
