# gnomon::engine — the host: job system, scene, loaders, frame loop, image files.
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # PNG writing (src/io/image_io.cpp)

add_library(gnomon_engine
  src/jobs/job_system.cpp
  src/scene/scene.cpp
  src/scene/gltf_loader.cpp
  src/scene/gltf_material.cpp
  src/scene/obj_loader.cpp
  src/scene/scene_loader.cpp
  src/scene/world_triangles.cpp
  src/scene/animation.cpp
  src/scene/gltf_animation.cpp
  src/scene/skin.cpp
  src/scene/gltf_skin.cpp
  src/frame/frame_loop.cpp
  src/io/image_io.cpp
)
add_library(gnomon::engine ALIAS gnomon_engine)
target_include_directories(gnomon_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gnomon_engine
  PUBLIC gnomon::shadows Threads::Threads
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::STB PkgConfig::SPNG gnomon_warnings)

# The presenters (OpenGL): their own target, gnomon::present, so gnomon::engine needs no GL.
add_subdirectory(src/present)
