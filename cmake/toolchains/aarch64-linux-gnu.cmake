# Cross-compiling eldyn for 64-bit ARM Linux with Debian's cross toolchain
# (crossbuild-essential-arm64) against the :arm64 development packages, the built programs run
# under qemu-user (qemu-aarch64): gtest_discover_tests and ctest start them through the
# emulator. scripts/cross-test aarch64 installs all of it and runs the suite.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

# the cross compilers and binutils (CMAKE_NM reads the kernel objects, tests/CMakeLists.txt)
set(ELDYN_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${ELDYN_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${ELDYN_CROSS_TRIPLE}-g++)
find_program(CMAKE_NM ${ELDYN_CROSS_TRIPLE}-nm)
find_program(CMAKE_AR ${ELDYN_CROSS_TRIPLE}-ar)
find_program(CMAKE_RANLIB ${ELDYN_CROSS_TRIPLE}-ranlib)
find_program(CMAKE_STRIP ${ELDYN_CROSS_TRIPLE}-strip)

# libraries and CMake packages of the target: Debian's multiarch directories
# (/usr/lib/aarch64-linux-gnu, /usr/include/aarch64-linux-gnu) under the one root /, the
# arch-independent ones (Eigen, CLI11, nlohmann-json: /usr/share, /usr/include) as they are
set(CMAKE_LIBRARY_ARCHITECTURE ${ELDYN_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH /usr/${ELDYN_CROSS_TRIPLE})
# ELDYN_CROSS_SYSROOT: the target packages that cannot be installed beside the host's (their
# :arm64 and :amd64 versions hold the same files: yaml-cpp's, Ceres', glog's and gflags'),
# unpacked into a folder by scripts/cross-test; searched first, linked and run from there
set(ELDYN_CROSS_SYSROOT "$ENV{ELDYN_CROSS_SYSROOT}" CACHE PATH "unpacked target packages")
set(ELDYN_CROSS_SYSROOT_LIB "")
if(ELDYN_CROSS_SYSROOT)
  list(PREPEND CMAKE_FIND_ROOT_PATH ${ELDYN_CROSS_SYSROOT})
  set(ELDYN_CROSS_SYSROOT_LIB ${ELDYN_CROSS_SYSROOT}/usr/lib/${ELDYN_CROSS_TRIPLE})
  string(APPEND CMAKE_EXE_LINKER_FLAGS_INIT " -Wl,-rpath-link,${ELDYN_CROSS_SYSROOT_LIB}")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS_INIT " -Wl,-rpath-link,${ELDYN_CROSS_SYSROOT_LIB}")
endif()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# pkg-config (GiNaC, when the symbolic engine is on) through the target's .pc files
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${ELDYN_CROSS_TRIPLE}/pkgconfig:/usr/share/pkgconfig)

# the programs built here run under qemu-user, with the target's loader and libraries
find_program(ELDYN_QEMU_AARCH64 qemu-aarch64 REQUIRED)
if(ELDYN_CROSS_SYSROOT_LIB)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${ELDYN_QEMU_AARCH64} -L /usr/${ELDYN_CROSS_TRIPLE}
      -E LD_LIBRARY_PATH=${ELDYN_CROSS_SYSROOT_LIB})
else()
  set(CMAKE_CROSSCOMPILING_EMULATOR ${ELDYN_QEMU_AARCH64} -L /usr/${ELDYN_CROSS_TRIPLE})
endif()
