// stones2.inc for thrifty: POV-Ray's half of the stone names, all in stones.inc.
#include "stones.inc"
