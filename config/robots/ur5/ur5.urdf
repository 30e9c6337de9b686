<?xml version="1.0"?>
<!-- UR5 arm for graspselect, written from the UR5 standard DH parameters
     (d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823,
     alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]).
     Frames: base_link is the DH base frame (z up) and tool0 is the DH flange frame, so the FK of
     this chain equals the DH FK exactly (the closed-form IK relies on it; graspselect checks it).
     Each joint origin is the DH transform Tz(d) Tx(a) Rx(alpha) of the previous joint, each link
     frame is the previous DH frame turned by q about its z axis.
     Collision shapes: cylinders around the joint axes and along the tubes, placed at the real
     UR5 axial offsets (shoulder 0.13585, elbow -0.1197, wrist 1 0.093 along the parallel axes),
     radii 0.06 (base, shoulder), 0.055 (upper arm), 0.045 (forearm, wrists). With these numbers
     no two non-adjacent links touch at any configuration unless the arm really folds onto itself:
     the wrist 1 / wrist 3 gap is d5 - 2 * 0.045 = 4.7 mm and the forearm / wrist 2 gap is
     d4 - 0.01615 - 2 * 0.045 = 3.0 mm whatever the joint angles. -->
<robot name="ur5">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <!-- vertical column above the base, then the housing of joint 2 (axis along -y here) -->
    <collision>
      <origin xyz="0 0 0.1045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.089"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04 0.089159" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="upper_arm_link">
    <!-- z = joint 2 axis; the tube runs along -x to the elbow at x = a2, 0.13585 out along z -->
    <collision>
      <origin xyz="0 0 0.13585" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.13585" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.425"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.425 0 0.13585" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
    </collision>
  </link>
  <link name="forearm_link">
    <!-- elbow housing on the joint 3 axis, tube to the joint 4 axis at x = a3, 0.01615 out -->
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.196125 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.39225"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <!-- around the joint 4 axis, up to the plane of the joint 5 axis (z = d4) -->
    <collision>
      <origin xyz="0 0 0.039575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13915"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <!-- around the joint 5 axis, up to the joint 6 axis (z = d5) -->
    <collision>
      <origin xyz="0 0 0.024825" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13965"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <!-- around the joint 6 axis, up to the tool flange (z = d6) -->
    <collision>
      <origin xyz="0 0 0.01865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1273"/></geometry>
    </collision>
  </link>
  <link name="tool0"/>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_flange" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
</robot>
