# Sourced by build.sh and test.sh: configure "$1" as a CMake build of type
# "$2" (Release or Debug), with Ninja for a new build directory; the cmake
# output goes to "$1/cmake.log" and is shown only on failure.
configure() {
  local dir="$1" type="$2" generator=()
  mkdir -p "$dir"
  if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja > /dev/null; then
    generator=(-G Ninja)
  fi
  cmake -S "$top" -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" \
    > "$dir/cmake.log" || { cat "$dir/cmake.log"; return 1; }
}
