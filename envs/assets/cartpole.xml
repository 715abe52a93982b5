<!--
  Pole-balancing car (cart-pole), SI units: metres, kilograms, seconds, newtons.
  The classic parameters of Barto, Sutton & Anderson (1983): a 1.0 kg cart on a rail,
  a 0.1 kg pole of length 1.0 m hinged on top of it, pushed by a force of at most 10 N.
  The rail spans +-2.4 m; end stops at +-2.5 m keep the cart on it in the swing-up task.
  Physics at 500 Hz (timestep 0.002 s) for the swing-up, whose cart runs into the end stops; the
  balance task replaces it with one RK4 step of 20 ms per action (envs/cartpole.py, PHYSICS). The
  environment acts at 50 Hz.
-->
<mujoco model="cartpole">
  <compiler angle="radian" autolimits="true"/>
  <!-- nothing collides (every geom has contype 0): collision detection is off, the same motion 10% faster -->
  <option timestep="0.002" integrator="RK4" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient=".3 .3 .3" diffuse=".6 .6 .6"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".5 .65 .8" rgb2=".05 .05 .1" width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1=".15 .2 .25" rgb2=".2 .25 .3" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="rail" rgba=".6 .6 .6 1"/>
    <material name="cart" rgba=".8 .45 .1 1"/>
    <material name="pole" rgba=".2 .5 .8 1"/>
  </asset>

  <worldbody>
    <light name="light" pos="0 -2 4" dir="0 0.5 -1"/>
    <camera name="side" pos="0 -5 1.3" xyaxes="1 0 0 0 0 1" mode="fixed"/>
    <!-- floor, for looks only: nothing collides in this model -->
    <geom name="floor" type="plane" pos="0 0 0" size="4 2 .1" material="grid" contype="0" conaffinity="0"/>
    <!-- the rail, 4.8 m long, 1 m above the floor -->
    <geom name="rail" type="capsule" fromto="-2.4 0 1  2.4 0 1" size="0.02" material="rail"
          contype="0" conaffinity="0" mass="0"/>
    <!-- the cart: 1.0 kg, slides along x; end stops at +-2.5 m -->
    <body name="cart" pos="0 0 1">
      <joint name="slider" type="slide" axis="1 0 0" range="-2.5 2.5" damping="0"/>
      <geom name="cart" type="box" size="0.2 0.1 0.08" mass="1.0" material="cart" contype="0" conaffinity="0"/>
      <!-- the pole: 0.1 kg, 1.0 m long, hinged at the cart's centre; angle 0 = upright -->
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" damping="0"/>
        <geom name="pole" type="capsule" fromto="0 0 0  0 0 1.0" size="0.02" mass="0.1" material="pole"
              contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- horizontal force on the cart: control in [-1, 1] times a 10 N gear -->
    <motor name="force" joint="slider" gear="10" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
