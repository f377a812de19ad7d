// stdinc.inc for thrifty, written for this project: includes the standard files thrifty ships, as POV-Ray's
// stdinc.inc includes its own standard set.
#include "colors.inc"
#include "consts.inc"
#include "shapes.inc"
#include "shapes2.inc"
#include "functions.inc"
#include "finish.inc"
#include "textures.inc"
