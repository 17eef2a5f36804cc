# Sourced by the hand-run bench scripts (bench-ring.sh, bench-rubber.sh):
# the checks every one of them makes before it times anything.
#   require_built BUILD_DIR PROGRAM...   each PROGRAM (relative to BUILD_DIR)
#                                        exists and is executable
#   require_ccx                          CalculiX is on the PATH
require_built() {
  local build="$1" f
  shift
  for f in "$@"; do
    [ -x "$build/$f" ] || {
      echo "missing $build/$f: cmake --build $build --target $(basename "$f")" >&2
      exit 1
    }
  done
}
require_ccx() {
  command -v ccx >/dev/null || { echo "ccx not found (Debian package calculix-ccx)" >&2; exit 1; }
}
