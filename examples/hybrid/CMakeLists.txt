# gnomon-hybrid-example: hybrid mode (gnomon/hybrid.h) in an OpenGL renderer, headless through
# OSMesa. Built with the engine and its presenters (gnomon::present), whose OSMesa context and
# GL function table it reuses.
if(NOT TARGET gnomon::present)
  message(STATUS "gnomon-hybrid-example: not built (gnomon::present is not available)")
  return()
endif()

# Everything but main(), so tests/hybrid can run the example in-process.
add_library(gnomon_hybrid_example_lib STATIC
  gl_extra.cpp
  gl_raster.cpp
  depth_precision.cpp
  mask_agreement.cpp
  hybrid_example.cpp
)
target_include_directories(gnomon_hybrid_example_lib
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/present ${GNOMON_GLCOREARB_DIR})
target_link_libraries(gnomon_hybrid_example_lib
  PUBLIC gnomon::engine
  PRIVATE gnomon::present gnomon_warnings)

add_executable(gnomon-hybrid-example main.cpp)
target_compile_definitions(gnomon-hybrid-example PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(gnomon-hybrid-example PRIVATE gnomon_hybrid_example_lib gnomon_warnings)
