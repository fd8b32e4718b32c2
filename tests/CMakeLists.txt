# The test suite: GoogleTest under ctest, mirroring the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(reference)
add_subdirectory(shadows)
if(TARGET gnomon::engine)
  add_subdirectory(engine)
endif()
# Masks and eye visibility against Embree 3 (libembree-dev), the independent reference.
find_package(embree 3 QUIET)
if(TARGET embree AND TARGET gnomon::engine)
  add_subdirectory(embree)
else()
  message(STATUS "tests/embree skipped: needs Embree 3 (libembree-dev) and gnomon::engine")
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demo/CMakeLists.txt AND TARGET gnomon::engine)
  add_subdirectory(demo)
endif()
# Installs the module and builds examples/consumer against the installed tree.
if(GNOMON_INSTALL)
  add_subdirectory(packaging)
endif()
# Presenters (OSMesa, headless) and the courtyard demo; only when they are built.
if(TARGET gnomon_present)
  add_subdirectory(present)
  add_subdirectory(screenshot)
  # Hybrid mode against OpenGL (the example) and against full frames (label hybrid).
  if(TARGET gnomon_hybrid_example_lib)
    add_subdirectory(hybrid)
  endif()
endif()
# Bad and extreme input, grid memory bounds (issue 9).
add_subdirectory(robust)
