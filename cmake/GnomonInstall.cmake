# Install rules for the module gnomon::shadows: the CMake package (find_package(gnomon)), its
# version file and the pkg-config file. Included from the top-level CMakeLists.txt before
# shadows/ is added; shadows/CMakeLists.txt adds the library and headers to the export set
# `gnomonTargets` (export sets are resolved at generate time, so the order is free).
#
# Installed layout, relative to the prefix (GNUInstallDirs; lib may be lib64 or
# lib/<multiarch> for a /usr prefix):
#   include/gnomon/*.h                   public headers
#   lib/libgnomon_shadows.a              the module (.so with BUILD_SHARED_LIBS)
#   lib/cmake/gnomon/gnomonConfig*.cmake find_package(gnomon) -> gnomon::shadows
#   lib/pkgconfig/gnomon_shadows.pc      pkg-config --cflags --libs gnomon_shadows
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GNOMON_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/gnomon"
    CACHE STRING "Where the CMake package files go, relative to the install prefix")
set(GNOMON_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig"
    CACHE STRING "Where gnomon_shadows.pc goes, relative to the install prefix")

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/gnomonConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gnomonConfig.cmake
  INSTALL_DESTINATION ${GNOMON_INSTALL_CMAKEDIR})
# find_package(gnomon 0.1) accepts any installed 0.x not older than 0.1, never 1.x.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/gnomonConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gnomonConfig.cmake
              ${PROJECT_BINARY_DIR}/gnomonConfigVersion.cmake
        DESTINATION ${GNOMON_INSTALL_CMAKEDIR})
install(EXPORT gnomonTargets
        NAMESPACE gnomon::
        FILE gnomonTargets.cmake
        DESTINATION ${GNOMON_INSTALL_CMAKEDIR})

# The .pc file finds the prefix from its own location, so a moved or `--prefix`-installed
# tree stays usable; an absolute libdir or includedir is written as is.
function(_gnomon_pc_dir out dir)
  if(IS_ABSOLUTE "${dir}")
    set(${out} "${dir}" PARENT_SCOPE)
  else()
    set(${out} "\${prefix}/${dir}" PARENT_SCOPE)
  endif()
endfunction()
if(IS_ABSOLUTE "${GNOMON_INSTALL_PKGCONFIGDIR}")
  set(GNOMON_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  string(REGEX REPLACE "/+$" "" _gnomon_pc_up "${GNOMON_INSTALL_PKGCONFIGDIR}")
  string(REGEX REPLACE "[^/]+" ".." _gnomon_pc_up "${_gnomon_pc_up}")
  set(GNOMON_PC_PREFIX "\${pcfiledir}/${_gnomon_pc_up}")
endif()
_gnomon_pc_dir(GNOMON_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
_gnomon_pc_dir(GNOMON_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/gnomon_shadows.pc.in
               ${PROJECT_BINARY_DIR}/gnomon_shadows.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/gnomon_shadows.pc DESTINATION ${GNOMON_INSTALL_PKGCONFIGDIR})
