# Hybrid mode (gnomon/hybrid.h): masks from a depth buffer against full frames and against the
# reference (no GPU), and OpenGL's depth buffer through examples/hybrid, run in-process with
# stated agreement bounds and as the program itself. Built with the presenters, label hybrid.
foreach(t hybrid_masks gl_camera hybrid_alloc hybrid_example)
  add_executable(${t}_test ${t}_test.cpp)
  target_link_libraries(${t}_test PRIVATE gnomon_shadows_test_support gnomon_hybrid_example_lib
                                          GTest::gtest_main gnomon_warnings)
  gtest_discover_tests(${t}_test PROPERTIES TIMEOUT 600 LABELS hybrid)
endforeach()

# The program, headless at a small size: exits 0 and writes both pictures.
add_test(NAME hybrid_example_program
  COMMAND gnomon-hybrid-example --width 160 --height 100
          --out ${CMAKE_CURRENT_BINARY_DIR}/hybrid.png
          --out-gnomon ${CMAKE_CURRENT_BINARY_DIR}/gnomon.png)
set_tests_properties(hybrid_example_program PROPERTIES LABELS hybrid TIMEOUT 120
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_compile_definitions(hybrid_example_test PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
