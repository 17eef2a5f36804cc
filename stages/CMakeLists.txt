# The stage plumbing: what each `simchair` stage reads and writes (its
# installation keys, its tables), its input hash, reading and writing the
# tables, the plots and the threads; the numerics it calls are the layers
# below. One stage per file (ring, rubber, fit-liner, combine, simulate,
# fatigue), the shared parts beside them.
# NO_UNITY: each stage file keeps its own helpers in an anonymous namespace;
# the layer is a few per cent of the build.
simchair_layer(NAME stages NO_UNITY DEPENDS simchair_dynamics Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::MATIO)
