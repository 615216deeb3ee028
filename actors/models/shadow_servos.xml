<!-- The Shadow hand's position servos (docs/humanoid_bench.md §3; Menagerie's Shadow Hand E3M5 as
     Humanoid-Bench's h1hand_pos.xml includes it): force = kp (ctrl - q), clamped to +-forcerange; no
     damping term. One class per servo kind: wrist WRJ2/WRJ1, thumb THJ5..THJ1, knuckle J4, proximal
     J3, little-finger metacarpal LFJ5, and the J0 tendon (J1 + J2). Included by h1hand.xml. -->
<mujoco model="shadow_servos">
  <default>
    <default class="shadow_servo_WRJ2">
      <general gaintype="fixed" biastype="affine" gainprm="10" biasprm="0 -10 0" forcerange="-10 10"/>
    </default>
    <default class="shadow_servo_WRJ1">
      <general gaintype="fixed" biastype="affine" gainprm="8" biasprm="0 -8 0" forcerange="-5 5"/>
    </default>
    <default class="shadow_servo_THJ5">
      <general gaintype="fixed" biastype="affine" gainprm="0.4" biasprm="0 -0.4 0" forcerange="-3 3"/>
    </default>
    <default class="shadow_servo_THJ4">
      <general gaintype="fixed" biastype="affine" gainprm="1" biasprm="0 -1 0" forcerange="-2 2"/>
    </default>
    <default class="shadow_servo_THJ3">
      <general gaintype="fixed" biastype="affine" gainprm="0.5" biasprm="0 -0.5 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_THJ2">
      <general gaintype="fixed" biastype="affine" gainprm="1.5" biasprm="0 -1.5 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_THJ1">
      <general gaintype="fixed" biastype="affine" gainprm="1" biasprm="0 -1 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_J4">
      <general gaintype="fixed" biastype="affine" gainprm="1" biasprm="0 -1 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_J3">
      <general gaintype="fixed" biastype="affine" gainprm="1" biasprm="0 -1 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_LFJ5">
      <general gaintype="fixed" biastype="affine" gainprm="1" biasprm="0 -1 0" forcerange="-1 1"/>
    </default>
    <default class="shadow_servo_J0">
      <general gaintype="fixed" biastype="affine" gainprm="0.5" biasprm="0 -0.5 0" forcerange="-1 1"/>
    </default>
  </default>
</mujoco>
