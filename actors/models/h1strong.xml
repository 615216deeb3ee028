<!-- The h1hand with Humanoid-Bench's stronger hand servos (robots/h1strong_pos.xml;
     docs/humanoid_bench.md §3), the robot of highbar_hard: h1hand_body.xml with shadow_servos_strong.xml. -->
<mujoco model="h1strong">
  <include file="../models/shadow_servos_strong.xml"/>
  <include file="../models/h1hand_body.xml"/>
</mujoco>
