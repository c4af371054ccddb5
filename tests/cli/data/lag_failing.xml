<?xml version="1.0" encoding="UTF-8"?>
<!-- Three noise variances, the second negative: run 1 cannot be built, runs 0 and 2 complete. -->
<study name="lag_failing" diagram="noisy_lag.xml">
  <grid>
    <parameter name="variance" values="0.01 -1 0.02"/>
  </grid>
  <keep signals="x n" decimate="50"/>
</study>
