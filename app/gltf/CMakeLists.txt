# keyscope_gltf: a clip and its keys as a glTF 2.0 model (`keyscope export`), and the model's
# bytes (.gltf with its buffer embedded, or .glb). No GL, no CLI11: the command only wires options.
# tinygltf is Debian's libtinygltf-dev, which ships the header's implementation as a shared
# library (TinyGLTF::TinyGLTF; its README.Debian), so no file here defines TINYGLTF_IMPLEMENTATION.
find_package(TinyGLTF REQUIRED)
add_library(keyscope_gltf STATIC
  gltf_model.cpp
)
target_include_directories(keyscope_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(keyscope_gltf PUBLIC keyscope_analysis keyscope_motion keyscope_extract TinyGLTF::TinyGLTF
  PRIVATE keyscope_warnings)
