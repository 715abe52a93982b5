<!--
  Pole-balancing car, SI units: metres, kilograms, seconds, newtons.
  A four-wheeled car drives on a floor (wheel contact with friction, no rail) and carries a pole
  on a hinge on its top, as the robot of Bocsi & Csato (seed 001, Fig. 1(a)): "a car with a pole
  attached on the top". Masses and the pole follow the cart-pole (cartpole.xml): a 1.0 kg car
  (0.8 kg chassis, four 0.05 kg wheels), a 0.1 kg pole of length 1.0 m. Each wheel has a motor
  of at most 0.125 N m: on wheels of 0.05 m radius the four give at most 10 N of traction, the
  cart-pole's force.
  Physics at 100 Hz (timestep 0.01 s, implicit-fast Euler, which takes contacts well; the env's
  timestep argument sets another); the environment acts at 50 Hz (two physics steps per action).
-->
<mujoco model="polecar">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.01" integrator="implicitfast" gravity="0 0 -9.81"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient=".3 .3 .3" diffuse=".6 .6 .6"/>
  </visual>

  <default>
    <!-- only wheels touch the floor; the chassis and the pole collide with nothing -->
    <geom contype="0" conaffinity="0"/>
    <default class="wheel">
      <geom type="cylinder" size="0.05 0.015" mass="0.05" contype="1" conaffinity="1"
            friction="1.0 0.005 0.0001" material="wheel"/>
      <joint type="hinge" axis="0 1 0" damping="0.0005"/>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".5 .65 .8" rgb2=".05 .05 .1" width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1=".15 .2 .25" rgb2=".2 .25 .3" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="arena" rgba=".8 .2 .2 .4"/>
    <material name="car" rgba=".8 .45 .1 1"/>
    <material name="wheel" rgba=".15 .15 .15 1"/>
    <material name="pole" rgba=".2 .5 .8 1"/>
  </asset>

  <worldbody>
    <light name="light" pos="0 -2 4" dir="0 0.5 -1"/>
    <camera name="side" pos="0.3 -3 1.1" xyaxes="1 0 0 0 0.35 1" mode="fixed"/>
    <!-- the floor the wheels drive on; the arena is the square within +-2.4 m (marked at its edges) -->
    <geom name="floor" type="plane" size="4 4 .1" material="grid" contype="1" conaffinity="1" friction="1.0 0.005 0.0001"/>
    <geom name="edge_front" type="box" pos="0 2.4 0.001" size="2.4 0.01 0.001" material="arena"/>
    <geom name="edge_back" type="box" pos="0 -2.4 0.001" size="2.4 0.01 0.001" material="arena"/>
    <geom name="edge_left" type="box" pos="-2.4 0 0.001" size="0.01 2.4 0.001" material="arena"/>
    <geom name="edge_right" type="box" pos="2.4 0 0.001" size="0.01 2.4 0.001" material="arena"/>
    <!-- the car: its chassis rides 0.05 m above the wheel axles; it drives along x -->
    <body name="car" pos="0 0 0.05">
      <freejoint name="car"/>
      <geom name="chassis" type="box" pos="0 0 0.05" size="0.2 0.1 0.03" mass="0.8" material="car"/>
      <body name="wheel_fl" pos="0.15 0.12 0">
        <joint name="wheel_fl" class="wheel"/>
        <geom name="wheel_fl" class="wheel" euler="1.5708 0 0"/>
      </body>
      <body name="wheel_fr" pos="0.15 -0.12 0">
        <joint name="wheel_fr" class="wheel"/>
        <geom name="wheel_fr" class="wheel" euler="1.5708 0 0"/>
      </body>
      <body name="wheel_bl" pos="-0.15 0.12 0">
        <joint name="wheel_bl" class="wheel"/>
        <geom name="wheel_bl" class="wheel" euler="1.5708 0 0"/>
      </body>
      <body name="wheel_br" pos="-0.15 -0.12 0">
        <joint name="wheel_br" class="wheel"/>
        <geom name="wheel_br" class="wheel" euler="1.5708 0 0"/>
      </body>
      <!-- the pole: 0.1 kg, 1.0 m long, hinged on the chassis' top; it falls forward or backward -->
      <body name="pole" pos="0 0 0.08">
        <joint name="hinge" type="hinge" axis="0 1 0" damping="0"/>
        <geom name="pole" type="capsule" fromto="0 0 0  0 0 1.0" size="0.02" mass="0.1" material="pole"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- one torque command drives all four wheels: control in [-1, 1] times 0.125 N m each -->
    <motor name="wheel_fl" joint="wheel_fl" gear="0.125" ctrlrange="-1 1"/>
    <motor name="wheel_fr" joint="wheel_fr" gear="0.125" ctrlrange="-1 1"/>
    <motor name="wheel_bl" joint="wheel_bl" gear="0.125" ctrlrange="-1 1"/>
    <motor name="wheel_br" joint="wheel_br" gear="0.125" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
