# Tests of the presenters (headless, through OSMesa: no display needed) and of the courtyard
# walkthrough demo: its parts (path, cameras, lights, props, debug views, options) and the
# built binary end to end. Every test carries the label "present".
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
find_package(nlohmann_json REQUIRED)

add_executable(osmesa_presenter_test osmesa_presenter_test.cpp)
target_link_libraries(osmesa_presenter_test PRIVATE gnomon::present GTest::gtest_main
                                                    gnomon_warnings)
gtest_discover_tests(osmesa_presenter_test PROPERTIES LABELS present)

# shader_source.cpp again, told to look in a directory that does not exist.
add_executable(shader_source_test shader_source_test.cpp
                                  ${PROJECT_SOURCE_DIR}/engine/src/present/shader_source.cpp)
target_include_directories(shader_source_test PRIVATE
  ${PROJECT_SOURCE_DIR}/engine/src/present
  $<TARGET_PROPERTY:gnomon_present,BINARY_DIR>/generated)
target_compile_definitions(shader_source_test PRIVATE
  GNOMON_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/no-such-directory"
  GNOMON_REPO_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(shader_source_test PRIVATE GTest::gtest_main gnomon_warnings)
add_dependencies(shader_source_test gnomon_present)
gtest_discover_tests(shader_source_test PROPERTIES LABELS present)

if(NOT TARGET courtyard)
  message(STATUS "tests/present: the courtyard demo is not built; skipping its tests")
  return()
endif()

add_executable(courtyard_unit_test
  camera_path_test.cpp
  courtyard_cli_test.cpp
  debug_view_test.cpp
  fly_camera_test.cpp
  light_rig_test.cpp
  prop_animation_test.cpp
  trace_session_test.cpp
  walkthrough_lights_test.cpp
)
target_compile_definitions(courtyard_unit_test PRIVATE
  GNOMON_COURTYARD_ASSET="${PROJECT_SOURCE_DIR}/assets/courtyard.glb")
target_link_libraries(courtyard_unit_test PRIVATE courtyard_lib GTest::gtest_main gnomon_warnings)
gtest_discover_tests(courtyard_unit_test PROPERTIES LABELS present)

# Runs the binary (tests/demo's process helper).
add_executable(courtyard_demo_test courtyard_demo_test.cpp
                                   ${CMAKE_CURRENT_SOURCE_DIR}/../demo/run_process.cpp)
target_include_directories(courtyard_demo_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../demo)
target_compile_definitions(courtyard_demo_test PRIVATE
  GNOMON_COURTYARD_EXE="$<TARGET_FILE:courtyard>")
target_link_libraries(courtyard_demo_test PRIVATE courtyard_lib nlohmann_json::nlohmann_json
                                                  PkgConfig::STB GTest::gtest_main
                                                  gnomon_warnings)
add_dependencies(courtyard_demo_test courtyard)
gtest_discover_tests(courtyard_demo_test PROPERTIES LABELS present)

# A glTF with node animations and a skinned mesh, written at test time, through the trace
# session and the binary (tests/engine's glTF writer, tests/demo's process helper).
add_executable(courtyard_animation_test animated_scene_test.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/../demo/run_process.cpp)
target_include_directories(courtyard_animation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../demo
                                                            ${CMAKE_CURRENT_SOURCE_DIR}/../engine)
target_compile_definitions(courtyard_animation_test PRIVATE
  GNOMON_COURTYARD_EXE="$<TARGET_FILE:courtyard>"
  GNOMON_RENDER_EXE="$<TARGET_FILE:gnomon-render>")
target_link_libraries(courtyard_animation_test PRIVATE courtyard_lib nlohmann_json::nlohmann_json
                                                       GTest::gtest_main gnomon_warnings)
add_dependencies(courtyard_animation_test courtyard gnomon-render)
gtest_discover_tests(courtyard_animation_test PROPERTIES LABELS present)

# Loading a scene while the walkthrough runs: failed loads change nothing rendered, a good one
# renders the new scene (against the brute-force reference). glTF files written at test time.
add_executable(courtyard_scene_switch_test scene_switch_test.cpp)
target_include_directories(courtyard_scene_switch_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../engine)
target_compile_definitions(courtyard_scene_switch_test PRIVATE
  GNOMON_COURTYARD_ASSET="${PROJECT_SOURCE_DIR}/assets/courtyard.glb"
  GNOMON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../demo/data")
target_link_libraries(courtyard_scene_switch_test PRIVATE courtyard_lib gnomon_reference
                                                          nlohmann_json::nlohmann_json
                                                          GTest::gtest_main gnomon_warnings)
gtest_discover_tests(courtyard_scene_switch_test PROPERTIES LABELS present)
