<!--
A test body with every part shape erl2d reads: a box torso, a capsule thigh, a box shin rotated
10 degrees and a sphere foot on the front leg, a sphere thigh and a capsule shin on the back leg;
5 motorized hinges. The end-to-end check of boxes and spheres (tests/cli/test_part_shapes.cpp:
read, write back, validate, simulate, render, erl2d check, mutate) and a starting body of the
MuJoCo check's mutation sequences (tests/mujoco/mujoco_check.cpp).
-->
<mujoco model="parts">
  <compiler angle="degree" autolimits="true"/>
  <worldbody>
    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="box" size="0.3 0.1 0.08" density="800"/>
      <body name="front_thigh" pos="0.25 0 -0.08">
        <joint name="front_thigh_joint" type="hinge" axis="0 -1 0" limited="true" range="-35 35"/>
        <geom name="front_thigh_geom" type="capsule" size="0.05" fromto="0 0 0 0 0 -0.22"/>
        <body name="front_shin" pos="0 0 -0.22">
          <joint name="front_shin_joint" type="hinge" axis="0 -1 0" limited="true" range="-35 35"/>
          <geom name="front_shin_geom" type="box" size="0.04 0.04 0.1" pos="0 0 -0.1" axisangle="0 1 0 10"/>
          <body name="front_foot" pos="0 0 -0.2">
            <joint name="front_foot_joint" type="hinge" axis="0 -1 0" limited="true" range="-30 30"/>
            <geom name="front_foot_geom" type="sphere" size="0.05" pos="0 0 -0.05" friction="1.5"/>
          </body>
        </body>
      </body>
      <body name="back_thigh" pos="-0.25 0 -0.08">
        <joint name="back_thigh_joint" type="hinge" axis="0 -1 0" limited="true" range="-35 35"/>
        <geom name="back_thigh_geom" type="sphere" size="0.07" pos="0 0 -0.07"/>
        <body name="back_shin" pos="0 0 -0.14">
          <joint name="back_shin_joint" type="hinge" axis="0 -1 0" limited="true" range="-35 35"/>
          <geom name="back_shin_geom" type="capsule" size="0.05" fromto="0 0 0 0 0 -0.4"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="front_thigh" joint="front_thigh_joint" gear="120" ctrlrange="-1 1"/>
    <motor name="front_shin" joint="front_shin_joint" gear="120" ctrlrange="-1 1"/>
    <motor name="front_foot" joint="front_foot_joint" gear="60" ctrlrange="-1 1"/>
    <motor name="back_thigh" joint="back_thigh_joint" gear="120" ctrlrange="-1 1"/>
    <motor name="back_shin" joint="back_shin_joint" gear="120" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
