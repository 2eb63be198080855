target_sources(neatfx_core PRIVATE
  activation.cpp
  genome.cpp
  innovation.cpp
  mutation.cpp
  crossover.cpp
)
