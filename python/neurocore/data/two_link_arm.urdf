<?xml version="1.0"?>
<!-- The paper's planar two-link arm, neurocore.TwoLinkArm with the default ArmParams (docs/theory.md
     section 2): links are solid cylinders of length l = 1 m and radius r = 0.5 m along their
     link's x axis, masses m1 = 0.8 kg and m2 = 2.3 kg, centre of mass at l/2.

     Inertia about the centre of mass of a solid cylinder whose axis is x: m r^2/2 about x, and
     m (r^2/4 + l^2/12) about the transverse axes y and z; with the parallel-axis term m (l/2)^2
     the inertia about the joint axis z is m (r^2/4 + l^2/3), the term of M11 and M22 in
     docs/theory.md section 2.
       link1: ixx = 0.8 * 0.125 = 0.1,  iyy = izz = 0.8 * (1/16 + 1/12) = 7/60
       link2: ixx = 2.3 * 0.125 = 0.2875, iyy = izz = 2.3 * (1/16 + 1/12) = 2.3 * 7/48

     Both joints turn about their z axis. joint1's origin rolls the arm's plane (the links' x-y
     plane) up by 90 degrees about the world x axis, so it is vertical and contains gravity
     (-9.81 along the world z axis, Pinocchio's default): at q1 = 0 link 1 points along the
     world x axis, horizontal, and q1 > 0 lifts it, as TwoLinkArm measures q1 from the
     horizontal. q2 is link 2's angle relative to link 1. Friction is not here: RobotArmConfig
     gives neurocore's viscous and Coulomb friction (nu, kappa), and RobotArm ignores <dynamics>
     tags. The limits are data only (URDF needs them on a revolute joint; TwoLinkArm has none,
     and RobotArm enforces none). The tip frame sits at the end of link 2, where TwoLinkArm's
     payload m_load goes. -->
<robot name="two_link_arm">
  <link name="base_link"/>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="20"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.11666666666666667" iyz="0"
               izz="0.11666666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.5" length="1.0"/></geometry>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="20"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.2875" ixy="0" ixz="0" iyy="0.33541666666666667" iyz="0"
               izz="0.33541666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.5" length="1.0"/></geometry>
    </visual>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
