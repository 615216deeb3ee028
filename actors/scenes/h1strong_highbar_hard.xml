<!-- The built-in h1strong (h1hand with Humanoid-Bench's stronger hand servos) in Humanoid-Bench's
     "highbar_hard" scene (envs/h1strong_pos_highbar_hard.xml): the robot starts hanging from the bar
     with both hands closed around it, arms straight up (shoulder roll +-3.11), and the keyframe
     also holds that grasp as servo targets. -->
<mujoco model="h1strong-highbar_hard">
  <!-- Newton, 100 iterations; Euler integration damps joints implicitly, as HB's eulerdamp;
       the linesearch is fixed at 50 iterations, as HB's ls_iterations: the same physics
       (docs/humanoid_bench.md §5). -->
  <option timestep="0.002" iterations="100" solver="Newton"/>
  <include file="floor.xml"/>
  <include file="../models/h1strong.xml"/>
  <include file="tasks/highbar_hard.xml"/>
  <!-- qpos: base; legs; torso; left arm and wrist yaw; left hand; right arm and wrist yaw; right
       hand. ctrl (actuator order): legs and torso; left arm and wrist yaw; right arm and wrist yaw;
       left hand; right hand. -->
  <keyframe>
    <key name="qpos0"
         qpos="0.27 0 1.62 1 0 0 0
                 0 0 0 0 0 0 0 0 0 0
                 0
                 0 3.11 0 1.6 0
                 0.11 0.33 0 1.3 0.7 1.7 0 1.3 0.7 1.7 0 1.3 0.7 1.7 0.1 0 1.2 0.77 1.62 0.31 1.35 0.27 0.27 1.45
                 0 -3.11 0 1.6 0
                 0.11 0.33 0 1.3 0.7 1.7 0 1.3 0.7 1.7 0 1.3 0.7 1.7 0.1 0 1.2 0.77 1.62 0.31 1.35 0.27 0.27 1.45"
         ctrl="0 0 0 0 0 0 0 0 0 0 0
                 0 3.11 0 1.6 0
                 0 -3.11 0 1.6 0
                 0.11 0.33 1.05 1.22 0.209 0.698 1.57 0 1.57 2.5 0 1.57 2.5 0 1.57 2.5 0.785 0 1.57 2.5
                 0.11 0.33 1.05 1.22 0.209 0.698 1.57 0 1.57 2.5 0 1.57 2.5 0 1.57 2.5 0.785 0 1.57 2.5"/>
  </keyframe>
</mujoco>
