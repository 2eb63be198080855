target_sources(neatfx_core PRIVATE
  activation.cpp
  genome.cpp
  markings.cpp
  mutation.cpp
  crossover.cpp
)
