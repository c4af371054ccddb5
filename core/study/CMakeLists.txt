# Studies: many runs of one diagram (sweeps, Monte Carlo, Latin hypercubes) as pure data. Knows
# neither XML nor the engine, so a runner can build studies in C++ without the loader.
blocksim_library(NAME study
  SOURCES
    counter_random.cc
    distribution.cc
    grid_values.cc
    shard.cc
    standard_normal.cc
    study_definition.cc
    study_runs.cc
  DEPS blocksim::base)
