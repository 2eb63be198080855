# gallery/: the store of the gallery server, behind one Repository interface: SQLite (the
# embedded default) and PostgreSQL (libpqxx), users with hashed tokens (OpenSSL). Over the core
# (io/ for the strict loader); no HTTP, no GL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)  # GLOBAL: the crash test checks the file
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET GLOBAL libpqxx)  # GLOBAL: the tests connect too
find_package(OpenSSL REQUIRED)

add_library(neatfx_gallery STATIC
  postgres_store.cpp
  repository.cpp
  schema.cpp
  sqlite_store.cpp
  token.cpp
  upload.cpp
)
target_compile_options(neatfx_gallery PRIVATE ${NEATFX_WARNINGS})
target_link_libraries(neatfx_gallery PUBLIC neatfx_core PRIVATE PkgConfig::SQLITE3 PkgConfig::PQXX OpenSSL::Crypto)
