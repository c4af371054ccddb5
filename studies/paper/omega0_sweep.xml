<?xml version="1.0" encoding="UTF-8"?>
<!-- ITAE and ISU of both controllers against the observer bandwidth, under the load step of
     Figure 4: 21 bandwidths from 3.5 to 350 rad/s, ten a decade, the paper's omega0 = 35 the
     middle one (the 11th). Each run keeps both speeds at every 10th sample. -->
<study name="omega0_sweep" diagram="../../diagrams/paper/fig4_disturbance.xml">
  <grid>
    <parameter name="omega0" logspace="3.5 350 21"/>
  </grid>
  <keep signals="y_nleso y_leso" decimate="10"/>
</study>
