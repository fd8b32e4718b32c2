# Bad input and extreme-but-valid input (issue 9): every bad input gets one clear error and
# breaks nothing else; extreme input renders like the brute-force reference; grid memory stays
# within the bound of docs/robustness.md. Module-level tests need only the module and the
# reference; loader and CLI tests need the engine and gnomon-render.
if(NOT TARGET gnomon_shadows_test_support)
  message(STATUS "tests/robust: needs tests/shadows' support library; skipping")
  return()
endif()

# Module against the reference: degenerate and non-finite triangles, extreme views, lights and
# geometry, the grid memory bound and the reference budget, receivers inside closed meshes.
set(_gnomon_robust_module_tests degenerate_triangles extreme_views extreme_lights extreme_geometry
                                grid_memory grid_budget closed_mesh_receivers)
foreach(t IN LISTS _gnomon_robust_module_tests)
  add_executable(robust_${t}_test ${t}_test.cpp reference_compare.cpp)
  target_include_directories(robust_${t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(robust_${t}_test PRIVATE gnomon_shadows_test_support GTest::gtest_main
                                                 gnomon_warnings)
  # The reference is brute force; a sanitizer build runs it several times slower.
  gtest_discover_tests(robust_${t}_test PROPERTIES TIMEOUT 900 LABELS robust)
endforeach()

if(NOT TARGET gnomon::engine)
  return()
endif()
find_package(nlohmann_json REQUIRED)

# Broken and truncated scene files through the loaders (tests/engine covers the basic cases;
# these are the ones it does not).
add_executable(robust_loader_bad_input_test loader_bad_input_test.cpp)
target_include_directories(robust_loader_bad_input_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(robust_loader_bad_input_test PRIVATE gnomon::engine GTest::gtest_main
                                                     nlohmann_json::nlohmann_json gnomon_warnings)
gtest_discover_tests(robust_loader_bad_input_test PROPERTIES TIMEOUT 600 LABELS robust)

if(NOT TARGET gnomon-render)
  return()
endif()
# gnomon-render end to end: bad values, unwritable outputs, degenerate scenes, the up fallback
# and peak_grid_bytes.
add_executable(robust_cli_test cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/demo/run_process.cpp)
target_include_directories(robust_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/demo
                                                   ${PROJECT_SOURCE_DIR}/tests/engine)
target_compile_definitions(robust_cli_test PRIVATE
  GNOMON_RENDER_EXE="$<TARGET_FILE:gnomon-render>")
target_link_libraries(robust_cli_test PRIVATE nlohmann_json::nlohmann_json glm::glm GTest::gtest_main
                                              gnomon_warnings)
add_dependencies(robust_cli_test gnomon-render)
gtest_discover_tests(robust_cli_test PROPERTIES TIMEOUT 600 LABELS robust)
