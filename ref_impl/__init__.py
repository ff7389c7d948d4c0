"""The paper in code: Szkodny, "Differential kinematics of contemporary industrial robots".

numpy only.  Lengths in mm, angles in rad, joint variables θ' of shape (..., 6).
"""
from .jacobian import gripper_to_flange_differentials, jacobian, jacobian_from_links, jacobian_general
from .kinematics import (axis_angle_matrix, dh_transform, forward_kinematics, forward_kinematics_closed_form, gripper_matrix,
                         gripper_pose, link_matrices, link_matrices_from_dh, partial_chain)
from .robot import IRB1400, Robot, as_joint_array, check_within_limits, within_limits
from . import ik, robots
from .singularities import (dimensionless_jacobian, jacobian_det, jacobian_det_printed, jacobian_rank,
                            elbow_distance, theta3_star_dd, locus_reachability, minimal_increment, singular_distances,
                            singular_factors, singular_theta3_double_star, singular_theta3_star,
                            theta3_double_star_discriminant, theta3_star_roots, vanishing_factors)

__all__ = [
    "ik", "robots",
    "Robot", "IRB1400", "as_joint_array", "within_limits", "check_within_limits",
    "axis_angle_matrix", "dh_transform", "link_matrices", "link_matrices_from_dh", "gripper_matrix", "partial_chain",
    "forward_kinematics", "forward_kinematics_closed_form", "gripper_pose",
    "jacobian", "jacobian_general", "jacobian_from_links", "gripper_to_flange_differentials",
    "jacobian_det", "jacobian_det_printed", "elbow_distance", "theta3_star_dd", "jacobian_rank", "dimensionless_jacobian", "singular_factors", "singular_distances", "vanishing_factors",
    "singular_theta3_star", "theta3_star_roots", "singular_theta3_double_star",
    "theta3_double_star_discriminant", "locus_reachability", "minimal_increment",
]
