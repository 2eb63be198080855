target_sources(neatfx_core PRIVATE
  asset.cpp
  breed.cpp
  descriptor.cpp
  reset.cpp
)
