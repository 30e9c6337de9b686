<?xml version="1.0"?>
<!-- Barrett BH8-282, written for graspgen from FACTS.md numbers (not a copy of any public URDF).
     Palm frame: origin at the wrist, z out of the palm face (z = 0.075), fingers 1 and 2 on +y of
     their spread pivots at x = -/+0.025 (palm offset 0.025), finger 3 fixed at y = -0.05.
     Knuckle 0.050 (pivot to flexion axis), proximal 0.070, distal 0.050 to the end of the tip
     (fingertip centre 0.040, sphere r = 0.010), distal bent 42 deg inward at j*3 = 0.
     Spread j11 0..pi, j21 mimic x1; flexion j12/j22/j32 0..2.44; distal mimic x0.344 (0..0.84).
     Collision shapes between the palm and the finger bases (spine, palm plate, knuckles about each
     flexion axis, knuckle base boxes) follow the public BH8 description's primitive shapes (sizes
     only), shifted to this file's heights; the kinematics are unchanged (the flexion axes lie
     0.02 above the spread pivots here and 0.0339 there, which only moves the palm origin, since the
     spread axes are vertical). -->
<robot name="barrett_bh8_282">
  <link name="palm">
    <collision><origin xyz="0 0 0.0375" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.075"/></geometry></collision>
    <!-- Solid between the palm and the finger bases, sized after the public BH8 description's primitive
         collision shapes (jhu-lcsr barrett_model: flexion axes 0.0754 above its palm origin; here they
         are at 0.095, so its heights are shifted by +0.0196 and mirrored in y, finger 3 being on -y here):
         the spine under the knuckles, the palm plate (top 3 mm above the flexion axes) and the fixed
         knuckle of finger 3 (r 0.015 about its flexion axis). -->
    <collision><origin xyz="0 -0.01105 0.07728" rpy="0 0 0"/><geometry><box size="0.024 0.108 0.033"/></geometry></collision>
    <collision><origin xyz="0 0 0.09203" rpy="0 0 0"/><geometry><box size="0.076 0.046 0.012"/></geometry></collision>
    <collision><origin xyz="0 -0.05 0.095" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.015" length="0.024"/></geometry></collision>
  </link>
  <link name="finger1_knuckle">
    <collision><origin xyz="0.03217 0 0.00284" rpy="0 0 0"/><geometry><box size="0.066 0.024 0.033"/></geometry></collision>
    <collision><origin xyz="0.05 0 0.02" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.015" length="0.024"/></geometry></collision>
  </link>
  <link name="finger1_proximal">
    <collision><origin xyz="0 0 0.038" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.064"/></geometry></collision>
  </link>
  <link name="finger1_distal">
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="finger2_knuckle">
    <collision><origin xyz="0.03217 0 0.00284" rpy="0 0 0"/><geometry><box size="0.066 0.024 0.033"/></geometry></collision>
    <collision><origin xyz="0.05 0 0.02" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.015" length="0.024"/></geometry></collision>
  </link>
  <link name="finger2_proximal">
    <collision><origin xyz="0 0 0.038" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.064"/></geometry></collision>
  </link>
  <link name="finger2_distal">
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="finger3_proximal">
    <collision><origin xyz="0 0 0.038" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.064"/></geometry></collision>
  </link>
  <link name="finger3_distal">
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>

  <joint name="j11" type="revolute">
    <parent link="palm"/><child link="finger1_knuckle"/>
    <origin xyz="-0.025 0 0.075" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.141592653589793" effort="2" velocity="1"/>
  </joint>
  <joint name="j12" type="revolute">
    <parent link="finger1_knuckle"/><child link="finger1_proximal"/>
    <origin xyz="0.05 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="1"/>
  </joint>
  <joint name="j13" type="revolute">
    <parent link="finger1_proximal"/><child link="finger1_distal"/>
    <origin xyz="0 0 0.07" rpy="0 -0.7330382858376184 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="2" velocity="1"/>
    <mimic joint="j12" multiplier="0.344" offset="0"/>
  </joint>
  <joint name="j21" type="revolute">
    <parent link="palm"/><child link="finger2_knuckle"/>
    <origin xyz="0.025 0 0.075" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.141592653589793" effort="2" velocity="1"/>
    <mimic joint="j11" multiplier="1" offset="0"/>
  </joint>
  <joint name="j22" type="revolute">
    <parent link="finger2_knuckle"/><child link="finger2_proximal"/>
    <origin xyz="0.05 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="1"/>
  </joint>
  <joint name="j23" type="revolute">
    <parent link="finger2_proximal"/><child link="finger2_distal"/>
    <origin xyz="0 0 0.07" rpy="0 -0.7330382858376184 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="2" velocity="1"/>
    <mimic joint="j22" multiplier="0.344" offset="0"/>
  </joint>
  <joint name="j32" type="revolute">
    <parent link="palm"/><child link="finger3_proximal"/>
    <origin xyz="0 -0.05 0.095" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="1"/>
  </joint>
  <joint name="j33" type="revolute">
    <parent link="finger3_proximal"/><child link="finger3_distal"/>
    <origin xyz="0 0 0.07" rpy="0 -0.7330382858376184 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="2" velocity="1"/>
    <mimic joint="j32" multiplier="0.344" offset="0"/>
  </joint>
</robot>
