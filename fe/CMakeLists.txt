# NO_UNITY: the rubber stage (element and contact kernels, Newton) ran 40-55 %
# slower from unity batches of this layer (reference `simchair rubber`, 2 cores:
# 36-38 s against 23-28 s file by file; GCC inlines less in a large unit).
simchair_layer(NAME fe NO_UNITY DEPENDS simchair_meshes SuiteSparse::CHOLMOD SuiteSparse::UMFPACK SuiteSparse::KLU BLAS::BLAS)
