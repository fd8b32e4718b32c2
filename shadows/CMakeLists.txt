# gnomon::shadows — the module. GLM and the standard library only; never the engine.
add_library(gnomon_shadows
  src/frame/light_grids.cpp
  src/frame/shadow_system.cpp
  src/grid/bin_sort.cpp
  src/grid/distance_order.cpp
  src/grid/eye_grid.cpp
  src/grid/light_grid.cpp
  src/grid/directional_grid.cpp
  src/grid/receiver_bounds.cpp
  src/frame/light_plan.cpp
  src/frame/mesh_gather.cpp
  src/frame/hybrid_frame.cpp
  src/frame/hybrid_surface.cpp
  src/frame/gl_camera.cpp
  src/trace/tile_scratch.cpp
  src/trace/eye_tile.cpp
  src/trace/shadow_tile.cpp
  src/grid/soft_grid.cpp
  src/trace/soft_traversal.cpp
  src/trace/soft_tile.cpp
  src/frame/soft_frame.cpp
  src/shade/soft_denoise.cpp
  src/shade/shade_tile.cpp
  src/simd/kernel_isa.cpp
  src/mesh_closure.cpp
)
add_library(gnomon::shadows ALIAS gnomon_shadows)
target_include_directories(gnomon_shadows
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# BUILD_INTERFACE: the warning flags belong to this build, not to the installed package.
target_link_libraries(gnomon_shadows PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:gnomon_warnings>)
target_compile_features(gnomon_shadows PUBLIC cxx_std_20)
# No fused multiply-add contraction: the crack-free edge test relies on a shared edge being
# evaluated with exactly negated results in its two triangles (geometry/triangle_setup.h).
target_compile_options(gnomon_shadows PRIVATE -ffp-contract=off)
set_target_properties(gnomon_shadows PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The kernels: one source per kernel, compiled once per ISA into a namespace of that name
# (simd/kernel_isa.h); the objects go into gnomon_shadows itself, and the ISA is chosen at
# run time from CPUID. x86-64 only for the SIMD copies; elsewhere the scalar one is used.
function(gnomon_add_kernels isa lanes)
  add_library(gnomon_kernels_${isa} OBJECT src/trace/tile_kernels_isa.cpp
                                            src/grid/grid_kernels_isa.cpp)
  target_include_directories(gnomon_kernels_${isa} PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(gnomon_kernels_${isa} PRIVATE glm::glm gnomon_warnings)
  target_compile_definitions(gnomon_kernels_${isa} PRIVATE GNOMON_ISA=${isa} GNOMON_ISA_LANES=${lanes})
  # -Wno-psabi: simd/simd_width.h's double lanes are twice the ISA's vector width, and GCC
  # notes that passing such vectors by value changes the ABI; they never cross a call
  # boundary (every helper is inlined into the kernels of its translation unit).
  target_compile_options(gnomon_kernels_${isa} PRIVATE -ffp-contract=off -Wno-psabi ${ARGN})
  set_target_properties(gnomon_kernels_${isa} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(gnomon_shadows PRIVATE $<TARGET_OBJECTS:gnomon_kernels_${isa}>)
endfunction()
gnomon_add_kernels(scalar 1)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  gnomon_add_kernels(sse2 4)
  gnomon_add_kernels(avx2 8 -mavx2 -mfma)
  gnomon_add_kernels(avx512 16 -mavx512f -mavx2 -mfma)
endif()
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_compile_definitions(gnomon_shadows PRIVATE GNOMON_SCALAR_KERNELS_ONLY=1)
endif()

# --- Installation (package files: cmake/GnomonInstall.cmake) ---------------------------------
if(GNOMON_INSTALL)
  set_target_properties(gnomon_shadows PROPERTIES
    EXPORT_NAME shadows
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS gnomon_shadows EXPORT gnomonTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/gnomon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
endif()
