<!-- The paper's planar two-link arm as a MuJoCo model (MJCF), TwoLinkArm with the default
     ArmParams (docs/theory.md section 2), for neurocore.MujocoArm.

     Links are solid cylinders of length l = 1 m and radius r = 0.5 m along their body's x axis,
     masses m1 = 0.8 kg and m2 = 2.3 kg: MuJoCo computes each body's inertia from its cylinder
     (m r^2/2 about the axis, m (3 r^2 + l^2)/12 across it, centre at l/2), the same numbers the
     URDF twin two_link_arm.urdf writes out, so the agreement with TwoLinkArm checks MuJoCo's
     geometry-to-inertia step as well.

     The arm moves in the vertical x-z plane; both hinges turn about -y, so at q1 = 0 link 1
     points along +x (horizontal) and q1 > 0 lifts it, as TwoLinkArm measures q1 from the
     horizontal; q2 is link 2's angle relative to link 1. Friction is the paper's: viscous
     nu = 0.4 N m s/rad as joint damping (MuJoCo's passive force -b q', exactly nu q') and
     Coulomb kappa = 0.8 N m as frictionloss (MuJoCo's dry-friction constraint, a soft version
     of kappa sign(q'); MujocoArmConfig.friction_loss = false drops it).

     Contact: the cylinders collide with nothing (contype = conaffinity = 0: they carry the
     paper's inertia, not its shape); the tip sphere (radius 5 cm, no mass) collides with
     whatever a scene adds, e.g. the wall of neurocore.mujoco.contact_scene(). -->
<mujoco model="two_link_arm">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <joint type="hinge" axis="0 -1 0" damping="0.4" frictionloss="0.8"/>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="link1">
      <joint name="joint1"/>
      <geom name="link1" type="cylinder" fromto="0 0 0 1 0 0" size="0.5" mass="0.8"/>
      <body name="link2" pos="1 0 0">
        <joint name="joint2"/>
        <geom name="link2" type="cylinder" fromto="0 0 0 1 0 0" size="0.5" mass="2.3"/>
        <site name="tip" pos="1 0 0"/>
        <geom name="tip" type="sphere" pos="1 0 0" size="0.05" density="0" contype="1"
              conaffinity="1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
