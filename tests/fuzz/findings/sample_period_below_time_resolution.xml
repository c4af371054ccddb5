<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed: a sample period far below the time resolution at the run's times (1e-20 s at t = 1)
     made the next sample hit round to the current time, so `blocksim run` logged t = 1 forever.
     Now refused before the run, at the block, with both numbers (the Simulator's sample-period
     check; regression test in tests/core/time_grid_test.cc). -->
<diagram name="sample_period_below_time_resolution">
  <simulation start="1" stop="1.001" step="1e-4"/>
  <blocks>
    <block name="c" type="Sine"/>
    <block name="z" type="ZeroOrderHold" period="1e-20"/>
  </blocks>
  <connections>
    <connect from="c.y" to="z.u"/>
  </connections>
</diagram>
