<!-- The project's H1 with two Shadow hands, 61 servos (docs/humanoid_bench.md §1: Humanoid-Bench's
     robots/h1hand_pos.xml), for MuJoCo 2.2.2 with no file outside the project. The model is
     h1hand_body.xml; this file picks the hand servo gains. Include paths are relative to the main
     file's directory, so ../models/ works from actors/scenes/ and from here. -->
<mujoco model="h1hand">
  <include file="../models/shadow_servos.xml"/>
  <include file="../models/h1hand_body.xml"/>
</mujoco>
