# courtyard: the walkthrough demo, in a window (GLFW) or headless (OSMesa). Included from
# demo/CMakeLists.txt so the executable lands in build/demo/ (CONTRACT.md); a build/demo/courtyard
# directory would collide with it.

# Everything but main(), so tests/present can test the path, cameras, views and options.
add_library(courtyard_lib STATIC
  courtyard/camera_path.cpp
  courtyard/courtyard_cli.cpp
  courtyard/debug_view.cpp
  courtyard/demo_panel.cpp
  courtyard/fly_camera.cpp
  courtyard/frame_record.cpp
  courtyard/light_rig.cpp
  courtyard/prop_animation.cpp
  courtyard/run_modes.cpp
  courtyard/run_report.cpp
  courtyard/scene_switch.cpp
  courtyard/trace_session.cpp
  courtyard/walkthrough.cpp
)
target_include_directories(courtyard_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/courtyard)
target_link_libraries(courtyard_lib
  PUBLIC gnomon::present gnomon_render_lib
  PRIVATE CLI11::CLI11 gnomon_warnings)

add_executable(courtyard courtyard/main.cpp)
target_compile_definitions(courtyard PRIVATE GNOMON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(courtyard PRIVATE courtyard_lib gnomon_warnings)
