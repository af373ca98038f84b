# keyscope_motion: the motion model (BVH reading and writing, skeleton, forward kinematics) and
# the atomic file writer every output goes through. No GL: tools and tests use motion without a
# context. Needs keyscope_base only (the channel matrix, the joint layout, the worker pool).
add_library(keyscope_motion
  src/motion/version.cpp
  src/motion/clip.cpp
  src/motion/diagnostic.cpp
  src/motion/bvh_reader.cpp
  src/motion/bvh_text.cpp
  src/motion/bvh_writer.cpp
  src/motion/forward_kinematics.cpp
  src/motion/clip_analysis.cpp
  src/io/atomic_file.cpp
)
target_include_directories(keyscope_motion PUBLIC include)
find_package(Threads REQUIRED)
# Nothing in engine/ includes keyscope/extract/: the checks that need the key-frame library on a
# whole Clip (T-pose, Euler filter, glitches) are app/analysis/clip_checks.
target_link_libraries(keyscope_motion PUBLIC keyscope_base Eigen3::Eigen
  PRIVATE FastFloat::fast_float Threads::Threads keyscope_warnings)

# keyscope_render (the GL renderer) is added here by the viewer work; it may link
# keyscope_extract and keyscope_motion.

# keyscope_render_scene: the renderer's part without GL (the orbit camera, bounds, the
# side-by-side offset, the error colours), for code that decides what to draw without drawing:
# the viewer's state, which builds and is tested without GL (e.g. the sanitizer build).
find_package(glm REQUIRED CONFIG)
add_library(keyscope_render_scene STATIC
  src/render/camera.cpp
  src/render/scene_math.cpp
)
target_include_directories(keyscope_render_scene PUBLIC include)
target_link_libraries(keyscope_render_scene PUBLIC glm::glm PRIVATE keyscope_warnings)

if(KEYSCOPE_BUILD_VIEWER)
  find_package(glm REQUIRED CONFIG)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(OSMESA REQUIRED osmesa)
  # libOSMesa is loaded at run time (dlopen in offscreen_context.cpp), not linked: it brings
  # libLLVM, whose relocations cost every process tens of ms at start-up though only offscreen
  # drawing needs it. dlopen takes the soname (what the runtime package installs, e.g.
  # libOSMesa.so.8), read from the library pkg-config finds; its real file is the fallback.
  find_library(KEYSCOPE_OSMESA_LIBRARY NAMES ${OSMESA_LIBRARIES} HINTS ${OSMESA_LIBRARY_DIRS}
    DOC "libOSMesa.so that offscreen_context.cpp dlopens (by its soname)")
  if(NOT KEYSCOPE_OSMESA_LIBRARY)
    message(FATAL_ERROR "libOSMesa not found in ${OSMESA_LIBRARY_DIRS}: set KEYSCOPE_OSMESA_LIBRARY")
  endif()
  file(REAL_PATH ${KEYSCOPE_OSMESA_LIBRARY} KEYSCOPE_OSMESA_PATH)
  set(KEYSCOPE_OSMESA_SONAME "")
  if(CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${KEYSCOPE_OSMESA_PATH} OUTPUT_VARIABLE osmesa_headers
      ERROR_QUIET)
    if(osmesa_headers MATCHES "SONAME +([^ \n]+)")
      set(KEYSCOPE_OSMESA_SONAME ${CMAKE_MATCH_1})
    endif()
  endif()
  if(NOT KEYSCOPE_OSMESA_SONAME)  # no objdump: cut libOSMesa.so.8.0.0 to libOSMesa.so.8
    get_filename_component(osmesa_file ${KEYSCOPE_OSMESA_PATH} NAME)
    string(REGEX REPLACE "^(.*\\.so\\.[0-9]+).*$" "\\1" KEYSCOPE_OSMESA_SONAME ${osmesa_file})
  endif()
  message(STATUS "OSMesa: ${KEYSCOPE_OSMESA_SONAME} (${KEYSCOPE_OSMESA_PATH}), loaded at run time")
  # osmesa.h's include directories and flags without the library.
  add_library(keyscope_osmesa_headers INTERFACE)
  target_include_directories(keyscope_osmesa_headers INTERFACE ${OSMESA_INCLUDE_DIRS})
  target_compile_options(keyscope_osmesa_headers INTERFACE ${OSMESA_CFLAGS_OTHER})
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

  # Dear ImGui's OpenGL3 backend, compiled from the source Debian ships in the doc folder (MIT)
  # with IMGUI_IMPL_OPENGL_LOADER_CUSTOM: its gl* calls go through keyscope::render's GL table
  # (force-included gl.hpp), so it works under OSMesa as well as in a GLFW window. libimgui.a's
  # prebuilt backend (gl3w over GLX) fails under OSMesa. Third-party code: no project warnings.
  find_path(KEYSCOPE_IMGUI_BACKEND_SOURCE_DIR imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH
    DOC "Folder of Dear ImGui's imgui_impl_opengl3.cpp (Debian: libimgui-dev's doc folder)")
  if(NOT KEYSCOPE_IMGUI_BACKEND_SOURCE_DIR)
    message(FATAL_ERROR "imgui_impl_opengl3.cpp not found: install libimgui-dev (scripts/packages.txt) "
      "or set KEYSCOPE_IMGUI_BACKEND_SOURCE_DIR")
  endif()
  add_library(keyscope_imgui_opengl3 STATIC src/render/imgui_opengl3_marker.cpp)
  target_compile_definitions(keyscope_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
  target_include_directories(keyscope_imgui_opengl3 PRIVATE include ${KEYSCOPE_IMGUI_BACKEND_SOURCE_DIR}
    ${IMGUI_INCLUDEDIR}/backends)
  target_compile_options(keyscope_imgui_opengl3 PRIVATE
    -include ${CMAKE_CURRENT_SOURCE_DIR}/include/keyscope/render/gl.hpp -w)
  target_link_libraries(keyscope_imgui_opengl3 PUBLIC PkgConfig::IMGUI)

  # keyscope_render: the GL renderer (loader, contexts, skeleton renderer, PNG, image compare).
  add_library(keyscope_render
    src/render/gl.cpp
    src/render/offscreen_context.cpp
    src/render/window_context.cpp
    src/render/imgui_backend.cpp
    src/render/shaders.cpp
    src/render/shader_program.cpp
    src/render/skeleton_renderer.cpp
    src/render/skeleton_instances.cpp
    src/render/instance_meshes.cpp
    src/render/image.cpp
    src/render/image_compare.cpp
    src/render/motion_pose.cpp
    src/render/readback.cpp
  )
  target_include_directories(keyscope_render PUBLIC include)
  target_compile_definitions(keyscope_render PRIVATE
    KEYSCOPE_SHADER_SOURCE_DIR="${KEYSCOPE_SOURCE_DIR}/shaders"
    KEYSCOPE_OSMESA_SONAME="${KEYSCOPE_OSMESA_SONAME}"
    KEYSCOPE_OSMESA_PATH="${KEYSCOPE_OSMESA_PATH}")
  # No libGL, no libOSMesa and no direct gl* calls: GL comes only through the table (gl.hpp).
  # OffscreenContext dlopens libOSMesa; GLFW loads libGL itself for a window.
  target_link_libraries(keyscope_render
    PUBLIC keyscope_motion keyscope_render_scene keyscope_imgui_opengl3 PkgConfig::IMGUI PkgConfig::GLFW glm::glm
    PRIVATE keyscope_osmesa_headers PkgConfig::STB ${CMAKE_DL_LIBS} keyscope_warnings)
  install(DIRECTORY ${KEYSCOPE_SOURCE_DIR}/shaders/ DESTINATION share/keyscope/shaders)
endif()
