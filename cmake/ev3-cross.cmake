# The host build also builds the brick's programs, as a cross sub-build of
# this same source tree in <build>/ev3 (cmake/toolchain-armel.cmake), so that
# the tests in tests/ev3 run the real ARM forager-ev3 under qemu. No
# download: the sub-build uses the same Debian packages.
# Without the cross compiler or qemu-arm, configuring fails: a skipped ev3 test
# would let CI and `./setup.sh test` pass with the brick's program untested.
# -DFORAGER_REQUIRE_EV3=OFF builds without them on purpose; the ev3 tests then
# report SKIP with the reason.
option(FORAGER_REQUIRE_EV3 "fail configuring without arm-linux-gnueabi-g++ and qemu-arm (forager-ev3 and its tests)" ON)
find_program(FORAGER_ARMEL_CXX arm-linux-gnueabi-g++)
find_program(FORAGER_QEMU_ARM qemu-arm)
if(FORAGER_REQUIRE_EV3 AND NOT (FORAGER_ARMEL_CXX AND FORAGER_QEMU_ARM))
  message(FATAL_ERROR "forager-ev3 and its tests need arm-linux-gnueabi-g++ (Debian package "
    "crossbuild-essential-armel) and qemu-arm (qemu-user): found '${FORAGER_ARMEL_CXX}' and "
    "'${FORAGER_QEMU_ARM}'. ./setup.sh installs both; -DFORAGER_REQUIRE_EV3=OFF builds without the "
    "brick's program and skips its tests.")
endif()
# FORAGER_EV3_FROM: the folder of a cross sub-build made already (another
# build folder's ev3/): the tests run its forager-ev3 instead of building the
# same program again. The ARM program is built without this build's flags
# (no sanitizers), so it is the same program: .ci/run's sanitizer build uses
# the release build's.
set(FORAGER_EV3_FROM "" CACHE PATH "use the forager-ev3 cross-built in this folder instead of building it again")
set(FORAGER_EV3_DIR ${PROJECT_BINARY_DIR}/ev3)
if(FORAGER_EV3_FROM)
  if(NOT EXISTS ${FORAGER_EV3_FROM}/forager-ev3)
    message(FATAL_ERROR "FORAGER_EV3_FROM=${FORAGER_EV3_FROM}: no forager-ev3 there (build that folder's ev3 sub-build first)")
  endif()
  set(FORAGER_EV3_DIR ${FORAGER_EV3_FROM})
elseif(FORAGER_ARMEL_CXX)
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
endif()
if(NOT (FORAGER_ARMEL_CXX AND FORAGER_QEMU_ARM))
  message(STATUS "FORAGER_REQUIRE_EV3=OFF without arm-linux-gnueabi-g++ or qemu-arm: the ev3 tests of forager-ev3 (the brick's program) are skipped")
endif()
