target_sources(neatfx_core PRIVATE
  asset.cpp
  breed.cpp
  descriptor.cpp
  genes.cpp
  reset.cpp
  variation.cpp
)
