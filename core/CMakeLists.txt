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
    simulator_rosenbrock4.cc
    simulator_steppers.cc
  DEPS Eigen3::Eigen Boost::headers)
# Boost 1.74's uBLAS, which rosenbrock4 needs, does not compile as C++20.
set_source_files_properties(simulator_rosenbrock4.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
add_subdirectory(loader)
