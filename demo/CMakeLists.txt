# gnomon-render (headless CLI of CONTRACT.md). The executable sits directly in build/demo/, so
# its sources live in gnomon-render/ but the targets are defined here (a build/demo/gnomon-render
# directory would collide with the binary's path).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

# Everything but main(), so tests/demo can unit-test the parsing, defaults and report.
add_library(gnomon_render_lib STATIC
  common/cli_parse.cpp
  gnomon-render/cli_options.cpp
  gnomon-render/json_report.cpp
  gnomon-render/light_spec.cpp
  gnomon-render/number_parse.cpp
  gnomon-render/output_files.cpp
  gnomon-render/scene_defaults.cpp
)
# common/: the command-line plumbing gnomon-render and courtyard share.
target_include_directories(gnomon_render_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gnomon-render
                                                    ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(gnomon_render_lib
  PUBLIC gnomon::engine nlohmann_json::nlohmann_json
  PUBLIC CLI11::CLI11
  PRIVATE gnomon_warnings)

add_executable(gnomon-render gnomon-render/main.cpp)
# Lets the default scene be found from build/ as well as from the repository root.
target_compile_definitions(gnomon-render PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(gnomon-render PRIVATE gnomon_render_lib gnomon_warnings)

# courtyard, the walkthrough demo: needs the presenters (GLFW, OSMesa, Dear ImGui).
if(TARGET gnomon::present)
  include(${CMAKE_CURRENT_SOURCE_DIR}/courtyard/courtyard.cmake)
else()
  message(STATUS "courtyard demo: not built (gnomon::present is not available)")
endif()
