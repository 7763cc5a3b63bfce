"""A robot built from a model file is the file as read once (issue 28): RobotArm.from_urdf used to
read the URDF a second time, unchecked, to keep its text, so that a file changed in between
pickled and compared as another robot than the one built. The opens of the file are counted with
Linux's inotify (ctypes, no package), and the kept text is checked against the file at build
time after the file changed."""

import ctypes
import os
import pickle
import struct
import sys

import pytest

from neurocore import mujoco, robots

from robot_support import needs_mujoco, needs_robots

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="inotify is Linux's")

IN_OPEN, IN_CLOSE_WRITE, IN_CLOSE_NOWRITE = 0x20, 0x08, 0x10
EVENT = struct.Struct("iIII")  # struct inotify_event: wd, mask, cookie, len (then the name)


class Opens:
    """Counts the opens of one file while the block runs. Closes are watched too: inotify merges
    two identical events in a row, and an open, a close and an open are not."""

    def __init__(self, path):
        self.path = os.fsencode(path)
        self.count = 0

    def __enter__(self):
        libc = ctypes.CDLL(None, use_errno=True)
        self.fd = libc.inotify_init1(os.O_NONBLOCK | os.O_CLOEXEC)
        assert self.fd >= 0, os.strerror(ctypes.get_errno())
        mask = IN_OPEN | IN_CLOSE_WRITE | IN_CLOSE_NOWRITE
        assert libc.inotify_add_watch(self.fd, self.path, mask) >= 0, \
            os.strerror(ctypes.get_errno())
        return self

    def __exit__(self, *exc):
        try:
            data = os.read(self.fd, 1 << 16)
        except BlockingIOError:
            data = b""
        finally:
            os.close(self.fd)
        offset = 0
        while offset < len(data):
            _, mask, _, length = EVENT.unpack_from(data, offset)
            self.count += bool(mask & IN_OPEN)
            offset += EVENT.size + length
        return False


def test_the_counter_sees_each_open(tmp_path):
    path = tmp_path / "f.txt"
    path.write_text("x")
    with Opens(path) as opens:
        path.read_text()
        path.read_text()
    assert opens.count == 2


@needs_robots
def test_a_robot_arm_reads_its_urdf_file_once_and_keeps_that_text(tmp_path):
    text = robots.urdf_path("two_link").read_text()
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    RobotArm = robots._extension().RobotArm
    with Opens(path) as opens:
        arm = RobotArm.from_urdf(path)
    assert opens.count == 1  # two before the fix: the second read kept the text
    other = text.replace('name="two_link_arm"', 'name="changed"')
    assert other != text
    path.write_text(other)
    assert arm.urdf == text and arm.urdf_path == str(path)
    assert arm.__getstate__()[0] == text  # what a pickle holds and rebuilds
    data = pickle.dumps(arm)
    with pytest.raises(ValueError, match="holds another URDF"):  # robots._checked_attributes
        pickle.loads(data)
    assert RobotArm.from_urdf(path) != arm  # the file is another robot now
    path.write_text(text)
    back = pickle.loads(data)
    assert back.urdf == text and back.name == "two_link_arm" and back == arm


@needs_mujoco
def test_a_mujoco_arm_reads_its_model_file_once_and_keeps_that_model(tmp_path):
    text = mujoco.model_path().read_text()
    path = tmp_path / "arm.xml"
    path.write_text(text)
    MujocoArm = mujoco._extension().MujocoArm
    with Opens(path) as opens:
        arm = MujocoArm.from_file(path)
    assert opens.count == 1  # MuJoCo parses the file itself (its folder resolves <include>)
    xml, n = arm.xml, arm.n_joints
    path.write_text(mujoco.contact_scene())  # the arm above a table: another model
    assert arm.xml == xml and MujocoArm.from_string(xml, config=arm.config) == arm
    back = pickle.loads(pickle.dumps(arm))
    assert back == arm and back.n_joints == n and back.xml_path == str(path)
    assert MujocoArm.from_file(path) != arm
