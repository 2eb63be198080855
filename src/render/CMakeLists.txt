# render/: OpenGL 3.3 core drawing of fx::System (billboards, beam ribbons, plane quads, trails),
# headless EGL contexts and offscreen targets, and the image exports (PNG, GIF, flipbook,
# contact sheet). A library of its own over neatfx_core: the core never depends on GL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(GIF 5 REQUIRED)
find_package(glm REQUIRED)

add_library(neatfx_render STATIC
  camera.cpp
  framing.cpp
  geometry.cpp
  gpu_system.cpp
  gif.cpp
  gl_context.cpp
  image.cpp
  offscreen.cpp
  render_target.cpp
  renderer.cpp
  shaders.cpp
  sheets.cpp
  text.cpp
  texture.cpp
)
target_compile_options(neatfx_render PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_render PUBLIC neatfx_core neatfx_shader glm::glm nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::EPOXY PkgConfig::EGL PkgConfig::STB GIF::GIF)
