# Tests of gnomon-render: unit tests of its parsing, defaults, output naming and report, and
# end-to-end runs of the built binary (gnomon_render_cli_test).
if(NOT TARGET gnomon-render)
  message(STATUS "tests/demo: gnomon-render is not built (GNOMON_BUILD_DEMO=OFF); skipping")
  return()
endif()
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
# Imported targets are directory-scoped: look these up again for this directory.
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

add_executable(gnomon_render_unit_test
  cli_options_test.cpp
  json_report_test.cpp
  light_spec_test.cpp
  output_files_test.cpp
  scene_defaults_test.cpp
)
target_link_libraries(gnomon_render_unit_test PRIVATE gnomon_render_lib GTest::gtest_main
                                                      gnomon_warnings)
gtest_discover_tests(gnomon_render_unit_test)

add_executable(gnomon_render_cli_test gnomon_render_cli_test.cpp run_process.cpp)
target_compile_definitions(gnomon_render_cli_test PRIVATE
  GNOMON_RENDER_EXE="$<TARGET_FILE:gnomon-render>"
  GNOMON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(gnomon_render_cli_test PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB
                                                     gnomon::shadows GTest::gtest_main
                                                     gnomon_warnings)
# The tests run the binary, so it must be built first.
add_dependencies(gnomon_render_cli_test gnomon-render)
gtest_discover_tests(gnomon_render_cli_test)
