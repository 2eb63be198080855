# web/: the gallery's pages as HTML and their live WebGL 2 previews (the GLSL ES step shader from
# shader/, the renderer's shaders, the framing camera). preview.js, mesh.js and style.css are real
# files here, embedded into the library at build time (embed.cmake), never downloaded.
set(embedded)
foreach(pair "preview.js;kPreviewJs" "mesh.js;kMeshJs" "style.css;kStyleCss")
  list(GET pair 0 file)
  list(GET pair 1 name)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${name}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/${file} -DNAME=${name} -DOUT=${out}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding src/web/${file}")
  list(APPEND embedded ${out})
endforeach()

add_library(neatfx_web STATIC
  assets.cpp
  html.cpp
  pages.cpp
  preview.cpp
  ${embedded}
)
target_compile_options(neatfx_web PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_web PUBLIC neatfx_core neatfx_shader neatfx_render nlohmann_json::nlohmann_json)
