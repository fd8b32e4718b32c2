# Screenshot tests: each case traces a frame, composes it through the headless OSMesa
# presenter (the window's GL code, Dear ImGui included) and compares the read-back with a
# golden PNG in tests/golden/, after checks of its own against hand geometry and the
# brute-force reference (tests/reference), so a wrong golden cannot hide a bug. Every test
# carries the label "screenshot"; failures leave NAME_actual.png and NAME_diff.png in
# screenshot-out/ here. Goldens are refreshed only by scripts/update-goldens.sh (README.md).
if(NOT TARGET courtyard_lib OR NOT TARGET gnomon_shadows_test_support)
  message(STATUS "tests/screenshot: the courtyard demo is not built; skipping the screenshot tests")
  return()
endif()
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

add_executable(screenshot_test
  golden_image.cpp
  headless_frame.cpp
  reference_samples.cpp
  yard_case.cpp
  yard_scene.cpp
  alpha_mask_test.cpp
  debug_view_test.cpp
  geometry_test.cpp
  light_type_test.cpp
  overlay_test.cpp
  shadow_mode_test.cpp
  soft_shadow_test.cpp
  walkthrough_test.cpp
)
target_compile_definitions(screenshot_test PRIVATE
  GNOMON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  GNOMON_SCREENSHOT_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshot-out"
  GNOMON_COURTYARD_ASSET="${PROJECT_SOURCE_DIR}/assets/courtyard.glb")
target_link_libraries(screenshot_test PRIVATE courtyard_lib gnomon_shadows_test_support
                                              PkgConfig::STB GTest::gtest_main gnomon_warnings)
gtest_discover_tests(screenshot_test PROPERTIES LABELS screenshot)
