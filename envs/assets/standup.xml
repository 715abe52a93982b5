<!--
  Stand-up leg after Morimoto & Doya (2001): a planar robot of three links and two joints,
  SI units (metres, kilograms, seconds, newton-metres).
    foot/shank  0.25 m shank on a rigid 0.28 m foot (no ankle joint; heel 12 cm behind the ankle,
                toe 16 cm ahead), 0.8 kg together
    thigh       0.25 m, 0.8 kg, on the knee joint (flexion is negative: the thigh folds back)
    trunk       0.35 m to the top of the head, 1.6 kg, on the hip joint (flexion is positive;
                it folds down to 3.0 rad, onto the thigh)
  Root: the shank moves freely in the sagittal x-z plane (slide x, slide z, pitch hinge theta0).
  Motors: hip and knee torques at most 6 N m and 8 N m (control in [-1, 1] times the gear).
  Every body touches the floor (contacts with the floor only, none between the links).
  Physics at 250 Hz (timestep 4 ms); the environment acts at 50 Hz (frame_skip 5).
-->
<mujoco model="standup">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.004" gravity="0 0 -9.81"/>

  <default>
    <joint damping="0.05" armature="0.01"/>
    <geom contype="1" conaffinity="0" friction="1.0 0.01 0.001" condim="3"/>
  </default>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient=".3 .3 .3" diffuse=".6 .6 .6"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".5 .65 .8" rgb2=".05 .05 .1" width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1=".15 .2 .25" rgb2=".2 .25 .3" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="shank" rgba=".8 .45 .1 1"/>
    <material name="thigh" rgba=".2 .5 .8 1"/>
    <material name="trunk" rgba=".3 .7 .3 1"/>
  </asset>

  <worldbody>
    <light name="light" pos="0 -2 3" dir="0 0.6 -1"/>
    <camera name="side" pos="0 -2.2 0.45" xyaxes="1 0 0 0 0 1" mode="fixed"/>
    <!-- the floor: the only thing the links collide with -->
    <geom name="floor" type="plane" pos="0 0 0" size="3 1 .1" material="grid" contype="1" conaffinity="1"/>
    <!-- foot/shank: the ankle is 2 cm above the sole; the heel 12 cm behind it, the toe 16 cm ahead;
         the shank's capsule ends 5 mm above the sole, so that the robot stands on its flat foot -->
    <body name="shank" pos="0 0 0.02">
      <joint name="rootx" type="slide" axis="1 0 0" damping="0" armature="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" damping="0" armature="0"/>
      <joint name="pitch" type="hinge" axis="0 1 0" damping="0" armature="0"/>
      <geom name="foot" type="box" pos="0.02 0 -0.01" size="0.14 0.05 0.01" mass="0.2" material="shank"/>
      <geom name="shank" type="capsule" fromto="0 0 0.01  0 0 0.25" size="0.025" mass="0.6" material="shank"/>
      <!-- thigh: 0.25 m from knee to hip -->
      <body name="thigh" pos="0 0 0.25">
        <joint name="knee" type="hinge" axis="0 1 0" range="-2.6 0"/>
        <geom name="thigh" type="capsule" fromto="0 0 0  0 0 0.25" size="0.025" mass="0.8" material="thigh"/>
        <!-- trunk: 0.31 m from hip to the head's centre, head radius 4 cm -->
        <body name="trunk" pos="0 0 0.25">
          <joint name="hip" type="hinge" axis="0 1 0" range="-0.5 3.0"/>
          <geom name="trunk" type="capsule" fromto="0 0 0  0 0 0.31" size="0.03" mass="1.2" material="trunk"/>
          <geom name="head" type="sphere" pos="0 0 0.31" size="0.04" mass="0.4" material="trunk"/>
          <site name="head" pos="0 0 0.31" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="hip" joint="hip" gear="6" ctrlrange="-1 1"/>
    <motor name="knee" joint="knee" gear="8" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
