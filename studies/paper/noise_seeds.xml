<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 5 under 100 noise sequences: each replicate draws one noise_seed, which both drives
     share as in the paper, at the paper's omega0 = 35 with the 2 N m load step: 100 runs, each
     keeping both speeds at every 10th sample. -->
<study name="noise_seeds" diagram="../../diagrams/paper/fig5_noise.xml" seed="7">
  <seeds count="100">
    <parameter name="noise_seed"/>
  </seeds>
  <keep signals="y_nleso y_leso" decimate="10"/>
</study>
