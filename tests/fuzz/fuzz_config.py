"""atheris fuzz target for neurocore's configuration and validation entry points.

Every input must either be rejected with ValueError/TypeError or build objects whose per-tick
calls return finite torques. A crash, another exception type or a non-finite torque is a
finding. Run: python tests/fuzz/fuzz_config.py -max_total_time=30 (make test does).
"""

import math
import struct
import sys

import atheris

with atheris.instrument_imports():
    import numpy as np

    import neurocore as nc

SPECIALS = (0.0, -0.0, 1.0, -1.0, 1e-300, 1e300, -1e300, math.inf, -math.inf, math.nan)


def floats(fdp, n):
    """n doubles, biased towards the values that break validation."""
    out = []
    for _ in range(n):
        if fdp.ConsumeBool():
            out.append(SPECIALS[fdp.ConsumeIntInRange(0, len(SPECIALS) - 1)])
        else:
            out.append(struct.unpack("d", fdp.ConsumeBytes(8).ljust(8, b"\0"))[0])
    return out


def check_torque(out):
    assert np.all(np.isfinite(out.tau)), f"non-finite torque {out.tau}"


def one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    target = fdp.ConsumeIntInRange(0, 6)
    try:
        if target == 0:
            v = floats(fdp, 12)
            p = nc.ArmParams(m1=v[0], m2=v[1], l1=v[2], l2=v[3], r1=v[4], r2=v[5],
                             m_load=v[6], g=v[7], nu=v[8:10], kappa=v[10:12])
            arm = nc.TwoLinkArm(p)
            state = nc.ArmState(q=floats(fdp, 2), qd=floats(fdp, 2))
            arm.step(state, floats(fdp, 2), 1e-4)
        elif target == 1:
            v = floats(fdp, 10)
            c = nc.IdentifierConfig(A=np.reshape(v[0:4], (2, 2)), eta_bar=v[4], leakage=v[5],
                                    sigma_b=v[6:8], Lambda=v[8:10])
            ident = nc.DnnIdentifier(c)
            ident.step(floats(fdp, 2), floats(fdp, 2), floats(fdp, 2), 1e-4)
        elif target == 2:
            v = floats(fdp, 8)
            cfg = nc.HybridConfig(k=v[0], delta=v[1], Qc=np.reshape(v[2:6], (2, 2)))
            cfg.safety.torque_limit = v[6:8]
            ctrl = nc.HybridController(cfg)
            ref = nc.ReferenceSample(q=floats(fdp, 2), qd=floats(fdp, 2), qdd=floats(fdp, 2))
            for _ in range(3):
                check_torque(ctrl.step(floats(fdp, 2), floats(fdp, 2), ref, 1e-4))
        elif target == 3:
            n = fdp.ConsumeIntInRange(1, 4)
            v = floats(fdp, 3 * n * n)
            A, R, Q = (np.reshape(v[i * n * n:(i + 1) * n * n], (n, n)) for i in range(3))
            P = nc.solve_riccati(A, R, Q)
            assert np.all(np.isfinite(P))
            nc.solve_lyapunov(A, Q)
        elif target == 4:
            v = floats(fdp, 6)
            s = nc.SimConfig(dt=v[0], duration=v[1], q0=v[2:4], qd0=v[4:6],
                             log_every=fdp.ConsumeIntInRange(-2, 5))
            s.validate()
        elif target == 5:
            n = fdp.ConsumeIntInRange(0, 6)
            t = floats(fdp, n)
            q = np.reshape(floats(fdp, 2 * n), (n, 2))
            ref = nc.SampledReference(t, q)
            for x in floats(fdp, 3):
                sample = ref.sample(x)
                assert np.all(np.isfinite(sample.q)), sample
        else:
            v = floats(fdp, 4)
            cfg = nc.PDConfig(kp=v[0], kd=v[1])
            cfg.safety.measurement_bound = v[2]
            ctrl = nc.PDController(cfg)
            ref = nc.ReferenceSample(q=floats(fdp, 2))
            check_torque(ctrl.step(floats(fdp, 2), floats(fdp, 2), ref, v[3]))
    except (ValueError, TypeError):
        pass  # rejected with a clear error: the wanted outcome for bad input


if __name__ == "__main__":
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()
