# Cross-compiling for 64-bit Windows with Debian's mingw-w64 (g++-mingw-w64-x86-64-posix: the
# posix thread model, which std::thread, std::mutex and std::future need). tools/build-windows.sh
# passes TP3_WINDOWS_PREFIX, where it installed the dependencies built from Debian's sources.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc-posix)
set(CMAKE_CXX_COMPILER x86_64-w64-mingw32-g++-posix)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)

# Try-compiles and find_* calls see the prefix and the toolchain's own tree; programs (the
# host's glslangValidator, python3, xvfb-run) come from the host.
set(CMAKE_TRY_COMPILE_PLATFORM_VARIABLES TP3_WINDOWS_PREFIX)
set(CMAKE_FIND_ROOT_PATH ${TP3_WINDOWS_PREFIX} /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# One self-contained .exe: the C++ runtime, winpthreads and the dependencies linked in, only
# Windows' own DLLs (and vulkan-1.dll, the loader) left to find.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")

# No interprocedural register allocation: with it, GCC 12 lets a caller keep a value in a
# register the ABI says a call clobbers, because its own copy of the callee (an inline template,
# a COMDAT) leaves it alone; the PE linker may keep another translation unit's copy, which does
# not. Seen here: noteFrameVariants called std::set::find with rdx, the key, taken as kept across
# std::map::find, whose linked copy uses rdx (a null key, SpecializedVsUber.HybridSurvivesAFailedBuild).
set(CMAKE_C_FLAGS_INIT "-fno-ipa-ra")
set(CMAKE_CXX_FLAGS_INIT "-fno-ipa-ra")
