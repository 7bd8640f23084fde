# The host build also builds the brick's programs, as a cross sub-build of
# this same source tree in <build>/ev3 (cmake/toolchain-armel.cmake), so that
# the tests in tests/ev3 run the real ARM forager-ev3 under qemu-arm. No
# download: the sub-build uses the same Debian packages. Without the cross
# compiler it is left out and those tests say why they are skipped.
find_program(FORAGER_ARMEL_CXX arm-linux-gnueabi-g++)
find_program(FORAGER_QEMU_ARM qemu-arm)
set(FORAGER_EV3_DIR ${PROJECT_BINARY_DIR}/ev3)
if(FORAGER_ARMEL_CXX)
  include(ExternalProject)
  ExternalProject_Add(forager_ev3_cross
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${FORAGER_EV3_DIR}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchain-armel.cmake
      -DCMAKE_BUILD_TYPE=Release
    # Two jobs at most, as everywhere on a two-core machine.
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --parallel 2
    INSTALL_COMMAND ""
    # The sub-build has its own dependency tracking: always ask it.
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${FORAGER_EV3_DIR}/forager-ev3 ${FORAGER_EV3_DIR}/forager-ev3-bench)
else()
  message(STATUS "arm-linux-gnueabi-g++ not found: forager-ev3 (the brick's program) is not built, its tests are skipped")
endif()
