# Every block is one header/source pair in a themed folder; adding a block means adding its
# source here and its line in a register_*.cc.
blocksim_library(NAME blocks
  SOURCES
    adrc/adrc_law.cc
    adrc/extended_state_observer.cc
    adrc/fal.cc
    adrc/fhan.cc
    adrc/fhan_td.cc
    adrc/han_eso.cc
    adrc/inlsef.cc
    adrc/leso.cc
    adrc/linear_td.cc
    adrc/nleso.cc
    adrc/nlsef.cc
    adrc/sond.cc
    adrc/state_error_feedback.cc
    adrc/tracking_differentiator.cc
    discrete/zero_order_hold.cc
    indices/iae.cc
    indices/ise.cc
    indices/isu.cc
    indices/itae.cc
    indices/performance_index.cc
    math/demux.cc
    math/gain.cc
    math/integrator.cc
    math/mux.cc
    math/product.cc
    math/state_space.cc
    math/sum.cc
    math/transfer_function.cc
    nonlinear/saturation.cc
    nonlinear/sign.cc
    parameter_checks.cc
    plants/pmdc_constants.cc
    plants/pmdc_motor.cc
    plants/pmdc_motor_brunovsky.cc
    register_adrc.cc
    register_primitives.cc
    sources/clock.cc
    sources/constant.cc
    sources/gaussian_noise.cc
    sources/ramp.cc
    sources/sine.cc
    sources/step.cc
    standard_blocks.cc
    # The first-hour library (issue 11): function, nonlinear and routing, table, delay and
    # source blocks.
    math/abs.cc
    math/fcn.cc
    math/math_function.cc
    math/min_max.cc
    math/transport_delay.cc
    nonlinear/backlash.cc
    nonlinear/compare.cc
    nonlinear/dead_zone.cc
    nonlinear/logical_operator.cc
    nonlinear/quantizer.cc
    nonlinear/rate_limiter.cc
    nonlinear/relay.cc
    nonlinear/switch.cc
    sources/chirp.cc
    sources/from_file.cc
    sources/pulse.cc
    sources/signal.cc
    sources/time_table_source.cc
    sources/uniform_noise.cc
    tables/breakpoints.cc
    tables/csv_table.cc
    tables/lookup_1d.cc
    tables/lookup_2d.cc
  DEPS blocksim::core
  PRIVATE_DEPS PkgConfig::MUPARSER)
