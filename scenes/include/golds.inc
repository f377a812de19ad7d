// golds.inc for thrifty, written for this project: POV-Ray's gold names, P_Gold1 to 5 (shades from orange to pale)
// and T_Gold_1A to T_Gold_5E. A metal's look is mostly its mirror, which thrifty does not show: these are the
// pigment colours reflected diffusely, the finish letters A-E (dull to polished) lowering the diffuse part.
#ifndef (Golds_inc_Temp)
#declare Golds_inc_Temp = version;
#ifndef (F_MetalA)
#declare F_MetalA = finish { diffuse 0.8 }
#declare F_MetalB = finish { diffuse 0.75 }
#declare F_MetalC = finish { diffuse 0.7 }
#declare F_MetalD = finish { diffuse 0.65 }
#declare F_MetalE = finish { diffuse 0.6 }
#end
#declare P_Gold1 = color rgb <1, 0.675, 0.175>;
#declare P_Gold2 = color rgb <1, 0.725, 0.275>;
#declare P_Gold3 = color rgb <1, 0.775, 0.375>;
#declare P_Gold4 = color rgb <1, 0.825, 0.475>;
#declare P_Gold5 = color rgb <1, 0.875, 0.575>;
#declare T_Gold_1A = texture { pigment { P_Gold1 } finish { F_MetalA } }
#declare T_Gold_1B = texture { pigment { P_Gold1 } finish { F_MetalB } }
#declare T_Gold_1C = texture { pigment { P_Gold1 } finish { F_MetalC } }
#declare T_Gold_1D = texture { pigment { P_Gold1 } finish { F_MetalD } }
#declare T_Gold_1E = texture { pigment { P_Gold1 } finish { F_MetalE } }
#declare T_Gold_2A = texture { pigment { P_Gold2 } finish { F_MetalA } }
#declare T_Gold_2B = texture { pigment { P_Gold2 } finish { F_MetalB } }
#declare T_Gold_2C = texture { pigment { P_Gold2 } finish { F_MetalC } }
#declare T_Gold_2D = texture { pigment { P_Gold2 } finish { F_MetalD } }
#declare T_Gold_2E = texture { pigment { P_Gold2 } finish { F_MetalE } }
#declare T_Gold_3A = texture { pigment { P_Gold3 } finish { F_MetalA } }
#declare T_Gold_3B = texture { pigment { P_Gold3 } finish { F_MetalB } }
#declare T_Gold_3C = texture { pigment { P_Gold3 } finish { F_MetalC } }
#declare T_Gold_3D = texture { pigment { P_Gold3 } finish { F_MetalD } }
#declare T_Gold_3E = texture { pigment { P_Gold3 } finish { F_MetalE } }
#declare T_Gold_4A = texture { pigment { P_Gold4 } finish { F_MetalA } }
#declare T_Gold_4B = texture { pigment { P_Gold4 } finish { F_MetalB } }
#declare T_Gold_4C = texture { pigment { P_Gold4 } finish { F_MetalC } }
#declare T_Gold_4D = texture { pigment { P_Gold4 } finish { F_MetalD } }
#declare T_Gold_4E = texture { pigment { P_Gold4 } finish { F_MetalE } }
#declare T_Gold_5A = texture { pigment { P_Gold5 } finish { F_MetalA } }
#declare T_Gold_5B = texture { pigment { P_Gold5 } finish { F_MetalB } }
#declare T_Gold_5C = texture { pigment { P_Gold5 } finish { F_MetalC } }
#declare T_Gold_5D = texture { pigment { P_Gold5 } finish { F_MetalD } }
#declare T_Gold_5E = texture { pigment { P_Gold5 } finish { F_MetalE } }
#end
