cmake_minimum_required(VERSION 3.20)
project(gnomon VERSION 0.1.0 LANGUAGES CXX)

# Options are GNOMON_-prefixed so a parent project can set them; tests, tools and the demo
# build by default only when Gnomon is the top-level project.
set(_gnomon_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_gnomon_top ON)
endif()
option(GNOMON_BUILD_ENGINE "Build the host engine (gnomon::engine)" ${_gnomon_top})
option(GNOMON_BUILD_DEMO "Build gnomon-render and the demos" ${_gnomon_top})
option(GNOMON_BUILD_TOOLS "Build the asset generators" ${_gnomon_top})
option(GNOMON_BUILD_TESTS "Build the test suite" ${_gnomon_top})
option(GNOMON_WERROR "Treat compiler warnings as errors" ${_gnomon_top})
option(GNOMON_BUILD_BENCH "Build gnomon-bench (needs Embree 3, OSMesa, meshoptimizer)" ${_gnomon_top})
option(GNOMON_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; needs the tests)" OFF)

if(_gnomon_top AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(glm REQUIRED)
find_package(Threads REQUIRED)

# Warning flags are attached per target (never global) through this interface target.
add_library(gnomon_warnings INTERFACE)
target_compile_options(gnomon_warnings INTERFACE -Wall -Wextra $<$<BOOL:${GNOMON_WERROR}>:-Werror>)

if(GNOMON_BUILD_TESTS)
  enable_testing()
endif()

# Install rules for the module (headers, library, CMake package, pkg-config file).
option(GNOMON_INSTALL "Generate install rules for gnomon::shadows" ON)
if(GNOMON_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/GnomonInstall.cmake)
endif()

add_subdirectory(shadows)
if(GNOMON_BUILD_ENGINE)
  add_subdirectory(engine)
endif()
if(GNOMON_BUILD_DEMO)
  add_subdirectory(demo)
endif()
# examples/hybrid builds with the tree (it needs the engine's presenters); examples/consumer is
# built against the installed package by tests/packaging instead.
if(GNOMON_BUILD_DEMO AND GNOMON_BUILD_ENGINE)
  add_subdirectory(examples/hybrid)
endif()
if(GNOMON_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(GNOMON_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GNOMON_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GNOMON_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
