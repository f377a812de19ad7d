#include <OpenImageIO/imageio.h>  // deliberate: image/ is the only OpenImageIO user
