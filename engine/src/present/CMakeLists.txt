# gnomon::present — the window (GLFW) and headless (OSMesa) presenters over one OpenGL 3.3 core
# renderer, with Dear ImGui drawn over the image in both. A separate target so gnomon::engine
# itself never depends on OpenGL. Skipped, with a message, when a dependency is missing.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET)
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
find_path(GNOMON_GLCOREARB_DIR GL/glcorearb.h HINTS ${OPENGL_INCLUDE_DIR})
# Debian's libimgui.a has the OpenGL 3 backend compiled with its bundled loader, which only
# reaches GLX contexts (see gl_api.h); the backend's source ships with the package's examples
# and is compiled here against our GL table instead.
find_file(GNOMON_IMGUI_OPENGL3_SOURCE imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends ${IMGUI_INCLUDEDIR}/backends
  NO_DEFAULT_PATH)

set(_missing)
if(NOT glfw3_FOUND)
  list(APPEND _missing "GLFW 3.3 (libglfw3-dev)")
endif()
if(NOT OSMESA_FOUND)
  list(APPEND _missing "OSMesa (libosmesa6-dev)")
endif()
if(NOT IMGUI_FOUND OR NOT GNOMON_IMGUI_OPENGL3_SOURCE)
  list(APPEND _missing "Dear ImGui with its OpenGL 3 backend source (libimgui-dev)")
endif()
if(NOT OpenGL_FOUND OR NOT GNOMON_GLCOREARB_DIR)
  list(APPEND _missing "OpenGL headers with GL/glcorearb.h (libgl-dev)")
endif()
if(_missing)
  list(JOIN _missing ", " _missing_text)
  message(STATUS "gnomon::present and the courtyard demo are not built; missing: ${_missing_text}")
  return()
endif()

# The shaders are read at run time from the source tree, and embedded as a fallback so the
# binary works from anywhere. Editing a shader re-runs the configure step (and so re-embeds).
set(_shader_dir ${PROJECT_SOURCE_DIR}/shaders)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${_shader_dir}/fullscreen.vert ${_shader_dir}/present.frag)
file(READ ${_shader_dir}/fullscreen.vert GNOMON_FULLSCREEN_VERT)
file(READ ${_shader_dir}/present.frag GNOMON_PRESENT_FRAG)
configure_file(embedded_shaders.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.h
  @ONLY)

# Third-party code: built without gnomon_warnings.
add_library(gnomon_imgui_opengl3 OBJECT ${GNOMON_IMGUI_OPENGL3_SOURCE})
target_compile_definitions(gnomon_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(gnomon_imgui_opengl3 PRIVATE
  -include ${CMAKE_CURRENT_SOURCE_DIR}/gl_api.h -w)
target_include_directories(gnomon_imgui_opengl3 PRIVATE ${IMGUI_INCLUDEDIR}/backends
                                                        ${GNOMON_GLCOREARB_DIR})
target_link_libraries(gnomon_imgui_opengl3 PRIVATE PkgConfig::IMGUI)
set_target_properties(gnomon_imgui_opengl3 PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gnomon_present
  gl_api.cpp
  gl_image_renderer.cpp
  gl_presenter.cpp
  glfw_presenter.cpp
  osmesa_context.cpp
  osmesa_presenter.cpp
  shader_source.cpp
  $<TARGET_OBJECTS:gnomon_imgui_opengl3>
)
add_library(gnomon::present ALIAS gnomon_present)
target_include_directories(gnomon_present
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated
          ${IMGUI_INCLUDEDIR} ${GNOMON_GLCOREARB_DIR})
target_compile_definitions(gnomon_present PRIVATE GNOMON_SHADER_DIR="${_shader_dir}")
# Dear ImGui is public: programs build their panels with ImGui:: calls inside drawUi().
target_link_libraries(gnomon_present
  PUBLIC gnomon::engine PkgConfig::IMGUI
  PRIVATE glfw PkgConfig::OSMESA ${CMAKE_DL_LIBS} gnomon_warnings)
