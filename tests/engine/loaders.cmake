# Scene, loaders, world triangles and frame loop tests: included by tests/engine (the lead's
# CMakeLists); expects GoogleTest found. Test assets are written at test time
# (gltf_test_writer.h) or read from tests/data.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
find_package(nlohmann_json REQUIRED)

set(_gnomon_test_data "${CMAKE_CURRENT_LIST_DIR}/../data")
foreach(_unit scene gltf_loader gltf_material obj_loader world_triangles frame_loop)
  add_executable(${_unit}_test ${CMAKE_CURRENT_LIST_DIR}/${_unit}_test.cpp)
  target_link_libraries(${_unit}_test PRIVATE gnomon::engine GTest::gtest_main
                                              nlohmann_json::nlohmann_json gnomon_warnings)
  target_compile_definitions(${_unit}_test PRIVATE GNOMON_TEST_DATA_DIR="${_gnomon_test_data}")
  gtest_discover_tests(${_unit}_test)
endforeach()
