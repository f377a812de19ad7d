#include "gather/final_gather/final_gather.h"  // deliberate: the CLI sees only render.h and image/
