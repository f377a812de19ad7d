// glass.inc for thrifty, written for this project: the colour and finish names of POV-Ray's glass.inc that scenes
// use. thrifty draws opaque, diffuse surfaces: a glass colour's filter and transmit are dropped with a warning
// where a pigment uses it, and the glass finishes reflect little light. POV-Ray's interior names (I_Glass1, ...)
// need no definition: interior blocks are ignored unread.
#ifndef (Glass_Inc_Temp)
#declare Glass_Inc_Temp = version;
#include "consts.inc"
#declare Col_Glass_Clear = color rgbf <1.0, 1.0, 1.0, 1.0>;
#declare Col_Glass_General = color rgbf <0.97, 0.99, 0.98, 0.9>;
#declare Col_Glass_Old = color rgbf <0.8, 0.9, 0.85, 0.85>;
#declare Col_Glass_Winebottle = color rgbf <0.4, 0.72, 0.4, 0.6>;
#declare Col_Glass_Beerbottle = color rgbf <0.7, 0.5, 0.1, 0.6>;
#declare Col_Glass_Ruby = color rgbf <0.9, 0.1, 0.2, 0.8>;
#declare Col_Glass_Green = color rgbf <0.8, 1.0, 0.95, 0.9>;
#declare Col_Glass_Dark_Green = color rgbf <0.1, 0.7, 0.8, 0.8>;
#declare Col_Glass_Yellow = color rgbf <0.8, 0.8, 0.2, 0.8>;
#declare Col_Glass_Orange = color rgbf <1.0, 0.5, 0.0, 0.8>;
#declare Col_Glass_Vicksbottle = color rgbf <0.1, 0.15, 0.5, 0.9>;
#declare Col_Glass_Bluish = color rgbf <0.9, 0.94, 1.0, 0.9>;
#declare Col_Red_01 = color rgbf <0.95, 0.5, 0.5, 0.9>;
#declare Col_Red_02 = color rgbf <0.9, 0.35, 0.35, 0.9>;
#declare Col_Red_03 = color rgbf <0.85, 0.2, 0.2, 0.9>;
#declare Col_Red_04 = color rgbf <0.7, 0.1, 0.1, 0.9>;
#declare Col_Blue_01 = color rgbf <0.5, 0.6, 0.95, 0.9>;
#declare Col_Blue_02 = color rgbf <0.35, 0.45, 0.9, 0.9>;
#declare Col_Blue_03 = color rgbf <0.2, 0.3, 0.85, 0.9>;
#declare Col_Blue_04 = color rgbf <0.1, 0.15, 0.7, 0.9>;
#declare Col_Green_01 = color rgbf <0.5, 0.95, 0.6, 0.9>;
#declare Col_Green_02 = color rgbf <0.35, 0.9, 0.45, 0.9>;
#declare Col_Green_03 = color rgbf <0.2, 0.85, 0.3, 0.9>;
#declare Col_Green_04 = color rgbf <0.1, 0.7, 0.15, 0.9>;
#declare Col_Yellow_01 = color rgbf <0.95, 0.95, 0.5, 0.9>;
#declare Col_Yellow_02 = color rgbf <0.9, 0.9, 0.35, 0.9>;
#declare Col_Yellow_03 = color rgbf <0.85, 0.85, 0.2, 0.9>;
#declare Col_Yellow_04 = color rgbf <0.7, 0.7, 0.1, 0.9>;
#declare F_Glass1 = finish { diffuse 0.1 }
#declare F_Glass2 = finish { diffuse 0.1 }
#declare F_Glass3 = finish { diffuse 0.1 }
#declare F_Glass4 = finish { diffuse 0.1 }
#declare F_Glass5 = finish { diffuse 0.1 }
#declare F_Glass6 = finish { diffuse 0.1 }
#declare F_Glass7 = finish { diffuse 0.1 }
#declare F_Glass8 = finish { diffuse 0.1 }
#declare F_Glass9 = finish { diffuse 0.1 }
#declare F_Glass10 = finish { diffuse 0.1 }
#end
