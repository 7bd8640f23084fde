# Cross build for the LEGO EV3 (TI AM1808, ARM926EJ-S: ARMv5TE, no FPU) with
# Debian's arm-linux-gnueabi compiler (crossbuild-essential-armel).
#   cmake --preset ev3 && cmake --build --preset ev3
# Programs are linked statically: ev3dev-stretch ships glibc 2.24, older than
# the cross toolchain's, and a static binary runs on every ev3dev release.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FORAGER_CROSS_TRIPLE arm-linux-gnueabi)
set(CMAKE_C_COMPILER ${FORAGER_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FORAGER_CROSS_TRIPLE}-g++)

# 64-bit file offsets: with 32-bit ones, readdir() fails with EOVERFLOW on a
# folder whose entries have 64-bit offsets (ext4 on the host: the tests' fake tree).
# Sections per function and --gc-sections: a fifth less code to load (RAM is 64 MB).
set(FORAGER_CROSS_FLAGS "-march=armv5te -mtune=arm926ej-s -mfloat-abi=soft -D_FILE_OFFSET_BITS=64 -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${FORAGER_CROSS_FLAGS}")
set(CMAKE_C_FLAGS_INIT "${FORAGER_CROSS_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -Wl,--gc-sections")

# Libraries and headers come from the cross sysroot only, never from the host.
# The two header-only dependencies (Boost, CLI11) are found by cmake/cross/,
# which exposes just their folders, not the rest of the host's /usr/include.
set(CMAKE_FIND_ROOT_PATH /usr/${FORAGER_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

