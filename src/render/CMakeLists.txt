# render: GL-free drawing API (canvas, scenes, charts, text, PNG); every GL/OSMesa include lives in
# osmesa/. Depends on core only; OSMesa, stb and GLM are private.
find_package(glm REQUIRED)

# Shaders and colormaps are embedded into the library, so the tool does not depend on its working
# directory.
file(GLOB render_shader_files RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/shaders/*.vert" "${PROJECT_SOURCE_DIR}/shaders/*.frag")
file(GLOB render_colormap_files RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/data/colormaps/*.csv")
set(render_resource_files ${render_shader_files} ${render_colormap_files})
list(TRANSFORM render_resource_files PREPEND "${PROJECT_SOURCE_DIR}/" OUTPUT_VARIABLE render_resource_deps)
string(REPLACE ";" "," render_resource_arg "${render_resource_files}")
set(render_resources_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp")
add_custom_command(
  OUTPUT "${render_resources_cpp}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${render_resources_cpp}" "-DROOT=${PROJECT_SOURCE_DIR}"
          "-DFILES=${render_resource_arg}" -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_resources.cmake"
  DEPENDS ${render_resource_deps} "${CMAKE_CURRENT_SOURCE_DIR}/embed_resources.cmake"
  COMMENT "Embedding shaders and colormaps into auvplan_render"
  VERBATIM)

auvplan_module(render
  SOURCES axes3d.cpp canvas.cpp chart.cpp color_space.cpp colormap.cpp font.cpp image.cpp scene.cpp stb_impl.cpp svg.cpp
          tessellate.cpp ticks.cpp osmesa/backend.cpp osmesa/context.cpp osmesa/gl_objects.cpp
          "${render_resources_cpp}"
  PRIVATE_HEADERS osmesa/context.h osmesa/gl.h osmesa/gl_objects.h resources.h stb_wrappers.h
                  tessellate.h
  DEPS auvplan_core
  PRIVATE_DEPS PkgConfig::OSMESA glm::glm)
target_include_directories(auvplan_render SYSTEM PRIVATE "${STB_INCLUDE_DIR}")
target_compile_definitions(auvplan_render PRIVATE AUVPLAN_FONT_FILE="${AUVPLAN_FONT_FILE}")
