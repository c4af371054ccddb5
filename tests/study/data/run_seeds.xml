<?xml version="1.0" encoding="UTF-8"?>
<!-- 20 runs that differ only in the run seed, and so in every seed derived from it. -->
<study name="run_seeds" diagram="diagrams/noise_source.xml" seed="3">
  <seeds count="20"/>
  <keep signals="noise"/>
</study>
