<!-- The built-in H1 in Humanoid-Bench's "hurdle" scene (envs/h1_pos_hurdle.xml). -->
<mujoco model="h1-hurdle">
  <!-- Newton, 100 iterations; Euler integration damps joints implicitly, as HB's eulerdamp;
       the linesearch is fixed at 50 iterations, as HB's ls_iterations: the same physics
       (docs/humanoid_bench.md §5). -->
  <option timestep="0.002" iterations="100" solver="Newton"/>
  <include file="floor.xml"/>
  <include file="../models/h1.xml"/>
  <include file="tasks/hurdle.xml"/>
  <keyframe>
    <key name="qpos0" qpos="0 0 0.98 1 0 0 0 0 0 -0.4 0.8 -0.4 0 0 -0.4 0.8 -0.4 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
