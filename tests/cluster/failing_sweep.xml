<?xml version="1.0" encoding="UTF-8"?>
<!-- The cluster test's failing study (scripts/test-cluster.sh): two runs of the ramp, in two
     shards; in the second, x' = 1e308 * 10 overflows to infinity, so that run fails and its
     array task exits with 1, and the merge must still run and record it. -->
<study name="failing_sweep" diagram="ramp.xml" seed="11">
  <grid>
    <parameter name="level" values="1 1e308"/>
    <parameter name="rate" values="10"/>
  </grid>
</study>
