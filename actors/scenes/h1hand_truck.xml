<!-- The built-in h1hand in Humanoid-Bench's "truck" scene (envs/h1hand_pos_truck.xml). The robot starts at x = 2 m. -->
<mujoco model="h1hand-truck">
  <!-- Newton, 100 iterations; Euler integration damps joints implicitly, as HB's eulerdamp;
       the linesearch is fixed at 50 iterations, as HB's ls_iterations: the same physics
       (docs/humanoid_bench.md §5). -->
  <option timestep="0.002" iterations="100" solver="Newton"/>
  <include file="floor.xml"/>
  <include file="../models/h1hand.xml"/>
  <include file="tasks/truck.xml"/>
  <!-- qpos: base, legs, torso; left arm, wrist yaw, hand; right arm, wrist yaw, hand; objects. -->
  <keyframe>
    <key name="qpos0" qpos="2 0 0.98 1 0 0 0 0 0 -0.4 0.8 -0.4 0 0 -0.4 0.8 -0.4 0
                       0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
                       0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
                       5 0 1.1 0.707105 -0.707108 0 0
                       5.1 0 1.3 0.706752 0 0 0.707462
                       5 0.35 1.3 0.707105 0.707108 0 0
                       5 -0.5 1.1 1 0 0 0
                       5.1 -0.6 1.4 1 0 0 0"/>
  </keyframe>
</mujoco>
