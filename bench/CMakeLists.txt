# gnomon-simd-bench (our SIMD width abstraction against Highway) needs neither Embree nor OSMesa.
include(${CMAKE_CURRENT_SOURCE_DIR}/simd_bench.cmake)

# gnomon-bench: Gnomon beside Embree 3 and Mesa llvmpipe (README "Performance"). A program,
# not a test: the only ctest entry below is a smoke run that checks the report is written.
# Embree, OSMesa and meshoptimizer are optional for the library and required here: when one
# is missing the bench is skipped with a message, the rest of the tree still builds.
find_package(embree 3 QUIET)
find_package(meshoptimizer QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()

set(_gnomon_bench_missing "")
if(NOT TARGET embree)
  list(APPEND _gnomon_bench_missing "Embree 3 (libembree-dev)")
endif()
if(NOT TARGET PkgConfig::OSMESA)
  list(APPEND _gnomon_bench_missing "OSMesa (libosmesa6-dev)")
endif()
if(NOT TARGET meshoptimizer::meshoptimizer)
  list(APPEND _gnomon_bench_missing "meshoptimizer (libmeshoptimizer-dev)")
endif()
if(NOT TARGET gnomon_render_lib)
  list(APPEND _gnomon_bench_missing "gnomon-render's library (GNOMON_BUILD_DEMO)")
endif()
if(_gnomon_bench_missing)
  list(JOIN _gnomon_bench_missing ", " _gnomon_bench_missing_text)
  message(STATUS "gnomon-bench skipped: missing ${_gnomon_bench_missing_text}")
  return()
endif()

# The Embree reference with Gnomon's semantics (shared with tests/embree): how far Gnomon's mask
# and the shadow map's are from the exact answer.
include(${PROJECT_SOURCE_DIR}/tests/embree/embree_reference.cmake)

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(gnomon-bench
  main.cpp
  bench_options.cpp
  phase_times.cpp
  bench_run.cpp
  scenes.cpp
  decimate.cpp
  frame_images.cpp
  gnomon_side.cpp
  embree_side.cpp
  embree_geometry.cpp
  llvmpipe_side.cpp
  llvmpipe_renderer.cpp
  pipe_io.cpp
  agreement.cpp
  targets.cpp
  machine_info.cpp
  cpu_meter.cpp
  report_markdown.cpp
  report_json.cpp
  svg_charts.cpp
  soft_bench.cpp
  sweep_run.cpp
  sweep_report.cpp
)
# The shared reference scenes live beside the repository (../shared/scenes), the courtyard in it.
target_compile_definitions(gnomon-bench PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(gnomon-bench PRIVATE
  gnomon_render_lib gnomon::engine embree gnomon_embree_reference PkgConfig::OSMESA meshoptimizer::meshoptimizer
  CLI11::CLI11 nlohmann_json::nlohmann_json gnomon_warnings)

if(GNOMON_BUILD_TESTS)
  # Smoke run only (no timing is asserted): a tiny quick run must exit 0 and write the JSON
  # report with its top-level keys.
  add_test(NAME gnomon_bench_smoke
    COMMAND ${CMAKE_COMMAND}
      -DBENCH=$<TARGET_FILE:gnomon-bench>
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/smoke-results
      -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
  set_tests_properties(gnomon_bench_smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()
