<?xml version="1.0" encoding="UTF-8"?>
<!-- Unfixed (core/compiled_model.cc NextSampleHit, core/simulator.cc Run): a sample period far
     below the time resolution at the run's times (1e-20 s at t = 1) makes the next sample hit
     round to the current time, so the major-step loop stops advancing and logs the same time
     forever: `blocksim run` never ends and its memory grows. -->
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
