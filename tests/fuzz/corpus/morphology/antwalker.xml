<!--
AntWalker2D: the baseline body of the ERL experiment, a planar projection of the Gym/PyBullet Ant.

13 body parts: a spherical torso (radius 0.25 m) and four legs of three capsule segments each
(radius 0.08 m). In the 3D Ant two legs point forward and two backward; projected onto the x-z
plane they would lie on top of each other, so here the two legs of a pair leave the torso at
different angles: the "upper" legs 10 degrees below horizontal, the "lower" legs 50 degrees
below, so that no two shins overlap (a new segment may then extend any foot). Each leg:
  hip   (fixed to the torso: no joint)    0.28 m from the torso centre along the leg direction
  thigh (hinge at the hip end, motorized)  0.28 m further along the leg direction
  shin  (hinge at the thigh end, motorized) straight down to 1 cm above the ground
          (0.5728 m on upper legs, 0.241 m on lower legs, so all four feet stand level)
8 hinges about -y, all with motors of 150 N m maximum torque (gear); the action of each motor
is a target joint velocity. Everything is in the x-z plane; the root joints rootx/rootz/rooty
make the torso free in the plane, as Gymnasium's Hopper does, so MuJoCo loads it as a planar
robot too. Parts of one robot do not collide with each other, only with the ground.
-->
<mujoco model="antwalker">
  <compiler angle="degree"/>
  <default>
    <geom density="1000" friction="1.0"/>
    <joint limited="true" range="-35 35"/>
    <motor gear="150"/>
  </default>
  <worldbody>
    <body name="torso" pos="0 0 0.76">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="sphere" size="0.25" pos="0 0 0"/>
      <body name="front_upper_hip" pos="0 0 0">
        <geom name="front_upper_hip_geom" type="capsule" size="0.08" fromto="0 0 0 0.2758 0 -0.0486"/>
        <body name="front_upper_thigh" pos="0.2758 0 -0.0486">
          <joint name="front_upper_thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
          <geom name="front_upper_thigh_geom" type="capsule" size="0.08" fromto="0 0 0 0.2758 0 -0.0486"/>
          <body name="front_upper_shin" pos="0.2758 0 -0.0486">
            <joint name="front_upper_shin_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
            <geom name="front_upper_shin_geom" type="capsule" size="0.08" fromto="0 0 0 0 0 -0.5728"/>
          </body>
        </body>
      </body>
      <body name="front_lower_hip" pos="0 0 0">
        <geom name="front_lower_hip_geom" type="capsule" size="0.08" fromto="0 0 0 0.18 0 -0.2145"/>
        <body name="front_lower_thigh" pos="0.18 0 -0.2145">
          <joint name="front_lower_thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
          <geom name="front_lower_thigh_geom" type="capsule" size="0.08" fromto="0 0 0 0.18 0 -0.2145"/>
          <body name="front_lower_shin" pos="0.18 0 -0.2145">
            <joint name="front_lower_shin_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
            <geom name="front_lower_shin_geom" type="capsule" size="0.08" fromto="0 0 0 0 0 -0.241"/>
          </body>
        </body>
      </body>
      <body name="back_upper_hip" pos="0 0 0">
        <geom name="back_upper_hip_geom" type="capsule" size="0.08" fromto="0 0 0 -0.2758 0 -0.0486"/>
        <body name="back_upper_thigh" pos="-0.2758 0 -0.0486">
          <joint name="back_upper_thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
          <geom name="back_upper_thigh_geom" type="capsule" size="0.08" fromto="0 0 0 -0.2758 0 -0.0486"/>
          <body name="back_upper_shin" pos="-0.2758 0 -0.0486">
            <joint name="back_upper_shin_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
            <geom name="back_upper_shin_geom" type="capsule" size="0.08" fromto="0 0 0 0 0 -0.5728"/>
          </body>
        </body>
      </body>
      <body name="back_lower_hip" pos="0 0 0">
        <geom name="back_lower_hip_geom" type="capsule" size="0.08" fromto="0 0 0 -0.18 0 -0.2145"/>
        <body name="back_lower_thigh" pos="-0.18 0 -0.2145">
          <joint name="back_lower_thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
          <geom name="back_lower_thigh_geom" type="capsule" size="0.08" fromto="0 0 0 -0.18 0 -0.2145"/>
          <body name="back_lower_shin" pos="-0.18 0 -0.2145">
            <joint name="back_lower_shin_joint" type="hinge" axis="0 -1 0" pos="0 0 0"/>
            <geom name="back_lower_shin_geom" type="capsule" size="0.08" fromto="0 0 0 0 0 -0.241"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="front_upper_thigh" joint="front_upper_thigh_joint"/>
    <motor name="front_upper_shin" joint="front_upper_shin_joint"/>
    <motor name="front_lower_thigh" joint="front_lower_thigh_joint"/>
    <motor name="front_lower_shin" joint="front_lower_shin_joint"/>
    <motor name="back_upper_thigh" joint="back_upper_thigh_joint"/>
    <motor name="back_upper_shin" joint="back_upper_shin_joint"/>
    <motor name="back_lower_thigh" joint="back_lower_thigh_joint"/>
    <motor name="back_lower_shin" joint="back_lower_shin_joint"/>
  </actuator>
</mujoco>
