# shader/: the generator from an effect's compiled network and update rule to GLSL (4.3 and ES 3.00),
# Godot shading language and HLSL source. Over the core only (neat net fx); it never includes GL.
add_library(neatfx_shader STATIC
  effect_code.cpp
  generate.cpp
  glsl.cpp
  godot.cpp
  hlsl.cpp
  literal.cpp
  network.cpp
  webgl.cpp
  writer.cpp
)
target_compile_options(neatfx_shader PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_shader PUBLIC neatfx_core)
