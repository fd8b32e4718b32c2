# Asset generators. courtyard-gen writes assets/courtyard.glb (see assets/README.md).
find_package(TinyGLTF REQUIRED)

add_library(courtyard_gen_lib STATIC
  courtyard_gen/solid.cpp
  courtyard_gen/lattice_solid.cpp
  courtyard_gen/lathe_solid.cpp
  courtyard_gen/arch_solid.cpp
  courtyard_gen/render_mesh.cpp
  courtyard_gen/closure_check.cpp
  courtyard_gen/courtyard_scene.cpp
  courtyard_gen/courtyard_layout.cpp
  courtyard_gen/gltf_writer.cpp
  courtyard_gen/glb_readback.cpp
  courtyard_gen/scene_builder.cpp
  courtyard_gen/model_builder.cpp
  courtyard_gen/gltf_writer_extras.cpp
  courtyard_gen/png_writer.cpp
  courtyard_gen/leaf_texture.cpp
  courtyard_gen/materials.cpp
  courtyard_gen/open_mesh.cpp
  courtyard_gen/surface_check.cpp
  courtyard_gen/tree.cpp
  courtyard_gen/character.cpp
  courtyard_gen/courtyard_garden.cpp
  courtyard_gen/courtyard_dressing.cpp
)
target_include_directories(courtyard_gen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/courtyard_gen)
target_link_libraries(courtyard_gen_lib PUBLIC glm::glm TinyGLTF::TinyGLTF PRIVATE gnomon_warnings)
target_compile_features(courtyard_gen_lib PUBLIC cxx_std_20)
# The committed asset is compared byte for byte with a fresh run: keep the arithmetic free of
# contraction so the bytes do not depend on whether the compiler fuses multiply-adds.
target_compile_options(courtyard_gen_lib PRIVATE -ffp-contract=off)

add_executable(courtyard-gen courtyard_gen/main.cpp)
target_link_libraries(courtyard-gen PRIVATE courtyard_gen_lib gnomon_warnings)

# `cmake --build build --target courtyard_asset` rewrites the committed asset in the source tree.
add_custom_target(courtyard_asset
  COMMAND courtyard-gen ${CMAKE_CURRENT_SOURCE_DIR}/../assets/courtyard.glb
  DEPENDS courtyard-gen
  COMMENT "Regenerating assets/courtyard.glb"
  VERBATIM)

if(GNOMON_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(courtyard_gen_test
    courtyard_gen/test/closure_check_test.cpp
    courtyard_gen/test/solids_test.cpp
    courtyard_gen/test/animated_asset_test.cpp
  )
  target_link_libraries(courtyard_gen_test PRIVATE courtyard_gen_lib GTest::gtest_main gnomon_warnings)
  add_test(NAME courtyard_gen.unit COMMAND courtyard_gen_test)
  add_test(NAME courtyard_gen.asset_up_to_date
           COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:courtyard-gen>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/courtyard_fresh.glb
                   -DREF=${CMAKE_CURRENT_SOURCE_DIR}/../assets/courtyard.glb
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/courtyard_gen/test/check_asset.cmake)
endif()
