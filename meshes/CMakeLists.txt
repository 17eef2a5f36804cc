# NO_PCH: CGAL compiles with -frounding-math, the shared layer PCH without.
simchair_layer(NAME meshes NO_PCH DEPENDS simchair_core PRIVATE CGAL::CGAL)
