# What every part of blocksim uses and nothing of the engine: errors with their origin, number
# text, atomic result files, name lists. The renderer links this alone.
blocksim_library(NAME base
  SOURCES
    atomic_file.cc
    errors.cc
    input_file.cc
    numbers.cc)
