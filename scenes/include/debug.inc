// debug.inc for thrifty, written for this project: POV-Ray's debugging macros. Set_Debug(on) turns the messages
// on; Debug_Message(Text) prints Text with #debug while they are on.
#ifndef (Debug_Inc_Temp)
#declare Debug_Inc_Temp = version;
#declare Debug_On = false;
#macro Set_Debug(On) #declare Debug_On = On; #end
#macro Debug_Message(Text) #if (Debug_On) #debug Text #end #end
#end
