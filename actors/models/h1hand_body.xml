<!--
  The project's H1 with dexterous hands ("h1hand") for MuJoCo 2.2.2: everything but the gains of the
  hand servos, which come from shadow_servos.xml (h1hand.xml) or shadow_servos_strong.xml
  (h1strong.xml). Scenes include h1hand.xml or h1strong.xml, never this file alone.

  The H1 part is the built-in H1 of h1.xml (same bodies, inertias, joints, servos and fitted collision
  primitives; tests/actors/models/h1hand_test.cc checks that the two agree). Added, as in
  Humanoid-Bench's robots/h1hand_pos.xml (MIT) and MuJoCo Menagerie's Shadow Hand E3M5 (Apache-2.0)
  that it includes (docs/humanoid_bench.md §1): a wrist-yaw joint and servo on each forearm (body
  left_hand / right_hand, 0.169 m along the elbow link), and on it a Shadow hand without its
  forearm: 24 joints (WRJ2, WRJ1, 4 fingers, thumb), the J1 + J2 joints of FF, MF, RF and LF coupled
  by fixed tendons J0, and 20 position servos. Joints, ranges, damping, armature, friction loss,
  masses, inertias, contact parameters and the hand's primitive collision geoms are the reference's;
  the distal phalanges, which the reference collides as meshes, are capsules fitted to contain every
  vertex of f_distal_pst.obj / th_distal_pst.obj. The primitives are what is drawn, so the model
  needs no file outside the project. The geom after each "fit" marker is written by

    flam-fit-collision --meshes <humanoid_bench>/assets/h1/assets
        --meshes <humanoid_bench>/assets/shadow_hand_menagerie/assets
        --model actors/models/h1hand_body.xml --write

  qpos order differs from actuator order (docs/humanoid_bench.md §2): qpos runs left arm, left
  wrist yaw, left hand, right arm, right wrist yaw, right hand; actuators run the 21 arm and body
  servos (left wrist yaw at 15, right at 20), then the 20 left-hand servos, then the 20 right-hand
  ones.
--><mujoco model="h1hand_body">
  <compiler angle="radian" autolimits="true"/>
  <!-- MuJoCo 2.2.2 preallocates 100 contacts and 500 constraint rows and drops the rest (with a
       warning); MuJoCo 3, which Humanoid-Bench targets, allocates as needed. The 48 finger and wrist
       joints' friction loss alone takes 48 rows, and a fallen robot with both hands on a package or
       a table overflows the defaults, so raise them (the memory of 2.2.2's stack grows with njmax
       squared: ~50 MB per mjData here). -->
  <size nconmax="200" njmax="1000"/>

  <default>
    <default class="h1">
      <joint damping="1" armature="0.1"/>
      <site size="0.001" rgba="0.5 0.5 0.5 0.3" group="4"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" material="h1_black"/>
      </default>
      <default class="collision">
        <geom group="1" mass="0" density="0" material="h1_grey"/>
      </default>
      <default class="hip">
        <general gaintype="fixed" biastype="affine" gainprm="200" biasprm="0 -200 -5"
                 forcerange="-200 200"/>
      </default>
      <default class="knee">
        <general gaintype="fixed" biastype="affine" gainprm="300" biasprm="0 -300 -6"
                 forcerange="-300 300"/>
      </default>
      <default class="ankle">
        <general gaintype="fixed" biastype="affine" gainprm="40" biasprm="0 -40 -2"
                 forcerange="-40 40"/>
      </default>
      <default class="torso">
        <general gaintype="fixed" biastype="affine" gainprm="300" biasprm="0 -300 -6"
                 forcerange="-200 200"/>
      </default>
      <default class="shoulder1">
        <general gaintype="fixed" biastype="affine" gainprm="100" biasprm="0 -100 -2"
                 forcerange="-40 40"/>
      </default>
      <default class="shoulder2">
        <general gaintype="fixed" biastype="affine" gainprm="100" biasprm="0 -100 -2"
                 forcerange="-18 18"/>
      </default>
      <default class="elbow">
        <general gaintype="fixed" biastype="affine" gainprm="100" biasprm="0 -100 -2"
                 forcerange="-18 18"/>
      </default>
      <default class="wrist_yaw">
        <general gaintype="fixed" biastype="affine" gainprm="100" biasprm="0 -100 -2"
                 forcerange="-18 18"/>
      </default>
    </default>
    <!-- The Shadow hand (Menagerie's left_hand / right_hand classes): finger joints, wrist joints,
         and the soft contact of its plastic parts. -->
    <default class="shadow">
      <joint damping="0.05" armature="0.0002" frictionloss="0.01"/>
      <default class="shadow_wrist">
        <joint damping="0.5"/>
      </default>
      <default class="shadow_collision">
        <geom group="1" material="shadow_grey" solimp="0.5 0.99 0.0001" solref="0.005 1"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="h1_black" rgba="0.1 0.1 0.1 1"/>
    <material name="h1_grey" rgba="0.35 0.35 0.38 1"/>
    <material name="shadow_grey" rgba="0.16 0.16 0.16 1"/>
  </asset>

  <worldbody>
    <body name="pelvis" pos="0 0 2.7" childclass="h1">
      <site name="com" pos="0 0 0" rgba="1 0 0 0" size="0.01"/>
      <camera name="cam_default" pos="2 3 0.8" mode="trackcom" xyaxes="-1 0.5 0 -0.2 -0.2 1"/>
      <camera name="cam_maze" pos="3 3 3" mode="trackcom" xyaxes="-0.5 0.5 0 -0.4 -0.4 1"/>
      <camera name="cam_tabletop" pos="2.5 2 1.5" mode="trackcom" xyaxes="-0.5 0.5 0 -0.4 -0.4 1"/>
      <camera name="cam_hurdle" pos="-3 3 3" mode="trackcom" xyaxes="-0.5 -0.5 0 0.4 -0.4 1"/>
      <camera name="cam_basketball" pos="-1.8 3.5 3" mode="trackcom" xyaxes="-0.4 -0.5 0 0.4 -0.4 1"/>
      <camera name="cam_hand_visible" pos="-1.5 1.5 0.5" mode="trackcom" xyaxes="-0.8 -1 0 0 -0.3 1"/>
      <camera name="cam_inhand" pos="1.5 1.5 0.5" mode="trackcom" xyaxes="-1 0.8 0 0 -0.3 1"/>
      <inertial pos="-0.0002 4e-05 -0.04522" quat="0.498303 0.499454 -0.500496 0.501741" mass="5.39"
                diaginertia="0.0490211 0.0445821 0.00824619"/>
      <freejoint name="free_base"/>
      <!-- fit mesh="pelvis" type="box" -->
      <geom class="collision" type="box" size="0.0691 0.1536 0.0464" pos="0 0 -0.0385"/>
      <body name="left_hip_yaw_link" pos="0 0.0875 -0.1742">
        <inertial pos="-0.04923 0.0001 0.0072" quat="0.69699 0.219193 0.233287 0.641667" mass="2.244"
                  diaginertia="0.00304494 0.00296885 0.00189201"/>
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.43 0.43"/>
        <geom class="collision" type="cylinder" size="0.06 0.035" pos="-0.067 0 0"
              quat="0.707123 0 0.70709 0"/>
        <body name="left_hip_roll_link" pos="0.039468 0 0">
          <inertial pos="-0.0058 -0.00319 -9e-05" quat="0.0438242 0.70721 -0.0729075 0.701867"
                    mass="2.232" diaginertia="0.00243264 0.00225325 0.00205492"/>
          <joint name="left_hip_roll" axis="1 0 0" range="-0.43 0.43"/>
          <!-- fit mesh="left_hip_roll_link" type="capsule" -->
          <geom class="collision" type="capsule" size="0.0661 0.0256" pos="-0.0265 -0.0046 0" quat="0.5 0.5 0.5 0.5"/>
          <body name="left_hip_pitch_link" pos="0 0.11536 0">
            <inertial pos="0.00746 -0.02346 -0.08193" quat="0.979828 0.0513522 -0.0169854 -0.192382"
                      mass="4.152" diaginertia="0.0829503 0.0821457 0.00510909"/>
            <joint name="left_hip_pitch" axis="0 1 0" range="-3.14 2.53"/>
            <!-- fit mesh="left_hip_pitch_link" type="capsule cylinder" split="z -0.055" -->
            <geom class="collision" type="capsule" size="0.0544 0.1757" pos="0.0173 -0.0096 -0.2319"/>
            <geom class="collision" type="cylinder" size="0.0695 0.0623" pos="0.0062 -0.0322 -0.0056" quat="0.5 -0.5 -0.5 -0.5"/>
            <body name="left_knee_link" pos="0 0 -0.4">
              <inertial pos="-0.00136 -0.00512 -0.1384" quat="0.626132 -0.034227 -0.0416277 0.777852"
                        mass="1.721" diaginertia="0.0125237 0.0123104 0.0019428"/>
              <joint name="left_knee" axis="0 1 0" range="-0.26 2.05"/>
              <!-- fit mesh="left_knee_link" type="capsule" -->
              <geom class="collision" type="capsule" size="0.0618 0.1934" pos="-0.0057 -0.0044 -0.1973"/>
              <body name="left_ankle_link" pos="0 0 -0.4">
                <inertial pos="0.048568 0 -0.045609" quat="0.489385 0.510394 0.510394 0.489385"
                          mass="0.552448" diaginertia="0.00362 0.00355701 0.000149987"/>
                <joint name="left_ankle" axis="0 1 0" range="-0.87 0.52"/>
                <site name="left_foot" pos="0 0 -0.05" rgba="0 1 0 1" size="0.001"/>
                <!-- fit mesh="left_ankle_link" type="box" -->
                <geom class="collision" type="box" size="0.1502 0.0151 0.0406" pos="0.05 0 -0.0295"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_yaw_link" pos="0 -0.0875 -0.1742">
        <inertial pos="-0.04923 -0.0001 0.0072" quat="0.641667 0.233287 0.219193 0.69699" mass="2.244"
                  diaginertia="0.00304494 0.00296885 0.00189201"/>
        <joint name="right_hip_yaw" axis="0 0 1" range="-0.43 0.43"/>
        <geom class="collision" type="cylinder" size="0.06 0.035" pos="-0.067 0 0"
              quat="0.707123 0 0.70709 0"/>
        <body name="right_hip_roll_link" pos="0.039468 0 0">
          <inertial pos="-0.0058 0.00319 -9e-05" quat="-0.0438242 0.70721 0.0729075 0.701867"
                    mass="2.232" diaginertia="0.00243264 0.00225325 0.00205492"/>
          <joint name="right_hip_roll" axis="1 0 0" range="-0.43 0.43"/>
          <!-- fit mesh="right_hip_roll_link" type="capsule" -->
          <geom class="collision" type="capsule" size="0.0661 0.0256" pos="-0.0265 0.0046 0" quat="0.5 0.5 0.5 0.5"/>
          <body name="right_hip_pitch_link" pos="0 -0.11536 0">
            <inertial pos="0.00746 0.02346 -0.08193" quat="0.979828 -0.0513522 -0.0169854 0.192382"
                      mass="4.152" diaginertia="0.0829503 0.0821457 0.00510909"/>
            <joint name="right_hip_pitch" axis="0 1 0" range="-3.14 2.53"/>
            <!-- fit mesh="right_hip_pitch_link" type="capsule cylinder" split="z -0.055" -->
            <geom class="collision" type="capsule" size="0.0544 0.1757" pos="0.0172 0.0096 -0.2319"/>
            <geom class="collision" type="cylinder" size="0.0695 0.0623" pos="0.0062 0.0322 -0.0056" quat="0.5 -0.5 -0.5 -0.5"/>
            <body name="right_knee_link" pos="0 0 -0.4">
              <inertial pos="-0.00136 0.00512 -0.1384" quat="0.777852 -0.0416277 -0.034227 0.626132"
                        mass="1.721" diaginertia="0.0125237 0.0123104 0.0019428"/>
              <joint name="right_knee" axis="0 1 0" range="-0.26 2.05"/>
              <!-- fit mesh="right_knee_link" type="capsule" -->
              <geom class="collision" type="capsule" size="0.0618 0.1934" pos="-0.0057 0.0044 -0.1973"/>
              <body name="right_ankle_link" pos="0 0 -0.4">
                <inertial pos="0.048568 0 -0.045609" quat="0.489385 0.510394 0.510394 0.489385"
                          mass="0.552448" diaginertia="0.00362 0.00355701 0.000149987"/>
                <joint name="right_ankle" axis="0 1 0" range="-0.87 0.52"/>
                <site name="right_foot" pos="0 0 -0.05" rgba="0 1 0 1" size="0.001"/>
                <!-- fit mesh="right_ankle_link" type="box" -->
                <geom class="collision" type="box" size="0.1502 0.0151 0.0406" pos="0.05 0 -0.0295"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="torso_link">
        <site name="left_eye" pos="0.1 0.03 0.65" rgba="1 1 1 1" size="0.01" zaxis="1 0 0" group="1"/>
        <camera name="left_eye_camera" pos="0.1 0.03 0.65" xyaxes="0 -1 0 0 0 1"/>
        <site name="right_eye" pos="0.1 -0.03 0.65" rgba="1 1 1 1" size="0.01" zaxis="1 0 0" group="1"/>
        <camera name="right_eye_camera" pos="0.1 -0.03 0.65" xyaxes="0 -1 0 0 0 1"/>
        <inertial pos="0.000489 0.002797 0.20484" quat="0.999989 -0.00130808 -0.00282289 -0.00349105"
                  mass="17.789" diaginertia="0.487315 0.409628 0.127837"/>
        <joint name="torso" axis="0 0 1" range="-2.35 2.35"/>
        <!-- fit mesh="torso_link" type="box capsule box" split="z 0.35 0.5" -->
        <geom class="collision" type="box" size="0.0731 0.1051 0.175" pos="0 0 0.1748"/>
        <geom class="collision" type="capsule" size="0.0968 0.0799" pos="-0.0002 0 0.4155" quat="0.5 -0.5 -0.5 -0.5"/>
        <geom class="collision" type="box" size="0.1278 0.0727 0.0799" pos="0.0416 -0.0001 0.6259" quat="0.728427 -0.00711 -0.685072 -0.004506"/>
        <site name="head" size="0.01" pos="0 0 0.7" rgba="1 1 1 1"/>
        <site name="imu" size="0.01" pos="-0.04452 -0.01891 0.27756"/>
        <body name="left_shoulder_pitch_link" pos="0.0055 0.15535 0.42999" quat="0.976296 0.216438 0 0">
          <inertial pos="0.005045 0.053657 -0.015715" quat="0.814858 0.579236 -0.0201072 -0.00936488"
                    mass="1.033" diaginertia="0.00129936 0.000987113 0.000858198"/>
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-2.87 2.87"/>
          <!-- fit mesh="left_shoulder_pitch_link" type="box" -->
          <geom class="collision" type="box" size="0.035 0.0526 0.0519" pos="-0.0028 0.0525 -0.0132"/>
          <body name="left_shoulder_roll_link" pos="-0.0055 0.0565 -0.0165" quat="0.976296 -0.216438 0 0">
            <inertial pos="0.000679 0.00115 -0.094076" quat="0.732491 0.00917179 0.0766656 0.676384"
                      mass="0.793" diaginertia="0.00170388 0.00158256 0.00100336"/>
            <joint name="left_shoulder_roll" axis="1 0 0" range="-0.34 3.11"/>
            <!-- fit mesh="left_shoulder_roll_link" type="cylinder" -->
            <geom class="collision" type="cylinder" size="0.0487 0.0869" pos="0 0 -0.0528"/>
            <body name="left_shoulder_yaw_link" pos="0 0 -0.1343">
              <inertial pos="0.01365 0.002767 -0.16266" quat="0.703042 -0.0331229 -0.0473362 0.708798"
                        mass="0.839" diaginertia="0.00408038 0.00370367 0.000622687"/>
              <joint name="left_shoulder_yaw" axis="0 0 1" range="-1.3 4.45"/>
              <!-- fit mesh="left_shoulder_yaw_link" type="box" -->
              <geom class="collision" type="box" size="0.0487 0.0301 0.1233" pos="0.0185 0 -0.1231"/>
              <body name="left_elbow_link" pos="0.0185 0 -0.198">
                <inertial pos="0.15908 -0.000144 -0.015776" quat="0.0765232 0.720327 0.0853116 0.684102"
                          mass="0.669" diaginertia="0.00601829 0.00600579 0.000408305"/>
                <joint name="left_elbow" axis="0 1 0" range="-1.25 2.61"/>
                <!-- fit mesh="left_elbow_link" type="capsule" -->
                <geom class="collision" type="capsule" size="0.0467 0.1363" pos="0.1337 0.001 -0.0082" quat="0.065717 0.724607 0.072557 0.682174"/>
                <site name="left_hand" pos="0.31 0 -0.01" rgba="0 1 0 1" size="0.01"/>
                <!-- The wrist-yaw link: the forearm end turned by quat (0 1 0 1), its z axis along the
                     elbow link's x axis. -->
                <body name="left_hand" pos="0.169 0 -0.02912" quat="0 1 0 1">
                  <inertial mass="0.001" pos="0 0 0.001" diaginertia="1e-05 1e-05 1e-05"/>
                  <joint name="left_wrist_yaw" axis="0 0 1" range="-0.15 1.57"/>
                  <body name="lh_wrist" pos="0.01 0 0.15301" quat="1 0 0 1" childclass="shadow">
                    <inertial mass="0.1" pos="0 0 0.029" quat="0.5 0.5 0.5 0.5" diaginertia="6.4e-05 4.38e-05 3.5e-05"/>
                    <joint name="lh_WRJ2" class="shadow_wrist" axis="0 -1 0" range="-0.523599 0.174533"/>
                    <geom class="shadow_collision" type="cylinder" size="0.011 0.005" pos="0.026 0 0.034" quat="1 0 1 0"/>
                    <geom class="shadow_collision" type="cylinder" size="0.011 0.005" pos="-0.031 0 0.034" quat="1 0 1 0"/>
                    <geom class="shadow_collision" type="box" size="0.0135 0.009 0.005" pos="0.021 0 0.011" quat="-0.923879 0 0.382684 0"/>
                    <geom class="shadow_collision" type="box" size="0.0135 0.009 0.005" pos="-0.026 0 0.01" quat="-0.923879 0 -0.382684 0"/>
                    <body name="lh_palm" pos="0 0 0.034">
                      <inertial mass="0.3" pos="0 0 0.035" quat="1 0 0 1" diaginertia="0.0005287 0.0003581 0.000191"/>
                      <joint name="lh_WRJ1" class="shadow_wrist" axis="1 0 0" range="-0.698132 0.488692"/>
                      <geom class="shadow_collision" type="box" size="0.031 0.0035 0.049" pos="-0.011 0.0085 0.038"/>
                      <geom class="shadow_collision" type="box" size="0.018 0.0085 0.049" pos="0.002 -0.0035 0.038"/>
                      <geom class="shadow_collision" type="box" size="0.013 0.0085 0.005" pos="-0.029 -0.0035 0.082"/>
                      <geom class="shadow_collision" type="box" size="0.013 0.007 0.009" pos="-0.0265 -0.001 0.07" quat="0.987241 0.0990545 0.0124467 -0.124052"/>
                      <geom class="shadow_collision" type="box" size="0.0105 0.0135 0.0112" pos="-0.0315 -0.0085 0.001"/>
                      <geom class="shadow_collision" type="box" size="0.011 0.0025 0.015" pos="-0.0125 -0.015 0.004" quat="-0.971338 0 0 -0.237703"/>
                      <geom class="shadow_collision" type="box" size="0.009 0.012 0.002" pos="-0.011 0 0.089"/>
                      <geom class="shadow_collision" type="box" size="0.01 0.012 0.02" pos="0.03 0 0.009"/>
                      <body name="lh_ffknuckle" pos="-0.033 0 0.095">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="lh_FFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="lh_ffproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="lh_FFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="lh_ffmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="lh_FFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="lh_ffdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="lh_FFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="lh_mfknuckle" pos="-0.011 0 0.099">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="lh_MFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="lh_mfproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="lh_MFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="lh_mfmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="lh_MFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="lh_mfdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="lh_MFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="lh_rfknuckle" pos="0.011 0 0.095">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="lh_RFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="lh_rfproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="lh_RFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="lh_rfmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="lh_RFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="lh_rfdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="lh_RFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="lh_lfmetacarpal" pos="0.033 0 0.02071">
                        <inertial mass="0.03" pos="0 0 0.04" quat="1 0 0 1" diaginertia="1.638e-05 1.45e-05 4.272e-06"/>
                        <joint name="lh_LFJ5" axis="0.573576 0 -0.819152" range="0 0.785398"/>
                        <geom class="shadow_collision" type="box" size="0.011 0.012 0.025" pos="-0.002 0 0.033"/>
                        <body name="lh_lfknuckle" pos="0 0 0.06579">
                          <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                          <joint name="lh_LFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
                          <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                          <body name="lh_lfproximal">
                            <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                            <joint name="lh_LFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                            <body name="lh_lfmiddle" pos="0 0 0.045">
                              <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                              <joint name="lh_LFJ2" axis="1 0 0" range="0 1.5708"/>
                              <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                              <body name="lh_lfdistal" pos="0 0 0.025">
                                <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                                <joint name="lh_LFJ1" axis="1 0 0" range="0 1.5708"/>
                                <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                                <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="lh_thbase" pos="-0.034 -0.00858 0.029" quat="0 -0.382683 0 0.92388">
                        <inertial mass="0.01" pos="0 0 0" diaginertia="1.6e-07 1.6e-07 1.6e-07"/>
                        <joint name="lh_THJ5" axis="0 0 1" range="-1.0472 1.0472"/>
                        <geom class="shadow_collision" type="sphere" size="0.013"/>
                        <body name="lh_thproximal">
                          <inertial mass="0.04" pos="0 0 0.019" diaginertia="1.36e-05 1.36e-05 3.13e-06"/>
                          <joint name="lh_THJ4" axis="-1 0 0" range="0 1.22173"/>
                          <geom class="shadow_collision" type="capsule" size="0.0105 0.009" pos="0 0 0.02"/>
                          <body name="lh_thhub" pos="0 0 0.038">
                            <inertial mass="0.005" pos="0 0 0" diaginertia="1e-06 1e-06 3e-07"/>
                            <joint name="lh_THJ3" axis="-1 0 0" range="-0.20944 0.20944"/>
                            <geom class="shadow_collision" type="sphere" size="0.011"/>
                            <body name="lh_thmiddle">
                              <inertial mass="0.02" pos="0 0 0.016" diaginertia="5.1e-06 5.1e-06 1.21e-06"/>
                              <joint name="lh_THJ2" axis="0 -1 0" range="-0.698132 0.698132"/>
                              <geom class="shadow_collision" type="capsule" size="0.009 0.009" pos="0 0 0.012"/>
                              <geom class="shadow_collision" type="sphere" size="0.01" pos="0 0 0.03"/>
                              <body name="lh_thdistal" pos="0 0 0.032" quat="1 0 0 -1">
                                <inertial mass="0.017" pos="0 0 0.0145588" quat="1 0 0 1" diaginertia="2.37794e-06 2.27794e-06 1e-06"/>
                                <joint name="lh_THJ1" axis="1 0 0" range="-0.261799 1.5708"/>
                                <!-- fit mesh="th_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                                <geom class="shadow_collision" type="capsule" size="0.0113 0.0095" pos="0 0.0003 0.017"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="right_shoulder_pitch_link" pos="0.0055 -0.15535 0.42999" quat="0.976296 -0.216438 0 0">
          <inertial pos="0.005045 -0.053657 -0.015715" quat="0.579236 0.814858 0.00936488 0.0201072"
                    mass="1.033" diaginertia="0.00129936 0.000987113 0.000858198"/>
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-2.87 2.87"/>
          <!-- fit mesh="right_shoulder_pitch_link" type="box" -->
          <geom class="collision" type="box" size="0.035 0.0526 0.0519" pos="-0.0028 -0.0525 -0.0132"/>
          <body name="right_shoulder_roll_link" pos="-0.0055 -0.0565 -0.0165" quat="0.976296 0.216438 0 0">
            <inertial pos="0.000679 -0.00115 -0.094076" quat="0.676384 0.0766656 0.00917179 0.732491"
                      mass="0.793" diaginertia="0.00170388 0.00158256 0.00100336"/>
            <joint name="right_shoulder_roll" axis="1 0 0" range="-3.11 0.34"/>
            <!-- fit mesh="right_shoulder_roll_link" type="cylinder" -->
            <geom class="collision" type="cylinder" size="0.0487 0.0869" pos="0 0 -0.0528"/>
            <body name="right_shoulder_yaw_link" pos="0 0 -0.1343">
              <inertial pos="0.01365 -0.002767 -0.16266" quat="0.708798 -0.0473362 -0.0331229 0.703042"
                        mass="0.839" diaginertia="0.00408038 0.00370367 0.000622687"/>
              <joint name="right_shoulder_yaw" axis="0 0 1" range="-4.45 1.3"/>
              <!-- fit mesh="right_shoulder_yaw_link" type="box" -->
              <geom class="collision" type="box" size="0.0487 0.0301 0.1233" pos="0.0185 0 -0.1231"/>
              <body name="right_elbow_link" pos="0.0185 0 -0.198">
                <inertial pos="0.15908 0.000144 -0.015776" quat="-0.0765232 0.720327 -0.0853116 0.684102"
                          mass="0.669" diaginertia="0.00601829 0.00600579 0.000408305"/>
                <joint name="right_elbow" axis="0 1 0" range="-1.25 2.61"/>
                <!-- fit mesh="right_elbow_link" type="capsule" -->
                <geom class="collision" type="capsule" size="0.0467 0.1363" pos="0.1338 -0.001 -0.0081" quat="0.047572 -0.72608 0.053332 -0.683887"/>
                <site name="right_hand" pos="0.31 0 -0.01" rgba="0 1 0 1" size="0.01"/>
                <body name="right_hand" pos="0.169 0 -0.02912" quat="0 1 0 1">
                  <inertial mass="0.001" pos="0 0 0.001" diaginertia="1e-05 1e-05 1e-05"/>
                  <joint name="right_wrist_yaw" axis="0 0 -1" range="-0.15 1.57"/>
                  <body name="rh_wrist" pos="0.01 0 0.15301" quat="1 0 0 1" childclass="shadow">
                    <inertial mass="0.1" pos="0 0 0.029" quat="0.5 0.5 0.5 0.5" diaginertia="6.4e-05 4.38e-05 3.5e-05"/>
                    <joint name="rh_WRJ2" class="shadow_wrist" axis="0 1 0" range="-0.523599 0.174533"/>
                    <geom class="shadow_collision" type="cylinder" size="0.011 0.005" pos="-0.026 0 0.034" quat="1 0 1 0"/>
                    <geom class="shadow_collision" type="cylinder" size="0.011 0.005" pos="0.031 0 0.034" quat="1 0 1 0"/>
                    <geom class="shadow_collision" type="box" size="0.0135 0.009 0.005" pos="-0.021 0 0.011" quat="0.923879 0 0.382684 0"/>
                    <geom class="shadow_collision" type="box" size="0.0135 0.009 0.005" pos="0.026 0 0.01" quat="0.923879 0 -0.382684 0"/>
                    <body name="rh_palm" pos="0 0 0.034">
                      <inertial mass="0.3" pos="0 0 0.035" quat="1 0 0 1" diaginertia="0.0005287 0.0003581 0.000191"/>
                      <joint name="rh_WRJ1" class="shadow_wrist" axis="1 0 0" range="-0.698132 0.488692"/>
                      <geom class="shadow_collision" type="box" size="0.031 0.0035 0.049" pos="0.011 0.0085 0.038"/>
                      <geom class="shadow_collision" type="box" size="0.018 0.0085 0.049" pos="-0.002 -0.0035 0.038"/>
                      <geom class="shadow_collision" type="box" size="0.013 0.0085 0.005" pos="0.029 -0.0035 0.082"/>
                      <geom class="shadow_collision" type="box" size="0.013 0.007 0.009" pos="0.0265 -0.001 0.07" quat="0.987241 0.0990545 0.0124467 0.124052"/>
                      <geom class="shadow_collision" type="box" size="0.0105 0.0135 0.012" pos="0.0315 -0.0085 0.001"/>
                      <geom class="shadow_collision" type="box" size="0.011 0.0025 0.015" pos="0.0125 -0.015 0.004" quat="0.971338 0 0 -0.237703"/>
                      <geom class="shadow_collision" type="box" size="0.009 0.012 0.002" pos="0.011 0 0.089"/>
                      <geom class="shadow_collision" type="box" size="0.01 0.012 0.02" pos="-0.03 0 0.009"/>
                      <body name="rh_ffknuckle" pos="0.033 0 0.095">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="rh_FFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="rh_ffproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="rh_FFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="rh_ffmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="rh_FFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="rh_ffdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="rh_FFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="rh_mfknuckle" pos="0.011 0 0.099">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="rh_MFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="rh_mfproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="rh_MFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="rh_mfmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="rh_MFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="rh_mfdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="rh_MFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="rh_rfknuckle" pos="-0.011 0 0.095">
                        <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                        <joint name="rh_RFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
                        <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                        <body name="rh_rfproximal">
                          <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                          <joint name="rh_RFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                          <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                          <body name="rh_rfmiddle" pos="0 0 0.045">
                            <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                            <joint name="rh_RFJ2" axis="1 0 0" range="0 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                            <body name="rh_rfdistal" pos="0 0 0.025">
                              <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                              <joint name="rh_RFJ1" axis="1 0 0" range="0 1.5708"/>
                              <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                              <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="rh_lfmetacarpal" pos="-0.033 0 0.02071">
                        <inertial mass="0.03" pos="0 0 0.04" quat="1 0 0 1" diaginertia="1.638e-05 1.45e-05 4.272e-06"/>
                        <joint name="rh_LFJ5" axis="0.573576 0 0.819152" range="0 0.785398"/>
                        <geom class="shadow_collision" type="box" size="0.011 0.012 0.025" pos="0.002 0 0.033"/>
                        <body name="rh_lfknuckle" pos="0 0 0.06579">
                          <inertial mass="0.008" pos="0 0 0" quat="0.5 0.5 -0.5 0.5" diaginertia="3.2e-07 2.6e-07 2.6e-07"/>
                          <joint name="rh_LFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
                          <geom class="shadow_collision" type="cylinder" size="0.009 0.009" quat="1 0 1 0"/>
                          <body name="rh_lfproximal">
                            <inertial mass="0.03" pos="0 0 0.0225" quat="1 0 0 1" diaginertia="1e-05 9.8e-06 1.8e-06"/>
                            <joint name="rh_LFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
                            <geom class="shadow_collision" type="capsule" size="0.009 0.02" pos="0 0 0.025"/>
                            <body name="rh_lfmiddle" pos="0 0 0.045">
                              <inertial mass="0.017" pos="0 0 0.0125" quat="1 0 0 1" diaginertia="2.7e-06 2.6e-06 8.7e-07"/>
                              <joint name="rh_LFJ2" axis="1 0 0" range="0 1.5708"/>
                              <geom class="shadow_collision" type="capsule" size="0.009 0.0125" pos="0 0 0.0125"/>
                              <body name="rh_lfdistal" pos="0 0 0.025">
                                <inertial mass="0.013" pos="0 0 0.0130769" quat="1 0 0 1" diaginertia="1.28092e-06 1.12092e-06 5.3e-07"/>
                                <joint name="rh_LFJ1" axis="1 0 0" range="0 1.5708"/>
                                <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                                <geom class="shadow_collision" type="capsule" size="0.0094 0.0082" pos="-0.0001 0.0006 0.0156" quat="0.999253 -0.038069 -0.003356 -0.00571"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="rh_thbase" pos="0.034 -0.00858 0.029" quat="0.92388 0 0.382683 0">
                        <inertial mass="0.01" pos="0 0 0" diaginertia="1.6e-07 1.6e-07 1.6e-07"/>
                        <joint name="rh_THJ5" axis="0 0 -1" range="-1.0472 1.0472"/>
                        <geom class="shadow_collision" type="sphere" size="0.013"/>
                        <body name="rh_thproximal">
                          <inertial mass="0.04" pos="0 0 0.019" diaginertia="1.36e-05 1.36e-05 3.13e-06"/>
                          <joint name="rh_THJ4" axis="1 0 0" range="0 1.22173"/>
                          <geom class="shadow_collision" type="capsule" size="0.0105 0.009" pos="0 0 0.02"/>
                          <body name="rh_thhub" pos="0 0 0.038">
                            <inertial mass="0.005" pos="0 0 0" diaginertia="1e-06 1e-06 3e-07"/>
                            <joint name="rh_THJ3" axis="1 0 0" range="-0.20944 0.20944"/>
                            <geom class="shadow_collision" type="sphere" size="0.011"/>
                            <body name="rh_thmiddle">
                              <inertial mass="0.02" pos="0 0 0.016" diaginertia="5.1e-06 5.1e-06 1.21e-06"/>
                              <joint name="rh_THJ2" axis="0 -1 0" range="-0.698132 0.698132"/>
                              <geom class="shadow_collision" type="capsule" size="0.009 0.009" pos="0 0 0.012"/>
                              <geom class="shadow_collision" type="sphere" size="0.01" pos="0 0 0.03"/>
                              <body name="rh_thdistal" pos="0 0 0.032" quat="1 0 0 -1">
                                <inertial mass="0.017" pos="0 0 0.0145588" quat="1 0 0 1" diaginertia="2.37794e-06 2.27794e-06 1e-06"/>
                                <joint name="rh_THJ1" axis="1 0 0" range="-0.261799 1.5708"/>
                                <!-- fit mesh="th_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
                                <geom class="shadow_collision" type="capsule" size="0.0113 0.0095" pos="0 0.0003 0.017"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Mechanically joined neighbours two links apart. Their fitted primitives overlap where the mesh
       hulls do not (the reference's contact rate for these pairs is ~1% of steps under a random policy,
       the primitives' 60%), so they do not collide. All other pairs collide as in the reference. -->
  <contact>
    <exclude body1="torso_link" body2="left_shoulder_roll_link"/>
    <exclude body1="torso_link" body2="right_shoulder_roll_link"/>
    <exclude body1="pelvis" body2="left_hip_roll_link"/>
    <exclude body1="pelvis" body2="right_hip_roll_link"/>
    <!-- The reference's own excludes: the wrist against the forearm, the thumb's proximal against
         its middle phalanx. -->
    <exclude body1="lh_wrist" body2="left_elbow_link"/>
    <exclude body1="lh_thproximal" body2="lh_thmiddle"/>
    <exclude body1="rh_wrist" body2="right_elbow_link"/>
    <exclude body1="rh_thproximal" body2="rh_thmiddle"/>
  </contact>

  <!-- J0 = J1 + J2 of each finger but the thumb: one servo curls the middle and distal phalanges. -->
  <tendon>
    <fixed name="lh_FFJ0"><joint joint="lh_FFJ2" coef="1"/><joint joint="lh_FFJ1" coef="1"/></fixed>
    <fixed name="lh_MFJ0"><joint joint="lh_MFJ2" coef="1"/><joint joint="lh_MFJ1" coef="1"/></fixed>
    <fixed name="lh_RFJ0"><joint joint="lh_RFJ2" coef="1"/><joint joint="lh_RFJ1" coef="1"/></fixed>
    <fixed name="lh_LFJ0"><joint joint="lh_LFJ2" coef="1"/><joint joint="lh_LFJ1" coef="1"/></fixed>
    <fixed name="rh_FFJ0"><joint joint="rh_FFJ2" coef="1"/><joint joint="rh_FFJ1" coef="1"/></fixed>
    <fixed name="rh_MFJ0"><joint joint="rh_MFJ2" coef="1"/><joint joint="rh_MFJ1" coef="1"/></fixed>
    <fixed name="rh_RFJ0"><joint joint="rh_RFJ2" coef="1"/><joint joint="rh_RFJ1" coef="1"/></fixed>
    <fixed name="rh_LFJ0"><joint joint="rh_LFJ2" coef="1"/><joint joint="rh_LFJ1" coef="1"/></fixed>
  </tendon>

  <actuator>
    <general name="left_hip_yaw" joint="left_hip_yaw" ctrlrange="-0.43 0.43" class="hip"/>
    <general name="left_hip_roll" joint="left_hip_roll" ctrlrange="-0.43 0.43" class="hip"/>
    <general name="left_hip_pitch" joint="left_hip_pitch" ctrlrange="-3.14 2.53" class="hip"/>
    <general name="left_knee" joint="left_knee" ctrlrange="-0.26 2.05" class="knee"/>
    <general name="left_ankle" joint="left_ankle" ctrlrange="-0.87 0.52" class="ankle"/>
    <general name="right_hip_yaw" joint="right_hip_yaw" ctrlrange="-0.43 0.43" class="hip"/>
    <general name="right_hip_roll" joint="right_hip_roll" ctrlrange="-0.43 0.43" class="hip"/>
    <general name="right_hip_pitch" joint="right_hip_pitch" ctrlrange="-3.14 2.53" class="hip"/>
    <general name="right_knee" joint="right_knee" ctrlrange="-0.26 2.05" class="knee"/>
    <general name="right_ankle" joint="right_ankle" ctrlrange="-0.87 0.52" class="ankle"/>
    <general name="torso" joint="torso" ctrlrange="-2.35 2.35" class="torso"/>
    <general name="left_shoulder_pitch" joint="left_shoulder_pitch" ctrlrange="-2.87 2.87"
             class="shoulder1"/>
    <general name="left_shoulder_roll" joint="left_shoulder_roll" ctrlrange="-0.34 3.11"
             class="shoulder1"/>
    <general name="left_shoulder_yaw" joint="left_shoulder_yaw" ctrlrange="-1.3 4.45" class="shoulder2"/>
    <general name="left_elbow" joint="left_elbow" ctrlrange="-1.25 2.61" class="elbow"/>
    <general name="left_wrist_yaw" joint="left_wrist_yaw" ctrlrange="-0.15 1.57" class="wrist_yaw"/>
    <general name="right_shoulder_pitch" joint="right_shoulder_pitch" ctrlrange="-2.87 2.87"
             class="shoulder1"/>
    <general name="right_shoulder_roll" joint="right_shoulder_roll" ctrlrange="-3.11 0.34"
             class="shoulder1"/>
    <general name="right_shoulder_yaw" joint="right_shoulder_yaw" ctrlrange="-4.45 1.3"
             class="shoulder2"/>
    <general name="right_elbow" joint="right_elbow" ctrlrange="-1.25 2.61" class="elbow"/>
    <general name="right_wrist_yaw" joint="right_wrist_yaw" ctrlrange="-0.15 1.57" class="wrist_yaw"/>
  </actuator>

  <!-- Hand servos, left hand then right: targets span the joint range (the tendon's [0, 3.1415]);
       gains and force limits from the shadow_servo_* classes. -->
  <actuator>
    <general name="lh_A_WRJ2" joint="lh_WRJ2" ctrlrange="-0.523599 0.174533" class="shadow_servo_WRJ2"/>
    <general name="lh_A_WRJ1" joint="lh_WRJ1" ctrlrange="-0.698132 0.488692" class="shadow_servo_WRJ1"/>
    <general name="lh_A_THJ5" joint="lh_THJ5" ctrlrange="-1.0472 1.0472" class="shadow_servo_THJ5"/>
    <general name="lh_A_THJ4" joint="lh_THJ4" ctrlrange="0 1.22173" class="shadow_servo_THJ4"/>
    <general name="lh_A_THJ3" joint="lh_THJ3" ctrlrange="-0.20944 0.20944" class="shadow_servo_THJ3"/>
    <general name="lh_A_THJ2" joint="lh_THJ2" ctrlrange="-0.698132 0.698132" class="shadow_servo_THJ2"/>
    <general name="lh_A_THJ1" joint="lh_THJ1" ctrlrange="-0.261799 1.5708" class="shadow_servo_THJ1"/>
    <general name="lh_A_FFJ4" joint="lh_FFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="lh_A_FFJ3" joint="lh_FFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="lh_A_FFJ0" tendon="lh_FFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="lh_A_MFJ4" joint="lh_MFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="lh_A_MFJ3" joint="lh_MFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="lh_A_MFJ0" tendon="lh_MFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="lh_A_RFJ4" joint="lh_RFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="lh_A_RFJ3" joint="lh_RFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="lh_A_RFJ0" tendon="lh_RFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="lh_A_LFJ5" joint="lh_LFJ5" ctrlrange="0 0.785398" class="shadow_servo_LFJ5"/>
    <general name="lh_A_LFJ4" joint="lh_LFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="lh_A_LFJ3" joint="lh_LFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="lh_A_LFJ0" tendon="lh_LFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="rh_A_WRJ2" joint="rh_WRJ2" ctrlrange="-0.523599 0.174533" class="shadow_servo_WRJ2"/>
    <general name="rh_A_WRJ1" joint="rh_WRJ1" ctrlrange="-0.698132 0.488692" class="shadow_servo_WRJ1"/>
    <general name="rh_A_THJ5" joint="rh_THJ5" ctrlrange="-1.0472 1.0472" class="shadow_servo_THJ5"/>
    <general name="rh_A_THJ4" joint="rh_THJ4" ctrlrange="0 1.22173" class="shadow_servo_THJ4"/>
    <general name="rh_A_THJ3" joint="rh_THJ3" ctrlrange="-0.20944 0.20944" class="shadow_servo_THJ3"/>
    <general name="rh_A_THJ2" joint="rh_THJ2" ctrlrange="-0.698132 0.698132" class="shadow_servo_THJ2"/>
    <general name="rh_A_THJ1" joint="rh_THJ1" ctrlrange="-0.261799 1.5708" class="shadow_servo_THJ1"/>
    <general name="rh_A_FFJ4" joint="rh_FFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="rh_A_FFJ3" joint="rh_FFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="rh_A_FFJ0" tendon="rh_FFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="rh_A_MFJ4" joint="rh_MFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="rh_A_MFJ3" joint="rh_MFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="rh_A_MFJ0" tendon="rh_MFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="rh_A_RFJ4" joint="rh_RFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="rh_A_RFJ3" joint="rh_RFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="rh_A_RFJ0" tendon="rh_RFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
    <general name="rh_A_LFJ5" joint="rh_LFJ5" ctrlrange="0 0.785398" class="shadow_servo_LFJ5"/>
    <general name="rh_A_LFJ4" joint="rh_LFJ4" ctrlrange="-0.349066 0.349066" class="shadow_servo_J4"/>
    <general name="rh_A_LFJ3" joint="rh_LFJ3" ctrlrange="-0.261799 1.5708" class="shadow_servo_J3"/>
    <general name="rh_A_LFJ0" tendon="rh_LFJ0" ctrlrange="0 3.1415" class="shadow_servo_J0"/>
  </actuator>

  <sensor>
    <touch name="left_foot_sensor" site="left_foot"/>
    <touch name="right_foot_sensor" site="right_foot"/>
    <subtreelinvel name="pelvis_subtreelinvel" body="pelvis"/>
    <subtreelinvel name="left_hand_subtreelinvel" body="left_hand"/>
    <subtreelinvel name="right_hand_subtreelinvel" body="right_hand"/>
    <velocimeter name="body_velocimeter" site="com"/>
  </sensor>
</mujoco>
