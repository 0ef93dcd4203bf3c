"""The bimanual robot: URDF written here, pinocchio model, IK with grippers parallel to the table, head camera.

```python
from stages.robot import BimanualIK, JOINT_NAMES
ik = BimanualIK()                                   # RobotConfig(): two UR10e-like arms, head camera
res = ik.solve(left_xyz, right_xyz, q_init=prev)    # prev: the previous IKResult (None: cold start)
res.success, res.position_residual_m, res.orientation_residual_deg, res.iterations
joint_angles = ik.robot.joint_angles(res.arm_q, left_closed, right_closed)   # JOINT_NAMES order
camera = ik.robot.head_camera(480, 360)            # a stages.rendering.PinholeCamera
```
"""

from .ik import ArmSolution, BimanualIK, IKConfig, IKResult, reachability, scripted_trajectory
from .model import ArmMount, CameraIntrinsics, RobotConfig, RobotModel, TipPose
from .urdf import ARM_JOINT_NAMES, FINGER_JOINT_NAMES, JOINT_NAMES, SIDES, build_urdf

__all__ = [
    "ARM_JOINT_NAMES", "FINGER_JOINT_NAMES", "JOINT_NAMES", "SIDES", "ArmMount", "ArmSolution", "BimanualIK",
    "CameraIntrinsics", "IKConfig", "IKResult", "RobotConfig", "RobotModel", "TipPose", "build_urdf",
    "reachability", "scripted_trajectory",
]  # fmt: skip
