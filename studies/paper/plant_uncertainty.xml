<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 6 as a Monte Carlo: 200 plants from a Latin hypercube over a box around the nominal
     motor, every parameter uniform in it, driven by both controllers (which keep the nominal b0
     and their gains) at the paper's omega0 = 35, without load step. With delta = -1 each plant
     parameter is its nominal value times (1 - Delta): inertia J +-20 %, viscous friction b
     +-40 %, resistance R +-50 %, inductance L +-20 %, motor constant Kt (and the back-EMF
     constant Kb with it) +-10 %, Coulomb friction Fc +-50 %. Figure 6's plant (J -20 %,
     b -40 %, R -50 %) is a corner of the box. Each run keeps the perturbed plants' speeds at
     every 10th sample. -->
<study name="plant_uncertainty" diagram="../../diagrams/paper/fig6_uncertainty.xml" seed="2026">
  <samples count="200" method="latin-hypercube">
    <parameter name="Delta_J" uniform="-0.2 0.2"/>
    <parameter name="Delta_b" uniform="-0.4 0.4"/>
    <parameter name="Delta_R" uniform="-0.5 0.5"/>
    <parameter name="Delta_L" uniform="-0.2 0.2"/>
    <parameter name="Delta_K" uniform="-0.1 0.1"/>
    <parameter name="Delta_Fc" uniform="-0.5 0.5"/>
  </samples>
  <keep signals="y_nleso_perturbed y_leso_perturbed" decimate="10"/>
</study>
