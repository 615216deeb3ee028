<!-- The stronger hand servos of Humanoid-Bench's h1strong_pos.xml (docs/humanoid_bench.md §3),
     used by highbar_hard: kp 50 and force limit +-50 on every hand servo but WRJ2, which keeps
     kp 10, +-10. Included by h1strong.xml; the classes are those of shadow_servos.xml. -->
<mujoco model="shadow_servos_strong">
  <default>
    <default class="shadow_servo_WRJ2">
      <general gaintype="fixed" biastype="affine" gainprm="10" biasprm="0 -10 0" forcerange="-10 10"/>
    </default>
    <default class="shadow_servo_WRJ1">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_THJ5">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_THJ4">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_THJ3">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_THJ2">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_THJ1">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_J4">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_J3">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_LFJ5">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
    <default class="shadow_servo_J0">
      <general gaintype="fixed" biastype="affine" gainprm="50" biasprm="0 -50 0" forcerange="-50 50"/>
    </default>
  </default>
</mujoco>
