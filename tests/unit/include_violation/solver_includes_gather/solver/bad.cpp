#include "gather/render.h"  // deliberate: the solver must not see the gather
