add_subdirectory(base)
blocksim_library(NAME core
  SOURCES
    block.cc
    block_harness.cc
    block_registry.cc
    block_type.cc
    compiled_model.cc
    connection_resolver.cc
    diagram.cc
    execution_order.cc
    flat_diagram.cc
    model_compiler.cc
    parameter_rule.cc
    parameters.cc
    run_limits.cc
    run_state.cc
    signal_log.cc
    simulator.cc
    simulator_config.cc
    simulator_rosenbrock4.cc
    simulator_steppers.cc
    time_grid.cc
  DEPS blocksim::base Eigen3::Eigen Boost::headers)
# Boost 1.74's uBLAS, which rosenbrock4 needs, does not compile as C++20.
set_source_files_properties(simulator_rosenbrock4.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
add_subdirectory(study)
add_subdirectory(loader)
