// rad_def.inc for thrifty, written for this project: POV-Ray scenes choose radiosity presets with
// Rad_Settings(Quality, Normal, Media) inside global_settings { radiosity { } }, which thrifty ignores (its own
// hierarchical radiosity always runs), so the macro gives nothing.
#ifndef (Rad_Def_Inc_Temp)
#declare Rad_Def_Inc_Temp = version;
#include "consts.inc"
#macro Rad_Settings(Quality, Normal, Media) #end
#end
