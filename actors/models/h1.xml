<!--
  The project's Unitree H1 for MuJoCo 2.2.2, included by the scenes in actors/scenes/.

  Kinematics, inertias, joints, actuators, sites and sensors are those of Humanoid-Bench's
  robots/h1_pos.xml (MIT; itself from MuJoCo Menagerie's unitree_h1, BSD-3-Clause), so that bodies,
  sites, masses and gains match it exactly (tests/actors/models/h1_test.cc checks this against the
  reference). What differs: collision geometry is one primitive per link instead of the link's mesh,
  fitted by actors/tools (flam-fit-collision) to contain every vertex of the reference mesh, and the
  primitives are also what is drawn, so the model needs no file outside the project. The geom after
  each "fit" marker is written by

    flam-fit-collision --meshes <humanoid_bench>/assets/h1/assets --model actors/models/h1.xml --write

  Actuators are position servos (docs/humanoid_bench.md §3): force = kp (ctrl - q) - kv qdot,
  clamped to forcerange, written as MuJoCo 2.2.2 <general> elements (2.2.2's <position> has no kv).
-->
<mujoco model="h1">
  <compiler angle="radian" autolimits="true"/>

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
    </default>
  </default>

  <asset>
    <material name="h1_black" rgba="0.1 0.1 0.1 1"/>
    <material name="h1_grey" rgba="0.35 0.35 0.38 1"/>
  </asset>

  <worldbody>
    <body name="pelvis" pos="0 0 2.7" childclass="h1">
      <site name="com" pos="0 0 0" rgba="1 0 0 0" size="0.01"/>
      <camera name="cam_default" pos="2 3 0.8" mode="trackcom" xyaxes="-1 0.5 0 -0.2 -0.2 1"/>
      <camera name="cam_maze" pos="3 3 3" mode="trackcom" xyaxes="-0.5 0.5 0 -0.4 -0.4 1"/>
      <camera name="cam_hurdle" pos="-3 3 3" mode="trackcom" xyaxes="-0.5 -0.5 0 0.4 -0.4 1"/>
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
                <body name="left_hand" pos="0.31 0 -0.01"/>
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
                <body name="right_hand" pos="0.31 0 -0.01"/>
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
  </contact>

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
    <general name="right_shoulder_pitch" joint="right_shoulder_pitch" ctrlrange="-2.87 2.87"
             class="shoulder1"/>
    <general name="right_shoulder_roll" joint="right_shoulder_roll" ctrlrange="-3.11 0.34"
             class="shoulder1"/>
    <general name="right_shoulder_yaw" joint="right_shoulder_yaw" ctrlrange="-4.45 1.3"
             class="shoulder2"/>
    <general name="right_elbow" joint="right_elbow" ctrlrange="-1.25 2.61" class="elbow"/>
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
