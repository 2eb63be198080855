target_sources(neatfx_core PRIVATE
  asset.cpp
  breed.cpp
  descriptor.cpp
  genes.cpp
  pins.cpp
  reset.cpp
  variation.cpp
)
