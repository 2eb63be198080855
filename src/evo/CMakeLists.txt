target_sources(neatfx_core PRIVATE
  asset.cpp
  breed.cpp
  descriptor.cpp
  designer_model.cpp
  genes.cpp
  reset.cpp
  variation.cpp
)
