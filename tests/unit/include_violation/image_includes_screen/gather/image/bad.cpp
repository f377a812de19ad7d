#include "gather/screen/camera.h"  // deliberate: image/ includes nothing else of gather
