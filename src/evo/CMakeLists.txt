target_sources(neatfx_core PRIVATE
  asset.cpp
  breed.cpp
  descriptor.cpp
  designer_model.cpp
  genes.cpp
  pins.cpp
  reset.cpp
  step.cpp
  variation.cpp
)
