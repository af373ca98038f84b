# The glTF export (app/gltf, `keyscope export`).

# The model on a hand-written clip: nodes, samplers, values, bytes. No files but one temporary.
keyscope_add_test(test_gltf_model
  SOURCES test_gltf_model.cpp
  LIBS keyscope_gltf)

# The exported CMU clips (and the Bandai Namco corpus where it is) read by three programs: the
# Khronos validator and three.js under node (npm packages pinned in js/package-lock.json,
# installed by scripts/setup.sh with npm ci into js/node_modules) and Assimp's glTF importer.
# Without node the node checks skip, saying so.
find_package(assimp REQUIRED)
find_program(KEYSCOPE_NODE node DOC "Node.js for the glTF validator and three.js checks (nodejs)")
set(keyscope_node "")
if(KEYSCOPE_NODE)
  set(keyscope_node "${KEYSCOPE_NODE}")
endif()
keyscope_add_test(test_gltf_clients
  SOURCES test_gltf_clients.cpp
  LIBS keyscope_gltf assimp::assimp)
target_compile_definitions(test_gltf_clients PRIVATE
  KEYSCOPE_NODE="${keyscope_node}"
  KEYSCOPE_GLTF_JS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/js")
add_dependencies(test_gltf_clients keyscope)
