"""The Model's names, limits, friction and gravity against the files they come from."""
import os
import pickle
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import eldyn
from conftest import DATA, path


def test_panda_names_limits_gravity():
    f = path("models/panda.urdf")
    model = eldyn.load(f)
    joints = [j for j in ET.parse(f).getroot().findall("joint") if j.get("type") != "fixed"]
    assert model.n == 7 and model.num_bodies == 7
    assert model.joint_names == [j.get("name") for j in joints]
    assert model.link_names == [j.find("child").get("link") for j in joints]
    for key, attr in (("lower", "lower_limits"), ("upper", "upper_limits"),
                      ("velocity", "velocity_limits"), ("effort", "effort_limits")):
        want = [float(j.find("limit").get(key)) for j in joints]
        assert np.array_equal(getattr(model, attr), want), attr
    assert np.array_equal(model.gravity, [0, 0, -9.81])
    assert model.convention == "URDF" and model.format == "urdf" and model.source == f
    assert model.tip_frames == ["panda_link8"]
    assert model.frame_index("panda_link8") == model.frame_names.index("panda_link8")
    assert model.joint_index("panda_joint4") == 3
    assert model.bodies[0].joint_type == "revolute" and model.bodies[0].parent == -1
    assert model.bodies[1].parent == 0 and model.parents == list(range(-1, 6))
    assert model.masses[0] == float(ET.parse(f).getroot().find("link[@name='panda_link1']/inertial/mass").get("value"))


def test_friction_and_rotor_inertia_of_a_dh_table():
    model = eldyn.load(path("models/puma560.yaml"), allow_nonphysical_inertia=True)
    assert model.convention == "standard DH"
    assert (model.rotor_inertia > 0).all() and (model.viscous_friction > 0).all()
    assert (model.coulomb_friction_pos > 0).all() and (model.coulomb_friction_neg < 0).all()
    bare = eldyn.load(path("models/puma560.yaml"), allow_nonphysical_inertia=True,
                      include_rotor_inertia=False, include_friction=False)
    assert (bare.rotor_inertia == 0).all() and (bare.viscous_friction == 0).all()
    qd = np.linspace(-1, 1, 6)
    want = model.viscous_friction * qd + np.where(qd > 0, model.coulomb_friction_pos,
                                                  np.where(qd < 0, model.coulomb_friction_neg, 0))
    np.testing.assert_allclose(eldyn.friction_torque(model, qd), want + model.friction_offset,
                               rtol=1e-15)


def test_urdf_options_root_tips_locked_gravity():
    f = path("tests/data/real/erd_panda.urdf")
    full = eldyn.load(f)
    assert full.has_mimic_joints and full.n == 8 and full.num_bodies == 9
    arm = eldyn.load(f, tips=["panda_link8"], locked_joints={"panda_joint7": 0.3},
                     gravity=(0, 0, -1))
    assert arm.n == 6 and "panda_joint7" not in arm.joint_names
    assert np.array_equal(arm.gravity, [0, 0, -1])
    assert arm.options == {"tips": ["panda_link8"], "locked_joints": {"panda_joint7": 0.3},
                           "gravity": [0.0, 0.0, -1.0]}
    upper = eldyn.load(f, root="panda_link3")
    assert upper.joint_names[0] == "panda_joint4"


def test_repr_and_records():
    model = eldyn.load(path("models/ur5.urdf"))
    assert repr(model).startswith("<eldyn.Model 'ur5")
    b = model.bodies[2]
    assert b.placement.shape == (4, 4) and b.axis.shape == (3,) and b.inertia.inertia.shape == (3, 3)
    assert model.frames[0].body == -1 and model.frames[0].pose.shape == (4, 4)


def test_model_builder_makes_the_two_link_arm_of_the_urdf():
    rx = np.eye(4)
    rx[1:3, 1:3] = [[0, -1], [1, 0]]  # Rx(pi/2): world -> base
    shift = np.eye(4)
    shift[0, 3] = 1.0
    b = eldyn.ModelBuilder("two_link_code")
    b.add_link("base", "world", joint_type="fixed", placement=rx)
    b.add_link("link1", "base", joint_name="joint1", mass=2.0, com=[0.5, 0, 0],
               inertia=np.diag([0.01, 0.2, 0.2]), lower=-np.pi, upper=np.pi)
    b.add_link("link2", "link1", joint_name="joint2", placement=shift, mass=1.5,
               com=[0.4, 0, 0], inertia=np.diag([0.005, 0.1, 0.1]))
    model = b.build()
    urdf = eldyn.load(path("models/two_link.urdf"))
    assert model.joint_names == urdf.joint_names and model.convention == "code"
    q, qd, qdd = [0.3, -0.7], [0.5, 0.2], [1.0, -1.0]
    np.testing.assert_allclose(eldyn.rnea(model, q, qd, qdd), eldyn.rnea(urdf, q, qd, qdd),
                               rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(eldyn.crba(model, q), eldyn.crba(urdf, q), rtol=1e-15, atol=1e-16)
    with pytest.raises(eldyn.ModelError, match="link2"):
        eldyn.ModelBuilder("bad").add_link("link2", "nowhere").build()
    with pytest.raises(eldyn.ArgumentError, match=r"^placement: expected shape \(4, 4\), got \(3, 3\)"):
        eldyn.ModelBuilder("bad").add_link("l", "world", placement=np.eye(3))


def test_a_kinematics_only_file_gives_its_kinematics_and_refuses_its_dynamics():
    model = eldyn.load(path("tests/data/urdf/kinematics_only.urdf"))
    assert not model.has_mass_data and eldyn.load(path("models/panda.urdf")).has_mass_data
    q = np.array([0.0, 0.5])
    J = eldyn.frame_jacobian(model, q, "tool0")
    # the tool at (0.1 + 0.5 cos q2, 0, 0.6 - 0.5 sin q2): column 2 its derivative
    assert J.shape == (6, 2)
    assert abs(J[0, 1] - (-0.5 * np.sin(0.5))) < 1e-15 and abs(J[2, 1] - (-0.5 * np.cos(0.5))) < 1e-15
    with pytest.raises(eldyn.ModelError, match="the file has no mass data"):
        eldyn.crba(model, q)


def test_a_xacro_file_with_packages_and_arguments(tmp_path):
    # the 2019 UR5 outside its package: $(find ur_description) needs packages=
    package = os.path.join(DATA, "xacro", "ur_2019", "ur_description")
    inside = os.path.join(package, "urdf", "ur5_robot.urdf.xacro")
    outside = tmp_path / "ur5_robot.urdf.xacro"
    shutil.copy(inside, outside)
    with pytest.raises(eldyn.ModelError, match=r"\$\(find ur_description\): package not given"):
        eldyn.load(outside)
    model = eldyn.load(outside, packages={"ur_description": package})
    reference = eldyn.load(inside)
    q = np.linspace(-1.0, 1.0, 6)
    assert model.joint_names == reference.joint_names
    assert np.array_equal(eldyn.crba(model, q), eldyn.crba(reference, q))
    # pickled as the URDF it expands to: a worker needs neither the includes nor the package
    again = pickle.loads(pickle.dumps(model))
    assert np.array_equal(eldyn.crba(again, q), eldyn.crba(model, q))
    # $(arg NAME): the file's default, or xacro_args
    arm = tmp_path / "arm.xacro"
    arm.write_text(
        '<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">'
        '<xacro:arg name="m" default="1"/><link name="base"/>'
        '<link name="l1"><inertial><mass value="$(arg m)"/>'
        '<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>'
        '<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/>'
        '<axis xyz="0 0 1"/></joint></robot>')
    assert list(eldyn.load(arm).masses) == [1.0]
    assert list(eldyn.load(arm, xacro_args={"m": "2.5"}).masses) == [2.5]
