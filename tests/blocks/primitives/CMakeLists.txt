blocksim_test(NAME primitive_block_tests
  SOURCES
    clock_test.cc
    constant_test.cc
    demux_test.cc
    gain_test.cc
    gaussian_noise_test.cc
    integrator_test.cc
    mux_test.cc
    pid_test.cc
    primitive_diagram_test.cc
    product_test.cc
    ramp_test.cc
    register_primitives_test.cc
    saturation_test.cc
    sign_test.cc
    sine_test.cc
    state_space_test.cc
    step_test.cc
    sum_test.cc
    transfer_function_test.cc
    zero_order_hold_test.cc
  DEPS blocksim::blocks)
