// The window room with a floor the radiosity solution may not split (min_area 5 of its 33.6 m^2): every corner
// of the floor triangles under the window lies in the wall's shadow, and only the shaft rule can find the sun patch.
#include "window-room.pov"
settings { radiosity { min_area 5 } }
