# Debian packages with CPack (docs/ev3.md, "Packages"):
#   cross build (cmake --preset ev3):  cd build/ev3 && cpack   -> forager-ev3_VERSION_armel.deb
#   host build (cmake --preset release): cd build/release && cpack -> forager_VERSION_amd64.deb
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "forager maintainers <forager@localhost>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# gzip: dpkg on ev3dev-stretch (1.18) reads gzip and xz, not zstd.
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_PACKAGE_HOMEPAGE_URL "")
if(CMAKE_CROSSCOMPILING)
  set(CPACK_PACKAGE_NAME forager-ev3)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE armel)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "forager's checked stuff-collecting controller for the LEGO EV3 (ev3dev)")
  # Statically linked: no dependencies, runs on every ev3dev release.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "")
  set(CPACK_STRIP_FILES ON)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/ev3.md DESTINATION share/doc/forager-ev3)
  install(FILES ${PROJECT_SOURCE_DIR}/src/ev3/forager-ev3.conf DESTINATION share/doc/forager-ev3 RENAME forager-ev3.conf.example)
else()
  set(CPACK_PACKAGE_NAME forager)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "forager: check, draw and simulate the stuff-collecting robot's statechart")
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  install(TARGETS forager RUNTIME DESTINATION bin)
  install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/forager)
endif()
include(CPack)
