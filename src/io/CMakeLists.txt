target_sources(neatfx_core PRIVATE
  atomic_write.cpp
  bounded_read.cpp
  data_home.cpp
  genome_json.cpp
  effect_file.cpp
  readable_text.cpp
)
target_link_libraries(neatfx_core PUBLIC nlohmann_json::nlohmann_json)
