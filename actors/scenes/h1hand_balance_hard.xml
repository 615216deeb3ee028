<!-- The built-in h1hand in Humanoid-Bench's "balance_hard" scene (envs/h1hand_pos_balance_hard.xml). -->
<mujoco model="h1hand-balance_hard">
  <!-- Newton, 100 iterations; Euler integration damps joints implicitly, as HB's eulerdamp;
       the linesearch is fixed at 50 iterations, as HB's ls_iterations: the same physics
       (docs/humanoid_bench.md §5). -->
  <option timestep="0.002" iterations="100" solver="Newton"/>
  <include file="floor.xml"/>
  <include file="../models/h1hand.xml"/>
  <include file="tasks/balance_hard.xml"/>
  <!-- qpos: base, legs, torso; left arm, wrist yaw, hand; right arm, wrist yaw, hand; objects. -->
  <keyframe>
    <key name="qpos0" qpos="-0.1 0 1.38 1 0 0 0 0 0 -0.4 0.8 -0.4 0 0 -0.4 0.8 -0.4 0
                       0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
                       0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
                       0 0 0.37 1 0 0 0 0 0 0.17 1 0 0 0"/>
  </keyframe>
</mujoco>
