# Writes OUT, a C++ file defining neatfx::web::NAME as the bytes of FILE (a std::string_view over a
# raw string literal), run at build time by src/web/CMakeLists.txt whenever FILE changes.
# Usage: cmake -DFILE=... -DNAME=... -DOUT=... -P embed.cmake
file(READ "${FILE}" text)
string(FIND "${text}" ")neatfx_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${FILE} contains the raw-string delimiter )neatfx_embed\"")
endif()
file(WRITE "${OUT}" "// Generated from ${FILE} by src/web/embed.cmake; do not edit.\n#include \"web/embedded.h\"\n\nnamespace neatfx::web {\n\nextern const std::string_view ${NAME};\nconst std::string_view ${NAME} = R\"neatfx_embed(${text})neatfx_embed\";\n\n}  // namespace neatfx::web\n")
