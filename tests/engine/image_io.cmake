# image_io_test: included by tests/engine (the lead's CMakeLists); expects GoogleTest found.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
find_package(PkgConfig REQUIRED)
# pkg-config imported targets are directory-scoped: look stb up again for this directory.
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

add_executable(image_io_test ${CMAKE_CURRENT_LIST_DIR}/image_io_test.cpp)
# stb_image (the independent PNG reader) comes compiled in Debian's libstb.
target_link_libraries(image_io_test PRIVATE gnomon::engine GTest::gtest_main PkgConfig::STB
                                            gnomon_warnings)
gtest_discover_tests(image_io_test)
