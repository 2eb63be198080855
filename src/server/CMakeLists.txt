# server/: `neatfx serve`, the gallery's HTTP API and web pages (web/) on cpp-httplib (Debian's libcpp-httplib, built
# with OpenSSL) over the gallery store, the preview GIFs through export/, and the client calls
# that `neatfx publish` and the editor make.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: tests use its client

add_library(neatfx_server STATIC
  client.cpp
  json.cpp
  load.cpp
  load_readers.cpp
  pages.cpp
  previews.cpp
  rate_limit.cpp
  read_cache.cpp
  server.cpp
)
target_compile_options(neatfx_server PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_server PUBLIC neatfx_gallery neatfx_web neatfx_export neatfx_core nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::HTTPLIB Threads::Threads)
