// Breaks the rule that only lang/csg.cpp includes CGAL.
#include <CGAL/Surface_mesh.h>
