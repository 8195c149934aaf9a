# swarm3d_render: OSMesa context, scene renderer, text overlay and PNG writer.
# Reads a const snapshot only; never includes Bullet. Assets come from the source tree's
# assets/ (SWARM3D_ASSET_DIR), overridable at run time with the SWARM3D_ASSETS variable.
add_library(swarm3d_render STATIC
  camera.cpp
  contact_sheet.cpp
  frame_recorder.cpp
  half_res_layer.cpp
  link_selection.cpp
  mesh.cpp
  osmesa_context.cpp
  overlay.cpp
  png_writer.cpp
  scene_renderer.cpp
  shaders.cpp
  trail_history.cpp
  video.cpp
)
target_link_libraries(swarm3d_render
  PUBLIC swarm3d::core
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBDEFLATE PNG::PNG Freetype::Freetype Threads::Threads)
target_compile_definitions(swarm3d_render PRIVATE SWARM3D_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
add_library(swarm3d::render ALIAS swarm3d_render)
