#include "lang/scene/scene.h"  // deliberate: the numerics kernel is std + GLM only
