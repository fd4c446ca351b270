#!/usr/bin/env bash
# Cross-builds the Windows programs and tests (x86_64-w64-mingw32, Debian's mingw-w64) into DIR
# (default build-windows/), on Debian 12:
#   DIR/deps/  the dependencies, built from Debian's source packages (apt-get source) and kept:
#              each is rebuilt only when its Debian version changes (DIR/deps/stamps/)
#   DIR/build/ the project: tp3.exe, tp3-dump.exe, tp3-bench.exe and the test programs
# Header-only dependencies (GLM, CLI11, nlohmann-json, the Vulkan headers) are Debian's -dev
# packages' own files; vulkan-1.dll's import library is Wine's (libwine-dev). The shaders are
# compiled by the host's glslangValidator, as on Linux.
#   tools/build-windows.sh [DIR] [-- cmake --build arguments, e.g. --target tp3-dump]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
dir=build-windows
if [ $# -gt 0 ] && [ "$1" != "--" ]; then dir=$1; shift; fi
[ "${1:-}" = "--" ] && shift
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
deps=$dir/deps
prefix=$deps/prefix
jobs=${TP3_JOBS:-$(nproc)}

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

# ---- packages: the Linux build's (the host's glslangValidator, headers), the cross compiler,
# Wine (the tests' emulator and vulkan-1.dll's import library), dpkg-dev (apt-get source)
bash tools/install-deps.sh
packages=(g++-mingw-w64-x86-64-posix wine64 libwine-dev dpkg-dev xvfb)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

# ---- Debian's source packages: a deb-src twin of each deb entry, if there is none
if ! grep -rqs '^Types:.*deb-src\|^deb-src ' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  echo "adding deb-src entries (/etc/apt/sources.list.d/tp3-deb-src.*)"
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -e "$f" ] || continue
    sed 's/^Types: deb$/Types: deb-src/' "$f" | $sudo tee "/etc/apt/sources.list.d/tp3-deb-src-$(basename "$f")" >/dev/null
  done
  if [ -f /etc/apt/sources.list ]; then
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list | $sudo tee /etc/apt/sources.list.d/tp3-deb-src.list >/dev/null
  fi
  $sudo apt-get update
fi

toolchain=$root/cmake/toolchains/mingw-w64-x86_64.cmake
cross=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_TOOLCHAIN_FILE="$toolchain"
       -DTP3_WINDOWS_PREFIX="$prefix" -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_PREFIX_PATH="$prefix")

# fetch PACKAGE: its sources unpacked (Debian's patches applied) into deps/src/PACKAGE; prints
# the version. The first listed version that downloads (a security update's sources may be
# missing from a mirror: the release's then).
fetch() {
  local pkg=$1 v
  mkdir -p "$deps/src" "$deps/stamps"
  for v in $(apt-cache showsrc "$pkg" | awk '/^Package:/ {p = $2} /^Version:/ && p == "'"$pkg"'" {print $2}'); do
    # Unpacked already (built or not): kept, so that a build resumes where it stopped.
    if [ -f "$deps/src/$pkg/.tp3-version" ] && [ "$(cat "$deps/src/$pkg/.tp3-version")" = "$v" ]; then
      echo "$v"
      return
    fi
    rm -rf "$deps/src/$pkg" "$deps/dl"
    mkdir -p "$deps/dl"
    if (cd "$deps/dl" && apt-get source --download-only "$pkg=$v" >/dev/null 2>&1); then
      dpkg-source -x --no-check "$deps/dl"/*.dsc "$deps/src/$pkg" >/dev/null
      echo "$v" > "$deps/src/$pkg/.tp3-version"
      rm -f "$deps/src/"*.orig.tar.* "$deps/src/"*.debian.tar.* "$deps/src/"*.diff.gz
      rm -rf "$deps/dl"
      echo "$v"
      return
    fi
  done
  echo "build-windows.sh: cannot get the sources of $pkg (apt-get source)" >&2
  exit 1
}

# built PACKAGE VERSION: whether this version is already installed in the prefix, built with
# this toolchain file (its flags: a change rebuilds every dependency).
toolchain_sum=$(sha256sum "$toolchain" | cut -c1-16)
built() { [ -f "$deps/stamps/$1" ] && [ "$(cat "$deps/stamps/$1")" = "$2 $toolchain_sum" ]; }
stamp() { echo "$2 $toolchain_sum" > "$deps/stamps/$1"; }

# cmake_dep PACKAGE VERSION [cmake options]: configure, build and install one CMake project.
cmake_dep() {
  local pkg=$1 v=$2; shift 2
  echo "== $pkg $v"
  rm -rf "$deps/obj/$pkg"  # a cache from other flags would keep them
  cmake -S "$deps/src/$pkg" -B "$deps/obj/$pkg" "${cross[@]}" "$@" >/dev/null
  cmake --build "$deps/obj/$pkg" -j "$jobs"
  cmake --install "$deps/obj/$pkg" >/dev/null
}

mkdir -p "$prefix/include" "$prefix/lib/pkgconfig" "$prefix/share/cmake"

v=$(fetch zlib)
if ! built zlib "$v"; then
  # The static library only (the shared one needs win32/zlib1.rc, not in Debian's sources):
  # the .exe carries it (the toolchain links -static).
  echo "== zlib $v"
  rm -rf "$deps/obj/zlib"
  cmake -S "$deps/src/zlib" -B "$deps/obj/zlib" "${cross[@]}" >/dev/null
  cmake --build "$deps/obj/zlib" -j "$jobs" --target zlibstatic
  cp "$deps/obj/zlib/libzlibstatic.a" "$prefix/lib/libz.a"
  cp "$deps/src/zlib/zlib.h" "$deps/obj/zlib/zconf.h" "$prefix/include/"
  stamp zlib "$v"
fi

v=$(fetch libspng)
if ! built libspng "$v"; then
  # SPNG_SHARED stays on: 0.7.3's CMakeLists names the shared target when it is off.
  cmake_dep libspng "$v" -DSPNG_SHARED=ON -DSPNG_STATIC=ON -DBUILD_EXAMPLES=OFF -DENABLE_OPT=OFF \
    -DZLIB_LIBRARY="$prefix/lib/libz.a" -DZLIB_INCLUDE_DIR="$prefix/include"
  # The name the project asks pkg-config for (Debian's libspng-dev: spng.pc), static.
  cat > "$prefix/lib/pkgconfig/spng.pc" <<PC
prefix=$prefix
Name: spng
Description: libspng $v, static, for x86_64-w64-mingw32
Version: ${v%%-*}
Cflags: -I\${prefix}/include -DSPNG_STATIC
Libs: -L\${prefix}/lib -lspng_static -lz
PC
  stamp libspng "$v"
fi

v=$(fetch glfw3)
if ! built glfw3 "$v"; then
  cmake_dep glfw3 "$v" -DBUILD_SHARED_LIBS=OFF -DGLFW_BUILD_EXAMPLES=OFF -DGLFW_BUILD_TESTS=OFF -DGLFW_BUILD_DOCS=OFF
  stamp glfw3 "$v"
fi

v=$(fetch googletest)
if ! built googletest "$v"; then
  cmake_dep googletest "$v" -DBUILD_GMOCK=OFF -DINSTALL_GTEST=ON
  stamp googletest "$v"
fi

v=$(fetch glslang)
if ! built glslang "$v"; then
  # Key v's run-time compiler (no SPIRV-Tools optimiser, as Debian's build); the binaries
  # too: glslang-default-resource-limits, which the engine links, is built with them.
  cmake_dep glslang "$v" -DBUILD_SHARED_LIBS=OFF -DENABLE_OPT=OFF -DENABLE_GLSLANG_BINARIES=ON \
    -DBUILD_TESTING=OFF -DENABLE_CTEST=OFF
  stamp glslang "$v"
fi

# Header-only: Debian's own files, with their CMake package configurations beside them.
for d in glm CLI nlohmann vulkan vk_video stb; do
  # -a: their times kept, so that a rerun rebuilds nothing that includes them
  [ -d "/usr/include/$d" ] && cp -a "/usr/include/$d" "$prefix/include/"
done
for d in glm CLI11 nlohmann_json; do cp -a "/usr/share/cmake/$d" "$prefix/share/cmake/"; done
cp -a /usr/lib/x86_64-linux-gnu/wine/x86_64-windows/libvulkan-1.a "$prefix/lib/libvulkan-1.a"

# ---- the project
export PKG_CONFIG_LIBDIR=$prefix/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=
cmake -S . -B "$dir/build" "${cross[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CROSSCOMPILING_EMULATOR="$root/tools/wine-run.sh"
cmake --build "$dir/build" -j "$jobs" "$@"
