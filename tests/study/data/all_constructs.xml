<?xml version="1.0" encoding="UTF-8"?>
<!-- Every construct of the format on Figure 5: two grids (one crossed, one zipped), random
     samples of three distributions, a seed parameter and kept signals.
     Runs: (2 x 3) x 2 grid points x 8 samples x 3 replicates = 288. -->
<study name="all_constructs" diagram="../../../diagrams/paper/fig5_noise.xml" seed="42">
  <grid combine="cross">
    <parameter name="omega0" values="20 35"/>
    <parameter name="nleso/sond.sigma" linspace="20 30 3"/>
  </grid>
  <grid combine="zip">
    <parameter name="T_ext" values="0 2"/>
    <parameter name="t_load" values="5 6"/>
  </grid>
  <samples count="8" method="random">
    <parameter name="noise_variance" lognormal="-10.2 0.3"/>
    <parameter name="nleso.K_beta" normal="0.38 0.02" truncate="0.34 0.42"/>
    <parameter name="noise_period" uniform="0.05 0.15"/>
  </samples>
  <seeds count="3">
    <parameter name="noise_seed"/>
  </seeds>
  <keep signals="y_nleso y_leso" decimate="10"/>
</study>
