# Correctness tests of gnomon::shadows against the brute-force reference (tests/reference).
# Tests may reach module internals (grids) through shadows/src.

add_library(gnomon_shadows_test_support STATIC test_scenes.cpp frame_compare.cpp
                                               hybrid_frames.cpp)
target_include_directories(gnomon_shadows_test_support
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shadows/src
         ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(gnomon_shadows_test_support
  PUBLIC gnomon::shadows gnomon_reference GTest::gtest PRIVATE gnomon_warnings)
if(TARGET gnomon::engine)
  # Scenes from files (courtyard, Stanford bunny) and the job system need the host engine.
  target_sources(gnomon_shadows_test_support PRIVATE asset_scenes.cpp)
  target_link_libraries(gnomon_shadows_test_support PUBLIC gnomon::engine)
  target_compile_definitions(gnomon_shadows_test_support
    PUBLIC GNOMON_TESTS_HAVE_ENGINE=1 PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

set(_gnomon_shadow_tests eye_visibility hard_shadow bin_sort distance_order eye_grid light_grid
                         face_rows
                         light_grid_locate directional_grid exactness mesh_input kernel_paths
                         mesh_closure async_scheduler tone_map adaptive_resolution
                         blocker_bounds)
if(TARGET gnomon::engine)
  list(APPEND _gnomon_shadow_tests determinism steady_state_alloc)
endif()
# Soft shadows of area lights (issue 5): the grid, its traversal, convergence to the reference.
list(APPEND _gnomon_shadow_tests soft_grid soft_shadow)
# Debug outputs (FrameOutput::shadowQueryKinds, lightCellRefs) against the reference.
list(APPEND _gnomon_shadow_tests shadow_query_kinds)
target_sources(gnomon_shadows_test_support PRIVATE soft_reference.cpp)
foreach(t IN LISTS _gnomon_shadow_tests)
  add_executable(${t}_test ${t}_test.cpp)
  target_link_libraries(${t}_test PRIVATE gnomon_shadows_test_support GTest::gtest_main
                                          gnomon_warnings)
  # The reference is brute force: a test may take tens of seconds in Debug.
  gtest_discover_tests(${t}_test PROPERTIES TIMEOUT 600 LABELS shadows)
endforeach()
