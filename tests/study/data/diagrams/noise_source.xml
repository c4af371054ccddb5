<?xml version="1.0" encoding="UTF-8"?>
<!-- A noise source whose seed the diagram leaves unset, so that it comes from the run seed. -->
<diagram name="noise_source">
  <simulation stop="1" solver="rk4" step="1e-3" output-step="1e-2"/>
  <blocks>
    <block name="noise" type="GaussianNoise" variance="0.01" period="0.01"/>
  </blocks>
  <log>
    <signal port="noise.y" as="noise"/>
  </log>
</diagram>
