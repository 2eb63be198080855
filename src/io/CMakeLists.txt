target_sources(neatfx_core PRIVATE
  genome_json.cpp
)
target_link_libraries(neatfx_core PUBLIC nlohmann_json::nlohmann_json)
