"""Factories for ``neurocore study benchmark --controller`` (tests/python/test_study_benchmark.py):
PD written in Python with its gains declared, the same untuned, and a built-in config."""

import numpy as np

import neurocore as nc


class PythonPD(nc.PythonController):
    """tau = -kp (q - q*) - kd (q' - q*'): the law of the built-in PDController."""

    def __init__(self, arm, kp: float, kd: float) -> None:
        super().__init__(arm.n_joints, safety=nc.SafetyConfig(arm.n_joints,
                                                              torque_limit=arm.torque_limit))
        self.kp, self.kd = kp, kd

    def law(self, q, qd, ref, dt):
        return -self.kp * (q - ref.q) - self.kd * (qd - ref.qd)


def make(arm, kp: float = 100.0, kd: float = 20.0):
    return PythonPD(arm, kp, kd)


# two gains, their ranges scaled by the arm's heaviest inertia, like the built-in PD's rule
make.gains = lambda arm: {"kp": (100.0 * arm.m_heavy, 10.0 * arm.m_heavy, 1e3 * arm.m_heavy),
                          "kd": (20.0 * arm.m_heavy, 2.0 * arm.m_heavy, 200.0 * arm.m_heavy)}
make.label = "PD in Python"


def untuned(arm):
    return PythonPD(arm, 100.0 * arm.m_heavy, 20.0 * arm.m_heavy)


def builtin(arm, kp: float = 100.0, kd: float = 20.0):
    """A built-in model-based config: the scenario gives it the nominal model."""
    return nc.PDGravityConfig(arm.n_joints, kp=np.full(arm.n_joints, kp),
                              kd=np.full(arm.n_joints, kd),
                              safety=nc.SafetyConfig(arm.n_joints, torque_limit=arm.torque_limit))


builtin.gains = {"kp": (300.0, 30.0, 3000.0), "kd": (60.0, 6.0, 600.0)}


def wrong_limit(arm):
    return PythonPD(dataclass_replace(arm), 1.0, 1.0)


def dataclass_replace(arm):
    import dataclasses

    return dataclasses.replace(arm, torque_limit=2 * arm.torque_limit)


not_a_function = 3
