<?xml version="1.0" encoding="UTF-8"?>
<!-- The cluster test's study (scripts/test-cluster.sh): 3 levels crossed with 2 random rates,
     3 x 2 = 6 runs of a ramp, each far under a second, keeping x at every 10th sample. -->
<study name="tiny_sweep" diagram="ramp.xml" seed="11">
  <grid>
    <parameter name="level" values="1 2 3"/>
  </grid>
  <samples count="2">
    <parameter name="rate" uniform="0.5 1.5"/>
  </samples>
  <keep signals="x" decimate="10"/>
</study>
