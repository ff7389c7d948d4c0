"""crosscheck.units: the mm ↔ m conversions of poses."""
import numpy as np

import ref_impl as ri
from crosscheck.units import MM_PER_M, pose_to_metres, pose_to_mm


def test_pose_to_metres_scales_the_translations_only_and_inverts_pose_to_mm(rng):
    T = ri.forward_kinematics(ri.IRB1400, rng.uniform(-1, 1, (50, 6)))
    before = T.copy()
    Tm = pose_to_metres(T)
    assert np.array_equal(T, before)                                       # a new array
    assert np.array_equal(Tm[..., :3, 3], T[..., :3, 3] / MM_PER_M)
    assert np.array_equal(np.delete(Tm.reshape(50, 16), [3, 7, 11], axis=1), np.delete(T.reshape(50, 16), [3, 7, 11], axis=1))
    assert np.allclose(pose_to_mm(Tm), T, rtol=2 * np.finfo(float).eps, atol=0)
    assert pose_to_metres(T[0]).shape == (4, 4)
