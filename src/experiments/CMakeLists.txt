target_sources(neatfx_core PRIVATE
  xor.cpp
)
