<!-- A small valid planar robot (torso + one motorized leg): erl2d check accepts it (exit 0). -->
<mujoco model="two_link">
  <compiler angle="degree"/>
  <worldbody>
    <body name="torso" pos="0 0 0.5">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="sphere" size="0.2"/>
      <body name="leg" pos="0.2 0 0">
        <joint name="hip" type="hinge" axis="0 -1 0" range="-30 30"/>
        <geom name="leg_geom" type="capsule" size="0.05" fromto="0 0 0 0.3 0 -0.3"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_motor" joint="hip" gear="100" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
