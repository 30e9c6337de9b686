<?xml version="1.0"?>
<!-- Franka Emika Panda arm for graspselect, written from Franka's published kinematics
     (Franka Control Interface documentation, "Robot and interface specifications": modified
     (Craig) DH parameters and joint limits):
       joint   a (m)    d (m)   alpha (rad)
       1       0        0.333   0
       2       0        0       -pi/2
       3       0        0.316    pi/2
       4       0.0825   0        pi/2
       5      -0.0825   0.384   -pi/2
       6       0        0        pi/2
       7       0.088    0        pi/2
       flange  0        0.107    0
     A modified DH row is Rx(alpha) Tx(a) Rz(theta) Tz(d): as a URDF joint origin it is
     xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0), every joint turning about z.
     Limits (rad), same source: q1, q3, q5, q7 +-2.8973; q2 +-1.7628; q4 [-3.0718, -0.0698];
     q6 [-0.0175, 3.7525]. Link and joint names follow franka_description (panda_link0..8).
     Collision shapes: our own spheres and cylinders enclosing the link housings (outer
     diameter ~0.12 m at the shoulder and elbow, ~0.11 m at the forearm and wrist, from the
     datasheet's dimensional drawing), not Franka's meshes. At the "ready" pose
     q = (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4) no two non-adjacent links touch (tests/select). -->
<robot name="panda">
  <link name="panda_link0">
    <!-- the base housing: 0.14 m tall, reaching back (-x) to the cable outlet -->
    <collision>
      <origin xyz="-0.03 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <!-- the column below joint 2 (this frame sits at the shoulder, z = joint 1 axis) -->
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </collision>
  </link>
  <link name="panda_link2">
    <!-- shoulder housing around joint 2 and the upper arm along -y towards joint 3 -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </collision>
  </link>
  <link name="panda_link3">
    <!-- the rest of the upper arm below joint 3, and the elbow housing at joint 4 -->
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0825 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="panda_link4">
    <!-- the start of the forearm (along +y, 0.0825 back along -x) -->
    <collision>
      <origin xyz="-0.0825 0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="panda_link5">
    <!-- the forearm, along -z up to the wrist (joint 6 sits at this frame's origin) -->
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="panda_link6">
    <!-- the wrist housing around joint 6 and the offset towards joint 7 (+x) -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.088 0.02 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="panda_link7">
    <!-- the last housing, ending at the flange (z = 0.107) -->
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="panda_link8"/>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
</robot>
