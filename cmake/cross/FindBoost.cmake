# Cross builds only (cmake/toolchain-armel.cmake): Boost.MSM and the rest of
# what forager uses are header-only, so the host's headers serve the target.
# Putting /usr/include itself on the cross compiler's path would shadow the
# target's C library headers, so only /usr/include/boost is exposed, through a
# folder of its own in the build tree. No Boost library is ever linked.
find_path(Boost_HOST_INCLUDE_DIR boost/version.hpp PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(Boost_HOST_INCLUDE_DIR)
  file(STRINGS "${Boost_HOST_INCLUDE_DIR}/boost/version.hpp" _boost_version REGEX "^#define BOOST_VERSION [0-9]+")
  string(REGEX REPLACE ".* ([0-9]+)$" "\\1" _boost_version "${_boost_version}")
  math(EXPR _major "${_boost_version} / 100000")
  math(EXPR _minor "${_boost_version} / 100 % 1000")
  math(EXPR _patch "${_boost_version} % 100")
  set(Boost_VERSION_STRING "${_major}.${_minor}.${_patch}")
  set(Boost_VERSION "${Boost_VERSION_STRING}")
  set(Boost_INCLUDE_DIR "${CMAKE_BINARY_DIR}/host-headers/boost")
  file(MAKE_DIRECTORY "${Boost_INCLUDE_DIR}")
  file(CREATE_LINK "${Boost_HOST_INCLUDE_DIR}/boost" "${Boost_INCLUDE_DIR}/boost" SYMBOLIC)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Boost REQUIRED_VARS Boost_INCLUDE_DIR VERSION_VAR Boost_VERSION_STRING)
if(Boost_FOUND AND NOT TARGET Boost::headers)
  add_library(Boost::headers INTERFACE IMPORTED)
  set_target_properties(Boost::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${Boost_INCLUDE_DIR}")
  add_library(Boost::boost ALIAS Boost::headers)
endif()
