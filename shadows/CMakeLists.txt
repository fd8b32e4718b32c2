# gnomon::shadows — the module. GLM and the standard library only; never the engine.
add_library(gnomon_shadows
  src/frame/shadow_system.cpp
  src/grid/bin_sort.cpp
  src/grid/eye_grid.cpp
  src/grid/light_grid.cpp
  src/trace/tile_scratch.cpp
  src/trace/eye_tile.cpp
  src/trace/shadow_tile.cpp
  src/shade/shade_tile.cpp
  src/shade/tone_map.cpp
  src/mesh_closure.cpp
)
add_library(gnomon::shadows ALIAS gnomon_shadows)
target_include_directories(gnomon_shadows
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gnomon_shadows PUBLIC glm::glm PRIVATE gnomon_warnings)
target_compile_features(gnomon_shadows PUBLIC cxx_std_20)
# No fused multiply-add contraction: the crack-free edge test relies on a shared edge being
# evaluated with exactly negated results in its two triangles (geometry/triangle_setup.h).
target_compile_options(gnomon_shadows PRIVATE -ffp-contract=off)
set_target_properties(gnomon_shadows PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Installation (package files: cmake/GnomonInstall.cmake) ---------------------------------
if(GNOMON_INSTALL)
  set_target_properties(gnomon_shadows PROPERTIES
    EXPORT_NAME shadows
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  # A static library lists its private dependencies in its link interface as $<LINK_ONLY:...>;
  # gnomon_warnings only carries this build's warning flags, so keep it out of the export.
  get_target_property(_gnomon_link_interface gnomon_shadows INTERFACE_LINK_LIBRARIES)
  list(TRANSFORM _gnomon_link_interface REPLACE "^\\$<LINK_ONLY:gnomon_warnings>$"
       "$<LINK_ONLY:$<BUILD_INTERFACE:gnomon_warnings>>")
  set_property(TARGET gnomon_shadows PROPERTY INTERFACE_LINK_LIBRARIES ${_gnomon_link_interface})
  install(TARGETS gnomon_shadows EXPORT gnomonTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/gnomon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
endif()
