"""Arm planning: robot models, inverse kinematics, joint-space approach, squeeze, trajectories."""
