<?xml version="1.0" encoding="UTF-8"?>
<!-- Seven lags of random speed, each under its own noise sequence, keeping x at every 10th
     sample: 7 runs, which three shards split unevenly (2, 2, 3). -->
<study name="lag_sweep" diagram="noisy_lag.xml" seed="11">
  <samples count="7">
    <parameter name="omega0" uniform="5 50"/>
  </samples>
  <seeds count="1">
    <parameter name="noise_seed"/>
  </seeds>
  <keep signals="x" decimate="10"/>
</study>
