#include "gather/screen/leaf_mesh_view.h"  // deliberate: no include runs back up
