<!-- The built-in h1 on the floor of the stand scene with its base held by a support: a mocap body
     welded to the pelvis (EnvOptions::support; Env::MoveSupport moves it). Reference rollouts of a
     stable robot for the stabilizing reward (docs/reward.md, "Reference rollouts"). -->
<mujoco model="h1-supported">
  <option timestep="0.002" iterations="100" solver="Newton"/>
  <include file="floor.xml"/>
  <include file="../models/h1.xml"/>
  <worldbody>
    <body name="support" mocap="true" pos="0 0 0.98"/>
  </worldbody>
  <equality>
    <weld name="support" body1="support" body2="pelvis" relpose="0 0 0 1 0 0 0"/>
  </equality>
  <keyframe>
    <key name="qpos0" qpos="0 0 0.98 1 0 0 0 0 0 -0.4 0.8 -0.4 0 0 -0.4 0.8 -0.4 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
