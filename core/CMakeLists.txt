blocksim_library(NAME core
  SOURCES
    atomic_file.cc
    block.cc
    block_harness.cc
    block_registry.cc
    compiled_model.cc
    diagram.cc
    errors.cc
    model_compiler.cc
    numbers.cc
    parameters.cc
    signal_log.cc
    simulator.cc
    simulator_config.cc
    simulator_steppers.cc
  DEPS Eigen3::Eigen Boost::headers)
